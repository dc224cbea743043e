// Attitude conversions between roll/pitch/yaw (aerospace ZYX: C_bn = R_z(yaw) R_y(pitch) R_x(roll)),
// quaternion q_bn and DCM C_bn. Lane-generic and branch-free, for I/O, metrics and kernels alike.
#pragma once

#include <cmath>

#include "strapbench/lane/atan2.hpp"
#include "strapbench/lane/quat.hpp"
#include "strapbench/lane/trig.hpp"

namespace strapbench {

template <class T>
struct Euler {
  T roll, pitch, yaw;  ///< [rad]
};

template <class T>
inline Quat<T> quat_from_euler(const Euler<T>& e) {
  const auto [sr, cr] = sin_cos(T(0.5) * e.roll);
  const auto [sp, cp] = sin_cos(T(0.5) * e.pitch);
  const auto [sy, cy] = sin_cos(T(0.5) * e.yaw);
  return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
          cr * cp * sy - sr * sp * cy};
}

/// Pitch by atan2 rather than asin: full precision near ±90°, where asin(−C_31) loses half the digits.
/// At exactly ±90° roll and yaw are not separable; the split atan2 gives is as good as any.
template <class T>
inline Euler<T> euler_from_dcm(const Mat3<T>& C_bn) {
  using std::sqrt;
  const T c21 = C_bn.m[2][1], c22 = C_bn.m[2][2];
  return {lane_atan2(c21, c22), lane_atan2(-C_bn.m[2][0], sqrt(c21 * c21 + c22 * c22)),
          lane_atan2(C_bn.m[1][0], C_bn.m[0][0])};
}
template <class T>
inline Euler<T> euler_from_quat(const Quat<T>& q_bn) {
  return euler_from_dcm(dcm_from_quat(q_bn));
}

/// Shepperd's method (J. Guidance Control 1(3), 1978): of the four algebraically equal forms, take the one
/// with the largest divisor. The pivot's inputs are selected per lane first and one form is evaluated (one
/// square root and one division, not four of each), so the lanes never branch. Returns the quaternion with
/// w ≥ 0 whenever w is the best-conditioned component.
template <class T>
inline Quat<T> quat_from_dcm(const Mat3<T>& C) {
  using std::sqrt;
  const T tr = C.m[0][0] + C.m[1][1] + C.m[2][2];
  // 4w², 4x², 4y², 4z² from the diagonal; the largest wins.
  const T d0 = T(1.0) + tr, d1 = T(1.0) + C.m[0][0] - C.m[1][1] - C.m[2][2];
  const T d2 = T(1.0) - C.m[0][0] + C.m[1][1] - C.m[2][2], d3 = T(1.0) - C.m[0][0] - C.m[1][1] + C.m[2][2];
  const T s21 = C.m[2][1] - C.m[1][2], s02 = C.m[0][2] - C.m[2][0], s10 = C.m[1][0] - C.m[0][1];
  const T a01 = C.m[0][1] + C.m[1][0], a02 = C.m[0][2] + C.m[2][0], a12 = C.m[1][2] + C.m[2][1];
  auto form = [](const T& d, const T& a, const T& b, const T& c) {
    // d = 4 u² for the pivot component u; the others are (a, b, c) / (4u).
    const T u2 = T(2.0) * sqrt(d);  // 2 · 2u = 4u
    const T inv = T(1.0) / u2;
    return Quat<T>{T(0.5) * u2 * T(0.5), a * inv, b * inv, c * inv};
  };
  // & rather than &&: every comparison made on every input (a bool && would skip some, data-dependent).
  using Mask = decltype(d0 >= d1);
  const Mask w_best = Mask((d0 >= d1) & (d0 >= d2) & (d0 >= d3));
  const Mask x_best = Mask((d1 >= d2) & (d1 >= d3));
  const Mask y_best = d2 >= d3;
  const auto pick = [&](const T& w, const T& x, const T& y, const T& z) {
    return select(w_best, w, select(x_best, x, select(y_best, y, z)));
  };
  // Each candidate lists (pivot, then the three others): w (x, y, z), x (w, y, z), y (w, x, z), z (w, x, y).
  const Quat<T> p = form(pick(d0, d1, d2, d3), pick(s21, s21, s02, s10), pick(s02, a01, a01, a02),
                         pick(s10, a02, a12, a12));
  // Reordered into (w, x, y, z) by where the pivot sits.
  return {pick(p.w, p.x, p.x, p.x), pick(p.x, p.w, p.y, p.y), pick(p.y, p.y, p.w, p.z),
          pick(p.z, p.z, p.z, p.w)};
}

}  // namespace strapbench
