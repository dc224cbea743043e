// From a motion's pose(t) to what an ideal IMU on it senses, by forward-mode differentiation (jet.hpp) of
// the closed-form pose through the shared WGS84 model (earth/wgs84.hpp) — no finite differences.
//   v^n   = ((R_M + h) φ̇, (R_N + h) cos φ λ̇, −ḣ)                       (NOTES.md §6, inverted)
//   f^b   = C_nb [v̇^n + (2ω_ie^n + ω_en^n) × v^n − g_l^n],  g_l^n = (0, 0, γ)  (NOTES.md §5, solved for f)
//   ω_nb^b = 2 vec(q_bn* ⊗ q̇_bn)                                        (q̇_bn = ½ q_bn ⊗ ω_nb^b)
//   ω_ib^b = ω_nb^b + C_nb (ω_ie^n + ω_en^n)
// A motion whose pose is an EcefPose (crossing or on a pole) is derived in ECEF instead, with no (φ, λ):
//   v^e = ṙ_e,  f^b = C_eb (r̈_e + 2 ω_ie^e × ṙ_e − g^e),  g^e = C_n^e (0, 0, γ(φ, h))   (Groves 2nd ed. §5.3)
//   ω_ib^b = 2 vec(q_be* ⊗ q̇_be) + C_eb ω_ie^e
// and the NED fields follow from (φ, λ, h) of r_e (frames.hpp; λ = 0 on the axis, README.md "Pole
// convention").
#pragma once

#include <type_traits>
#include <utility>

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/reference/frames.hpp"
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
  // Pole-safe state, for every motion (NED motions: from lat, lon, h, v_n, q_bn).
  Vec3<Real> r_e;   ///< position, ECEF [m]
  Vec3<Real> v_e;   ///< velocity relative to the Earth, ECEF axes [m/s]
  Quat<Real> q_be;  ///< body to ECEF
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

/// The NED derivation (header comment), for a motion whose pose is a Pose.
template <class M>
Kinematics kinematics_ned(const M& motion, Real t) {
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
  const Quat<Real> q_ne_t = q_ne(k.lat, k.lon);
  k.r_e = ecef_from_geodetic_real(k.lat, k.lon, k.h);
  k.v_e = rotate(q_ne_t, k.v_n);
  k.q_be = q_ne_t * k.q_bn;
  return k;
}

/// The ECEF derivation (header comment). The NED fields: v^n = C_e^n v^e, q_bn = q_ne* ⊗ q_be, and the
/// transport rate of the NED frame along the path, ω_en^n = (λ̇ cos φ, −φ̇, −λ̇ sin φ) with
/// λ̇ = (x ẏ − y ẋ)/p² (p² = x² + y²) and φ̇ = v_N/(R_M + h); then dv^n/dt = C_e^n r̈_e − ω_en^n × v^n and
/// ω_nb^b = ω_eb^b − C_nb ω_en^n, so that the NED identities of kinematics() hold to rounding. On the axis
/// (p = 0) λ̇ is undefined: there ω_en^n = (v_E/(R_N + h), −v_N/(R_M + h), 0), the limits of its
/// horizontal part, and the vertical part 0 (README.md "Pole convention"). f^b and ω_ib^b never use it.
template <class M>
Kinematics kinematics_ecef(const M& motion, Real t) {
  using J = Jet<Real, 2>;
  const EcefPose<J> p = motion.pose(J::variable(t));
  Kinematics k;
  k.t = t;
  k.r_e = {p.r_e.x.c[0], p.r_e.y.c[0], p.r_e.z.c[0]};
  k.v_e = {p.r_e.x.c[1], p.r_e.y.c[1], p.r_e.z.c[1]};
  const Vec3<Real> a_e{p.r_e.x.derivative(2), p.r_e.y.derivative(2), p.r_e.z.derivative(2)};
  k.q_be = {p.q_be.w.c[0], p.q_be.x.c[0], p.q_be.y.c[0], p.q_be.z.c[0]};
  const Quat<Real> dq{p.q_be.w.c[1], p.q_be.x.c[1], p.q_be.y.c[1], p.q_be.z.c[1]};
  const Quat<Real> q_eb = conj(k.q_be);
  const Vec3<Real> w_eb_b = Real(2) * (q_eb * dq).vec();

  const Geodetic g = geodetic_from_ecef_real(k.r_e);
  k.lat = g.lat;
  k.lon = g.lon;
  k.h = g.h;
  const auto [sl, cl] = sin_cos(k.lat);
  const auto r = wgs84::radii_from_sin(sl);
  k.gravity = wgs84::gravity_from_sin(sl, k.h);
  const Quat<Real> q_ne_t = q_ne(k.lat, k.lon), q_en = conj(q_ne_t);
  const Vec3<Real> w_ie_e{0, 0, Real(wgs84::kOmegaE)};
  const Vec3<Real> g_e = rotate(q_ne_t, Vec3<Real>{0, 0, k.gravity});
  const Vec3<Real> f_e = a_e + Real(2) * cross(w_ie_e, k.v_e) - g_e;
  k.f_b = rotate(q_eb, f_e);
  k.w_ib_b = w_eb_b + rotate(q_eb, w_ie_e);

  k.q_bn = q_en * k.q_be;
  k.v_n = rotate(q_en, k.v_e);
  const Real p2 = k.r_e.x * k.r_e.x + k.r_e.y * k.r_e.y;
  const Real lon_rate = p2 == 0 ? Real(0) : (k.r_e.x * k.v_e.y - k.r_e.y * k.v_e.x) / p2;
  const Vec3<Real> w_en_n{p2 == 0 ? k.v_n.y / (r.R_N + k.h) : lon_rate * cl, -k.v_n.x / (r.R_M + k.h),
                          -lon_rate * sl};
  k.w_in_n = wgs84::w_ie_n(sl, cl) + w_en_n;
  k.a_n = rotate(q_en, a_e) - cross(w_en_n, k.v_n);
  k.w_nb_b = w_eb_b - rotate(conj(k.q_bn), w_en_n);
  return k;
}

/// Whether a motion's pose is an EcefPose (derived in ECEF) rather than a Pose (in NED).
template <class M>
inline constexpr bool kHasEcefPose =
    std::is_same_v<decltype(std::declval<const M&>().pose(std::declval<Jet<Real, 2>>())),
                   EcefPose<Jet<Real, 2>>>;

/// Exact state and sensor values of any motion at time t, by the derivation its pose's form calls for.
template <class M>
Kinematics kinematics(const M& motion, Real t) {
  if constexpr (kHasEcefPose<M>)
    return kinematics_ecef(motion, t);
  else
    return kinematics_ned(motion, t);
}

}  // namespace strapbench::reference
