// Polar motions: poses in ECEF (EcefPose), defined for all t across and on the poles, where latitude,
// longitude and the NED frame are singular. kinematics.hpp derives them in ECEF; README.md "Pole convention"
// says what truth.txt holds on the axis.
#pragma once

#include "strapbench/reference/frames.hpp"
#include "strapbench/reference/motions/common.hpp"

namespace strapbench::reference::motion {

namespace polar {
/// R_N = R_M = a / √(1 − e²) at the poles [m].
inline Real pole_radius() {
  return wgs84::radii_from_sin(Real(1)).R_N;
}
/// `pole=1` north, `pole=-1` south: the sign decides (≥ 0 north), so every value of the declared range is a
/// pole (the catalogue's ranges are the whole contract: fuzz/param_fuzz.cpp).
inline double pole_sign(const ParamValues& p) {
  return p.get("pole") >= 0 ? 1.0 : -1.0;
}
inline ParamSpec pole_spec() {
  return {"pole", Quantity::kNumber, 1.0, "", "1: north pole, -1: south pole (the sign decides)", -1.0, 1.0};
}
}  // namespace polar

/// The meridian ellipse of λ0 (and on from the pole along λ0 + π) at constant ellipsoidal height h, continued
/// through the north pole with the signed angle u = ω_u (t − t_pole) from it: the point of geodetic latitude
/// ψ = π/2 + u on meridian λ0, read with sin ψ = cos u, cos ψ = −sin u (for u > 0 it is latitude π/2 − u on
/// λ0 + π):
///   r_e = (−(R_N + h) sin u cos λ0, −(R_N + h) sin u sin λ0, (R_N (1 − e²) + h) cos u),  R_N = a/√(1 − e²
///   cos²u),
/// so x = y = 0 exactly at t_pole (sin 0 = 0). Ground speed |ṙ_e| = (R_M(φ) + h) ω_u with
/// ω_u = speed / (R_M(pole) + h): exactly `speed` at the pole, lower by (3/2) e'² u² relative away from it
/// (e'² = e²/(1 − e²); 5.6e-6 at the default ends, 150 km out). Attitude: the track frame (forward along
/// the route, level, right perpendicular to the meridian plane) q_ne(ψ, λ0) = R_z(λ0) R_y(−π) R_y(−u), then
/// roll and pitch offsets: yaw 0 before the pole, 180° after it.
struct Transpolar {
  static constexpr const char* kName = "transpolar";
  static constexpr const char* kPhysics =
      "great ellipse over the north pole: along the meridian lon, then lon+180deg, at constant height; "
      "ground speed `speed` at the pole (t_pole), level, heading along the route";
  static constexpr double kDefaultDuration = 1200.0;
  static std::vector<ParamSpec> params() {
    return {lon_spec(0.0),
            height_spec(10000.0),
            {"speed", Quantity::kSpeed, 250.0, "m/s", "ground speed at the pole", 1.0, 3000.0},
            {"t_pole", Quantity::kTime, 600.0, "s", "time of the pole crossing", -1e6, 1e6},
            angle_spec("roll", 0.0, "roll relative to the track frame", -180, 180),
            angle_spec("pitch", 0.0, "pitch relative to the track frame", -89, 89)};
  }
  explicit Transpolar(const ParamValues& p)
      : lon0(p.get("lon")),
        h0(p.get("h")),
        t_pole(p.get("t_pole")),
        roll(p.get("roll")),
        pitch(p.get("pitch")),
        omega_u(Real(p.get("speed")) / (polar::pole_radius() + Real(p.get("h")))) {}

  template <class S>
  EcefPose<S> pose(const S& t) const {
    const S u = omega_u * (t - Real(t_pole));
    const auto [su, cu] = sin_cos(u);
    const S R_N = wgs84::radii_from_sin(cu).R_N;
    const S horizontal = -(R_N + h0) * su;
    const auto [sl, cl] = sin_cos(Real(lon0));
    const Quat<S> q_track = axis_quat(2, S(lon0)) * Quat<S>{S(0), S(0), S(-1), S(0)} * axis_quat(1, -u);
    return {{horizontal * cl, horizontal * sl, (R_N * Real(1.0 - wgs84::kE2) + h0) * cu},
            q_track * quat_rpy(S(roll), S(pitch), S(0))};
  }
  /// The track turns at ω_u; R_N(u) varies at 2 ω_u.
  Spectrum spectrum() const { return {2.0 * static_cast<double>(omega_u), kInf}; }

