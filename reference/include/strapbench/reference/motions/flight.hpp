// flight: an aircraft climbing, S-turning in coordinated turns, descending, with two 360° rolls.
#pragma once

#include <numbers>

#include "strapbench/reference/motions/common.hpp"

namespace strapbench::reference::motion {

/// Track in local (along course x, right of course y, up) metres:
///   x = V t,  y = A w(t) (1 − cos ω_s (t − 150)) with w a tanh window on (150 s, 390 s) and A = a_turn/ω_s²,
///   up = H [σ(t; 60 s, 15 s) − σ(t; 480 s, 15 s)]  (climb, then descend).
/// Attitude follows the air path: yaw = atan2(v_E, v_N), pitch = flight-path angle atan2(v_up, |v_h|), and
/// the coordinated-turn bank atan(a_lat/g0), a_lat = (v_N a_E − v_E a_N)/|v_h|, from the track's first and
/// second derivatives (nested jets); plus a roll of +360° around 100 s and −360° around 440 s whose peak
/// rate is `roll_rate` (roll 2π σ(t; t_r, τ_r), τ_r = π/roll_rate).
struct Flight {
  static constexpr const char* kName = "flight";
  static constexpr const char* kPhysics =
      "aircraft: climb, coordinated S-turns (bank = atan(a_lat/g)), descent, "
      "two 360 deg rolls at roll_rate; attitude follows the flight path";
  static constexpr double kDefaultDuration = 600.0;
  static std::vector<ParamSpec> params() {
    return {lat_spec(45.0),
            lon_spec(7.0),
            height_spec(3000.0),
            angle_spec("course", 0.0, "mean course", -360, 360),
            {"speed", Quantity::kSpeed, 200.0, "m/s", "along-course ground speed", 1.0, 1000.0},
            {"turn_accel", Quantity::kAcceleration, 5.0, "m/s2", "peak lateral acceleration of the S-turns",
             0.0, 100.0},
            {"turn_period", Quantity::kTime, 120.0, "s", "period of the S-turns", 10.0, 1e4},
            {"climb", Quantity::kLength, 1000.0, "m", "height gained at 60 s, lost at 480 s", 0.0, 10000.0},
            {"roll_rate", Quantity::kAngularRate, 360.0 * kDeg, "deg/s", "peak rate of the two full rolls",
             1e-3, 3600.0 * kDeg}};
  }
  explicit Flight(const ParamValues& p)
      : origin(p.get("lat"), p.get("lon"), p.get("h")),
        course(p.get("course")),
        speed(p.get("speed")),
        omega_s(2 * std::numbers::pi / p.get("turn_period")),
        amp(p.get("turn_accel") / (omega_s * omega_s)),
        climb(p.get("climb")),
        roll_rate(p.get("roll_rate")),
        tau_roll(std::numbers::pi / roll_rate) {}

  /// (north, east, up) [m] from the origin.
  template <class U>
  Vec3<U> track(const U& t) const {
    const U x = speed * t;
    const U y = amp * window(t, 150.0, 390.0, 10.0) * (U(1) - cos(omega_s * (t - 150.0)));
    const U up = climb * (step(t, 60.0, 15.0) - step(t, 480.0, 15.0));
    return {std::cos(course) * x - std::sin(course) * y, std::sin(course) * x + std::cos(course) * y, up};
  }

  template <class S>
  Pose<S> pose(const S& t) const {
    const auto tr = taylor<2>([this](const auto& u) { return this->track(u); }, t);
    const Vec3<S> v{tr.x.c[1], tr.y.c[1], tr.z.c[1]};
    const Vec3<S> a{tr.x.derivative(2), tr.y.derivative(2), tr.z.derivative(2)};
    const S v_h = sqrt(v.x * v.x + v.y * v.y);
    const S yaw = atan2(v.y, v.x);
    const S pitch = atan2(v.z, v_h);
    const S bank = atan((v.x * a.y - v.y * a.x) / (v_h * kG0));
    const S rolls = (2 * std::numbers::pi) * (step(t, 100.0, tau_roll) - step(t, 440.0, tau_roll));
    Pose<S> p;
    origin.apply(tr.x.c[0], tr.y.c[0], tr.z.c[0], p.lat, p.lon, p.h);
    p.q_bn = quat_rpy(bank + rolls, pitch, yaw);
    return p;
  }
  Spectrum spectrum() const { return {roll_rate + 4.0 * omega_s + speed / 1e4, tau_roll}; }

  LocalOrigin origin;
  double course, speed, omega_s, amp, climb, roll_rate, tau_roll;
};

}  // namespace strapbench::reference::motion
