// Kernel `seed-wander`: the seed's algorithms carried over to the wander-azimuth frame w (NED's down axis,
// turned from NED by the wander angle α about it, no vertical transport rate: ρ_z = 0; Savage, Strapdown
// Analytics ch. 4–5, and JGCD 21(2), 1998, Part 2; Titterton & Weston 2004 §3.7). Attitude q_bw, velocity
// v^w, position q_ne (convert/ne_quaternion.hpp, whose α is the wander angle) and h:
//   attitude: one-plus-previous coning, exact q(ϕ), ζ = (ω_ie^w + ρ^w) Δt at the extrapolated mid-point (the
//             seed's t_{k−1} would be first order here: ω_iw^w turns with α whenever v_E ≠ 0; NOTES.md §4's
//             erratum, as seed-zeta-mid);
//   velocity: rotation + one-plus-previous sculling, [I − ½ζ×] and g^w − (2ω_ie^w + ρ^w) × v^w at the
//             extrapolated mid-point;
//   position: h with the mean v_D, q_ne(k) = q_ne(k−1) ⊗ q(ρ̄^w Δt), ρ̄ of the mean velocity at the mid-point.
// Earth terms without tan φ or 1/cos φ:
//   ω_ie^w = ω_e z^w with z^w = C_e^w (0, 0, 1), the ECEF z axis in w (the third row of C_w^e from q_ne);
//   ρ^w = J K_w v^w_h, J(a, b) = (b, −a), K_w = I/(R_N + h) + κ z_h z_hᵀ,
//   κ = (1/(R_M + h) − 1/(R_N + h))/cos²φ = e² R_M / ((1 − e²)(R_M + h)(R_N + h)),
// z_h the horizontal part of z^w (cos φ times the north unit vector). In NED (α = 0, z_h = (cos φ, 0)) this
// is the notes' (v_E/(R_N + h), −v_N/(R_M + h)); R_N − R_M = R_N e² cos²φ/(1 − e² sin²φ) gives κ (derivation:
// kernels/README.md, "Poles"). Gravity (0, 0, γ(sin φ, h)) in w, sin φ = −z^w_z.
// The mid-point: v^w and h extrapolated from t_{k−2}, t_{k−1} as the seed does; z^w by half a step of its
// own kinematics, z_mid = z − ½Δt ρ × z (a vector fixed in e seen from w), second order like the seed's
// extrapolated latitude. Coning and sculling errors fourth order in the sample interval, Earth terms and
// position second order: the seed's orders. Pole-safe: finite at the pole and through it.
//
// The state keeps NavState's NED fields as the NED view every consumer reads. A step converts in with α from
// q_ne (q_ne(w) = q_ne(NED) ⊗ q_z(α), so q_bw = q_z(α)* ⊗ q_bn, v^w = R_z(−α) v_n), runs in w, and converts
// out with the new α, writing q_bn, v_n, lat, lon (from q_ne) and h. At a pole only λ ∓ α is defined; there
// the view takes λ = 0 and the α that q_ne has with λ = 0, so converting out and in again gives q_bw and v^w
// back to rounding. History: dtheta_prev, dvel_prev, dt_prev as the seed; v_n_prev holds v^w at t_{k−2} in
// the axes of w(t_{k−2}); h_prev h at t_{k−2}; lat_prev the latitude at t_{k−2} (written, not used).
// initial() sets q_ne with α = 0, so there v^w = v_n and v_n_prev = v_n are its history.
#pragma once

#include <span>
#include <utility>

#include "strapbench/attitude/coning.hpp"
#include "strapbench/attitude/quaternion_attitude.hpp"
#include "strapbench/attitude/quaternion_update.hpp"
#include "strapbench/convert/ne_quaternion.hpp"
#include "strapbench/earth/wgs84.hpp"
#include "strapbench/kernels/kernel_info.hpp"
#include "strapbench/kernels/validity.hpp"
#include "strapbench/nav/extrapolate.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"
#include "strapbench/velocity/navigation_frame.hpp"
#include "strapbench/velocity/sculling.hpp"
#include "strapbench/velocity/velocity_algorithm.hpp"

