// NavState<T>: what a strapdown step carries from one epoch to the next, for one vehicle per lane.
// The navigation solution (q_bn, v_n, lat, lon, h) at epoch t_{k−1}, plus the history that the seed's
// algorithms need: the previous sample's increments (one-plus-previous coning and sculling) and the
// navigation state one epoch earlier (linear extrapolation to the mid-point t_{k−1/2}).
#pragma once

#include "strapbench/convert/ne_quaternion.hpp"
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

  // Carried by some kernels only (the others leave them as initial() set them):
  // - C_bn: the DCM kernels integrate the DCM itself, so that the truncation of the matrix exponential and
  //   the loss of orthogonality between re-orthonormalizations are what they are; converting to and from
  //   q_bn every update would re-orthonormalize every update and hide both. They write q_bn from it.
  // - dcm_phase: updates since the last re-orthonormalization (a lane value, so that the period needs no
  // branch).
  // - q_ne: the pole-safe position kernels' position (convert/ne_quaternion.hpp); they write lat, lon from
  // it.
  Mat3<T> C_bn;  ///< body to NED
  T dcm_phase;   ///< [updates]
  Quat<T> q_ne;  ///< q_n^e of a wander-azimuth frame sharing NED's down axis (α = 0 at initial())

  /// A state at rest in its history: see above.
  static NavState initial(const Quat<T>& q_bn, const Vec3<T>& v_n, const T& lat, const T& lon, const T& h) {
    return {q_bn,
            v_n,
            lat,
            lon,
            h,
            Vec3<T>::zero(),
            Vec3<T>::zero(),
            v_n,
            lat,
            h,
            T(1.0),
            dcm_from_quat(q_bn),
            T(0.0),
            quat_ne_from_geodetic(lat, lon)};
  }

  /// The history update at the end of a step, before it writes the state at t_k: the last sample's
  /// increments, the velocity at t_{k−1} (`v_n_now`: the wander kernel's is in its own frame), lat, h and
  /// the update's interval. One place for the shift that every kernel with history does.
  void push_history(const Vec3<T>& dtheta, const Vec3<T>& dvel, const Vec3<T>& v_n_now, const T& dt) {
    dtheta_prev = dtheta;
    dvel_prev = dvel;
    v_n_prev = v_n_now;
    lat_prev = lat;
    h_prev = h;
    dt_prev = dt;
  }

  /// Calls f(T&) on every lane value, in a fixed order (the batch engine's structure-of-arrays layout).
  template <class F>
  void for_each_field(F&& f) {
    f(q_bn.w), f(q_bn.x), f(q_bn.y), f(q_bn.z), f(v_n.x), f(v_n.y), f(v_n.z), f(lat), f(lon), f(h);
    f(dtheta_prev.x), f(dtheta_prev.y), f(dtheta_prev.z), f(dvel_prev.x), f(dvel_prev.y), f(dvel_prev.z);
    f(v_n_prev.x), f(v_n_prev.y), f(v_n_prev.z), f(lat_prev), f(h_prev), f(dt_prev);
    for (auto& row : C_bn.m)
      for (T& c : row)
        f(c);
    f(dcm_phase), f(q_ne.w), f(q_ne.x), f(q_ne.y), f(q_ne.z);
  }
  static constexpr int kFields = 36;
};

}  // namespace strapbench
