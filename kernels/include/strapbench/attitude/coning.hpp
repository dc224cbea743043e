// Coning compensation: the body rotation vector ϕ_k of one update from the gyro increments.
#pragma once

#include "strapbench/lane/vec3.hpp"

namespace strapbench::coning {

/// One-plus-previous: ϕ_k = Δθ_k + (1/12) Δθ_{k−1} × Δθ_k  (NOTES.md §4; Savage, JGCD 21(1), 1998, Part 1).
/// Classical coning drift α²Ω(Ωh)⁴/60: fourth order in the sample interval h.
template <class T>
inline Vec3<T> one_plus_previous(const Vec3<T>& dtheta_prev, const Vec3<T>& dtheta) {
  return dtheta + T(1.0 / 12.0) * cross(dtheta_prev, dtheta);
}

}  // namespace strapbench::coning
