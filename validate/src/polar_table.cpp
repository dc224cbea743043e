#include "strapbench/validate/polar_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/reference_set.hpp"

namespace strapbench::validate {

namespace {

struct PolarCase {
  std::string id, motion, params;
  double duration;  ///< [s]
};

// transpolar crosses the pole at mid-run; the mid-latitude cruise flies the same speed, height, duration
// and course (due north), so the two compare like with like.
std::vector<PolarCase> polar_cases(bool quick, PolarResults& r) {
  r.transpolar_s = quick ? 240.0 : 1200.0;
  r.circle_s = quick ? 30.0 : 120.0;
  r.rest_s = quick ? 60.0 : 600.0;
  const std::string t_pole = quick ? "t_pole=120s" : "t_pole=600s";
  std::vector<PolarCase> c = {
      {"transpolar", "transpolar", t_pole, r.transpolar_s},
      {"cruise-45", "cruise", "lat=45deg,course=0deg,speed=250m/s,h=10000m", r.transpolar_s},
      {"pole-rest", "pole-rest", "", r.rest_s}};
  for (double d : kCircleRadii) {
    char id[64], params[64];
    std::snprintf(id, sizeof id, "pole-circle-%gm", d);
    std::snprintf(params, sizeof params, "radius=%gm,speed=20m/s", d);
    c.push_back({id, "pole-circle", params, r.circle_s});
  }
  return c;
}

double axis_distance(const TruthEpoch& e) {
  return (wgs84::radii(e.lat).R_N + e.h) * std::cos(e.lat);
}

std::string g(const char* fmt, double x) {
  char b[64];
  std::snprintf(b, sizeof b, fmt, x);
  return b;
}
std::string e1(double x) {
  return std::isnan(x) ? "–" : std::isfinite(x) ? g("%.1e", x) : "diverged";
}

PolarRun run_one(int k, const std::string& id, const Reference& ref) {
  const KernelEntry& e = kernel_table()[k];
  const long updates = long(ref.samples.size() / std::size_t(e.info->samples));
  const NavMetrics m = e.nav(ref, int(updates));  // a series point per epoch
  PolarRun r;
  r.kernel = k;
  r.case_id = id;
  r.pos_max_m = m.finite ? 0.0 : std::numeric_limits<double>::infinity();
  if (m.finite)  // the combined horizontal and vertical error's max
    for (const SeriesPoint& p : m.series)
      r.pos_max_m = std::max(r.pos_max_m, p.pos_m);
  r.vel_max_mps = m.vel_mps.max;
  r.att_max_rad = m.att_rad.max;
  r.finite = m.finite;
  r.nonfinite_t = m.nonfinite_t - ref.t.front();
  auto index_of = [&](double t) {
    const auto it = std::lower_bound(ref.t.begin(), ref.t.end(), t);
    return std::min(std::size_t(it - ref.t.begin()), ref.t.size() - 1);
  };
  if (!m.finite)
    r.nonfinite_distance_m = axis_distance(ref.truth[index_of(m.nonfinite_t)]);
  r.pos_before_pole_m = std::numeric_limits<double>::quiet_NaN();
  if (id == "transpolar")
    for (const SeriesPoint& p : m.series)
      if (axis_distance(ref.truth[index_of(p.t)]) <= kBeforePole) {
        r.pos_before_pole_m = p.pos_m;
        break;
      }
  return r;
}

}  // namespace

PolarResults run_polar(const std::vector<int>& kernels, bool quick, const Progress& progress) {
  PolarResults out;
  ReferenceSet refs;
  for (const PolarCase& c : polar_cases(quick, out)) {
    if (progress)
      progress("polar: " + c.id + " at 100 Hz, " + std::to_string(kernels.size()) + " kernels");
    const Reference& ref = refs.get(c.motion, c.params, out.rate, c.duration);
    std::vector<PolarRun> runs(kernels.size());
#pragma omp parallel for schedule(dynamic)
    for (std::size_t i = 0; i < kernels.size(); ++i)
      runs[i] = run_one(kernels[i], c.id, ref);
    out.runs.insert(out.runs.end(), runs.begin(), runs.end());
    refs.clear();
  }
  return out;
}

std::string polar_markdown(const PolarResults& r) {
  const auto& table = kernel_table();
  auto find = [&](int k, const std::string& id) -> const PolarRun* {
    for (const PolarRun& x : r.runs)
      if (x.kernel == k && x.case_id == id)
        return &x;
    return nullptr;
  };
  auto triple = [](const PolarRun* x) {
    return x ? e1(x->pos_max_m) + " / " + e1(x->vel_max_mps) + " / " + e1(x->att_max_rad) : std::string("–");
  };
  auto circle_id = [](double d) { return g("pole-circle-%gm", d); };
  std::vector<int> kernels;
  for (const PolarRun& x : r.runs)
    if (std::find(kernels.begin(), kernels.end(), x.kernel) == kernels.end())
      kernels.push_back(x.kernel);

  std::string o = "\n## Over the pole\n\n";
  o += "Every kernel at " + g("%g", r.rate) +
       " Hz with the pole-safe metrics (validate/README.md): *pos* the "
       "ECEF position error, *vel* |Δv^e|, *att* the C_b^e angle; max over each run; *pole-safe*: no tan φ "
       "or 1/cos φ (`strapbench kernels`, pole[m]; `mechanize` stops the others within that distance of the "
       "pole axis).\n\n";
  o += "**Through the pole**: `transpolar`, " + g("%g", r.transpolar_s) +
       " s along a meridian at 250 m/s and 10 km over the north pole at mid-run, beside `cruise` at 45° "
       "flown due north at the same speed, height and duration. *100 m before*: the position error when the "
       "vehicle first comes within 100 m of the pole axis.\n\n";
  o += "| kernel | pole-safe | pos 100 m before | transpolar pos / vel / att | cruise-45 pos / vel / att | "
       "first "
       "non-finite |\n|---|---|---|---|---|---|\n";
  for (int k : kernels) {
    const PolarRun* t = find(k, "transpolar");
    if (!t)
      continue;
    o += "| " + std::string(table[k].info->name) + " | " +
         (table[k].info->pole_distance_m > 0 ? "no" : "yes") + " | " + e1(t->pos_before_pole_m) + " | " +
         triple(t) + " | " + triple(find(k, "cruise-45")) + " | " +
         (t->finite ? std::string("–")
                    : g("%+.2f s from the crossing, ", t->nonfinite_t - 0.5 * r.transpolar_s) +
                          g("%.3g m from the pole", t->nonfinite_distance_m)) +
         " |\n";
  }
  o += "\n**Round the pole** at distance d from its axis, 20 m/s, level, " + g("%g", r.circle_s) +
       " s (`pole-circle`: the NED frame turns about down at v/d, 2 rad/s at 10 m), and **at rest on it** "
       "(`pole-rest`, " +
       g("%g", r.rest_s) +
       " s). *growth*: the exponent p of pos ∝ d^p from 1 km to 10 m. A 10 m circle at 20 m/s is a 4 g turn "
       "at "
       "2 rad/s, hard for any second-order algorithm: `seed-wander`'s row, which has no pole singularity, is "
       "the circle's own difficulty; what the NED kernels add to it is the pole's, clearest in attitude.\n\n";
  o += "| kernel | pos at d = 10 km | 1 km | 100 m | 10 m | growth | att at 1 km | att at 10 m | pole-rest "
       "pos / vel / att |\n";
  o += "|---|---|---|---|---|---|---|---|---|\n";
  for (int k : kernels) {
    o += "| " + std::string(table[k].info->name);
    for (double d : kCircleRadii) {
      const PolarRun* c = find(k, circle_id(d));
      o += " | " + (c ? e1(c->pos_max_m) : std::string("–"));
    }
    const PolarRun* a = find(k, circle_id(1e3));
    const PolarRun* b = find(k, circle_id(1e1));
    const bool fit = a && b && std::isfinite(a->pos_max_m) && std::isfinite(b->pos_max_m) &&
                     a->pos_max_m > 0 && b->pos_max_m > 0;
    o += " | " + (fit ? g("%.2f", std::log(b->pos_max_m / a->pos_max_m) / std::log(1e-2)) : std::string("–"));
    o += " | " + (a ? e1(a->att_max_rad) : std::string("–")) + " | " +
         (b ? e1(b->att_max_rad) : std::string("–")) + " | " + triple(find(k, "pole-rest")) + " |\n";
  }
  return o;
}

std::string polar_csv(const PolarResults& r) {
  std::string o =
      "kernel,case,rate_hz,pos_max_m,vel_max_mps,att_max_rad,pos_before_pole_m,finite,nonfinite_t_s,"
      "nonfinite_distance_m\n";
  for (const PolarRun& x : r.runs)
    o += std::string(kernel_table()[x.kernel].info->name) + "," + x.case_id + g(",%g", r.rate) +
         g(",%.17g", x.pos_max_m) + g(",%.17g", x.vel_max_mps) + g(",%.17g", x.att_max_rad) +
         g(",%.17g", x.pos_before_pole_m) + (x.finite ? ",1" : ",0") + g(",%.17g", x.nonfinite_t) +
         g(",%.17g", x.nonfinite_distance_m) + "\n";
  return o;
}

}  // namespace strapbench::validate
