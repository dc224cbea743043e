// Shared by the kernels' tests: exact increments of simple motions, and error metrics.
#pragma once

#include <array>
#include <cmath>
#include <stdexcept>

#include "strapbench/batch/soa.hpp"
#include "strapbench/convert/attitude.hpp"
#include "strapbench/earth/local_terms.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"

namespace strapbench::test {

inline constexpr double kDeg = M_PI / 180.0;

/// Angle [rad] of the rotation between two attitudes.
inline double attitude_error(const Quat<double>& a, const Quat<double>& b) {
  const Quat<double> d = conj(a) * b;
  const double s = std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z);
  return 2.0 * std::atan2(s, std::abs(d.w));
}

/// Exact increments of an IMU at rest on the rotating Earth with constant attitude q_bn: the body turns with
/// the Earth at the constant rate C_nb ω_ie^n and feels −g_l^n (NOTES.md §2).
inline Increment<double> resting_increment(const Quat<double>& q_bn, double lat, double h, double dt) {
  const LocalEarth<double> e = local_earth(lat, h, Vec3<double>::zero());
  const Quat<double> q_nb = conj(q_bn);
  return {rotate(q_nb, e.w_ie_n * dt), rotate(q_nb, Vec3<double>{0.0, 0.0, -e.gravity} * dt), dt};
}

/// One batch value whose lane i is s[i] (NavState, Increment: anything with for_each_field), moved through
/// the batch engine's own structure-of-arrays layout.
template <template <class> class S>
S<Batch> pack(const std::array<S<double>, kLanes<Batch>>& s) {
  // kFields sizes the buffer; for_each_field fills it: they must agree (a forgotten kFields would overflow).
  if (batch::field_count<S<double>>() != S<double>::kFields)
    throw std::logic_error("kFields does not match for_each_field");
  alignas(64) double buf[S<double>::kFields * kLanes<Batch>];
  for (std::size_t i = 0; i < kLanes<Batch>; ++i)
    batch::store_lane(s[i], buf + i, kLanes<Batch>);
  S<Batch> out;
  batch::load_pack(out, buf, kLanes<Batch>);
  return out;
}

}  // namespace strapbench::test
