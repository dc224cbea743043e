// Attitude algorithm: quaternion q_bn updated by the rotation vector of a coning policy (NOTES.md §4),
//   q_bn(k) = q_{n(k−1)}^{n(k)} ⊗ q_bn(k−1) ⊗ q(ϕ_k),   q_{n(k−1)}^{n(k)} = q(−ζ_k),
// with ζ = ω_in^n Δt at the epoch Z and q(ϕ) from the rotation-vector policy Q. Normalized every update.
#pragma once

#include <cstddef>
#include <span>

#include "strapbench/attitude/coning.hpp"
#include "strapbench/attitude/quaternion_update.hpp"
#include "strapbench/attitude/rotvec_quat.hpp"
#include "strapbench/nav/epoch.hpp"

namespace strapbench::attitude {

template <class Coning, class Q = rotvec::Exact, Epoch Z = Epoch::previous>
struct Quaternion {
  static constexpr Epoch kZeta = Z;
  static constexpr int kConingOrder = Coning::kOrder;

  /// C_bn(k−1) v_b.
  template <class T>
  static Vec3<T> to_nav(const NavState<T>& s, const Vec3<T>& v_b) {
    return rotate(s.q_bn, v_b);
  }

  template <class T, std::size_t N>
  static void update(NavState<T>& s, std::span<const Increment<T>, N> in, const Vec3<T>& zeta) {
    const Vec3<T> phi = Coning::rotation_vector(s, in);
    const Quat<T> q_b = Q::quat(phi);                          // q_{b(k)}^{b(k−1)}
    const Quat<T> q_n = quat_from_small_rotvec_series(-zeta);  // q_{n(k−1)}^{n(k)}
    s.q_bn = renormalized(q_n * (s.q_bn * q_b));
  }
};

}  // namespace strapbench::attitude
