// math/gauss_jordan.hpp: the inverse of the Hilbert matrix H_ij = 1/(i+j+1) against its closed form
// (Choi, "Tricks or treats with the Hilbert matrix", Amer. Math. Monthly 90(5), 1983), the n = 4 inverse
// against its integer entries written out, and a matrix that needs a row exchange (a zero first pivot).
#include <cmath>

#include <gtest/gtest.h>

#include "strapbench/math/gauss_jordan.hpp"

namespace strapbench {
namespace {

using R = long double;

/// The binomial coefficient C(n, k) (0 when k is outside [0, n]), exact in long double for these sizes.
R binomial(int n, int k) {
  if (k < 0 || k > n)
    return 0;
  R c = 1;
  for (int i = 1; i <= k; ++i)
    c = c * R(n - k + i) / R(i);
  return c;
}

/// (H⁻¹)_ij = (−1)^{i+j} (i+j+1) C(n+i, n−j−1) C(n+j, n−i−1) C(i+j, i)², 0-based indices.
R hilbert_inverse(int n, int i, int j) {
  const R sign = (i + j) % 2 == 0 ? 1 : -1;
  const R c = binomial(i + j, i);
  return sign * R(i + j + 1) * binomial(n + i, n - j - 1) * binomial(n + j, n - i - 1) * c * c;
}

template <int n>
void hilbert(R (&a)[n][n]) {
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      a[i][j] = R(1) / R(i + j + 1);
}

template <int n>
constexpr auto inverted_hilbert() {
  struct M {
    R a[n][n];
  } m{};
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      m.a[i][j] = R(1) / R(i + j + 1);
  math::invert(m.a);
  return m;
}

TEST(GaussJordan, HilbertFourMatchesThePublishedInverse) {
  const R published[4][4] = {
      {16, -120, 240, -140}, {-120, 1200, -2700, 1680}, {240, -2700, 6480, -4200}, {-140, 1680, -4200, 2800}};
  R a[4][4];
  hilbert(a);
  math::invert(a);
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j)
      EXPECT_NEAR(static_cast<double>(a[i][j]), static_cast<double>(published[i][j]),
                  1e-12 * std::abs(static_cast<double>(published[i][j])))
          << "(" << i << ", " << j << ")";
}

TEST(GaussJordan, HilbertSixMatchesTheClosedForm) {
  // cond(H_6) ≈ 1.5e7: long double's 64-bit significand leaves about 1e-12 of relative accuracy.
  constexpr int n = 6;
  R a[n][n];
  hilbert(a);
  math::invert(a);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const R want = hilbert_inverse(n, i, j);
      EXPECT_LE(std::abs(static_cast<double>((a[i][j] - want) / want)), 1e-9) << "(" << i << ", " << j << ")";
    }
}

TEST(GaussJordan, WorksInAConstantExpression) {
  constexpr auto m = inverted_hilbert<3>();  // H_3⁻¹ = [[9, −36, 30], [−36, 192, −180], [30, −180, 180]]
  static_assert(m.a[0][0] > 8.999L && m.a[0][0] < 9.001L, "H_3 inverse (0, 0) is 9");
  static_assert(m.a[1][2] > -180.001L && m.a[1][2] < -179.999L, "H_3 inverse (1, 2) is -180");
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(static_cast<double>(m.a[i][j]), static_cast<double>(hilbert_inverse(3, i, j)), 1e-9);
}

TEST(GaussJordan, ExchangesRowsOnAZeroPivot) {
  // [[0, 2, 0], [1, 0, 0], [0, 0, 4]]⁻¹ = [[0, 1, 0], [½, 0, 0], [0, 0, ¼]]: without the exchange the
  // first step divides by zero.
  R a[3][3] = {{0, 2, 0}, {1, 0, 0}, {0, 0, 4}};
  const R want[3][3] = {{0, 1, 0}, {0.5L, 0, 0}, {0, 0, 0.25L}};
  math::invert(a);
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_EQ(static_cast<double>(a[i][j]), static_cast<double>(want[i][j]))
          << "(" << i << ", " << j << ")";
}

}  // namespace
}  // namespace strapbench
