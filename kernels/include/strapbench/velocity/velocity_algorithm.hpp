// Velocity algorithm: v_k = v_{k−1} + [I − ½ζ×] C_bn(k−1) Δv_b + Δv_g/cor  (NOTES.md §5), with Δv_b from a
// sculling policy (Δv + rotation + sculling in b(k−1)) and the navigation-frame terms from a gravity policy.
#pragma once

#include <cstddef>
#include <span>

#include "strapbench/velocity/gravity_coriolis.hpp"
#include "strapbench/velocity/sculling.hpp"

namespace strapbench::velocity {

template <class Sculling, class Gravity>
struct Algorithm {
  using sculling_type = Sculling;
  static constexpr int kScullingOrder = Sculling::kOrder;

  /// to_nav(v_b) = C_bn(k−1) v_b, supplied by the attitude algorithm (quaternion or DCM).
  template <class T, std::size_t N, class ToNav>
  static gravity::VelocityStep<T> update(const NavState<T>& s, std::span<const Increment<T>, N> in,
                                         const T& dt, const LocalEarth<T>& e_prev, ToNav&& to_nav) {
    const Vec3<T> dvel_b = Sculling::body_dv(s, in);
    return Gravity::update(s, to_nav(dvel_b), dt, e_prev);
  }
};

}  // namespace strapbench::velocity
