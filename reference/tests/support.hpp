// Shared by reference/'s tests: every motion by type, small vector helpers.
#pragma once

#include <cmath>
#include <string>

#include "strapbench/reference/catalogue.hpp"
#include "strapbench/reference/motions/coning.hpp"
#include "strapbench/reference/motions/cruise.hpp"
#include "strapbench/reference/motions/drive.hpp"
#include "strapbench/reference/motions/flight.hpp"
#include "strapbench/reference/motions/high_dynamics.hpp"
#include "strapbench/reference/motions/polar.hpp"
#include "strapbench/reference/motions/sculling.hpp"
#include "strapbench/reference/motions/stationary.hpp"

namespace strapbench::reference::test {

template <class M>
M make(const std::string& params = "") {
  return M(resolve_params(M::params(), params, M::kName));
}

/// Calls f(motion) for one instance of every motion type (the polar ones with an ECEF pose).
template <class F>
void for_each_motion(F&& f) {
  using namespace motion;
  f(make<Stationary>("lat=-30deg,roll=5deg,pitch=-3deg,yaw=40deg"));
  f(make<Cruise>());
  f(make<Coning>());
  f(make<Sculling>());
  f(make<SpinCone>());
  f(make<Drive>());
  f(make<Flight>());
  f(make<HighDynamics>());
  f(make<Transpolar>(
      "t_pole=100s,lon=30deg,roll=2deg,pitch=1deg"));  // the tests' times 99.7, 100 s straddle it
  f(make<PoleRest>("roll=5deg,pitch=-3deg,yaw=40deg"));
  f(make<PoleCircle>("pole=-1,lon=20deg"));
}

inline double norm(const Vec3<Real>& v) {
  return std::sqrt(static_cast<double>(norm2(v)));
}
inline double norm(const Vec3<double>& v) {
  return std::sqrt(norm2(v));
}
inline Vec3<Real> to_real(const Vec3<double>& v) {
  return {v.x, v.y, v.z};
}
inline Vec3<double> to_double(const Vec3<Real>& v) {
  return {static_cast<double>(v.x), static_cast<double>(v.y), static_cast<double>(v.z)};
}
/// Angle [rad] between two attitudes.
inline double angle_between(const Quat<Real>& a, const Quat<Real>& b) {
  const Quat<Real> d = conj(a) * b;
  const double s = std::sqrt(static_cast<double>(d.x * d.x + d.y * d.y + d.z * d.z));
  return 2.0 * std::atan2(s, std::abs(static_cast<double>(d.w)));
}

}  // namespace strapbench::reference::test
