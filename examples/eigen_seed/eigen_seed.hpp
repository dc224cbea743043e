// A plain Eigen implementation of the seed's strapdown step, one vehicle at a time (array of structs),
// written straight from NOTES.md the way a navigation engineer would write it in a script-turned-program:
// Eigen types, AngleAxis for rotation vectors, an `if` for the zero-rotation case, its own state struct and
// its own WGS84 constants (the published digits). It includes nothing of strapbench, so agreement with the
// lane-generic kernel checks both. Used by kernels/tests (cross-check to 1e-14), by bench/ (the "what a user
// would write" speed baseline) and as the scalar-only plugin example (examples/README.md), which is why it
// lives here.
#pragma once

#include <cmath>

#include <Eigen/Geometry>

namespace eigen_seed {

/// WGS84 (NIMA TR8350.2, 3rd ed., tables 3.1 and 3.4; eq. 4-1 and 4-3 for gravity).
namespace wgs84 {
inline constexpr double kA = 6378137.0;                   ///< semi-major axis [m]
inline constexpr double kF = 1.0 / 298.257223563;         ///< flattening
inline constexpr double kE2 = kF * (2.0 - kF);            ///< first eccentricity squared
inline constexpr double kB = kA * (1.0 - kF);             ///< semi-minor axis [m]
inline constexpr double kOmegaE = 7.292115e-5;            ///< Earth rotation rate [rad/s]
inline constexpr double kGM = 3.986004418e14;             ///< [m³/s²]
inline constexpr double kGammaE = 9.7803253359;           ///< normal gravity at the equator [m/s²]
inline constexpr double kSomiglianaK = 0.00193185265241;  ///< b γ_p / (a γ_e) − 1
inline constexpr double kM = kOmegaE * kOmegaE * kA * kA * kB / kGM;  ///< ω² a² b / GM
}  // namespace wgs84

struct EigenSeedState {
  Eigen::Quaterniond q_bn = Eigen::Quaterniond::Identity();
  Eigen::Vector3d v_n = Eigen::Vector3d::Zero();
  double lat = 0, lon = 0, h = 0;
  Eigen::Vector3d dtheta_prev = Eigen::Vector3d::Zero(), dvel_prev = Eigen::Vector3d::Zero();
  Eigen::Vector3d v_n_prev = Eigen::Vector3d::Zero();
  double lat_prev = 0, h_prev = 0, dt_prev = 1;
};

inline EigenSeedState eigen_seed_initial(const Eigen::Quaterniond& q_bn, const Eigen::Vector3d& v_n,
                                         double lat, double lon, double h) {
  EigenSeedState s;
  s.q_bn = q_bn;
  s.v_n = s.v_n_prev = v_n;
  s.lat = s.lat_prev = lat;
  s.lon = lon;
  s.h = s.h_prev = h;
  return s;
}

namespace detail {
inline Eigen::Quaterniond rotvec_quat(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (angle < 1e-300)
    return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, phi / angle));
}
inline double RM(double lat) {
  const double s = std::sin(lat);
  return wgs84::kA * (1 - wgs84::kE2) / std::pow(1 - wgs84::kE2 * s * s, 1.5);
}
inline double RN(double lat) {
  const double s = std::sin(lat);
  return wgs84::kA / std::sqrt(1 - wgs84::kE2 * s * s);
}
inline double gravity(double lat, double h) {
  // WGS84 normal gravity: Somigliana's closed form and TR8350.2's second-order height expansion (eq. 4-1,
  // 4-3).
  const double s2 = std::sin(lat) * std::sin(lat);
  const double g0 = wgs84::kGammaE * (1 + wgs84::kSomiglianaK * s2) / std::sqrt(1 - wgs84::kE2 * s2);
  return g0 * (1 - 2 / wgs84::kA * (1 + wgs84::kF + wgs84::kM - 2 * wgs84::kF * s2) * h +
               3 * h * h / (wgs84::kA * wgs84::kA));
}
inline Eigen::Vector3d w_ie(double lat) {
  return {wgs84::kOmegaE * std::cos(lat), 0, -wgs84::kOmegaE * std::sin(lat)};
}
inline Eigen::Vector3d w_en(double lat, double h, const Eigen::Vector3d& v) {
  return {v.y() / (RN(lat) + h), -v.x() / (RM(lat) + h), -v.y() * std::tan(lat) / (RN(lat) + h)};
}
}  // namespace detail

