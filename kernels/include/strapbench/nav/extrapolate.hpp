// Linear extrapolation to the mid-point of the coming interval (NOTES.md §5):
//   x_{k−1/2} ≈ x_{k−1} + (x_{k−1} − x_{k−2}) · (Δt_k / 2) / Δt_{k−1},
// which is the notes' 1.5 x_{k−1} − 0.5 x_{k−2} when the two intervals are equal. Second-order error.
#pragma once

#include "strapbench/lane/vec3.hpp"

namespace strapbench {

/// The ratio (Δt_k / 2) / Δt_{k−1} of the extrapolation. When every lane's two intervals are equal (an IMU at
/// a constant rate) it is exactly ½ — (½Δt)/Δt rounds to ½ — so the division is skipped by a uniform branch
/// that gives the same bits as taking it.
template <class T>
inline T half_interval_ratio(const T& dt, const T& dt_prev) {
  if (all_lanes(dt == dt_prev))
    return T(0.5);
  return T(0.5) * dt / dt_prev;
}

template <class T>
inline T extrapolate_mid(const T& x_prev, const T& x, const T& ratio) {
  return mul_add(x - x_prev, ratio, x);
}
template <class T>
inline Vec3<T> extrapolate_mid(const Vec3<T>& x_prev, const Vec3<T>& x, const T& ratio) {
  return mul_add(ratio, x - x_prev, x);
}

}  // namespace strapbench
