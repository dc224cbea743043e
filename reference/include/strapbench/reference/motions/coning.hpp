// coning: the body z axis sweeps a cone of half-angle α at the coning rate Ω, on a stationary base.
#pragma once

#include <tuple>

#include "strapbench/reference/frames.hpp"
#include "strapbench/reference/motions/common.hpp"

namespace strapbench::reference::motion {

/// q_bn(t) = q_base ⊗ q_cone(t), q_cone = (cos α/2, sin α/2 cos Ωt, sin α/2 sin Ωt, 0): a rotation by α about
/// the horizontal axis (cos Ωt, sin Ωt, 0) of the base frame. Its body rate relative to the base is
///   ω = (−Ω sin α sin Ωt, Ω sin α cos Ωt, −Ω (1 − cos α))          (derived in coning_test; the classical
///   coning motion)
/// whose constant z part is the coning drift that a coning algorithm must capture from the oscillating x, y.
struct Coning {
  static constexpr const char* kName = "coning";
  static constexpr const char* kPhysics =
      "classical coning at rest: body z sweeps a cone (half-angle alpha, rate "
      "omega); rates w_x,w_y oscillate, w_z = -omega(1-cos alpha)";
  static constexpr double kDefaultDuration = 60.0;
  static std::vector<ParamSpec> params() {
    return {lat_spec(45.0),
            lon_spec(0.0),
            height_spec(0.0),
            angle_spec("yaw", 0.0, "heading of the base frame", -360, 360),
            angle_spec("alpha", 1.0, "half-cone angle", 0, 90),
            {"omega", Quantity::kAngularRate, 2.0 * kHz, "Hz", "coning rate", 0.0, 1e4 * kHz}};
  }
  explicit Coning(const ParamValues& p)
      : lat(p.get("lat")),
        lon(p.get("lon")),
        h(p.get("h")),
        yaw(p.get("yaw")),
        alpha(p.get("alpha")),
        omega(p.get("omega")) {
    std::tie(sa, ca) = sin_cos(0.5L * alpha);
  }

  template <class S>
  Quat<S> q_cone(const S& t) const {
    const auto [s, c] = sin_cos(omega * t);
    return {S(ca), sa * c, sa * s, S(0)};
  }
  template <class S>
  Pose<S> pose(const S& t) const {
    return {S(lat), S(lon), S(h), axis_quat(2, S(yaw)) * q_cone(t)};
  }
  Spectrum spectrum() const { return {omega, kInf}; }

  double lat, lon, h, yaw, alpha, omega;
  Real sa, ca;  ///< sin, cos of α/2
};

/// spin-cone: coning plus a fast spin about the body z (cone) axis, q_bn = q_base ⊗ q_cone(t) ⊗ q_z(ω_s t):
/// ω = R_z(−ω_s t) ω_cone + (0, 0, ω_s), the coning terms modulated at the spin rate (spinning projectiles).
struct SpinCone {
  static constexpr const char* kName = "spin-cone";
  static constexpr const char* kPhysics =
      "fast spin about body z on top of coning: the coning rates are "
      "modulated at the spin rate (a spinning, precessing body)";
  static constexpr double kDefaultDuration = 60.0;
  static std::vector<ParamSpec> params() {
    auto p = Coning::params();
    p[4].default_si = 2.0 * kDeg;
    p[5].default_si = 1.0 * kHz;
    p.push_back(
        {"spin", Quantity::kAngularRate, 10.0 * kHz, "Hz", "spin rate about body z", -1e4 * kHz, 1e4 * kHz});
    return p;
  }
  explicit SpinCone(const ParamValues& p) : cone(p), spin(p.get("spin")) {}

  template <class S>
  Pose<S> pose(const S& t) const {
    Pose<S> q = cone.pose(t);
    q.q_bn = q.q_bn * axis_quat(2, spin * t);
    return q;
  }
  Spectrum spectrum() const { return {cone.omega + std::abs(spin), kInf}; }

  Coning cone;
  double spin;
};

}  // namespace strapbench::reference::motion
