// Specific-force velocity increment in the start-of-update body frame b(k−1): Δv + rotation + sculling.
#pragma once

#include "strapbench/lane/vec3.hpp"

namespace strapbench::sculling {

/// Rotation term ½ Δθ × Δv and one-plus-previous sculling (1/12)(Δθ_{k−1} × Δv_k + Δv_{k−1} × Δθ_k)
/// (NOTES.md §5; Savage, JGCD 21(2), 1998, Part 2, in its one-plus-previous form).
/// Sculling error fourth order in h, like its coning twin.
template <class T>
inline Vec3<T> one_plus_previous(const Vec3<T>& dtheta_prev, const Vec3<T>& dvel_prev, const Vec3<T>& dtheta,
                                 const Vec3<T>& dvel) {
  const Vec3<T> rotation = T(0.5) * cross(dtheta, dvel);
  const Vec3<T> scul = T(1.0 / 12.0) * (cross(dtheta_prev, dvel) + cross(dvel_prev, dtheta));
  return dvel + rotation + scul;
}

}  // namespace strapbench::sculling
