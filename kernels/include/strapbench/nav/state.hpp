// NavState<T>: what a strapdown step carries from one epoch to the next, for one vehicle per lane.
// The navigation solution (q_bn, v_n, lat, lon, h) at epoch t_{k−1}, plus the history that the seed's
// algorithms need: the previous sample's increments (one-plus-previous coning and sculling) and the
// navigation state one epoch earlier (linear extrapolation to the mid-point t_{k−1/2}).
#pragma once

#include "strapbench/lane/quat.hpp"

namespace strapbench {

template <class T>
struct NavState {
  Quat<T> q_bn;  ///< attitude, body to NED
  Vec3<T> v_n;   ///< velocity (v_N, v_E, v_D) [m/s]
  T lat, lon;    ///< geodetic latitude, longitude [rad]
  T h;           ///< ellipsoidal height [m]

  // History. Before the first step it describes a vehicle that was already moving steadily: increments of
  // zero (which equals a constant rate for every cross-product term: Δθ_{k−1} × Δθ_k vanishes in both cases)
  // and an earlier epoch equal to the initial one (the extrapolation holds the initial values).
  Vec3<T> dtheta_prev;  ///< Δθ_{k−1} [rad]
  Vec3<T> dvel_prev;    ///< Δv_{k−1} [m/s]
  Vec3<T> v_n_prev;     ///< v_n at t_{k−2} [m/s]
  T lat_prev, h_prev;   ///< lat [rad], h [m] at t_{k−2}
  T dt_prev;            ///< t_{k−1} − t_{k−2} [s]; any positive value before the first step

  /// A state at rest in its history: see above.
  static NavState initial(const Quat<T>& q_bn, const Vec3<T>& v_n, const T& lat, const T& lon, const T& h) {
    return {q_bn, v_n, lat, lon, h, Vec3<T>::zero(), Vec3<T>::zero(), v_n, lat, h, T(1.0)};
  }

  /// Calls f(T&) on every lane value, in a fixed order (the batch engine's structure-of-arrays layout).
  template <class F>
  void for_each_field(F&& f) {
    f(q_bn.w), f(q_bn.x), f(q_bn.y), f(q_bn.z), f(v_n.x), f(v_n.y), f(v_n.z), f(lat), f(lon), f(h);
    f(dtheta_prev.x), f(dtheta_prev.y), f(dtheta_prev.z), f(dvel_prev.x), f(dvel_prev.y), f(dvel_prev.z);
    f(v_n_prev.x), f(v_n_prev.y), f(v_n_prev.z), f(lat_prev), f(h_prev), f(dt_prev);
  }
  static constexpr int kFields = 22;
};

}  // namespace strapbench
