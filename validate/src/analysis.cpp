#include "strapbench/validate/analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/reference/catalogue.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/theory.hpp"

namespace strapbench::validate {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// The closed forms and declared orders are for coning in inertial space; the reference cones on the rotating
// Earth. Once the coning drift itself is below ~1e-13 rad per update, terms outside every closed form show:
// they depend on latitude (moving coning-3e-4rad-20Hz from 45° to 0° moved quat4's ratio at 400 Hz from 3.94
// to 2.69, the ρ_4 term being latitude-free) and on the run length (5.0 over 1 s, 1.09 over 5 s); cross terms
// of ω_ie with the cone rates are the likely source. Not modelled here.
constexpr const char* kEarthNote =
    "Earth-rate cross terms: below ~1e-13 rad per update the coning drift shows terms outside the "
    "inertial-space "
    "closed form, which depend on latitude and run length (likely cross terms of the Earth rate with the "
    "cone "
    "rates; not modelled)";

std::string fmt(const char* f, double a, double b = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

// Largest α [rad] for which a kernel's coning order is its ρ_N term (theory.hpp); the polynomial/Taylor
// kernel has no α⁴ term.
bool alpha4_regime(const KernelInfo& k, double alpha) {
  return coning_theory_limit(k, alpha, 0.0, 1.0, 1.0) == TheoryLimit::alpha4_term;
}

struct CaseParams {
  double alpha = 0, omega = 0;
};

CaseParams case_params(const MotionCase& c) {
  if (!c.coning)
    return {};
  reference::ParamValues p;
  reference::make_motion(c.motion, c.params, &p);
  return {p.get("alpha"), p.get("omega")};
}

struct ScullingParams {
  double theta0 = 0, accel = 0, omega = 0, gamma = 0;
};

ScullingParams sculling_params(const MotionCase& c) {
  reference::ParamValues p;
  reference::make_motion(c.motion, c.params, &p);
  // The reference's gravity at the base point (reference/motions/common.hpp: WGS84 normal gravity).
  return {p.get("theta"), p.get("accel"), p.get("omega"), wgs84::gravity(p.get("lat"), p.get("h"))};
}

double metric_value(const RunResult& r, Metric metric) {
  switch (metric) {
    case Metric::coning_drift:
      return r.algorithm.coning_drift_radps;
    case Metric::att_update_drift:
      return r.algorithm.att_update_drift_radps;
    case Metric::dv_drift:
      return r.algorithm.dv_drift_mps2;
    case Metric::att_max:
      return r.nav.att_rad.max;
    case Metric::vel_max:
      break;
  }
  return r.nav.vel_mps.max;
}

}  // namespace

// Floors: a per-update error of a few ulps of the update's own size, if it were biased, gives a drift of
// 10 ε |ϕ| / T (rad/s) or 10 ε |Δv| / T (m/s²); a run of n updates accumulates at most ~10 ε n in attitude
// (unit-quaternion products, ≈ 1e-16 rad per update measured at rest) and ~1e-14 n m/s in velocity.
std::string to_string(Metric metric) {
  static constexpr const char* kNames[] = {"coning_drift", "att_update_drift", "dv_drift", "att_max",
                                           "vel_max"};
  return kNames[int(metric)];
}

double error_floor(const RunResult& r, Metric metric) {
  const double T = 1.0 / r.nav_rate;
  if (metric == Metric::coning_drift || metric == Metric::att_update_drift)
    return 10 * kEps * r.algorithm.phi_mean_rad / T;
  if (metric == Metric::dv_drift)
    return 10 * kEps * r.algorithm.dv_mean_mps / T;
  if (metric == Metric::att_max)
    return 10 * kEps * double(r.nav.updates);
  return 1e-14 * double(r.nav.updates);
}

namespace {

/// The runs of one (case, kernel) in the equal-IMU-rate view, ascending rate, with what every row kind
/// needs of them.
struct Series {
  const MatrixResults& m;
  int c, k;
  const std::vector<int>& idx;
  const MotionCase& mc;
  const KernelInfo& info;
  CaseParams cp;
  const RunResult& first() const { return m.runs[idx.front()]; }
};

/// The reason a flagged coning order misses its declared order, after refitting over the rates where the
/// series in ΩT converges fast (theory.hpp's bound): the coarse rates carry the next terms of the series.
std::string coning_refit_note(const Series& s, const OrderRow& row, const std::vector<double>& h,
                              const std::vector<double>& e, const std::vector<double>& fl) {
  std::vector<double> h2, e2, f2;
  for (std::size_t i = 0; i < h.size(); ++i)
    if (coning_theory_limit(s.info, s.cp.alpha, s.cp.omega, h[i], 1.0) != TheoryLimit::higher_terms)
      h2.push_back(h[i]), e2.push_back(e[i]), f2.push_back(fl[i]);
  const OrderFit f = fit_order(h2, e2, f2, 2);
  // Drift per update at the finest rate of the fit.
  const double finest =
      e[std::size_t(row.fit.points) - 1] * h[std::size_t(row.fit.points) - 1] * s.info.samples;
  if (f.ok && std::abs(f.order - row.declared) <= kOrderTolerance)
    return fmt("higher terms in WT at the coarse rates; over the fine rates the order is %.2f", f.order);
  if (finest < 1e-13)
    return kEarthNote;
  return "UNEXPLAINED";
}

/// Why a row with a declared order is flagged (or what limited its fit); empty when nothing is to say.
std::string order_note(const Series& s, const OrderRow& row, const std::vector<double>& h,
                       const std::vector<double>& e, const std::vector<double>& fl) {
  const bool off = row.flagged;
  if (!row.fit.ok)
    return "floor reached: " + std::to_string(row.fit.points) + " rate(s) above the rounding floor";
  if (off && s.mc.coning && alpha4_regime(s.info, s.cp.alpha) && s.info.name != "taylor4" &&
      !s.info.name.starts_with("fiter"))  // series / Picard: every order in alpha
    return fmt(
        "alpha^4 term dominates at alpha = %.3g rad (third-order terms of phi that no "
        "cross-product form models; kernels/README.md, Orders)",
        s.cp.alpha);
  if (off && s.mc.sculling && !kernel_table()[s.k].rotation_exact && std::abs(row.fit.order - 2.0) < 0.5)
    return "the classical rotation term 1/2 dth x dv leaves 1/6 dth x (dth x dv), second order, "
           "rectified by the roll: it dominates the sculling term";
  if (off && s.mc.coning)
    return coning_refit_note(s, row, h, e, fl);
  if (off)
    return "UNEXPLAINED";
  if (row.fit.floor_reached)
    return "fitted above the floor";
  return {};
}

/// The fitted order of one metric over the series, beside the declared order where theory states one.
OrderRow order_row(const Series& s, Metric metric, int& unexplained) {
  std::vector<double> h, e, fl;
  for (int i : s.idx) {  // ascending rate: coarse to fine
    const RunResult& r = s.m.runs[i];
    h.push_back(1.0 / r.imu_rate);
    e.push_back(metric_value(r, metric));
    fl.push_back(error_floor(r, metric));
  }
  OrderRow row;
  row.kernel = s.k;
  row.case_index = s.c;
  row.metric = metric;
  row.fit = fit_order(h, e, fl);
  // Theory states the order of the per-update coning drift for classical coning, and of the per-update
  // Δv error for classical sculling; the polynomial/Taylor kernel has only a whole attitude update.
  const bool coning_metric = metric == Metric::coning_drift ||
                             (metric == Metric::att_update_drift && !s.first().algorithm.has_coning);
  if (s.mc.coning && coning_metric)
    row.declared = s.info.coning_order;
  if (s.mc.sculling && metric == Metric::dv_drift)
    row.declared = s.info.sculling_order;
  if (row.declared < 0)
    return row;
  row.flagged = !row.fit.ok || std::abs(row.fit.order - row.declared) > kOrderTolerance;
  row.note = order_note(s, row, h, e, fl);
  if (row.flagged && row.note == "UNEXPLAINED")
    ++unexplained;
  return row;
}

void order_rows(const Series& s, Analysis& a) {
  std::vector<Metric> metrics = {Metric::att_max, Metric::vel_max};
  if (s.mc.algorithm)
    metrics.insert(metrics.begin(), {Metric::coning_drift, Metric::att_update_drift, Metric::dv_drift});
  for (const Metric metric : metrics) {
    if (metric == Metric::coning_drift && !s.first().algorithm.has_coning)
      continue;
    a.orders.push_back(order_row(s, metric, a.unexplained));
  }
}

/// What closed-form coning and sculling rows share: the run, Ω, ΩT and the form.
template <class Row, class Theory>
Row closed_form_row(const Series& s, const RunResult& r, double omega, const Theory& th) {
  Row row;
  row.kernel = s.k;
  row.case_index = s.c;
  row.imu_rate = r.imu_rate;
  row.omega_radps = omega;
  row.omega_T = omega * (1.0 / r.imu_rate) * s.info.samples;
  row.form = th.form;
  return row;
}

/// Closed-form coning drift, rate by rate.
void coning_rows(const Series& s, Analysis& a) {
  if (!(s.mc.coning && s.mc.algorithm && s.first().algorithm.has_coning))
    return;
  for (int i : s.idx) {
    const RunResult& r = s.m.runs[i];
    const double h = 1.0 / r.imu_rate;
    const auto th = coning_theory(s.info, s.cp.alpha, s.cp.omega, h);
    if (!th)
      continue;
    ClosedFormRow row = closed_form_row<ClosedFormRow>(s, r, s.cp.omega, *th);
    row.alpha_rad = s.cp.alpha;
    row.theory_radps = th->drift_radps;
    row.measured_radps = r.algorithm.coning_drift_radps;
    row.ratio = row.measured_radps / row.theory_radps;
    row.limit = coning_theory_limit(s.info, s.cp.alpha, s.cp.omega, h, row.measured_radps);
    row.flagged = !(std::abs(row.ratio - 1.0) <= kClosedFormTolerance);
    if (row.flagged) {
      if (row.limit == TheoryLimit::floor)
        row.note = "floor: drift per update below 5e-15 rad";
      else if (row.limit == TheoryLimit::alpha4_term)
        row.note = "alpha^4 term dominates (ratio > 1 grows with alpha^2)";
      else if (row.limit == TheoryLimit::higher_terms)
        row.note = fmt("higher terms of the series at WT = %.2f", row.omega_T);
      else if (row.theory_radps * s.info.samples / r.imu_rate < 1e-13)
        row.note = kEarthNote;
      else
        row.note = "UNEXPLAINED", ++a.unexplained;
    }
    a.closed_forms.push_back(row);
  }
}

/// Closed-form sculling drift, rate by rate (theory.hpp), on the rectification axis.
void sculling_rows(const Series& s, Analysis& a) {
  if (!(s.mc.sculling && s.mc.algorithm && s.mc.motion == "sculling"))
    return;
  const ScullingParams sp = sculling_params(s.mc);
  for (int i : s.idx) {
    const RunResult& r = s.m.runs[i];
    const double h = 1.0 / r.imu_rate;
    const auto th = sculling_theory(s.info, kernel_table()[s.k].rotation_exact, sp.theta0, sp.accel, sp.gamma,
                                    sp.omega, h);
    if (!th)
      continue;
    ScullingFormRow row = closed_form_row<ScullingFormRow>(s, r, sp.omega, *th);
    row.theta0_rad = sp.theta0;
    row.accel_mps2 = sp.accel;
    row.gamma_mps2 = sp.gamma;
    row.theory_mps2 = th->drift_mps2;
    row.measured_mps2 = r.algorithm.dv_drift_down_mps2;
    row.ratio = row.measured_mps2 / row.theory_mps2;
    row.next_rel = th->next_rel;
    row.limit = sculling_theory_limit(*th, row.measured_mps2, error_floor(r, Metric::dv_drift));
    row.flagged = !(std::abs(row.ratio - 1.0) <= kClosedFormTolerance);
    if (row.flagged) {
      if (row.limit == TheoryLimit::floor)
        row.note = "floor: drift below 30 x the rounding floor of the update's dv";
      else if (row.limit == TheoryLimit::higher_terms)
        row.note = fmt("higher terms of the series at WT = %.2f (next term %+.0f%%)", row.omega_T,
                       100 * row.next_rel);
      else
        row.note = "UNEXPLAINED", ++a.unexplained;
    }
    a.sculling_forms.push_back(row);
  }
}

/// The Pareto front of runs `idx` in (flops per second, err): cheapest first, kept when it beats every
/// cheaper run.
template <class Err>
std::vector<int> pareto_front(const MatrixResults& m, const std::vector<int>& idx, Err err) {
  std::vector<int> s = idx;
  std::stable_sort(s.begin(), s.end(), [&](int x, int y) {
    const double cx = m.runs[x].flops_per_second, cy = m.runs[y].flops_per_second;
    return cx != cy ? cx < cy : err(m.runs[x]) < err(m.runs[y]);
  });
  std::vector<int> f;
  double best = std::numeric_limits<double>::infinity();
  for (int i : s)
    if (err(m.runs[i]) < best)
      best = err(m.runs[i]), f.push_back(i);
  return f;
}

/// The cheapest run of `idx` meeting each need of case `c`.
void recommend(const MatrixResults& m, int c, const std::vector<int>& idx, Analysis& a) {
  const struct { double att, vel; } needs[] = {{1e-4, 1e-2}, {1e-6, 1e-4}, {1e-8, 1e-6}};
  for (const auto& nd : needs) {
    Recommendation rec;
    rec.case_index = c;
    rec.att_rad = nd.att;
    rec.vel_mps = nd.vel;
    rec.need = fmt("att <= %.0e rad, vel <= %.0e m/s", nd.att, nd.vel);
    double best = std::numeric_limits<double>::infinity();
    for (int i : idx) {
      const RunResult& r = m.runs[i];
      if (r.nav.att_rad.max <= nd.att && r.nav.vel_mps.max <= nd.vel && r.flops_per_second < best)
        best = r.flops_per_second, rec.run = i;
    }
    a.recommendations.push_back(rec);
  }
}

}  // namespace

Analysis analyse(const MatrixResults& m) {
  Analysis a;
  const std::size_t n_cases = m.spec.cases.size();
  a.pareto_att.resize(n_cases);
  a.pareto_vel.resize(n_cases);
  // Runs of the equal-IMU-rate view by (case, kernel), ascending rate.
  std::map<std::pair<int, int>, std::vector<int>> series;
  for (std::size_t i = 0; i < m.runs.size(); ++i)
    if (m.runs[i].imu_view)
      series[{m.runs[i].case_index, m.runs[i].kernel}].push_back(int(i));
  for (const auto& [key, idx] : series) {
    const auto [c, k] = key;
    const MotionCase& mc = m.spec.cases[c];
    const Series s{m, c, k, idx, mc, *kernel_table()[k].info, case_params(mc)};
    order_rows(s, a);
    coning_rows(s, a);
    sculling_rows(s, a);
  }
  // Pareto fronts and recommendations over every run of a case (both views) whose kernel has an operation
  // census: their axis is flops, which a scalar-only plugin or a program does not have (its 0 would win).
  for (std::size_t c = 0; c < n_cases; ++c) {
    std::vector<int> idx;
    for (std::size_t i = 0; i < m.runs.size(); ++i)
      if (m.runs[i].case_index == int(c) && kernel_table()[std::size_t(m.runs[i].kernel)].has_census)
        idx.push_back(int(i));
    a.pareto_att[c] = pareto_front(m, idx, [](const RunResult& r) { return r.nav.att_rad.max; });
    a.pareto_vel[c] = pareto_front(m, idx, [](const RunResult& r) { return r.nav.vel_mps.max; });
    recommend(m, int(c), idx, a);
  }
  return a;
}

}  // namespace strapbench::validate
