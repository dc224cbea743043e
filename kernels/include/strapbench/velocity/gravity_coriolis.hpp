// Where the velocity update evaluates its navigation-frame terms — the gravity/Coriolis increment
// [g − (2ω_ie + ω_en) × v] Δt and the ζ of [I − ½ζ×] (NOTES.md §5). Each policy returns v_k and the Earth
// terms at its estimate of the mid-point, which the attitude's ζ (when it asks for the mid-point) and the
// position algorithm reuse, so a kernel evaluates the Earth model once per point it uses.
#pragma once

#include "strapbench/nav/extrapolate.hpp"
#include "strapbench/nav/state.hpp"
#include "strapbench/velocity/navigation_frame.hpp"

namespace strapbench::gravity {

template <class T>
struct VelocityStep {
  Vec3<T> v_n;        ///< v at t_k
  LocalEarth<T> mid;  ///< Earth terms at the policy's mid-point estimate (t_{k−1} for AtPrevious)
};

/// Everything at t_{k−1}: exact inputs, but an O(Δt²) error per update in the terms' variation: first order.
struct AtPrevious {
  template <class T>
  static VelocityStep<T> update(const NavState<T>& s, const Vec3<T>& dvel_n, const T& dt,
                                const LocalEarth<T>& e_prev) {
    const Vec3<T> v = s.v_n + velocity::rotate_to_current_n(dvel_n, e_prev.w_in_n() * dt) +
                      velocity::gravity_coriolis(e_prev, s.v_n, dt);
    return {v, e_prev};
  }
};

/// The seed's: linear extrapolation from t_{k−2}, t_{k−1} to t_{k−1/2} (nav/extrapolate.hpp). Second order.
struct ExtrapolatedMid {
  template <class T>
  static VelocityStep<T> update(const NavState<T>& s, const Vec3<T>& dvel_n, const T& dt,
                                const LocalEarth<T>& /*e_prev*/) {
    const T ratio = half_interval_ratio(dt, s.dt_prev);
    const T lat_mid = extrapolate_mid(s.lat_prev, s.lat, ratio);
    const T h_mid = extrapolate_mid(s.h_prev, s.h, ratio);
    const Vec3<T> v_mid = extrapolate_mid(s.v_n_prev, s.v_n, ratio);
    const LocalEarth<T> e_mid = local_earth(lat_mid, h_mid, v_mid);
    const Vec3<T> zeta_mid = e_mid.w_in_n() * dt;
    const Vec3<T> v = s.v_n + velocity::rotate_to_current_n(dvel_n, zeta_mid) +
                      velocity::gravity_coriolis(e_mid, v_mid, dt);
    return {v, e_mid};
  }
};

/// Predict with everything at t_{k−1} (AtPrevious), take the mid-point as the mean of t_{k−1} and the
/// prediction (latitude and height advanced by the mean velocity), evaluate there and correct. Second order
/// without history, so also right on the first update and across a change of Δt; costs a second Earth-model
/// evaluation (Savage, JGCD 21(2), 1998, Part 2, on mid-point terms; Titterton & Weston, 2nd ed., 2004).
struct TwoPass {
  template <class T>
  static VelocityStep<T> update(const NavState<T>& s, const Vec3<T>& dvel_n, const T& dt,
                                const LocalEarth<T>& e_prev) {
    const Vec3<T> v_pred = AtPrevious::update(s, dvel_n, dt, e_prev).v_n;
    const Vec3<T> v_mid = T(0.5) * (s.v_n + v_pred);
    const T h_mid = s.h - T(0.5) * v_mid.z * dt;
    const T lat_mid = s.lat + T(0.5) * v_mid.x * dt * e_prev.inv_b;
    const LocalEarth<T> e_mid = local_earth(lat_mid, h_mid, v_mid);
    const Vec3<T> v = s.v_n + velocity::rotate_to_current_n(dvel_n, e_mid.w_in_n() * dt) +
                      velocity::gravity_coriolis(e_mid, v_mid, dt);
    return {v, e_mid};
  }
};

}  // namespace strapbench::gravity
