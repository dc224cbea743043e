// Rectangular (forward Euler) position update: every rate at t_{k−1},
//   h_k = h − v_D Δt,  φ_k = φ + v_N Δt/(R_M + h),  λ_k = λ + v_E Δt/((R_N + h) cos φ),
// all at t_{k−1}. First order in Δt (error ½ r̈ Δt² per update). At a pole 1/cos φ is infinite.
#pragma once

#include "strapbench/position/midpoint.hpp"

namespace strapbench::position {

struct Rectangular {
  template <class T>
  static Geodetic<T> update(NavState<T>& s, const Vec3<T>& /*v_new*/, const T& dt,
                            const LocalEarth<T>& e_prev, const LocalEarth<T>& /*e_mid*/) {
    const Vec3<T>& v = s.v_n;
    return {s.lat + v.x * dt * e_prev.inv_b, s.lon + v.y * dt * e_prev.inv_ac, s.h - v.z * dt};
  }
};

}  // namespace strapbench::position
