// Trapezoidal position update: the mean of the rates (not of the velocities, as the mid-point form) at both
// ends, the end's latitude from an Euler predictor (Heun):
//   h_k = h − ½(v_D + v_D,k) Δt
//   φ_k = φ + ½[v_N/(R_M(φ) + h) + v_N,k/(R_M(φ*) + h_k)] Δt,  φ* = φ + v_N Δt/(R_M(φ) + h)
//   λ_k = λ + ½[v_E/((R_N(φ) + h) cos φ) + v_E,k/((R_N(φ_k) + h_k) cos φ_k)] Δt.
// Second order in Δt; two sines and two divisions more than rectangular. At a pole 1/cos φ is infinite.
#pragma once

#include "strapbench/lane/trig.hpp"
#include "strapbench/position/midpoint.hpp"

namespace strapbench::position {

struct Trapezoidal {
  template <class T>
  static Geodetic<T> update(NavState<T>& s, const Vec3<T>& v_new, const T& dt, const LocalEarth<T>& e_prev,
                            const LocalEarth<T>& /*e_mid*/) {
    const Vec3<T>& v = s.v_n;
    const T h = s.h - T(0.5) * (v.z + v_new.z) * dt;
    const T rate_lat0 = v.x * e_prev.inv_b;
    const T lat_pred = s.lat + rate_lat0 * dt;
    // The kernels' own sin_cos, not libm's sin: scalar and batch lanes then compute the same bits (its cos
    // is dead code and compiled away).
    const T R_M1 = wgs84::radii_from_inv_w(wgs84::inv_w_from_sin(sin_cos(lat_pred).first)).R_M;
    const T lat = s.lat + T(0.5) * (rate_lat0 + v_new.x / (R_M1 + h)) * dt;
    const auto [sl, cl] = sin_cos(lat);
    const T R_N1 = T(wgs84::kA) * wgs84::inv_w_from_sin(sl);
    const T lon = s.lon + T(0.5) * (v.y * e_prev.inv_ac + v_new.y / ((R_N1 + h) * cl)) * dt;
    return {lat, lon, h};
  }
};

}  // namespace strapbench::position