/// One update on one sample. `Coning` = false drops the coning term Δθ_{k−1}×Δθ/12 from ϕ: the regression
/// that examples/README.md makes the accuracy gate catch.
template <bool Coning = true>
void eigen_seed_step(EigenSeedState& s, const Eigen::Vector3d& dtheta, const Eigen::Vector3d& dvel,
                     double dt) {
  using namespace detail;
  // Mid-point extrapolation from the two previous epochs.
  const double r = 0.5 * dt / s.dt_prev;
  const double lat_m = s.lat + (s.lat - s.lat_prev) * r;
  const double h_m = s.h + (s.h - s.h_prev) * r;
  const Eigen::Vector3d v_m = s.v_n + (s.v_n - s.v_n_prev) * r;

  // Velocity.
  const Eigen::Vector3d zeta_m = (w_ie(lat_m) + w_en(lat_m, h_m, v_m)) * dt;
  const Eigen::Vector3d dv_b =
      dvel + 0.5 * dtheta.cross(dvel) + (s.dtheta_prev.cross(dvel) + s.dvel_prev.cross(dtheta)) / 12.0;
  Eigen::Matrix3d I_zeta = Eigen::Matrix3d::Identity();
  I_zeta << 1, 0.5 * zeta_m.z(), -0.5 * zeta_m.y(), -0.5 * zeta_m.z(), 1, 0.5 * zeta_m.x(), 0.5 * zeta_m.y(),
      -0.5 * zeta_m.x(), 1;
  const Eigen::Vector3d dv_f = I_zeta * (s.q_bn.toRotationMatrix() * dv_b);
  const Eigen::Vector3d g(0, 0, gravity(lat_m, h_m));
  const Eigen::Vector3d dv_g = (g - (2 * w_ie(lat_m) + w_en(lat_m, h_m, v_m)).cross(v_m)) * dt;
  const Eigen::Vector3d v_new = s.v_n + dv_f + dv_g;

  // Attitude, ζ at t_{k−1}.
  const Eigen::Vector3d phi = Coning ? Eigen::Vector3d(dtheta + s.dtheta_prev.cross(dtheta) / 12.0) : dtheta;
  const Eigen::Vector3d zeta = (w_ie(s.lat) + w_en(s.lat, s.h, s.v_n)) * dt;
  const Eigen::Quaterniond q_new = (rotvec_quat(-zeta) * s.q_bn * rotvec_quat(phi)).normalized();

  // Position, h then φ then λ.
  const Eigen::Vector3d v_bar = 0.5 * (s.v_n + v_new);
  const double h_new = s.h - v_bar.z() * dt;
  const double h_bar = 0.5 * (h_new + s.h);
  const double lat_new = s.lat + v_bar.x() * dt / (RM(lat_m) + h_bar);
  const double lat_bar = 0.5 * (lat_new + s.lat);
  const double lon_new = s.lon + v_bar.y() * dt / ((RN(lat_bar) + h_bar) * std::cos(lat_bar));

  s.dtheta_prev = dtheta;
  s.dvel_prev = dvel;
  s.v_n_prev = s.v_n;
  s.lat_prev = s.lat;
  s.h_prev = s.h;
  s.dt_prev = dt;
  s.q_bn = q_new;
  s.v_n = v_new;
  s.lat = lat_new;
  s.lon = lon_new;
  s.h = h_new;
}

}  // namespace eigen_seed
