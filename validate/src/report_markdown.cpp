// report.md: the matrix and its analysis for people. Every number comes from the same structures as
// results.json; the timing section is the only part that changes between two runs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <tuple>

#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/report_files.hpp"

namespace strapbench::validate {

namespace {

std::string f(const char* fmt, double x) {
  char b[64];
  std::snprintf(b, sizeof b, fmt, x);
  return b;
}
std::string e1(double x) {
  return std::isfinite(x) ? f("%.1e", x) : "diverged";  // a non-finite run's statistics are +inf
}
/// A kernel's name; a loaded kernel's with its kind, so that the tables tell it from the catalogue's.
std::string name(int k) {
  const KernelEntry& e = kernel_table()[k];
  const std::string n(e.info->name);
  return e.kind == KernelKind::catalogue ? n : n + " (" + kind_name(e.kind) + ")";
}
std::string hz(double r) {
  return f("%g", r);
}

const RunResult* find_run(const MatrixResults& m, int c, int k, double imu_rate) {
  for (const RunResult& r : m.runs)
    if (r.case_index == c && r.kernel == k && r.imu_rate == imu_rate)
      return &r;
  return nullptr;
}

std::string run_label(const MatrixResults& m, int i) {
  const RunResult& r = m.runs[i];
  return name(r.kernel) + " @ " + hz(r.imu_rate) + " Hz";
}

// The report's sections, in order; each appends its markdown to `o`.

void intro(std::string& o, const MatrixResults& m, const ReportContext& ctx) {
  o += "# strapbench accuracy report (" + m.spec.preset + ")\n\n";
  o += "Made by `" + ctx.command + "`; build: " + ctx.build +
       ". Every number is also in `results.json` and the CSV files beside this report; the plots are made "
       "from `results.json` by `validate/plot_report.py`.\n\n";
  o += "Errors are kernel output minus an exact reference (reference/README.md), IMU increments free of "
       "sensor errors: what is left is the algorithms' own error. *att*: angle of the rotation between the "
       "estimated and true body-to-ECEF attitudes; *vel*: |Δv^e|; *pos*: the ECEF position error (each "
       "defined at the poles too; validate/README.md); max over each run. Algorithm errors (per update, "
       "against the exact "
       "body-frame ϕ_k and ∫C f dt) are drifts |Σ error| / run time.\n\n";
}

void matrix_section(std::string& o, const MatrixResults& m) {
  o += "## Matrix\n\n" + std::to_string(m.kernels.size()) + " kernels × " +
       std::to_string(m.spec.cases.size()) + " motion cases; equal IMU rate: ";
  for (double r : m.spec.rates)
    o += hz(r) + " ";
  o += "Hz; equal navigation-update rate: N × ";
  for (double r : m.spec.nav_rates)
    o += hz(r) + " ";
  o += "Hz; " + std::to_string(m.runs.size()) +
       " runs.\n\n| case | motion | parameters | duration [s] | from t [s] | what "
       "|\n|---|---|---|---|---|---|\n";
  for (const MotionCase& c : m.spec.cases)
    o += "| " + c.id + " | " + c.motion + " | " + (c.params.empty() ? "defaults" : c.params) + " | " +
         f("%g", c.duration) + " | " + f("%g", c.t0) + " | " + c.what + " |\n";
}

/// The runs of external kernels that failed (program_kernel.hpp: NavMetrics::problem), each with its reason;
/// nothing when none did.
void failed_runs_list(std::string& o, const MatrixResults& m, const std::vector<const RunResult*>& diverged) {
  std::string list;
  for (const RunResult* r : diverged)
    if (!r->nav.problem.empty())
      list += "- " + name(r->kernel) + ", " + m.spec.cases[r->case_index].id + " at " + hz(r->imu_rate) +
              " Hz: " + r->nav.problem + "\n";
  if (!list.empty())
    o += "\nWhy the external kernels' runs among them failed (their rows count as non-finite):\n\n" + list;
}

/// Non-finite runs: a finding about a kernel (its error is unbounded there), said before any table.
void diverged_section(std::string& o, const MatrixResults& m) {
  std::vector<const RunResult*> diverged;
  for (const RunResult& r : m.runs)
    if (!r.nav.finite)
      diverged.push_back(&r);
  o += "\n## Runs that went non-finite\n\n";
  if (diverged.empty()) {
    o += "None: every run's errors are finite at every epoch.\n";
    return;
  }
  o += std::to_string(diverged.size()) +
       " runs went non-finite: their errors are \"diverged\" in the tables below (null in results.json), "
       "and no order fit or recommendation uses them.\n\n| kernel | case | IMU rate [Hz] | first non-finite "
       "epoch t [s] | kernel's max\\|ϕ\\| per update [rad] |\n|---|---|---|---|---|\n";
  for (const RunResult* r : diverged)
    o += "| " + name(r->kernel) + " | " + m.spec.cases[r->case_index].id + " | " + hz(r->imu_rate) + " | " +
         f("%.6g", r->nav.nonfinite_t) + " | " + f("%g", kernel_table()[r->kernel].info->max_phi) + " |\n";
  failed_runs_list(o, m, diverged);
}

/// One headline row: case `c`'s seed against its best runs at rate `r0` of the view (0: IMU rate, 1: update
/// rate); empty when a run is missing.
std::string headline_row(const MatrixResults& m, std::size_t c, int view, double r0) {
  const RunResult* seed = find_run(m, int(c), m.kernels.front(), r0);
  const RunResult *ba = nullptr, *bv = nullptr;
  for (const RunResult& r : m.runs) {
    if (r.case_index != int(c) || (view == 0 ? r.imu_rate : r.nav_rate) != r0)
      continue;
    if (!ba || r.nav.att_rad.max < ba->nav.att_rad.max)
      ba = &r;
    if (!bv || r.nav.vel_mps.max < bv->nav.vel_mps.max)
      bv = &r;
  }
  if (!seed || !ba || !bv)
    return {};
  const RunResult* rs[] = {ba, bv};
  std::string at[2];
  for (int i = 0; i < 2; ++i)
    at[i] = name(rs[i]->kernel) + (view == 1 ? " @ " + hz(rs[i]->imu_rate) + " Hz" : std::string());
  return "| " + m.spec.cases[c].id + " | " + e1(seed->nav.att_rad.max) + " | " + e1(seed->nav.vel_mps.max) +
         " | " + e1(ba->nav.att_rad.max) + " (" + at[0] + ") | " + e1(bv->nav.vel_mps.max) + " (" + at[1] +
         ") |\n";
}

/// Headline: per case, the seed against the best kernel, at equal IMU rate and at equal update rate.
void headline_sections(std::string& o, const MatrixResults& m) {
  for (int view = 0; view < 2; ++view) {
    const double r0 = view == 0 ? m.spec.rates.front() : m.spec.nav_rates.front();
    o += view == 0 ? "\n## Headline: the seed against the best kernel at " + hz(r0) + " Hz IMU rate\n\n"
                   : "\n## Headline: the seed against the best kernel at " + hz(r0) +
                         " Hz update rate (an N-sample kernel on N × " + hz(r0) + " Hz samples)\n\n";
    o += "| case | seed att [rad] | seed vel [m/s] | best att [rad] (kernel) | best vel [m/s] (kernel) |\n"
         "|---|---|---|---|---|\n";
    for (std::size_t c = 0; c < m.spec.cases.size(); ++c)
      o += headline_row(m, c, view, r0);
  }
}

void recommendation_section(std::string& o, const MatrixResults& m, const Analysis& a) {
  o +=
      "\n## Recommendation: the cheapest kernel and IMU rate meeting each need\n\n"
      "Cost = census flops per update × update rate (flops per second of navigation, one vehicle); needs are "
      "the largest attitude and velocity error over the case's run; only the rates of the matrix are "
      "tried; kernels without a census (scalar-only plugins, programs) are not candidates.\n\n"
      "| case | need | kernel | IMU rate [Hz] | update rate [Hz] | Mflop/s | att [rad] | vel [m/s] "
      "|\n|---|---|---|---|---|---|---|---|\n";
  for (const Recommendation& r : a.recommendations) {
    o += "| " + m.spec.cases[r.case_index].id + " | " + r.need + " | ";
    if (r.run < 0) {
      o += "none in the matrix | | | | | |\n";
      continue;
    }
    const RunResult& x = m.runs[r.run];
    o += name(x.kernel) + " | " + hz(x.imu_rate) + " | " + hz(x.nav_rate) + " | " +
         f("%.3g", x.flops_per_second / 1e6) + " | " + e1(x.nav.att_rad.max) + " | " + e1(x.nav.vel_mps.max) +
         " |\n";
  }
}

/// The order table: a row per kernel, a column per case with a declared order.
void order_table(std::string& o, const MatrixResults& m, const Analysis& a) {
  std::map<int, std::vector<const OrderRow*>> by_kernel;
  std::vector<int> order_cases;
  for (const OrderRow& r : a.orders)
    if (r.declared >= 0) {
      by_kernel[r.kernel].push_back(&r);
      if (std::find(order_cases.begin(), order_cases.end(), r.case_index) == order_cases.end())
        order_cases.push_back(r.case_index);
    }
  std::sort(order_cases.begin(), order_cases.end());
  o += "| kernel | N | coning | sculling |";
  for (int c : order_cases)
    o += " " + m.spec.cases[c].id + " |";
  o += "\n|---|---|---|---|";
  for (std::size_t i = 0; i < order_cases.size(); ++i)
    o += "---|";
  o += "\n";
  for (int k : m.kernels) {
    const KernelInfo& info = *kernel_table()[k].info;
    o += "| " + name(k) + " | " + std::to_string(info.samples) + " | " + std::to_string(info.coning_order) +
         " | " + std::to_string(info.sculling_order) + " |";
    for (int c : order_cases) {
      const OrderRow* row = nullptr;
      for (const OrderRow* r : by_kernel[k])
        if (r->case_index == c)
          row = r;
      o += row ? (row->fit.points >= 2 ? " " + f("%.2f", row->fit.order) : std::string(" –")) +
                     (row->flagged ? " ⚑" : "") + " |"
               : " |";
    }
    o += "\n";
  }
}

/// The flagged orders, grouped by reason.
void order_reasons(std::string& o, const MatrixResults& m, const Analysis& a) {
  o += "\nFlagged orders (⚑) and their reasons:\n\n";
  std::map<std::string, std::vector<std::string>> reasons;
  for (const OrderRow& r : a.orders)
    if (r.flagged)
      reasons[r.note].push_back(
          name(r.kernel) + " on " + m.spec.cases[r.case_index].id +
          (r.fit.points >= 2 ? f(" (%.2f", r.fit.order) + ", declared " + std::to_string(r.declared) + ")"
                             : " (declared " + std::to_string(r.declared) + ")"));
  if (reasons.empty())
    o += "- none\n";
  for (const auto& [note, who] : reasons) {
    o += "- **" + note + "**: ";
    for (std::size_t i = 0; i < who.size(); ++i)
      o += (i ? "; " : "") + who[i];
    o += "\n";
  }
}

void orders_section(std::string& o, const MatrixResults& m, const Analysis& a) {
  o += "\n## Orders against theory\n\nFitted p of error ≈ c·h^p (least squares on log error against log h "
       "over "
       "the rates above the rounding floor, coarse to fine until the error stops falling), beside the "
       "declared "
       "order, for the metric theory states it for: the per-update coning drift on classical coning, the "
       "per-update Δv drift on classical sculling. A mismatch beyond ±" +
       f("%.1f", kOrderTolerance) + " is flagged with its reason.\n\n";
  order_table(o, m, a);
  order_reasons(o, m, a);
}

/// Of closed-form rows: how many are where the closed form should hold, and how many of those are within
/// the tolerance.
struct Applicable {
  int where = 0, ok = 0;
};
template <class Row>
Applicable count_applicable(const std::vector<Row>& rows) {
  Applicable n;
  for (const Row& r : rows)
    if (r.limit == TheoryLimit::none) {
      ++n.where;
      n.ok += !r.flagged;
    }
  return n;
}

/// Kernels sharing a policy give the same numbers: the applicable rows that differ in (case, IMU rate,
/// measured value), first seen first, each with how many rows share it.
template <class Row>
std::vector<std::pair<const Row*, int>> distinct_rows(const std::vector<Row>& rows, double Row::*measured) {
  std::map<std::tuple<int, double, double>, std::size_t> index;
  std::vector<std::pair<const Row*, int>> out;
  for (const Row& r : rows) {
    if (r.limit != TheoryLimit::none)
      continue;
    auto [it, added] = index.try_emplace(std::make_tuple(r.case_index, r.imu_rate, r.*measured), out.size());
    if (added)
      out.emplace_back(&r, 0);
    ++out[it->second].second;
  }
  return out;
}

/// The closing list of a closed-form section: the flagged comparisons' count by reason.
void flagged_by_reason(std::string& o, const std::map<std::string, int>& flagged, const char* csv) {
  o += "\nThe other comparisons flagged beyond " + f("%.0f", 100 * kClosedFormTolerance) +
       "%, by reason (each row in " + csv + "):\n\n";
  if (flagged.empty())
    o += "- none\n";
  for (const auto& [note, n] : flagged)
    o += "- " + note + ": " + std::to_string(n) + "\n";
}

/// A distinct closed-form row's cells: kernel (and how many alike), case, IMU rate, ΩT, form, theory,
/// measured, ratio and, when flagged, `why`; the row is left open for more cells.
template <class Row>
std::string closed_form_cells(const MatrixResults& m, const Row& r, int n, double theory, double measured,
                              const std::string& why) {
  return "| " + name(r.kernel) + (n > 1 ? " (+" + std::to_string(n - 1) + " alike)" : std::string()) + " | " +
         m.spec.cases[r.case_index].id + " | " + hz(r.imu_rate) + " | " + f("%.3f", r.omega_T) + " | " +
         r.form + " | " + f("%.4e", theory) + " | " + f("%.4e", measured) + " | " + f("%.4f", r.ratio) +
         (r.flagged ? " ⚑ " + why : std::string());
}

void coning_section(std::string& o, const MatrixResults& m, const Analysis& a) {
  const Applicable n = count_applicable(a.closed_forms);
  std::map<std::string, int> flagged;
  for (const ClosedFormRow& r : a.closed_forms)
    if (r.flagged)
      ++flagged[r.note];
  o += "\n## Closed-form coning drift\n\nMeasured per-update coning drift of each kernel's rotation vector "
       "against "
       "ρ_N α²Ω(ΩT)^{2N} (N-sample, Ignagni 1998), α²Ω(Ωh)⁴/60 (one-plus-previous) and α²Ω(Ωh)²/12 (none), "
       "within " +
       f("%.0f", 100 * kClosedFormTolerance) + "%. Of " + std::to_string(a.closed_forms.size()) +
       " comparisons, " + std::to_string(n.where) +
       " are where the closed form should hold (α below the α⁴ regime, ΩT where the "
       "leading term dominates, above the floor): " +
       std::to_string(n.ok) + " within " + f("%.0f", 100 * kClosedFormTolerance) + "%.\n\n";
  o += "| kernel | case | IMU rate [Hz] | ΩT | form | theory [rad/s] | measured [rad/s] | ratio "
       "|\n|---|---|---|---|---|---|---|---|\n";
  for (const auto& [r, alike] : distinct_rows(a.closed_forms, &ClosedFormRow::measured_radps))
    o += closed_form_cells(m, *r, alike, r->theory_radps, r->measured_radps,
                           r->note.substr(0, r->note.find(':'))) +
         " |\n";
  flagged_by_reason(o, flagged, "closed_forms.csv");
  o += "\nUnexplained mismatches: " + std::to_string(a.unexplained) + ".\n";
}

void sculling_section(std::string& o, const MatrixResults& m, const Analysis& a) {
  if (a.sculling_forms.empty())
    return;
  const Applicable n = count_applicable(a.sculling_forms);
  std::map<std::string, int> flagged;
  for (const ScullingFormRow& r : a.sculling_forms)
    if (r.flagged)
      ++flagged[r.note.substr(0, r.note.find(" at "))];
  o += "\n## Closed-form sculling drift\n\nMeasured per-update Δv drift on the `sculling` motion (roll θ0 "
       "sin Ωt in phase with A sin Ωt along y), its down component (the rectification axis), against the "
       "closed forms of validate/theory.hpp: θ0 (A − γθ0)(Ωh)⁴/60 for one-plus-previous with the "
       "closed-form "
       "rotation term (Savage 1998's sculling–coning equivalence with α²Ω ↦ θ0 B, B = A − γθ0 the in-phase "
       "specific force along body y: the gravity reaction leans into it as the body rolls); γθ0²(ΩT)²/12 "
       "for "
       "every form with the first-order rotation term ½Δθ×Δv (its residual ⅙Δθ×(Δθ×Δv) on the gravity "
       "reaction, above any sculling term); θ0 (A + γθ0/2)(Ωh)²/12 with no sculling term. Of " +
       std::to_string(a.sculling_forms.size()) + " comparisons, " + std::to_string(n.where) +
       " are where the closed form should hold (next term of the series below 3%, above the floor): " +
       std::to_string(n.ok) + " within " + f("%.0f", 100 * kClosedFormTolerance) + "%.\n\n";
  o += "| kernel | case | IMU rate [Hz] | ΩT | form | theory [m/s²] | measured [m/s²] | ratio | next term "
       "|\n|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& [r, alike] : distinct_rows(a.sculling_forms, &ScullingFormRow::measured_mps2))
    o += closed_form_cells(m, *r, alike, r->theory_mps2, r->measured_mps2, r->note) + " | " +
         f("%+.1f%%", 100 * r->next_rel) + " |\n";
  flagged_by_reason(o, flagged, "sculling_forms.csv");
}

/// One case's error table in one view (0: columns are IMU rates, 1: update rates).
void case_errors(std::string& o, const MatrixResults& m, std::size_t c, int view) {
  const auto& cols = view == 0 ? m.spec.rates : m.spec.nav_rates;
  o += "\n### " + m.spec.cases[c].id + (view == 0 ? " — equal IMU rate" : " — equal update rate") +
       "\n\n| kernel |";
  for (double r : cols)
    o += " " + hz(r) + " Hz |";
  o += "\n|---|";
  for (std::size_t i = 0; i < cols.size(); ++i)
    o += "---|";
  o += "\n";
  for (int k : m.kernels) {
    o += "| " + name(k) + " |";
    for (double col : cols) {
      const RunResult* r = find_run(m, int(c), k, view == 0 ? col : col * kernel_table()[k].info->samples);
      o += r ? " " + e1(r->nav.att_rad.max) + " / " + e1(r->nav.vel_mps.max) + " |" : " |";
    }
    o += "\n";
  }
}

/// Equal IMU rate and equal update rate tables.
void errors_section(std::string& o, const MatrixResults& m) {
  o += "\n## Errors by case\n\nLargest attitude error [rad] / largest velocity error [m/s] over the run. "
       "First at "
       "equal IMU sample rate (columns: IMU rate), then at equal navigation-update rate (columns: update "
       "rate; an "
       "N-sample kernel on N times the samples).\n";
  for (std::size_t c = 0; c < m.spec.cases.size(); ++c)
    for (int view = 0; view < 2; ++view)
      case_errors(o, m, c, view);
}

void pareto_section(std::string& o, const MatrixResults& m, const Analysis& a) {
  o += "\n## Accuracy against cost: Pareto fronts\n\nPer case, the runs (kernel @ IMU rate, both views) that "
       "no "
       "other run beats in both cost (flops per second) and largest error, cheapest first; runs of kernels "
       "without a census (scalar-only plugins, programs) are left out.\n\n| case | "
       "attitude front | velocity front |\n|---|---|---|\n";
  auto line = [&](const std::vector<int>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i)
      s += (i ? ", " : "") + run_label(m, v[i]);
    return s;
  };
  for (std::size_t c = 0; c < m.spec.cases.size(); ++c)
    o += "| " + m.spec.cases[c].id + " | " + line(a.pareto_att[c]) + " | " + line(a.pareto_vel[c]) + " |\n";
}

std::string ns_cell(double ns) {
  return ns > 0 ? f(ns < 100 ? "%.1f" : "%.0f", ns) : std::string("–");
}

void cost_section(std::string& o, const MatrixResults& m, const Timing& tm) {
  const auto& table = kernel_table();
  auto at = [](const std::vector<double>& v, int k) { return k < int(v.size()) ? v[k] : 0.0; };
  o += "\n## Cost per update\n\nCensus: exact operation count of one update (census/counting.hpp). Times "
       "per vehicle-step (one navigation update), **not deterministic** (machine and load; in cost.json, not "
       "in results.json). In-process on " +
       tm.machine + ": " + tm.how + ".";
  if (tm.have_bench_json)
    o += " From the file: `" + tm.bench.path + "` (strapbench_bench, " + tm.bench.machine +
         "; the benchmark of each figure is named in cost.json).";
  o += "\n\n| kernel | N | flops/update | libm calls/update | scalar ns (in-process) | batched ns "
       "(in-process) |";
  if (tm.have_bench_json)
    o += " scalar ns (file) | batched ns (file) |";
  o += "\n|---|---|---|---|---|---|";
  if (tm.have_bench_json)
    o += "---|---|";
  o += "\n";
  for (int k : m.kernels) {
    o += "| " + name(k) + " | " + std::to_string(table[k].info->samples) + " | " +
         (table[k].has_census ? std::to_string(table[k].census.flops) + " | " +
                                    std::to_string(table[k].census.transcendentals)
                              : std::string("– | –")) +
         " | " + ns_cell(at(tm.scalar_ns_per_update, k)) + " | " + ns_cell(at(tm.batch_ns_per_update, k)) +
         " |";
    if (tm.have_bench_json)
      o += " " + ns_cell(tm.bench.scalar[k].ns_per_vstep) + " | " + ns_cell(tm.bench.batch[k].ns_per_vstep) +
           " |";
    o += "\n";
  }
  o += "\nThis run took " + f("%.1f", tm.matrix_seconds) + " s for the matrix (of which " +
       f("%.1f", tm.reference_seconds) + " s generating references).\n";
}

void plots_section(std::string& o, const ReportContext& ctx) {
  o += "\n## Plots\n\n";
  if (ctx.plots.empty())
    o += "None: " + ctx.plot_note + "\n";
  for (const std::string& p : ctx.plots)
    o += "![" + p + "](" + p + ")\n\n";
}

}  // namespace

std::string report_markdown(const MatrixResults& m, const Analysis& a, const ReportContext& ctx) {
  std::string o;
  intro(o, m, ctx);
  matrix_section(o, m);
  diverged_section(o, m);
  headline_sections(o, m);
  recommendation_section(o, m, a);
  orders_section(o, m, a);
  coning_section(o, m, a);
  sculling_section(o, m, a);
  errors_section(o, m);
  pareto_section(o, m, a);
  cost_section(o, m, ctx.timing);
  plots_section(o, ctx);
  return o;
}

}  // namespace strapbench::validate
