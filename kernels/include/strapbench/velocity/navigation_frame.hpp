// The navigation-frame parts of the velocity update (NOTES.md §5).
#pragma once

#include "strapbench/earth/local_terms.hpp"

namespace strapbench::velocity {

/// Δv_f = [I − ½ζ×] Δv^{n(k−1)}: the specific-force increment, already in n(k−1), carried into n(k).
/// First order in ζ, which is ~1e-5 rad per second of Δt: the dropped ζ² term is below 1e-10 relative.
template <class T>
inline Vec3<T> rotate_to_current_n(const Vec3<T>& dvel_n_prev, const Vec3<T>& zeta) {
  return mul_add(T(-0.5), cross(zeta, dvel_n_prev), dvel_n_prev);
}

/// Δv_g/cor = [g_l^n − (2ω_ie^n + ω_en^n) × v^n] Δt with every term at one point (the caller's choice of
/// epoch; the seed uses the extrapolated mid-point). g_l^n = (0, 0, γ).
template <class T>
inline Vec3<T> gravity_coriolis(const LocalEarth<T>& e, const Vec3<T>& v_n, const T& dt) {
  const Vec3<T> w = mul_add(T(2.0), e.w_ie_n, e.w_en_n);
  const Vec3<T> cor = cross(w, v_n);
  return Vec3<T>{-cor.x, -cor.y, e.gravity - cor.z} * dt;
}

}  // namespace strapbench::velocity
