// Chebyshev collocation on one update, τ = (t − t_{k−1})/T ∈ [0, 1], x = 2τ − 1: the constant matrices of the
// functional-iteration kernel (kernels/functional_iteration.hpp).
//   - nodes: the K Chebyshev–Gauss–Lobatto points τ_m = (1 − cos(mπ/(K−1)))/2 (τ_0 = 0, τ_{K−1} = 1, and the
//     mid-point τ = ½ when K is odd);
//   - fit: the Chebyshev series Σ_{k<M} c_k T_k(x) of a rate whose integrals over the M equal cells
//     [i/M, (i+1)/M] are the M sample increments (exact for the increments: the fit of Wu's iNavFIter,
//     IEEE Trans. SP 67(15), 2019), evaluated at the nodes: r(τ_m) = Σ_i E_mi Δ_i, in increment units per
//     unit τ (rad or m/s over the whole update);
//   - integration: S_mj = ∫_0^{τ_m} ℓ_j(τ) dτ, ℓ_j the Lagrange polynomials of the nodes, i.e. the integral
//   of
//     the degree-(K−1) Chebyshev interpolant of node values, evaluated at the nodes (Clenshaw–Curtis; the
//     Chebyshev–Picard iteration of Bai & Junkins, J. Astronaut. Sci. 59, 2012, in nodal form).
// Built in long double at compile time (Gauss–Jordan with partial pivoting on the Chebyshev Vandermonde
// and cell-integral matrices, both well conditioned), rounded once to double.
#pragma once

#include "strapbench/math/gauss_jordan.hpp"

namespace strapbench::chebyshev {

using R = long double;

constexpr R kPi = 3.141592653589793238462643383279502884L;

/// cos x for |x| ≤ 2π by its Taylor series (constexpr; only used to build the tables).
constexpr R cos_series(R x) {
  R term = 1, sum = 1;
  for (int k = 1; k < 40; ++k) {
    term *= -x * x / R((2 * k - 1) * (2 * k));
    sum += term;
  }
  return sum;
}

/// T_k(x) by the three-term recurrence.
constexpr R cheb(int k, R x) {
  R a = 1, b = x;
  if (k == 0)
    return a;
  for (int j = 1; j < k; ++j) {
    const R c = 2 * x * b - a;
    a = b;
    b = c;
  }
  return b;
}

/// ∫_{−1}^{x} T_k(s) ds.
constexpr R cheb_integral(int k, R x) {
  auto F = [k](R y) -> R {
    if (k == 0)
      return y;
    if (k == 1)
      return y * y / 2;
    return (cheb(k + 1, y) / (k + 1) - cheb(k - 1, y) / (k - 1)) / 2;
  };
  return F(x) - F(R(-1));
}

/// x_m = −cos(mπ/(K−1)), ascending from −1 to 1.
template <int K>
constexpr R node_x(int m) {
  if (m == 0)
    return -1;
  if (m == K - 1)
    return 1;
  if (2 * m == K - 1)
    return 0;
  return -cos_series(kPi * R(m) / R(K - 1));
}

template <int M, int K>
struct Tables {
  double tau[K];            ///< nodes on [0, 1]
  double fit[K][M];         ///< E: rate at node m (per unit τ) from the M increments
  double integ[K][K];       ///< S: ∫_0^{τ_m} of the interpolant of node values
  double mid_weight[K][3];  ///< quadratic Lagrange weights of τ = 0, ½, 1 at each node
};

template <int M, int K>
constexpr Tables<M, K> make_tables() {
  static_assert(
      M >= 2 && K >= M && K % 2 == 1 && K <= 32,
      "at least 2 samples, at least as many nodes, an odd node count (the mid-point is a node), at most 32");
  Tables<M, K> t{};
  // Cell-integral matrix A_ik = ∫_{cell i} T_k(2τ − 1) dτ, k < M.
  R A[M][M] = {};
  for (int i = 0; i < M; ++i)
    for (int k = 0; k < M; ++k)
      A[i][k] = (cheb_integral(k, R(2 * (i + 1)) / M - 1) - cheb_integral(k, R(2 * i) / M - 1)) / 2;
  math::invert(A);  // now c = A Δ
  // Chebyshev Vandermonde at the nodes, V_mk = T_k(x_m), k < K.
  R V[K][K] = {};
  for (int m = 0; m < K; ++m)
    for (int k = 0; k < K; ++k)
      V[m][k] = cheb(k, node_x<K>(m));
  for (int m = 0; m < K; ++m) {
    const R x = node_x<K>(m);
    t.tau[m] = double((1 + x) / 2);
    for (int i = 0; i < M; ++i) {
      R e = 0;
      for (int k = 0; k < M; ++k)
        e += V[m][k] * A[k][i];
      t.fit[m][i] = double(e);
    }
    const R tau = (1 + x) / 2;
    t.mid_weight[m][0] = double(2 * (tau - R(0.5)) * (tau - 1));
    t.mid_weight[m][1] = double(-4 * tau * (tau - 1));
    t.mid_weight[m][2] = double(2 * tau * (tau - R(0.5)));
  }
  math::invert(V);  // coefficients of the interpolant: c_k = Σ_j V⁻¹_kj f_j
  for (int m = 0; m < K; ++m)
    for (int j = 0; j < K; ++j) {
      R s = 0;
      for (int k = 0; k < K; ++k)
        s += cheb_integral(k, node_x<K>(m)) * V[k][j];
      t.integ[m][j] = double(s / 2);  // dτ = dx/2
    }
  return t;
}

template <int M, int K>
inline constexpr Tables<M, K> kTables = make_tables<M, K>();

}  // namespace strapbench::chebyshev