namespace strapbench {

namespace wander {

/// Latitude, longitude and wander angle of q_ne, as the NED view reports them. Away from the poles
/// geodetic_from_quat_ne's. Within |w|, |z| < 1e-75 of the north pole (colatitude below ~1e-75 rad) λ is
/// taken as 0 and α = −D with (cos D, sin D) ∝ (−y, x): cos α = (y² − x²)/(x² + y²), sin α = 2xy/(x² + y²);
/// at the south pole (|x|, |y| < 1e-75) α = A with (cos A, sin A) ∝ (w, z). Both with q_ne = q_ne(NED at λ =
/// 0) ⊗ q_z(α).
template <class T>
inline NePosition<T> view_from_quat_ne(const Quat<T>& q) {
  const NePosition<T> g = geodetic_from_quat_ne(q);
  const T n1 = q.w * q.w + q.z * q.z, n2 = q.x * q.x + q.y * q.y;
  const auto north = n1 < T(1e-150), south = n2 < T(1e-150);
  const T ca_n = q.y * q.y - q.x * q.x, sa_n = T(2.0) * q.x * q.y;
  const T ca_s = q.w * q.w - q.z * q.z, sa_s = T(2.0) * q.w * q.z;
  const T inv_n = T(1.0) / select(north, n2, T(1.0)), inv_s = T(1.0) / select(south, n1, T(1.0));
  const T ca = select(north, ca_n * inv_n, select(south, ca_s * inv_s, g.cos_wa));
  const T sa = select(north, sa_n * inv_n, select(south, sa_s * inv_s, g.sin_wa));
  return {g.lat, select(north, T(0.0), select(south, T(0.0), g.lon)), ca, sa};
}

/// q_z(α) = (cos(α/2), 0, 0, sin(α/2)) from (cos α, sin α), up to sign: (1 + cos α, sin α) or, where cos α <
/// 0, (sin α, 1 − cos α), both ∝ (cos(α/2), sin(α/2)) with a norm² of at least 2, normalized.
template <class T>
inline Quat<T> quat_z_from_cos_sin(const T& ca, const T& sa) {
  using std::sqrt;
  const auto neg = ca < T(0.0);
  const T u = select(neg, sa, T(1.0) + ca), v = select(neg, T(1.0) - ca, sa);
  const T inv = T(1.0) / sqrt(mul_add(u, u, v * v));
  return {u * inv, T(0.0), T(0.0), v * inv};
}

/// The Earth terms in w at one point: z^w (ECEF z axis in w), radii, ω_ie^w, ρ^w, γ.
template <class T>
struct Earth {
  Vec3<T> w_ie_w;  ///< Earth rate in w [rad/s]
  Vec3<T> rho_w;   ///< transport rate, ρ_z = 0 [rad/s]
  T gravity;       ///< γ, down-positive [m/s²]
  wgs84::Radii<T> radii;
  Vec3<T> w_iw_w() const { return w_ie_w + rho_w; }
};

/// ρ^w = J K_w v_h (above) with the radii r at height h; z the ECEF z axis in w. One division.
template <class T>
inline Vec3<T> transport_rate(const Vec3<T>& z, const wgs84::Radii<T>& r, const T& h, const Vec3<T>& v_w) {
  const T a = r.R_N + h, b = r.R_M + h;
  const T d = T(1.0) / (a * b);
  const T inv_a = b * d;
  const T kappa = T(wgs84::kE2 / (1.0 - wgs84::kE2)) * r.R_M * d;
  const T zv = kappa * mul_add(z.x, v_w.x, z.y * v_w.y);
  const T ux = mul_add(zv, z.x, v_w.x * inv_a), uy = mul_add(zv, z.y, v_w.y * inv_a);
  return {uy, -ux, T(0.0)};
}

template <class T>
inline Earth<T> earth(const Vec3<T>& z, const T& h, const Vec3<T>& v_w) {
  const T sin_lat = -z.z;
  const wgs84::Radii<T> r = wgs84::radii_from_inv_w(wgs84::inv_w_from_sin(sin_lat));
  return {T(wgs84::kOmegaE) * z, transport_rate(z, r, h, v_w), wgs84::gravity_from_sin(sin_lat, h), r};
}

/// z^w = C_e^w (0, 0, 1): the third row of C_w^e = dcm_from_quat(q_ne).
template <class T>
inline Vec3<T> ecef_z_in_w(const Quat<T>& q) {
  return {T(2.0) * mul_sub(q.x, q.z, q.w * q.y), T(2.0) * mul_add(q.y, q.z, q.w * q.x),
          mul_sub(q.w, q.w, q.x * q.x) + mul_sub(q.z, q.z, q.y * q.y)};
}

}  // namespace wander

struct SeedWander {
  static constexpr int kSamples = 1;  ///< raw IMU samples consumed per navigation update
  /// Its body algorithms as policies, for the catalogue's order check and the validation tables' body-only
  /// errors (validate/algorithm_errors.hpp): seed-zeta-mid's. The navigation-frame parts run in w (step).
  using attitude_type = attitude::Quaternion<coning::OnePlusPrevious, rotvec::Exact, Epoch::midpoint>;
  using velocity_type = velocity::Algorithm<sculling::OnePlusPrevious<>, gravity::ExtrapolatedMid>;
  static constexpr KernelInfo kInfo{
      .name = "seed-wander",
      .description = "seed in the wander-azimuth frame (q_bw, v_w, q_ne, no tan or 1/cos phi): pole-safe",
      .source =
          "Savage, Strapdown Analytics ch. 4-5 and JGCD 21(2), 1998; Titterton & Weston 2004 3.7; NOTES.md "
          "4-6",
      .coning_order = 4,
      .sculling_order = 4,
      .samples = kSamples,
      .max_phi = validity::kRotationHalf,
      .pole_distance_m = 0.0};  // pole-safe

