// From a motion's pose(t) to what an ideal IMU on it senses, by forward-mode differentiation (jet.hpp) of
// the closed-form pose through the shared WGS84 model (earth/wgs84.hpp) — no finite differences.
//   v^n   = ((R_M + h) φ̇, (R_N + h) cos φ λ̇, −ḣ)                       (NOTES.md §6, inverted)
//   f^b   = C_nb [v̇^n + (2ω_ie^n + ω_en^n) × v^n − g_l^n],  g_l^n = (0, 0, γ)  (NOTES.md §5, solved for f)
//   ω_nb^b = 2 vec(q_bn* ⊗ q̇_bn)                                        (q̇_bn = ½ q_bn ⊗ ω_nb^b)
//   ω_ib^b = ω_nb^b + C_nb (ω_ie^n + ω_en^n)
#pragma once

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/reference/pose.hpp"

namespace strapbench::reference {

/// The exact state and sensor values at one instant, in long double (rounded to double only on output).
struct Kinematics {
  Real t;
  Real lat, lon, h;   ///< [rad], [rad], [m]
  Vec3<Real> v_n;     ///< (v_N, v_E, v_D) [m/s]
  Vec3<Real> a_n;     ///< dv^n/dt [m/s²]
  Quat<Real> q_bn;    ///< body to NED
  Vec3<Real> w_nb_b;  ///< body rate relative to NED [rad/s]
  Vec3<Real> w_ib_b;  ///< gyro reading: body rate relative to inertial space [rad/s]
  Vec3<Real> f_b;     ///< accelerometer reading: specific force [m/s²]
  Vec3<Real> w_in_n;  ///< ω_ie^n + ω_en^n [rad/s]
  Real gravity;       ///< γ [m/s²]
};

/// Earth terms at a point, in Real, from the shared model's templates.
struct EarthAt {
  Vec3<Real> w_ie_n, w_en_n;
  Real gravity;
};
inline EarthAt earth_at(Real lat, Real h, const Vec3<Real>& v_n) {
  const auto [s, c] = sin_cos(lat);
  const auto r = wgs84::radii_from_sin(s);
  return {wgs84::w_ie_n(s, c), wgs84::w_en_n(v_n, s, c, h, r), wgs84::gravity_from_sin(s, h)};
}

template <class M>
Kinematics kinematics(const M& motion, Real t) {
  using J = Jet<Real, 2>;  // position needs its second derivative, attitude its first
  const Pose<J> p = motion.pose(J::variable(t));
  const auto [sl, cl] = sin_cos(p.lat);
  const auto r = wgs84::radii_from_sin(sl);
  // v^n as jets: value and first derivative valid (shift_derivative drops the top coefficient).
  const J v_N = (r.R_M + p.h) * shift_derivative(p.lat);
  const J v_E = (r.R_N + p.h) * cl * shift_derivative(p.lon);
  const J v_D = -shift_derivative(p.h);

  Kinematics k;
  k.t = t;
  k.lat = p.lat.c[0];
  k.lon = p.lon.c[0];
  k.h = p.h.c[0];
  k.v_n = {v_N.c[0], v_E.c[0], v_D.c[0]};
  k.a_n = {v_N.c[1], v_E.c[1], v_D.c[1]};
  k.q_bn = {p.q_bn.w.c[0], p.q_bn.x.c[0], p.q_bn.y.c[0], p.q_bn.z.c[0]};
  const Quat<Real> dq{p.q_bn.w.c[1], p.q_bn.x.c[1], p.q_bn.y.c[1], p.q_bn.z.c[1]};
  k.w_nb_b = Real(2) * (conj(k.q_bn) * dq).vec();

  const EarthAt e = earth_at(k.lat, k.h, k.v_n);
  k.w_in_n = e.w_ie_n + e.w_en_n;
  k.gravity = e.gravity;
  const Quat<Real> q_nb = conj(k.q_bn);
  const Vec3<Real> f_n = k.a_n + cross(Real(2) * e.w_ie_n + e.w_en_n, k.v_n) - Vec3<Real>{0, 0, e.gravity};
  k.f_b = rotate(q_nb, f_n);
  k.w_ib_b = k.w_nb_b + rotate(q_nb, k.w_in_n);
  return k;
}

}  // namespace strapbench::reference
