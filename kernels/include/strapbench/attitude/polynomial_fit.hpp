// Polynomial fit of a rate over one update from its N sample increments: with τ = (t − t_{k−1})/T ∈ [0, 1]
// and r(τ) = Σ_{j<N} c_j τ^j, the N equations ∫_{(i−1)/N}^{i/N} r dτ = Δ_i fix c exactly (Miller, JGCD 6(4),
// 1983, and the N-sample algorithms built on it). The samples of one update are taken as equally spaced.
// The fit's inverse matrix is a compile-time constant; c = A⁻¹ Δ in units of the increments (rad, m/s).
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "strapbench/lane/vec3.hpp"
#include "strapbench/math/gauss_jordan.hpp"

namespace strapbench::polyfit {

template <int N>
struct FitMatrix {
  double inv[N][N];
};

/// A_ij = ((i+1)/N)^{j+1} − (i/N)^{j+1}) / (j+1), inverted by Gauss–Jordan with partial pivoting, in long
/// double: A's condition number (≈ 10³ at N = 4) would otherwise cost the inverse three digits, which the
/// fit of a cubic rate shows at 1e-14.
template <int N>
constexpr FitMatrix<N> make_fit_inverse() {
  using R = long double;
  R a[N][N] = {};
  for (int i = 0; i < N; ++i) {
    R lo = R(i) / N, hi = R(i + 1) / N, plo = lo, phi = hi;
    for (int j = 0; j < N; ++j) {
      a[i][j] = (phi - plo) / (j + 1);
      plo *= lo;
      phi *= hi;
    }
  }
  math::invert(a);
  FitMatrix<N> out{};
  for (int i = 0; i < N; ++i)
    for (int j = 0; j < N; ++j)
      out.inv[i][j] = a[i][j];
  return out;
}

template <int N>
inline constexpr FitMatrix<N> kFitInverse = make_fit_inverse<N>();

/// Coefficients c_j (j < N) of the fitted rate from the N increments, each given by `get(i)`. The fit is
/// applied to the deviations from the mean increment (a constant rate is Σ_i A⁻¹_0i = N, Σ_i A⁻¹_ji = 0 for
/// j > 0), so that a constant rate gives c_j = 0 exactly and the large, alternating entries of A⁻¹ (≈ 10³
/// at N = 6) only ever multiply the small non-constant part.
template <int N, class T, class Get>
inline std::array<Vec3<T>, N> fit(Get&& get) {
  std::array<Vec3<T>, N> d;
  Vec3<T> sum = get(0);
  for (int i = 1; i < N; ++i)
    sum += get(i);
  const Vec3<T> mean = T(1.0 / N) * sum;
  for (int i = 0; i < N; ++i)
    d[i] = get(i) - mean;
  std::array<Vec3<T>, N> c;
  for (int j = 0; j < N; ++j) {
    c[j] = T(kFitInverse<N>.inv[j][0]) * d[0];
    for (int i = 1; i < N; ++i)
      c[j] = mul_add(T(kFitInverse<N>.inv[j][i]), d[i], c[j]);
  }
  c[0] += sum;
  return c;
}

}  // namespace strapbench::polyfit
