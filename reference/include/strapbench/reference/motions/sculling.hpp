// sculling: an angular oscillation about one axis in phase with a linear oscillation along another.
#pragma once

#include "strapbench/reference/motions/common.hpp"

namespace strapbench::reference::motion {

/// Roll θ(t) = θ0 sin Ωt about body x (base heading yaw), and a horizontal acceleration A sin Ωt along the
/// base's y axis (displacement −(A/Ω²) sin Ωt). In the body, f_z = −sin θ · A sin Ωt + cos θ · f_D: averaged
/// over a period the first term rectifies to −A J₁(θ0) (≈ −A θ0/2, the sculling rectification; J₁ the Bessel
/// function, from sin(θ0 sin x) = 2 Σ J_{2k+1}(θ0) sin((2k+1)x)), which the raw Σ Δv_z shows and the true
/// velocity does not: a sculling algorithm must remove it.
struct Sculling {
  static constexpr const char* kName = "sculling";
  static constexpr const char* kPhysics =
      "roll theta0 sin(wt) in phase with acceleration A sin(wt) along y: "
      "raw dv_z rectifies at -A J1(theta0) per second (~ -A theta0/2)";
  static constexpr double kDefaultDuration = 60.0;
  static std::vector<ParamSpec> params() {
    return {lat_spec(45.0),
            lon_spec(0.0),
            height_spec(0.0),
            angle_spec("yaw", 0.0, "heading of the base frame", -360, 360),
            angle_spec("theta", 1.0, "roll amplitude theta0", 0, 90),
            {"accel", Quantity::kAcceleration, 1.0, "m/s2", "acceleration amplitude A along y", 0.0, 1e4},
            {"omega", Quantity::kAngularRate, 5.0 * kHz, "Hz", "oscillation rate", 1e-3, 1e4 * kHz}};
  }
  explicit Sculling(const ParamValues& p)
      : origin(p.get("lat"), p.get("lon"), p.get("h")),
        yaw(p.get("yaw")),
        theta0(p.get("theta")),
        accel(p.get("accel")),
        omega(p.get("omega")) {}

  template <class S>
  Pose<S> pose(const S& t) const {
    const auto [s, c] = sin_cos(omega * t);
    const S d = (-accel / (Real(omega) * omega)) * s;  // along the base y axis
    Pose<S> p;
    origin.apply(S(-std::sin(yaw)) * d, S(std::cos(yaw)) * d, S(0), p.lat, p.lon, p.h);
    p.q_bn = quat_rpy(theta0 * s, S(0), S(yaw));
    return p;
  }
  Spectrum spectrum() const { return {omega, kInf}; }

  LocalOrigin origin;
  double yaw, theta0, accel, omega;
};

}  // namespace strapbench::reference::motion
