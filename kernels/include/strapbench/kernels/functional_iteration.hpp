// The functional-iteration kernel (iNavFIter class): Y. Wu, "iNavFIter: Next-generation inertial navigation
// computation based on functional iteration", IEEE Trans. Signal Processing 67(15), 2019, and its
// velocity/position iteration (Y. Wu, US patent 11,959,748, "functional iterative integration-based
// method ... for inertial navigation solution", filed 2018), written from the method's equations in nodal
// (collocation) form. One update spans M samples, T = Σ dt, τ = (t − t_{k−1})/T ∈ [0, 1]:
//   1. fit: ω(τ)T and f(τ)T are Chebyshev series of degree M − 1 that reproduce the M gyro and accelerometer
//      increments exactly, held by their values at K Chebyshev–Lobatto nodes (iteration/chebyshev.hpp);
//   2. attitude: Picard iteration of q(τ) = q_{b(τ)}^{b(0)} = 1 + ∫_0^τ ½ q ⊗ ω, each pass integrating the
//      degree-(K − 1) interpolant of the integrand exactly (the truncated Chebyshev iteration), a fixed
//      kAttitudeIterations passes from q = 1;
//   3. velocity and position: Picard iteration of
//        v(τ) = v_0 + ∫_0^τ [C_{n(0)}^{n(s)} C_bn(0) q(s) f(s) + (g − (2ω_ie + ω_en) × v) T] ds,
//        (φ, λ, h)(τ) = (φ, λ, h)_0 + ∫_0^τ (v_N/(R_M + h), v_E/((R_N + h) cos φ), −v_D) T ds,
//      with C_{n(0)}^{n(τ)} = I − [ζ×] + ½[ζ×]², ζ(τ) = ∫_0^τ ω_in T, the Earth terms (ω_ie, ω_en, γ,
//      1/(R_M + h), 1/((R_N + h) cos φ)) evaluated at τ = 0, ½, 1 of the current iterate and interpolated
//      quadratically to the nodes, a fixed kNavIterations passes;
//   4. q_bn(k) = q(−ζ(1)) ⊗ q_bn(k−1) ⊗ q(1), normalized; v, φ, λ, h their node values at τ = 1.
// Errors: the fit (zero for rates and forces that are polynomials of degree < M; classical coning and
// sculling drift ∝ h^{M+2} for even M, attitude/chebyshev_picard.hpp), the
// collocation (a degree-(K − 1) solution: position and velocity integrals of order K), the Earth terms'
// quadratic interpolation (third order in T, with coefficients of ω_e, a/R and the gravity gradient:
// < 1e-16 relative per update at aircraft speeds) and the fixed iteration counts (Picard's remainder
// (|ϕ|/2)^n/n! for the attitude; the navigation terms contract by ≈ 1e-5 per pass). Fixed counts and no
// branch: every lane does the same work. No transcendental function besides the Earth terms' sin_cos
// (lane/trig.hpp) at two points per navigation pass and the ζ quaternion's series. Position as the
// mid-point forms: singular at the poles through 1/cos φ.
#pragma once

#include <array>
#include <span>

#include "strapbench/attitude/chebyshev_picard.hpp"
#include "strapbench/earth/local_terms.hpp"
#include "strapbench/iteration/chebyshev.hpp"
#include "strapbench/kernels/kernel_info.hpp"
#include "strapbench/kernels/validity.hpp"
#include "strapbench/lane/quat.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"

namespace strapbench {

template <int M, int K, int kAttitudeIterations, int kNavIterations>
struct FunctionalIteration {
  static constexpr int kSamples = M;
  static constexpr int kNodes = K;
  static constexpr int kAttitudeIter = kAttitudeIterations;
  static constexpr int kNavIter = kNavIterations;
  static constexpr int kConingOrder = attitude::ChebyshevPicard<M, K, kAttitudeIterations>::kConingOrder;
  static constexpr int kScullingOrder = sculling::ChebyshevPicard<M, K, kAttitudeIterations>::kOrder;
  /// The body-frame halves alone, for validation's per-update errors (validate/algorithm_errors.hpp): the
  /// step below does not call them, it shares their functions.
  using attitude_type = attitude::ChebyshevPicard<M, K, kAttitudeIterations>;
  struct velocity_type {
    using sculling_type = sculling::ChebyshevPicard<M, K, kAttitudeIterations>;
    static constexpr int kScullingOrder = sculling_type::kOrder;
  };

