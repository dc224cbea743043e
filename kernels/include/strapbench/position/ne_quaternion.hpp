// Position carried by the quaternion q_ne = q_n^e of a wander-azimuth frame w (NED's down axis, turned from
// NED by α about it; convert/ne_quaternion.hpp), with no vertical transport rate (the wander-azimuth position
// update of Savage, JGCD 21(2), 1998, Part 2, in quaternion form):
//   v_w = R_z(−α) v_ned,  ρ_w = R_z(−α) K R_z(α) v̄_w,  K v = (v_E/(R_N + h̄), −v_N/(R_M + h̄), 0),
//   q_ne(k) = q_ne(k−1) ⊗ q(ρ_w Δt),
// v̄_w the mean of v_{k−1} and v_k, each turned into w with its own epoch's α (α_k from a rectangular
// predictor), the radii at the velocity algorithm's mid-point latitude; h as the mid-point form. Then φ, λ
// from q_ne by atan2 only. Second order in Δt.
// At a pole: nothing divides by cos φ or uses tan φ, and the velocity is averaged in the frame that does not
// spin, so a step that passes the pole at any distance (even through it) lands on the far meridian at the
// right latitude. Only λ itself is undefined at the pole (reported as 0 there). The NED velocity and
// attitude algorithms, with ω_en,D = −v_E tan φ/(R_N + h), stay singular at the pole whatever the position
// algorithm. lon is kept in (−π, π].
#pragma once

#include <utility>

#include "strapbench/convert/ne_quaternion.hpp"
#include "strapbench/position/midpoint.hpp"

namespace strapbench::position {

struct NeQuaternion {
  template <class T>
  static Geodetic<T> update(NavState<T>& s, const Vec3<T>& v_new, const T& dt, const LocalEarth<T>& e_prev,
                            const LocalEarth<T>& e_mid) {
    const T h = s.h - T(0.5) * (s.v_n.z + v_new.z) * dt;
    const T h_bar = T(0.5) * (h + s.h);
    // Plain variables, not a structured binding: the lambda captures them (clang < 16 cannot).
    const std::pair<T, T> wa0 = wander_angle_from_quat_ne(s.q_ne);
    const T ca0 = wa0.first, sa0 = wa0.second;
    // ρ_w of a w-frame velocity (vx, vy) with the transport-rate matrix K in NED and radii R_N, R_M.
    auto rho = [&](const T& vx, const T& vy, const T& R_N, const T& R_M, const T& hh) {
      const T vn = ca0 * vx - sa0 * vy, ve = sa0 * vx + ca0 * vy;  // R_z(α) v_w
      const T a = R_N + hh, b = R_M + hh, d = T(1.0) / (a * b);    // one division for both quotients
      const T rn = ve * (d * b), re = -vn * (d * a);
      return Vec3<T>{ca0 * rn + sa0 * re, ca0 * re - sa0 * rn, T(0.0)};  // R_z(−α) ρ_ned
    };
    const T vx0 = ca0 * s.v_n.x + sa0 * s.v_n.y, vy0 = ca0 * s.v_n.y - sa0 * s.v_n.x;
    const Quat<T> q_pred =
        s.q_ne * quat_from_rotvec(rho(vx0, vy0, e_prev.radii.R_N, e_prev.radii.R_M, s.h) * dt);
    const auto [ca1, sa1] = wander_angle_from_quat_ne(q_pred);
    const T vx1 = ca1 * v_new.x + sa1 * v_new.y, vy1 = ca1 * v_new.y - sa1 * v_new.x;
    const Vec3<T> xi =
        rho(T(0.5) * (vx0 + vx1), T(0.5) * (vy0 + vy1), e_mid.radii.R_N, e_mid.radii.R_M, h_bar) * dt;
    s.q_ne = renormalized(s.q_ne * quat_from_rotvec(xi));
    const NePosition<T> p = geodetic_from_quat_ne(s.q_ne);
    return {p.lat, p.lon, h};
  }
};

}  // namespace strapbench::position
