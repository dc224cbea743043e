// Position carried by the quaternion q_ne = q_n^e of a wander-azimuth frame n (NED's down axis, turned from
// NED by α about it; convert/ne_quaternion.hpp), with no vertical transport rate (Savage, JGCD 21(2), 1998,
// Part 2, position algorithms; Savage, Strapdown Analytics, 2000, ch. 4: the wander-azimuth C_N^E):
//   ρ_ned = (v̄_E/(R_N + h̄), −v̄_N/(R_M + h̄), 0),  ρ_n = C_ned^n ρ_ned,  q_ne(k) = q_ne(k−1) ⊗ q(ρ_n Δt),
// with v̄, h̄ mid-point means and the radii at the velocity algorithm's mid-point latitude; h as the
// mid-point form. Then φ, λ, α from q_ne with atan2 only. Second order in Δt.
// At a pole: nothing here divides by cos φ or uses tan φ; a step across the pole comes out at φ < 90° on the
// far meridian (λ + 180°). Only λ itself is undefined at the pole (reported as 0 there) — and the NED
// velocity and attitude algorithms, whose ω_en,D = −v_E tan φ/(R_N + h), stay singular at the pole whatever
// the position algorithm. lon is kept in (−π, π].
#pragma once

#include "strapbench/convert/ne_quaternion.hpp"
#include "strapbench/position/midpoint.hpp"

namespace strapbench::position {

struct NeQuaternion {
  template <class T>
  static Geodetic<T> update(NavState<T>& s, const Vec3<T>& v_new, const T& dt,
                            const LocalEarth<T>& /*e_prev*/, const LocalEarth<T>& e_mid) {
    const Vec3<T> v_bar = T(0.5) * (s.v_n + v_new);
    const T h = s.h - v_bar.z * dt;
    const T h_bar = T(0.5) * (h + s.h);
    const NePosition<T> p0 = geodetic_from_quat_ne(s.q_ne);
    const T rho_n = v_bar.y / (e_mid.radii.R_N + h_bar), rho_e = -v_bar.x / (e_mid.radii.R_M + h_bar);
    // ρ in the wander frame: v_ned = R_z(α) v_w, so ρ_w = R_z(−α) ρ_ned.
    const Vec3<T> xi{(p0.cos_wa * rho_n + p0.sin_wa * rho_e) * dt,
                     (p0.cos_wa * rho_e - p0.sin_wa * rho_n) * dt, T(0.0)};
    s.q_ne = normalized(s.q_ne * quat_from_rotvec(xi));
    const NePosition<T> p = geodetic_from_quat_ne(s.q_ne);
    return {p.lat, p.lon, h};
  }
};

}  // namespace strapbench::position