  template <class T>
  static void step(NavState<T>& s, std::span<const Increment<T>, kSamples> in) {
    const Increment<T>& m = in[0];
    const T dt = m.dt;

    // In: the NED view into w with the α of q_ne at t_{k−1}.
    const NePosition<T> p0 = wander::view_from_quat_ne(s.q_ne);
    const Quat<T> q_wn0 = wander::quat_z_from_cos_sin(p0.cos_wa, p0.sin_wa);  // q_w^n = q_z(α)
    const Quat<T> q_bw = conj(q_wn0) * s.q_bn;
    const Vec3<T> v_w{mul_add(p0.cos_wa, s.v_n.x, p0.sin_wa * s.v_n.y),
                      mul_sub(p0.cos_wa, s.v_n.y, p0.sin_wa * s.v_n.x), s.v_n.z};

    // Earth terms at the extrapolated t_{k−1/2}; ρ at t_{k−1} only to carry z^w there.
    const Vec3<T> z0 = wander::ecef_z_in_w(s.q_ne);
    const Vec3<T> rho_prev =
        wander::transport_rate(z0, wgs84::radii_from_inv_w(wgs84::inv_w_from_sin(-z0.z)), s.h, v_w);
    const T ratio = half_interval_ratio(dt, s.dt_prev);
    const T h_mid = extrapolate_mid(s.h_prev, s.h, ratio);
    const Vec3<T> v_mid = extrapolate_mid(s.v_n_prev, v_w, ratio);
    const Vec3<T> z_mid = mul_add(T(-0.5) * dt, cross(rho_prev, z0), z0);
    const wander::Earth<T> e_mid = wander::earth(z_mid, h_mid, v_mid);

    // Velocity first: it needs C_bw at t_{k−1}.
    const Vec3<T> dvel_b = sculling::one_plus_previous(s.dtheta_prev, s.dvel_prev, m.dtheta, m.dvel);
    const Vec3<T> zeta_mid = e_mid.w_iw_w() * dt;
    const Vec3<T> dvel_f = velocity::rotate_to_current_n(rotate(q_bw, dvel_b), zeta_mid);
    const Vec3<T> cor = cross(mul_add(T(2.0), e_mid.w_ie_w, e_mid.rho_w), v_mid);
    const Vec3<T> v_new = v_w + dvel_f + Vec3<T>{-cor.x, -cor.y, e_mid.gravity - cor.z} * dt;

    const Vec3<T> phi = coning::one_plus_previous(s.dtheta_prev, m.dtheta);
    const Quat<T> q_bw_new = attitude::quaternion_exact(q_bw, phi, zeta_mid);

    // Position: h, then q_ne with ρ of the mean velocity at the mid-point (radii at z_mid, h̄).
    const Vec3<T> v_bar = T(0.5) * (v_w + v_new);
    const T h_new = neg_mul_add(v_bar.z, dt, s.h);
    const T h_bar = T(0.5) * (h_new + s.h);
    const Vec3<T> xi = wander::transport_rate(z_mid, e_mid.radii, h_bar, v_bar) * dt;
    const Quat<T> q_ne_new = renormalized(s.q_ne * quat_from_small_rotvec_series(xi));

    // Out: the NED view with the α of q_ne at t_k.
    const NePosition<T> p1 = wander::view_from_quat_ne(q_ne_new);
    const Quat<T> q_wn1 = wander::quat_z_from_cos_sin(p1.cos_wa, p1.sin_wa);

    s.push_history(m.dtheta, m.dvel, v_w, dt);
    s.q_ne = q_ne_new;
    s.q_bn = q_wn1 * q_bw_new;
    s.v_n = {mul_sub(p1.cos_wa, v_new.x, p1.sin_wa * v_new.y),
             mul_add(p1.sin_wa, v_new.x, p1.cos_wa * v_new.y), v_new.z};
    s.lat = p1.lat;
    s.lon = p1.lon;
    s.h = h_new;
  }
};

}  // namespace strapbench
