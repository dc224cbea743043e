// N-sample velocity algorithm with the rotation compensation's second-order terms accumulated at the sample
// rate: Savage, JGCD 21(2), 1998, Part 2 (high-rate/low-rate split, second-order terms); N-sample sculling
// coefficients of Ignagni, Navigation 45(2), 1998 (the coning k_i, by duality).
//
// With α(t), υ(t) the gyro and accelerometer integrals from the start of the update and C(t) =
// C_{b(t)}^{b(0)} = exp([ϕ(t)×]), ϕ = α + β + O(3), β(t) = ½∫α × ω dt (the coning part), the specific-force
// increment is
//   Δv_b = ∫ C f dt = υ + ∫ α × f dt + Q + O(3),   Q = ∫ [β × f + ½ α × (α × f)] dt,
//   ∫ α × f dt = ½ α × υ + ½ ∫ (α × f + υ × ω) dt            (rotation + sculling, first order in angle).
// The first-order part is the N-sample form of sculling::MultiSample<N> (classical sculling ρ_N A B
// (ΩT)^{2N}, exact for linear ω, f). The rotation term is rotation::Exact on the update's totals: all orders
// of the constant-rate part, including the ⅙ α × (α × υ) whose absence makes the first-order ½ α × υ lose to
// the seed as N grows (issue 16). The non-constant part of Q, Q − ⅙ α × (α × υ), is accumulated sample by
// sample (A = α, B = β at the sample's start; Δθ_p, Δv_p the sample before):
//   J  = ½ Δθ × Δv + (1/12)(Δθ_p × Δv + Δv_p × Δθ)                        (= ∫ δα × f over the sample)
//   Q += B × Δv + ½ A × (A × Δv) + A × J + ⅙ Δθ × (Δθ × Δv)
//        + (1/48)[Δθ_p × (Δθ × Δv) + Δθ × (Δθ_p × Δv) − 2 Δθ × (Δθ × Δv_p) + (Δθ_p × Δθ) × Δv]
//   B += ½ A × Δθ + (1/12) Δθ_p × Δθ,   A += Δθ.
// Each sample's terms are exact for linear ω, f across the sample and its predecessor to O(h⁵), so the
// second-order error per unit time is O(h⁴) in the sample interval h, whatever N (the update interval
// T = N h enters only at third order in angle). For a constant rate Σ Q = ⅙ α × (α × υ) exactly and the
// correction vanishes, so the form stays exact there (kernels/tests/second_order_sculling_test.cpp).
// Cost over MultiSample<N>: ≈ 11 cross products per sample and the exact rotation term.
#pragma once

#include <cstddef>
#include <span>

#include "strapbench/attitude/coning.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"
#include "strapbench/velocity/rotation_term.hpp"

namespace strapbench::sculling {

/// kRecursive: the first-order sculling ½ ∫ (α × f + υ × ω) dt accumulated per sample, Savage's high-rate
/// form ½ [(α_{l−1} + ⅙ Δθ_{l−1}) × Δv_l + (υ_{l−1} + ⅙ Δv_{l−1}) × Δθ_l] (one-plus-previous within the
/// update); otherwise the N-sample compressed form (Σ k_i Δθ_i) × Δv_N + (Σ k_i Δv_i) × Δθ_N.
template <int N, bool kRecursive = true>
struct SecondOrder {
  static_assert(N >= 2 && N <= 5, "the N-sample form uses the coning coefficients: 2 to 5 samples");
  /// Classical sculling: A B (Ωh)⁴/60 in the sample interval (recursive), or ρ_N A B (ΩT)^{2N} (N-sample).
  static constexpr int kOrder = kRecursive ? 4 : 2 * N;

  template <class T, std::size_t M>
  static Vec3<T> body_dv(const NavState<T>& s, std::span<const Increment<T>, M> in) {
    static_assert(M == std::size_t(N), "the update must carry exactly N samples");
    Vec3<T> alpha = Vec3<T>::zero(), beta = Vec3<T>::zero(), upsilon = Vec3<T>::zero(), q = Vec3<T>::zero();
    Vec3<T> kth = Vec3<T>::zero(), kdv = Vec3<T>::zero();
    Vec3<T> th_p = s.dtheta_prev, dv_p = s.dvel_prev;
    for (int l = 0; l < N; ++l) {
      const Vec3<T>& th = in[l].dtheta;
      const Vec3<T>& dv = in[l].dvel;
      const Vec3<T> th_dv = cross(th, dv);
      const Vec3<T> j = mul_add(T(0.5), th_dv, T(1.0 / 12.0) * (cross(th_p, dv) + cross(dv_p, th)));
      const Vec3<T> th_th_dv = cross(th, th_dv);
      const Vec3<T> th_p_th = cross(th_p, th);
      const Vec3<T> in_sample = cross(th_p, th_dv) + cross(th, cross(th_p, dv)) -
                                T(2.0) * cross(th, cross(th, dv_p)) + cross(th_p_th, dv);
      q += cross(beta, dv) + mul_add(T(0.5), cross(alpha, cross(alpha, dv)), cross(alpha, j)) +
           mul_add(T(1.0 / 6.0), th_th_dv, T(1.0 / 48.0) * in_sample);
      beta += mul_add(T(0.5), cross(alpha, th), T(1.0 / 12.0) * th_p_th);
      if constexpr (kRecursive) {  // 2 × ½ ∫ (α × f + υ × ω) dt over the sample, in kth
        kth +=
            cross(mul_add(T(1.0 / 6.0), th_p, alpha), dv) + cross(mul_add(T(1.0 / 6.0), dv_p, upsilon), th);
      } else if (l < N - 1) {
        kth = mul_add(T(coning::kMultiSample[N][l]), th, kth);
        kdv = mul_add(T(coning::kMultiSample[N][l]), dv, kdv);
      }
      alpha += th;
      upsilon += dv;
      th_p = th;
      dv_p = dv;
    }
    const Increment<T>& last = in[N - 1];
    Vec3<T> scul;
    if constexpr (kRecursive)
      scul = T(0.5) * kth;
    else
      scul = cross(kth, last.dvel) + cross(kdv, last.dtheta);
    const Vec3<T> q_var = mul_add(T(-1.0 / 6.0), cross(alpha, cross(alpha, upsilon)), q);
    return upsilon + rotation::Exact::term(alpha, upsilon) + (scul + q_var);
  }
};

}  // namespace strapbench::sculling
