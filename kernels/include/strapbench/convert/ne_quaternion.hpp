// The position quaternion q_ne = q_n^e (maps navigation-frame coordinates into Earth-fixed ones), for a
// navigation frame that shares NED's down axis and is turned from NED by a wander angle α about it:
//   q_ne = q_z(λ) ⊗ q_y(−φ − π/2) ⊗ q_z(α)      (ZYZ; α = 0 is NED itself)
// Its components are w = cβ cos((λ+α)/2), x = sβ sin((λ−α)/2), y = −sβ cos((λ−α)/2), z = cβ sin((λ+α)/2) with
// cβ = cos(φ/2 + π/4) ≥ 0, sβ = sin(φ/2 + π/4) ≥ 0, so φ, λ and α come back with atan2 of products of
// components and never a division by cos φ (the quaternion form of the position DCM C_N^E of Savage, JGCD
// 21(2), 1998).
#pragma once

#include <cmath>
#include <numbers>
#include <utility>

#include "strapbench/lane/atan2.hpp"
#include "strapbench/lane/quat.hpp"
#include "strapbench/lane/trig.hpp"

namespace strapbench {

/// q_ne of NED (α = 0) at (lat, lon).
template <class T>
inline Quat<T> quat_ne_from_geodetic(const T& lat, const T& lon) {
  const auto [sb, cb] = sin_cos(T(0.5) * lat + T(0.25 * std::numbers::pi));
  const auto [sl, cl] = sin_cos(T(0.5) * lon);
  return {cb * cl, sb * sl, -sb * cl, cb * sl};
}

template <class T>
struct NePosition {
  T lat, lon;        ///< [rad]; lon in (−π, π]
  T cos_wa, sin_wa;  ///< the wander angle α of the frame q_ne describes, as cos α, sin α
};

/// (cos α, sin α) of q_ne alone: the cheap part of geodetic_from_quat_ne below (no atan2).
template <class T>
inline std::pair<T, T> wander_angle_from_quat_ne(const Quat<T>& q) {
  using std::sqrt;
  const T p = sqrt((q.w * q.w + q.z * q.z) * (q.x * q.x + q.y * q.y));
  const auto at_pole = p < T(1e-200);
  const T inv = T(1.0) / select(at_pole, T(1.0), p);
  return {select(at_pole, T(1.0), (q.z * q.x - q.w * q.y) * inv),
          select(at_pole, T(0.0), -(q.z * q.y + q.w * q.x) * inv)};
}

/// Latitude, longitude and wander angle of q_ne. With n1 = w² + z² = cβ², n2 = x² + y² = sβ²:
///   sin φ = n2 − n1, cos φ = 2√(n1 n2);  λ = A + D, α = A − D with (cos A, sin A) ∝ (w, z), (cos D, sin D) ∝
///   (−y, x).
/// Well-conditioned everywhere but the pole itself, where only λ − α (north pole) or λ + α (south pole) is
/// defined: there atan2(0, 0) gives λ = 0 and α is taken as 0. Sign-invariant (q and −q give the same
/// result).
template <class T>
inline NePosition<T> geodetic_from_quat_ne(const Quat<T>& q) {
  using std::sqrt;
  const T n1 = q.w * q.w + q.z * q.z, n2 = q.x * q.x + q.y * q.y;
  const T p = sqrt(n1 * n2);  // cos φ / 2
  const T lat = lane_atan2(n2 - n1, T(2.0) * p);
  const T lon = lane_atan2(q.w * q.x - q.z * q.y, -(q.w * q.y + q.z * q.x));
  const auto at_pole = p < T(1e-200);
  const T inv = T(1.0) / select(at_pole, T(1.0), p);
  const T ca = select(at_pole, T(1.0), (q.z * q.x - q.w * q.y) * inv);
  const T sa = select(at_pole, T(0.0), -(q.z * q.y + q.w * q.x) * inv);
  return {lat, lon, ca, sa};
}

}  // namespace strapbench
