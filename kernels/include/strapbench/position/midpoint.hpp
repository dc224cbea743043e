// Position update with mid-point means, in the order h, φ, λ (NOTES.md §6).
#pragma once

#include "strapbench/earth/local_terms.hpp"
#include "strapbench/lane/trig.hpp"
#include "strapbench/nav/state.hpp"

namespace strapbench::position {

template <class T>
struct Geodetic {
  T lat, lon, h;  ///< [rad], [rad], [m]
};

/// h_k = h_{k−1} − v̄_D Δt;  φ_k = φ_{k−1} + v̄_N Δt / (R_M + h̄);  λ_k = λ_{k−1} + v̄_E Δt / ((R_N + h̄) cos φ̄),
/// v̄ the mean of v_{k−1} and v_k, h̄ and φ̄ the means of old and new (hence the order). R_M is taken at the
/// caller's estimate of the mid-point latitude (the seed's extrapolated one), R_N and cos at φ̄.
/// Second order in Δt (trapezoidal). Singular at the poles through 1 / cos φ̄.
template <class T>
inline Geodetic<T> midpoint(const Geodetic<T>& p, const Vec3<T>& v_prev, const Vec3<T>& v_new, const T& dt,
                            const T& R_M_mid) {
  const Vec3<T> v_bar = T(0.5) * (v_prev + v_new);
  const T h = neg_mul_add(v_bar.z, dt, p.h);
  const T h_bar = T(0.5) * (h + p.h);
  const T lat = p.lat + v_bar.x * dt / (R_M_mid + h_bar);
  const T lat_bar = T(0.5) * (lat + p.lat);
  const auto [s, c] = sin_cos(lat_bar);
  // R_N = a / w from the series for 1/w (no square root): one division for (R_N + h̄) cos φ̄.
  const T lon = p.lon + v_bar.y * dt / (mul_add(T(wgs84::kA), wgs84::inv_w_from_sin(s), h_bar) * c);
  return {lat, lon, h};
}

}  // namespace strapbench::position

// ---- Position policies: (lat, lon, h) at t_k from the state at t_{k−1} and v_k. ----

namespace strapbench::position {

/// The seed's mid-point update above, R_M from the velocity algorithm's mid-point Earth terms.
/// At a pole: 1/cos φ̄ is infinite (Inf/NaN longitude) and φ may step past ±90°.
struct Midpoint {
  template <class T>
  static Geodetic<T> update(NavState<T>& s, const Vec3<T>& v_new, const T& dt,
                            const LocalEarth<T>& /*e_prev*/, const LocalEarth<T>& e_mid) {
    return midpoint<T>({s.lat, s.lon, s.h}, s.v_n, v_new, dt, e_mid.radii.R_M);
  }
};

}  // namespace strapbench::position
