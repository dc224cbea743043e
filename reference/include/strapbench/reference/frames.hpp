// Frame rotations in closed form: NED to ECEF from (lat, lon), ECEF to inertial from elapsed time.
// Used for the body's attitude relative to inertial space over an interval (interval.hpp).
#pragma once

#include <cmath>

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/lane/quat.hpp"
#include "strapbench/reference/jet.hpp"

namespace strapbench::reference {

/// Rotation by `angle` about a coordinate axis (0 x, 1 y, 2 z), as the q_ab that maps a into b.
template <class S>
inline Quat<S> axis_quat(int axis, const S& angle) {
  const auto [s, c] = sin_cos(S(0.5) * angle);
  return {c, axis == 0 ? s : S(0), axis == 1 ? s : S(0), axis == 2 ? s : S(0)};
}

/// q_ne: NED → ECEF. C_n^e = R_z(λ) R_y(−φ − π/2): its columns are the ECEF components of the n axes,
/// N = (−sφ cλ, −sφ sλ, cφ), E = (−sλ, cλ, 0), D = (−cφ cλ, −cφ sλ, −sφ) (checked in frames_test).
template <class S>
inline Quat<S> q_ne(const S& lat, const S& lon) {
  return axis_quat(2, lon) * axis_quat(1, S(-0.5L * kPi) - lat);
}

/// ECEF position of a geodetic point, in Real with the reference's sin/cos (convert/ecef.hpp's formula).
inline Vec3<Real> ecef_from_geodetic_real(Real lat, Real lon, Real h) {
  const auto [sl, cl] = sin_cos(lat);
  const auto [so, co] = sin_cos(lon);
  const Real R_N = wgs84::radii_from_sin(sl).R_N;
  return {(R_N + h) * cl * co, (R_N + h) * cl * so, (R_N * Real(1.0 - wgs84::kE2) + h) * sl};
}

/// Geodetic (φ, λ, h) of an ECEF point in Real, exact at the poles. The fixed-point iteration of
/// convert/ecef.hpp, φ ← atan2(z + e² R_N(φ) sin φ, p), with long double atan2 (atan2l) and 12 passes (the
/// error shrinks by e² ≈ 0.0067 a pass: 1e-26 after 12); h = p cos φ + z sin φ − a √(1 − e² sin²φ), no 1/cos
/// φ. Pole convention (README.md): on the axis (x = y = 0) λ = 0, set (atan2(±0, ±0) can give ±π), and
/// φ = atan2(±z, 0) = ±π/2 as Real.
struct Geodetic {
  Real lat, lon, h;
};
inline Geodetic geodetic_from_ecef_real(const Vec3<Real>& r_e) {
  const Real p = std::hypot(r_e.x, r_e.y);
  Geodetic g;
  g.lon = (r_e.x == 0 && r_e.y == 0) ? Real(0) : std::atan2(r_e.y, r_e.x);
  g.lat = std::atan2(r_e.z, p * Real(1.0 - wgs84::kE2));
  for (int i = 0; i < 12; ++i) {
    const Real s = std::sin(g.lat);
    g.lat = std::atan2(r_e.z + Real(wgs84::kE2) * wgs84::radii_from_sin(s).R_N * s, p);
  }
  const Real s = std::sin(g.lat), c = std::cos(g.lat);
  g.h = p * c + r_e.z * s - Real(wgs84::kA) * std::sqrt(wgs84::w2_from_sin(s));
  return g;
}

/// q_ei: ECEF at time t0 + dt → inertial frame aligned with ECEF at t0 (the Earth turns by ω_e dt about z).
inline Quat<Real> q_ei(Real dt) {
  return axis_quat(2, Real(wgs84::kOmegaE) * dt);
}

/// Rotation vector of a unit quaternion (the shorter of q and −q), exact at zero.
inline Vec3<Real> rotvec_from_quat(const Quat<Real>& q) {
  const Real sgn = q.w < 0 ? -1 : 1;
  const Vec3<Real> u = sgn * q.vec();
  const Real s = sqrt(norm2(u));
  if (s == 0)
    return Vec3<Real>::zero();
  const Real angle = 2 * atan2(s, sgn * q.w);
  return (angle / s) * u;
}

}  // namespace strapbench::reference
