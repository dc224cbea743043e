// drive: a land vehicle, ten minutes of stop-and-go on a winding, hilly ring road, with road vibration.
#pragma once

#include <numbers>

#include "strapbench/reference/motions/common.hpp"

namespace strapbench::reference::motion {

/// The road is a closed-form curve in the distance parameter s: a ring of radius R with a radial meander
/// w(s) = A sin(2π s/λ) and hills up(s) = H (1 − cos(2π s/λ_h)). The vehicle's distance s(t) integrates a
/// speed made of tanh steps in closed form (smooth.hpp): start at rest, accelerate, brake to a stop,
/// accelerate harder, brake, accelerate, brake hard to a stop. Heading and pitch are the road's tangent,
/// dP/ds from a nested jet, so they stay defined at rest. Vibration scales with speed: vertical A_v sin(ω_v
/// t), roll and pitch θ_v sin(0.75 ω_v t), θ_v sin(0.6 ω_v t + 1).
struct Drive {
  static constexpr const char* kName = "drive";
  static constexpr const char* kPhysics =
      "land vehicle, stop-and-go on a winding hilly ring road (accelerate, "
      "brake, turn), heading along the road, speed-scaled road vibration";
  static constexpr double kDefaultDuration = 600.0;
  struct SpeedStep {
    double t, dv, tau;  ///< centre [s], change as a fraction of `speed`, time constant [s]
  };
  static constexpr SpeedStep kSteps[] = {{15, 1.0, 2.5},   {140, -1.0, 2.0}, {170, 1.5, 3.0},
                                         {320, -1.1, 2.0}, {360, 0.6, 3.0},  {570, -1.0, 1.5}};

  static std::vector<ParamSpec> params() {
    return {
        lat_spec(30.5),
        lon_spec(114.3),
        height_spec(20.0),
        angle_spec("yaw", 0.0, "initial heading", -360, 360),
        {"speed", Quantity::kSpeed, 15.0, "m/s", "cruising speed (the profile peaks at 1.5x)", 0.0, 100.0},
        {"ring", Quantity::kLength, 1500.0, "m", "ring road radius", 100.0, 1e6},
        {"meander", Quantity::kLength, 30.0, "m", "meander amplitude", 0.0, 1000.0},
        {"meander_len", Quantity::kLength, 600.0, "m", "meander wavelength", 10.0, 1e6},
        {"hill", Quantity::kLength, 15.0, "m", "hill height (peak to trough)/2", 0.0, 1000.0},
        {"hill_len", Quantity::kLength, 2000.0, "m", "hill wavelength", 10.0, 1e6},
        {"vib_accel", Quantity::kAcceleration, 1.5, "m/s2", "vertical vibration amplitude at cruising speed",
         0.0, 100.0},
        {"vib_freq", Quantity::kAngularRate, 12.0 * kHz, "Hz", "vertical vibration frequency", 1e-3,
         1e3 * kHz},
        angle_spec("vib_angle", 0.1, "roll/pitch vibration amplitude at cruising speed", 0, 10)};
  }
  explicit Drive(const ParamValues& p)
      : origin(p.get("lat"), p.get("lon"), p.get("h")),
        yaw0(p.get("yaw")),
        speed(p.get("speed")),
        ring(p.get("ring")),
        meander(p.get("meander")),
        k_meander(2 * std::numbers::pi / p.get("meander_len")),
        hill(p.get("hill")),
        k_hill(2 * std::numbers::pi / p.get("hill_len")),
        vib_accel(p.get("vib_accel")),
        vib_omega(p.get("vib_freq")),
        vib_angle(p.get("vib_angle")) {}

  /// The road at distance u: (north, east, up) [m] from the origin.
  template <class U>
  Vec3<U> road(const U& u) const {
    const auto [sa, ca] = sin_cos(u / ring);
    const U r = ring + meander * sin(k_meander * u);
    const U n = r * sa, e = ring - r * ca;
    return {std::cos(yaw0) * n - std::sin(yaw0) * e, std::sin(yaw0) * n + std::cos(yaw0) * e,
            hill * (U(1) - cos(k_hill * u))};
  }
  /// Distance travelled and speed as a fraction of `speed`.
  template <class S>
  void progress(const S& t, S& s, S& ratio) const {
    s = S(0);
    ratio = S(0);
    for (const auto& st : kSteps) {
      s += (speed * st.dv) * step_integral(t, st.t, st.tau);
      ratio += st.dv * step(t, st.t, st.tau);
    }
  }

  template <class S>
  Pose<S> pose(const S& t) const {
    S s, ratio;
    progress(t, s, ratio);
    const auto road_jet = taylor<1>([this](const auto& u) { return this->road(u); }, s);
    const Vec3<S> at{road_jet.x.c[0], road_jet.y.c[0], road_jet.z.c[0]};
    const Vec3<S> tangent{road_jet.x.c[1], road_jet.y.c[1], road_jet.z.c[1]};  // dP/ds
    const S yaw = atan2(tangent.y, tangent.x);
    const S grade = atan2(tangent.z, sqrt(tangent.x * tangent.x + tangent.y * tangent.y));

    const S vib_up = (-vib_accel / (Real(vib_omega) * vib_omega)) * ratio * sin(vib_omega * t);
    const S vib_roll = vib_angle * ratio * sin(0.75 * vib_omega * t);
    const S vib_pitch = vib_angle * ratio * sin(0.6 * vib_omega * t + 1.0);
    Pose<S> p;
    origin.apply(at.x, at.y, at.z + vib_up, p.lat, p.lon, p.h);
    p.q_bn = quat_rpy(vib_roll, grade + vib_pitch, yaw);
    return p;
  }
  Spectrum spectrum() const {
    const double path_rate =
        1.5 * speed * (1.0 / ring + meander * k_meander * k_meander + hill * k_hill * k_hill);
    return {2.35 * vib_omega + path_rate, 1.5};
  }

  LocalOrigin origin;
  double yaw0, speed, ring, meander, k_meander, hill, k_hill, vib_accel, vib_omega, vib_angle;
};

}  // namespace strapbench::reference::motion
