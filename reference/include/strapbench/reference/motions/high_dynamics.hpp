// high-dynamics: a fast, spinning, corkscrewing body: tens of g and thousands of °/s.
#pragma once

#include "strapbench/reference/motions/common.hpp"

namespace strapbench::reference::motion {

/// Forward flight at V along a course with a corkscrew of radius r = a/ω² (centripetal acceleration a, at ω)
/// in the cross-course plane: (x, y, up) = (V t, r (1 − cos ωt), r sin ωt). The body spins about x at ω_spin
/// (roll = ω_spin t) and nutates: yaw = course + ε sin ω_w t, pitch = ε cos ω_w t.
struct HighDynamics {
  static constexpr const char* kName = "high-dynamics";
  static constexpr const char* kPhysics =
      "spinning (3000 deg/s) nutating body on a 20 g corkscrew at 300 m/s: "
      "large, fast rates and specific forces on every axis";
  static constexpr double kDefaultDuration = 60.0;
  static std::vector<ParamSpec> params() {
    return {
        lat_spec(30.0),
        lon_spec(0.0),
        height_spec(1000.0),
        angle_spec("course", 0.0, "course", -360, 360),
        {"speed", Quantity::kSpeed, 300.0, "m/s", "forward speed", 0.0, 3000.0},
        {"accel", Quantity::kAcceleration, 20.0 * kG0, "g", "corkscrew centripetal acceleration", 0.0, 1e4},
        {"freq", Quantity::kAngularRate, 2.0 * kHz, "Hz", "corkscrew rate", 1e-2, 1e3 * kHz},
        {"spin", Quantity::kAngularRate, 3000.0 * kDeg, "deg/s", "spin rate about body x", -1e5 * kDeg,
         1e5 * kDeg},
        angle_spec("wobble", 10.0, "nutation amplitude", 0, 60),
        {"wobble_freq", Quantity::kAngularRate, 3.0 * kHz, "Hz", "nutation rate", 0.0, 1e3 * kHz}};
  }
  explicit HighDynamics(const ParamValues& p)
      : origin(p.get("lat"), p.get("lon"), p.get("h")),
        course(p.get("course")),
        speed(p.get("speed")),
        omega(p.get("freq")),
        radius(p.get("accel") / (omega * omega)),
        spin(p.get("spin")),
        wobble(p.get("wobble")),
        omega_w(p.get("wobble_freq")) {}

  template <class S>
  Pose<S> pose(const S& t) const {
    const auto [s, c] = sin_cos(omega * t);
    const S x = speed * t, y = radius * (S(1) - c), up = radius * s;
    const auto [sw, cw] = sin_cos(omega_w * t);
    Pose<S> p;
    origin.apply(std::cos(course) * x - std::sin(course) * y, std::sin(course) * x + std::cos(course) * y, up,
                 p.lat, p.lon, p.h);
    p.q_bn = quat_rpy(spin * t, wobble * cw, course + wobble * sw);
    return p;
  }
  Spectrum spectrum() const { return {std::abs(spin) + omega + 2.0 * omega_w, kInf}; }

  LocalOrigin origin;
  double course, speed, omega, radius, spin, wobble, omega_w;
};

}  // namespace strapbench::reference::motion
