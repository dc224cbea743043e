// Attitude update by quaternions: q_bn(k) = q_{n(k−1)}^{n(k)} ⊗ q_bn(k−1) ⊗ q_{b(k)}^{b(k−1)}  (NOTES.md §4).
#pragma once

#include "strapbench/lane/quat.hpp"

namespace strapbench::attitude {

/// phi: body rotation vector over the update; zeta: navigation-frame rotation ζ = ω_in^n Δt over it.
/// The notes write the quaternion of +ζ; the product needs its conjugate, the quaternion of −ζ (erratum).
/// Exact for the given ϕ and ζ (the quaternions' Taylor series, exact to rounding for |ϕ| ≤ 2π and
/// |ζ| ≤ 1 rad); renormalized every update (lane/quat.hpp).
template <class T>
inline Quat<T> quaternion_exact(const Quat<T>& q_bn, const Vec3<T>& phi, const Vec3<T>& zeta) {
  const Quat<T> q_b = quat_from_rotvec_series(phi);          // q_{b(k)}^{b(k−1)}
  const Quat<T> q_n = quat_from_small_rotvec_series(-zeta);  // q_{n(k−1)}^{n(k)}
  return renormalized(q_n * (q_bn * q_b));
}

}  // namespace strapbench::attitude