  /// The Earth terms the navigation integrals need at one point.
  template <class T>
  struct EarthPoint {
    Vec3<T> w_ie_n, w_en_n;
    T gravity, k_lat, k_lon;  ///< γ [m/s²]; 1/(R_M + h), 1/((R_N + h) cos φ) [1/m]
  };
  template <class T>
  static EarthPoint<T> earth_point(const T& lat, const T& h, const Vec3<T>& v_n) {
    const LocalEarth<T> e = local_earth(lat, h, v_n);
    return {e.w_ie_n, e.w_en_n, e.gravity, e.inv_b, e.inv_ac};
  }

  template <class T>
  static void step(NavState<T>& s, std::span<const Increment<T>, kSamples> in) {
    constexpr auto& tb = chebyshev::kTables<M, K>;
    constexpr int kMid = (K - 1) / 2;
    T dt = in[0].dt;
    for (int i = 1; i < M; ++i)
      dt += in[i].dt;

    // 1. Rates at the nodes (per unit τ), 2. the body attitude over the update.
    const std::array<Vec3<T>, K> w = picard::nodal_fit<M, K, T>([&](int i) { return in[i].dtheta; });
    const std::array<Vec3<T>, K> f = picard::nodal_fit<M, K, T>([&](int i) { return in[i].dvel; });
    const std::array<Quat<T>, K> q_b = picard::body_attitude<M, K, kAttitudeIterations>(w);

    // 3. Specific force in n(0) at the nodes: C_bn(0) C_{b(τ)}^{b(0)} f(τ).
    std::array<Vec3<T>, K> u;
    for (int m = 0; m < K; ++m)
      u[m] = rotate(s.q_bn * q_b[m], f[m]);

    // 4. Velocity and position, with the Earth terms at τ = 0, ½, 1 of the iterate.
    std::array<Vec3<T>, K> v, dv, rate_in;
    std::array<T, K> lat, lon, h, r_lat, r_lon, r_h;
    v.fill(s.v_n);
    lat.fill(s.lat);
    lon.fill(s.lon);
    h.fill(s.h);
    const EarthPoint<T> e0 = earth_point(s.lat, s.h, s.v_n);
    std::array<Vec3<T>, K> zeta;
    for (int it = 0; it < kNavIterations; ++it) {
      const EarthPoint<T> e1 = it == 0 ? e0 : earth_point(lat[kMid], h[kMid], v[kMid]);
      const EarthPoint<T> e2 = it == 0 ? e0 : earth_point(lat[K - 1], h[K - 1], v[K - 1]);
      std::array<EarthPoint<T>, K> e;
      for (int m = 0; m < K; ++m) {
        const T a(tb.mid_weight[m][0]), b(tb.mid_weight[m][1]), c(tb.mid_weight[m][2]);
        auto mix = [&](const auto& x0, const auto& x1, const auto& x2) {
          return mul_add(a, x0, mul_add(b, x1, c * x2));
        };
        e[m] = {mix(e0.w_ie_n, e1.w_ie_n, e2.w_ie_n), mix(e0.w_en_n, e1.w_en_n, e2.w_en_n),
                mix(e0.gravity, e1.gravity, e2.gravity), mix(e0.k_lat, e1.k_lat, e2.k_lat),
                mix(e0.k_lon, e1.k_lon, e2.k_lon)};
        rate_in[m] = (e[m].w_ie_n + e[m].w_en_n) * dt;
      }
      zeta[0] = Vec3<T>::zero();
      for (int m = 1; m < K; ++m)
        zeta[m] = picard::integrate_row<M, K, T>(m, [&](int j) { return rate_in[j]; });
      for (int m = 0; m < K; ++m) {
        // C_{n(0)}^{n(τ)} u = u − ζ × u + ½ ζ × (ζ × u)
        const Vec3<T> zu = cross(zeta[m], u[m]);
        const Vec3<T> a_n = mul_add(T(0.5), cross(zeta[m], zu), u[m] - zu);
        const Vec3<T> cor = cross(mul_add(T(2.0), e[m].w_ie_n, e[m].w_en_n), v[m]);
        dv[m] = a_n + Vec3<T>{-cor.x, -cor.y, e[m].gravity - cor.z} * dt;
      }
      for (int m = 1; m < K; ++m)
        v[m] = s.v_n + picard::integrate_row<M, K, T>(m, [&](int j) { return dv[j]; });
      for (int m = 0; m < K; ++m) {
        r_lat[m] = v[m].x * e[m].k_lat * dt;
        r_lon[m] = v[m].y * e[m].k_lon * dt;
        r_h[m] = -v[m].z * dt;
      }
      for (int m = 1; m < K; ++m) {
        T a_lat = T(tb.integ[m][0]) * r_lat[0], a_lon = T(tb.integ[m][0]) * r_lon[0],
          a_h = T(tb.integ[m][0]) * r_h[0];
        for (int j = 1; j < K; ++j) {
          const T c(tb.integ[m][j]);
          a_lat = mul_add(c, r_lat[j], a_lat);
          a_lon = mul_add(c, r_lon[j], a_lon);
          a_h = mul_add(c, r_h[j], a_h);
        }
        lat[m] = s.lat + a_lat;
        lon[m] = s.lon + a_lon;
        h[m] = s.h + a_h;
      }
    }

    // 5. The state at t_k, then the history for the next update.
    const Quat<T> q_n = quat_from_small_rotvec_series(-zeta[K - 1]);  // q_{n(k−1)}^{n(k)}, |ζ| ≪ 1 rad
    s.q_bn = renormalized(q_n * (s.q_bn * q_b[K - 1]));
    s.push_history(in[M - 1].dtheta, in[M - 1].dvel, s.v_n, dt);
    s.v_n = v[K - 1];
    s.lat = lat[K - 1];
    s.lon = lon[K - 1];
    s.h = h[K - 1];
  }
};

/// Window M = 8 samples (fit degree 7), K = 13 nodes, 14 attitude and 3 navigation passes.
struct FIter8 : FunctionalIteration<8, 13, 14, 3> {
  static constexpr KernelInfo kInfo{
      .name = "fiter8",
      .description =
          "functional iteration: Chebyshev fit over 8 samples, Picard attitude, velocity and position",
      .source = "Wu, IEEE Trans. SP 67(15), 2019 (iNavFIter); Bai & Junkins 2012 (nodal Chebyshev-Picard)",
      .coning_order = kConingOrder,
      .sculling_order = kScullingOrder,
      .samples = kSamples,
      .max_phi = validity::kPicard14};
};

/// Window M = 10 samples (fit degree 9), K = 15 nodes, 16 attitude and 3 navigation passes: the window that
/// meets both of issue 16's targets at 100 Hz (kernels/README.md).
struct FIter10 : FunctionalIteration<10, 15, 16, 3> {
  static constexpr KernelInfo kInfo{
      .name = "fiter10",
      .description =
          "functional iteration: Chebyshev fit over 10 samples, Picard attitude, velocity and position",
      .source = "Wu, IEEE Trans. SP 67(15), 2019 (iNavFIter); Bai & Junkins 2012 (nodal Chebyshev-Picard)",
      .coning_order = kConingOrder,
      .sculling_order = kScullingOrder,
      .samples = kSamples,
      .max_phi = validity::kPicard16};
};

/// Window M = 16 samples (fit degree 15), K = 21 nodes, 18 attitude and 3 navigation passes.
struct FIter16 : FunctionalIteration<16, 21, 18, 3> {
  static constexpr KernelInfo kInfo{
      .name = "fiter16",
      .description =
          "functional iteration: Chebyshev fit over 16 samples, Picard attitude, velocity and position",
      .source = "Wu, IEEE Trans. SP 67(15), 2019 (iNavFIter); Bai & Junkins 2012 (nodal Chebyshev-Picard)",
      .coning_order = kConingOrder,
      .sculling_order = kScullingOrder,
      .samples = kSamples,
      .max_phi = validity::kPicard18};
};

}  // namespace strapbench