  double lon0, h0, t_pole, roll, pitch;
  Real omega_u;  ///< [rad/s]
};

/// At rest exactly on a pole: r_e = (0, 0, ±(R_N (1 − e²) + h)) with R_N = a/√(1 − e²), and the attitude as
/// roll, pitch, yaw relative to the pole's NED frame of the λ = 0 meridian (q_ne(±π/2, 0) ⊗ q_bn: at the
/// north pole N = (−1, 0, 0), E = (0, 1, 0), D = (0, 0, −1) in ECEF; at the south pole N = (1, 0, 0), D = (0,
/// 0, 1)). Gyros read C_eb ω_ie^e (|ω| = ω_e along the Earth's axis), accelerometers −C_eb g^e with γ the
/// polar normal gravity.
struct PoleRest {
  static constexpr const char* kName = "pole-rest";
  static constexpr const char* kPhysics =
      "at rest exactly on a pole (pole=1 north, -1 south), attitude against the lon=0 meridian's NED frame: "
      "gyros read C_eb w_ie^e, accelerometers -C_eb g^e (polar normal gravity)";
  static constexpr double kDefaultDuration = 600.0;
  static std::vector<ParamSpec> params() {
    return {polar::pole_spec(), height_spec(0.0), angle_spec("roll", 0.0, "roll", -180, 180),
            angle_spec("pitch", 0.0, "pitch", -89, 89),
            angle_spec("yaw", 0.0, "yaw against the lon=0 meridian's north", -360, 360)};
  }
  explicit PoleRest(const ParamValues& p)
      : sign(polar::pole_sign(p)),
        h(p.get("h")),
        roll(p.get("roll")),
        pitch(p.get("pitch")),
        yaw(p.get("yaw")) {}

  template <class S>
  EcefPose<S> pose(const S& /*t*/) const {
    const Real z = sign * (polar::pole_radius() * Real(1.0 - wgs84::kE2) + h);
    const Quat<S> q_ne_pole = sign > 0 ? Quat<S>{S(0), S(0), S(-1), S(0)} : Quat<S>{S(1), S(0), S(0), S(0)};
    return {{S(0), S(0), S(z)}, q_ne_pole * quat_rpy(S(roll), S(pitch), S(yaw))};
  }
  Spectrum spectrum() const { return {}; }

  double sign, h, roll, pitch, yaw;
};

/// A circle of constant geodetic latitude φc about a pole, at distance `radius` from the Earth's axis
/// ((R_N(φc) + h) cos φc = radius, φc by Newton's method in the constructor) and height h, eastward at
/// constant ground speed: λ = λ0 + Ω t, Ω = speed / radius, r_e = (radius cos λ, radius sin λ, z_c),
/// z_c = (R_N(1 − e²) + h) sin φc. Level, heading along the circle (yaw 90°): q_be = q_ne(φc, λ) R_z(π/2).
struct PoleCircle {
  static constexpr const char* kName = "pole-circle";
  static constexpr const char* kPhysics =
      "eastward round a pole (pole=1 north, -1 south) at constant distance from the Earth's axis, height and "
      "ground speed; level, heading along the circle";
  static constexpr double kDefaultDuration = 600.0;
  static std::vector<ParamSpec> params() {
    return {polar::pole_spec(),
            lon_spec(0.0),
            height_spec(1000.0),
            {"radius", Quantity::kLength, 3000.0, "m", "distance from the Earth's axis", 1.0, 100000.0},
            {"speed", Quantity::kSpeed, 20.0, "m/s", "ground speed", 0.0, 1000.0}};
  }
  explicit PoleCircle(const ParamValues& p)
      : sign(polar::pole_sign(p)),
        lon0(p.get("lon")),
        h(p.get("h")),
        radius(p.get("radius")),
        omega(p.get("speed") / p.get("radius")) {
    // (R_N(φ) + h) cos φ = radius; d/dφ of the left side is −(R_M + h) sin φ.
    Real phi = kPi / 2 - Real(radius) / (polar::pole_radius() + Real(h));
    for (int i = 0; i < 8; ++i) {
      const Real s = std::sin(phi), c = std::cos(phi);
      const auto r = wgs84::radii_from_sin(s);
      phi += ((r.R_N + h) * c - Real(radius)) / ((r.R_M + h) * s);
    }
    lat_c = sign * phi;
    const Real s = std::sin(lat_c);
    z_c = (wgs84::radii_from_sin(s).R_N * Real(1.0 - wgs84::kE2) + h) * s;
  }

  template <class S>
  EcefPose<S> pose(const S& t) const {
    const S lon = lon0 + omega * t;
    const auto [so, co] = sin_cos(lon);
    return {{Real(radius) * co, Real(radius) * so, S(z_c)},
            axis_quat(2, lon) * axis_quat(1, S(-0.5L * kPi - lat_c)) * axis_quat(2, S(0.5L * kPi))};
  }
  Spectrum spectrum() const { return {omega, kInf}; }

  double sign, lon0, h, radius, omega;
  Real lat_c, z_c;  ///< [rad], [m]
};

}  // namespace strapbench::reference::motion
