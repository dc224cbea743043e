// Quat<T>: a unit quaternion over the lane type, Hamilton convention, scalar first.
// Names follow the notes: q_ab is q_a^b, it maps frame-a coordinates into frame b,
//   v_b = q_ab ⊗ v_a ⊗ q_ab*,   q_ac = q_bc ⊗ q_ab,
// so q_bn = q_b^n maps body to navigation, and C_bn = C_b^n is its DCM (v_n = C_bn v_b).
#pragma once

#include "strapbench/lane/mat3.hpp"
#include "strapbench/lane/trig.hpp"

namespace strapbench {

template <class T>
struct Quat {
  T w, x, y, z;

  static Quat identity() { return {T(1.0), T(0.0), T(0.0), T(0.0)}; }
  Vec3<T> vec() const { return {x, y, z}; }
};

template <class T>
inline Quat<T> operator*(const Quat<T>& a, const Quat<T>& b) {
  // Each component one product and three fused multiply-adds (the build does not contract).
  return {mul_sub(a.w, b.w, mul_add(a.x, b.x, mul_add(a.y, b.y, a.z * b.z))),
          mul_add(a.w, b.x, mul_add(a.x, b.w, mul_sub(a.y, b.z, a.z * b.y))),
          mul_add(a.w, b.y, mul_add(a.y, b.w, mul_sub(a.z, b.x, a.x * b.z))),
          mul_add(a.w, b.z, mul_add(a.z, b.w, mul_sub(a.x, b.y, a.y * b.x)))};
}
template <class T>
inline Quat<T> conj(const Quat<T>& q) {
  return {q.w, -q.x, -q.y, -q.z};
}
template <class T>
inline T norm2(const Quat<T>& q) {
  return mul_add(q.w, q.w, mul_add(q.x, q.x, mul_add(q.y, q.y, q.z * q.z)));
}
/// Rescale to unit norm. One division per lane; a zero quaternion (only from corrupt input) becomes NaN in
/// its own lane and nowhere else.
template <class T>
inline Quat<T> normalized(const Quat<T>& q) {
  using std::sqrt;
  const T inv = T(1.0) / sqrt(norm2(q));
  return {q.w * inv, q.x * inv, q.y * inv, q.z * inv};
}
/// Rescale a quaternion that is unit to within rounding (a product of unit quaternions: every attitude and
/// q_ne update) by one Newton step for 1/√n² from 1, q (3 − n²)/2: no square root or division. With
/// n² = 1 + ε the result's norm² is 1 − ¾ε² + O(ε³) (ε ~ 1e-16 here: unit to rounding, as normalized's);
/// a larger ε shrinks quadratically over the following updates (|ε| = 1e-2 reaches rounding in three).
template <class T>
inline Quat<T> renormalized(const Quat<T>& q) {
  const T y = neg_mul_add(T(0.5), norm2(q), T(1.5));
  return {q.w * y, q.x * y, q.y * y, q.z * y};
}
/// Quaternion of a rotation vector ϕ (exact: cos(|ϕ|/2), sin(|ϕ|/2) ϕ/|ϕ|), series near zero.
template <class T>
inline Quat<T> quat_from_rotvec(const Vec3<T>& phi) {
  const auto [s, c] = half_sinc_cos(norm2(phi));
  return {c, s * phi.x, s * phi.y, s * phi.z};
}
/// The same from the Taylor series of its coefficients (half_sinc_cos_series): for one update's rotation
/// vector, |ϕ| ≤ 2π, where it is exact to rounding and costs no square root, division or sin_cos.
template <class T>
inline Quat<T> quat_from_rotvec_series(const Vec3<T>& phi) {
  const auto [s, c] = half_sinc_cos_series(norm2(phi));
  return {c, s * phi.x, s * phi.y, s * phi.z};
}
/// The same for a rotation of at most 1 rad (half_sinc_cos_series_small): the navigation frame's ζ.
template <class T>
inline Quat<T> quat_from_small_rotvec_series(const Vec3<T>& zeta) {
  const auto [s, c] = half_sinc_cos_series_small(norm2(zeta));
  return {c, s * zeta.x, s * zeta.y, s * zeta.z};
}
/// The DCM of a unit quaternion: C_ab from q_ab (v_b = C_ab v_a).
template <class T>
inline Mat3<T> dcm_from_quat(const Quat<T>& q) {
  const T ww = q.w * q.w, xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z;
  const T wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
  const T xy = q.x * q.y, xz = q.x * q.z, yz = q.y * q.z;
  return {{{ww + xx - yy - zz, T(2.0) * (xy - wz), T(2.0) * (xz + wy)},
           {T(2.0) * (xy + wz), ww - xx + yy - zz, T(2.0) * (yz - wx)},
           {T(2.0) * (xz - wy), T(2.0) * (yz + wx), ww - xx - yy + zz}}};
}
/// v_b = q_ab ⊗ v_a ⊗ q_ab*, without forming the matrix (Rodrigues form: v + 2w(u×v) + 2u×(u×v)).
template <class T>
inline Vec3<T> rotate(const Quat<T>& q, const Vec3<T>& v) {
  const Vec3<T> u = q.vec();
  const Vec3<T> t = T(2.0) * cross(u, v);
  const Vec3<T> ut = cross(u, t);
  return {mul_add(q.w, t.x, v.x) + ut.x, mul_add(q.w, t.y, v.y) + ut.y, mul_add(q.w, t.z, v.z) + ut.z};
}
template <class M, class T>
inline Quat<T> select(const M& m, const Quat<T>& a, const Quat<T>& b) {
  return {select(m, a.w, b.w), select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

}  // namespace strapbench
