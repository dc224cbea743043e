// The body-frame half of the functional-iteration kernel (kernels/functional_iteration.hpp), also as the
// attitude and sculling policies that validation measures on their own (validate/algorithm_errors.hpp):
//   - the Chebyshev fit of the M increments over the update, held by its values at the K nodes
//     (iteration/chebyshev.hpp; Wu, IEEE Trans. SP 67(15), 2019, iNavFIter);
//   - Picard iteration of q(τ) = q_{b(τ)}^{b(0)} = 1 + ∫_0^τ ½ q ⊗ ω, I passes from q = 1, each integrating
//     the degree-(K − 1) interpolant of the integrand exactly;
//   - Δv_b = ∫_0^1 q(τ) f(τ) q*(τ) dτ by the same quadrature (rotation and sculling together).
// Exact (to rounding, the Picard remainder (|ϕ|/2)^I/I! and the collocation's truncation of q(τ) at degree
// K − 1) for rates and forces that are polynomials of degree < M. Classical coning and sculling drift
// ∝ h^{M+2} for even M, measured (functional_iteration_test.cpp: 5.98 for M = 4, 9.9 for M = 8; 7.9 for
// M = 6): the exact-fit polynomial's, which taylor_attitude.hpp's 2N − 2 matches at N = 4 only. No
// transcendental function.
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "strapbench/attitude/taylor_attitude.hpp"
#include "strapbench/iteration/chebyshev.hpp"
#include "strapbench/lane/quat.hpp"
#include "strapbench/nav/epoch.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"

namespace strapbench::picard {

/// The fitted rate at the K nodes, per unit τ (increment units over the whole update), from the M
/// increments `get(i)`. Applied to the deviations from the mean increment: a constant rate gives
/// Σ_i Δ_i at every node whatever the rounding of E (Σ_i E_mi = M).
template <int M, int K, class T, class Get>
inline std::array<Vec3<T>, K> nodal_fit(Get&& get) {
  constexpr auto& tb = chebyshev::kTables<M, K>;
  Vec3<T> sum = get(0);
  for (int i = 1; i < M; ++i)
    sum += get(i);
  const Vec3<T> mean = T(1.0 / M) * sum;
  std::array<Vec3<T>, M> d;
  for (int i = 0; i < M; ++i)
    d[i] = get(i) - mean;
  std::array<Vec3<T>, K> out;
  for (int m = 0; m < K; ++m) {
    Vec3<T> acc = sum;
    for (int i = 0; i < M; ++i)
      acc = mul_add(T(tb.fit[m][i]), d[i], acc);
    out[m] = acc;
  }
  return out;
}

/// Σ_j S_mj x_j: ∫_0^{τ_m} of the interpolant of the node values x_j = get(j).
template <int M, int K, class T, class Get>
inline Vec3<T> integrate_row(int m, Get&& get) {
  constexpr auto& tb = chebyshev::kTables<M, K>;
  Vec3<T> acc = T(tb.integ[m][0]) * get(0);
  for (int j = 1; j < K; ++j)
    acc = mul_add(T(tb.integ[m][j]), get(j), acc);
  return acc;
}

/// q_{b(τ_m)}^{b(0)} at every node by I Picard passes from q = 1, from the body rate at the nodes.
template <int M, int K, int I, class T>
inline std::array<Quat<T>, K> body_attitude(const std::array<Vec3<T>, K>& w) {
  constexpr auto& tb = chebyshev::kTables<M, K>;
  std::array<Quat<T>, K> q;
  q.fill(Quat<T>::identity());
  std::array<Quat<T>, K> g;
  for (int it = 0; it < I; ++it) {
    for (int j = 0; j < K; ++j) {
      const Quat<T> p = attitude::mul_pure(q[j], w[j]);
      g[j] = {T(0.5) * p.w, T(0.5) * p.x, T(0.5) * p.y, T(0.5) * p.z};
    }
    for (int m = 1; m < K; ++m) {
      const T c0(tb.integ[m][0]);
      Quat<T> acc{c0 * g[0].w, c0 * g[0].x, c0 * g[0].y, c0 * g[0].z};
      for (int j = 1; j < K; ++j) {
        const T c(tb.integ[m][j]);
        acc = {mul_add(c, g[j].w, acc.w), mul_add(c, g[j].x, acc.x), mul_add(c, g[j].y, acc.y),
               mul_add(c, g[j].z, acc.z)};
      }
      q[m] = {T(1.0) + acc.w, acc.x, acc.y, acc.z};
    }
  }
  return q;
}

}  // namespace strapbench::picard

namespace strapbench::attitude {

template <int M, int K, int I>
struct ChebyshevPicard {
  static constexpr Epoch kZeta = Epoch::midpoint;
  static constexpr int kConingOrder = M + 2;  ///< even M (measured, see above)

  template <class T>
  static Vec3<T> to_nav(const NavState<T>& s, const Vec3<T>& v_b) {
    return rotate(s.q_bn, v_b);
  }

  template <class T, std::size_t N>
  static void update(NavState<T>& s, std::span<const Increment<T>, N> in, const Vec3<T>& zeta) {
    static_assert(N == std::size_t(M), "the update must carry exactly M samples");
    const auto w = picard::nodal_fit<M, K, T>([&](int i) { return in[i].dtheta; });
    const Quat<T> q_b = picard::body_attitude<M, K, I>(w)[K - 1];
    s.q_bn = renormalized(quat_from_small_rotvec_series(-zeta) * (s.q_bn * q_b));  // |ζ| ≪ 1 rad
  }
};

}  // namespace strapbench::attitude

namespace strapbench::sculling {

template <int M, int K, int I>
struct ChebyshevPicard {
  static constexpr int kOrder = M + 2;

  template <class T, std::size_t N>
  static Vec3<T> body_dv(const NavState<T>& /*s*/, std::span<const Increment<T>, N> in) {
    static_assert(N == std::size_t(M), "the update must carry exactly M samples");
    const auto w = picard::nodal_fit<M, K, T>([&](int i) { return in[i].dtheta; });
    const auto f = picard::nodal_fit<M, K, T>([&](int i) { return in[i].dvel; });
    const auto q = picard::body_attitude<M, K, I>(w);
    return picard::integrate_row<M, K, T>(K - 1, [&](int j) { return rotate(q[j], f[j]); });
  }
};

}  // namespace strapbench::sculling
