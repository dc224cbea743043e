#include "strapbench/gates/accuracy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/validate/reference_set.hpp"

namespace strapbench::gates {

namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

std::string rate_tag(double hz) {
  char b[32];
  std::snprintf(b, sizeof b, "@%gHz", hz);
  return b;
}

struct Scales {
  double speed_mps = 1, height_m = 1;
};

Scales scales_of(const validate::Reference& ref) {
  Scales s;
  for (const validate::TruthEpoch& e : ref.truth) {
    s.speed_mps = std::max(s.speed_mps, std::sqrt(norm2(e.v_n)));
    s.height_m = std::max(s.height_m, std::abs(e.h));
  }
  return s;
}

void add_rows(std::vector<Row>& out, const std::string& kernel, const std::string& item,
              const validate::NavMetrics& m, const Scales& sc, bool with_algorithm,
              const validate::AlgorithmErrors& a, double nav_rate) {
  const double n = double(std::max(1L, m.updates));
  const double att_floor = kFloorUlps * kEps * n;
  // Position rounds at the ulp of latitude and longitude (radians) on the Earth's radius, and of height.
  const double horiz_floor = kFloorUlps * kEps * n * wgs84::kA;
  auto push = [&](const char* metric, double v, double floor) {
    out.push_back({kernel, item, metric, m.finite ? v : std::nan(""), floor});
  };
  push("att_max_rad", m.att_rad.max, att_floor);
  push("heading_max_rad", m.heading_rad.max, att_floor);
  push("vel_max_mps", m.vel_mps.max, att_floor * sc.speed_mps);
  push("horiz_max_m", m.horiz_m.max, horiz_floor);
  push("vert_max_m", m.vert_m.max, att_floor * sc.height_m);
  if (!with_algorithm)
    return;
  // Per-update errors: rounding of ε|ϕ| (ε|Δv|) per update; a drift is a sum over updates divided by time.
  const double phi_floor = kFloorUlps * kEps * a.phi_mean_rad, dv_floor = kFloorUlps * kEps * a.dv_mean_mps;
  if (a.has_coning) {
    push("coning_drift_radps", a.coning_drift_radps, phi_floor * nav_rate);
  }
  push("att_update_drift_radps", a.att_update_drift_radps, phi_floor * nav_rate);
  push("dv_drift_mps2", a.dv_drift_mps2, dv_floor * nav_rate);
}

}  // namespace

std::vector<validate::MotionCase> accuracy_cases() {
  // The validation matrix's cases (validate/src/matrix.cpp) at gate durations: whole seconds, so every
  // oscillation runs whole periods and the algorithm drifts are their rectified parts.
  return {
      {"coning-1deg-2Hz", "coning", "alpha=1deg,omega=2Hz", "classical coning, 1 deg at 2 Hz", 5, 0, true,
       true, false},
      {"coning-3e-3rad-10Hz", "coning", "alpha=3e-3rad,omega=10Hz", "classical coning, 3e-3 rad at 10 Hz", 2,
       0, true, true, false},
      {"sculling", "sculling", "", "classical sculling, 1 deg roll and 1 m/s2 at 5 Hz", 5, 0, true, false,
       true},
      {"spin-cone", "spin-cone", "", "2 deg coning at 1 Hz under a 10 Hz spin", 2, 0, true, false, false},
      {"high-dynamics", "high-dynamics", "", "3000 deg/s spin, 20 g corkscrew at 300 m/s", 2, 0, true, false,
       false},
      {"stationary", "stationary", "", "at rest at 45 deg latitude", 60, 0, false, false, false},
      {"cruise", "cruise", "", "straight and level, 250 m/s at 10 km", 30, 0, false, false, false},
      {"drive", "drive", "", "land vehicle with 1.5 m/s2 vibration at 12 Hz", 20, 0, false, false, false},
      {"flight", "flight", "", "aircraft S-turns with a 360 deg/s roll (90 s onwards)", 20, 90, false, false,
       false},
  };
}

std::vector<double> accuracy_rates() {
  return {100, 200, 400, 800};
}

std::vector<Row> measure_accuracy(std::span<const validate::KernelEntry> kernels,
                                  const std::function<void(const std::string&)>& progress) {
  const auto cases = accuracy_cases();
  const auto rates = accuracy_rates();
  std::vector<Row> rows;
  validate::ReferenceSet refs;
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const validate::MotionCase& mc = cases[c];
    if (progress)
      progress("[" + std::to_string(c + 1) + "/" + std::to_string(cases.size()) + "] " + mc.id + ": " +
               std::to_string(kernels.size() * rates.size()) + " runs");
    std::vector<validate::Reference*> ref_of(rates.size());
    std::vector<Scales> scales(rates.size());
    for (std::size_t r = 0; r < rates.size(); ++r) {
      ref_of[r] = &refs.get(mc.motion, mc.params, rates[r], mc.duration, mc.t0);
      scales[r] = scales_of(*ref_of[r]);
      if (mc.algorithm) {
        std::set<int> ns;
        for (const auto& k : kernels)
          ns.insert(k.info->samples);
        for (int n : ns)
          validate::ReferenceSet::body(*ref_of[r], n);  // here, read-only in the parallel runs
      }
    }
    const long runs = long(kernels.size() * rates.size());
    std::vector<std::vector<Row>> slot(static_cast<std::size_t>(runs));
    std::vector<std::string> problems(static_cast<std::size_t>(runs));  // an external kernel's failed runs
#pragma omp parallel for schedule(dynamic)
    for (long i = 0; i < runs; ++i) {
      const validate::KernelEntry& k = kernels[std::size_t(i) / rates.size()];
      const std::size_t r = std::size_t(i) % rates.size();
      const validate::NavMetrics m = k.nav(*ref_of[r], 0);
      if (!m.problem.empty())
        problems[std::size_t(i)] =
            std::string(k.info->name) + " " + mc.id + rate_tag(rates[r]) + ": " + m.problem;
      // Loaded kernels have no per-update algorithm errors (kernel_table.hpp): their rows are the
      // end-to-end ones.
      const bool with_algorithm = mc.algorithm && bool(k.algorithm);
      validate::AlgorithmErrors a;
      if (with_algorithm)
        a = k.algorithm(*ref_of[r]);
      add_rows(slot[std::size_t(i)], std::string(k.info->name), mc.id + rate_tag(rates[r]), m, scales[r],
               with_algorithm, a, rates[r] / k.info->samples);
    }
    for (auto& s : slot)
      rows.insert(rows.end(), s.begin(), s.end());
    for (const std::string& p : problems)
      if (!p.empty() && progress)
        progress("  failed: " + p);  // its rows are NaN: the reason is said here
    refs.clear();
  }
  return rows;
}

}  // namespace strapbench::gates
