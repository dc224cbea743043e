// The benchmarks' workload: every vehicle its own start and motion (rates 0 to a few rad/s, as in
// kernels/tests), 100 Hz samples. Shared by strapbench_bench and the work gate's probe
// (ci/gates/probe/work_probe.cpp), so that the instructions the gate counts are of the workload timed here.
#pragma once

#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>

#include "strapbench/convert/attitude.hpp"
#include "strapbench/lane/lane.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"

namespace strapbench::bench {

inline constexpr double kWorkloadDt = 0.01;  ///< the workload's sample interval [s]

inline NavState<double> vehicle_initial(std::size_t i) {
  const double u = double(i % 97) / 97.0, deg = std::numbers::pi / 180.0;
  return NavState<double>::initial(quat_from_euler(Euler<double>{0.3 * u, -0.2 * u, 6.0 * u - 3.0}),
                                   Vec3<double>{40.0 * u, -10.0 + 3.0 * u, 0.5 * u},
                                   (-75.0 + 150.0 * u) * deg, double(i % 13) * 0.4, 50.0 + 900.0 * u);
}

inline Increment<double> vehicle_increment(std::size_t i, std::size_t k) {
  const double dt = kWorkloadDt, t = double(k) * dt, w = 0.1 + double(i % 7) * 0.5;
  if (i % 2 == 0)
    return {Vec3<double>{2.0 * std::cos(w * t), 1.5 * std::sin(w * t), 0.8} * dt,
            Vec3<double>{1.0 * std::sin(t), 0.5, -9.6} * dt, dt};
  return {Vec3<double>{0.05, 0.3 * std::sin(w * t), 0.3 * std::cos(w * t)} * dt,
          Vec3<double>{2.0 * std::cos(w * t), 0.3 * std::sin(w * t), -9.81} * dt, dt};
}

/// One scalar vehicle through `Epochs` updates of kernel K, reading its samples from in[0, Epochs ·
/// K::kSamples). Flattened like the batch engine's pack loop, so that the scalar and batch instantiations of
/// the kernel are compiled alike (only libm's sin/cos stay calls) and the work gate counts the kernel as
/// written, not whatever GCC's unit-wide inlining budget left as calls. Internal linkage (`static`): each
/// user compiles its own copy, which GCC may inline into its one caller, as when the bench and the work
/// probe each defined it in an unnamed namespace; an external definition changes that code and moved the
/// work gate's scalar counts (ci/baselines/work.json).
template <class K, std::size_t Epochs>
STRAPBENCH_FLATTEN static void scalar_vehicle(NavState<double>& s, const Increment<double>* in) {
  constexpr int S = K::kSamples;
  for (std::size_t e = 0; e < Epochs; ++e)
    K::template step<double>(s, std::span<const Increment<double>, S>(in + e * S, S));
}

}  // namespace strapbench::bench
