// Frame rotations in closed form: NED to ECEF from (lat, lon), ECEF to inertial from elapsed time.
// Used for the body's attitude relative to inertial space over an interval (interval.hpp).
#pragma once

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
