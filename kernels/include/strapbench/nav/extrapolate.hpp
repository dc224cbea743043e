// Linear extrapolation to the mid-point of the coming interval (NOTES.md §5):
//   x_{k−1/2} ≈ x_{k−1} + (x_{k−1} − x_{k−2}) · (Δt_k / 2) / Δt_{k−1},
// which is the notes' 1.5 x_{k−1} − 0.5 x_{k−2} when the two intervals are equal. Second-order error.
#pragma once

#include "strapbench/lane/vec3.hpp"

namespace strapbench {

template <class T>
inline T extrapolate_mid(const T& x_prev, const T& x, const T& ratio) {
  return mul_add(x - x_prev, ratio, x);
}
template <class T>
inline Vec3<T> extrapolate_mid(const Vec3<T>& x_prev, const Vec3<T>& x, const T& ratio) {
  return mul_add(ratio, x - x_prev, x);
}

}  // namespace strapbench
