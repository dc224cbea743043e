// The compile-time matrix inverse of the kernels' constant tables (the polynomial fit, the Chebyshev
// collocation): Gauss–Jordan elimination with partial pivoting on [A | I] (Press et al., Numerical Recipes,
// 3rd ed., 2007, §2.1), in whatever precision the caller builds its table in.
#pragma once

namespace strapbench::math {

/// |x| without <cmath>, usable in a constant expression.
template <class R>
constexpr R abs_value(R x) {
  return x < 0 ? -x : x;
}

/// In-place inverse of the n×n matrix `a` (row-major). `a` must be non-singular: no pivot is checked, as
/// every caller inverts a fixed, well-posed matrix at compile time.
template <class R, int n>
constexpr void invert(R (&a)[n][n]) {
  R w[n][2 * n] = {};
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      w[i][j] = a[i][j];
    w[i][n + i] = 1;
  }
  for (int c = 0; c < n; ++c) {
    int p = c;
    for (int r = c + 1; r < n; ++r)
      if (abs_value(w[r][c]) > abs_value(w[p][c]))
        p = r;
    for (int k = 0; k < 2 * n; ++k) {
      const R t = w[c][k];
      w[c][k] = w[p][k];
      w[p][k] = t;
    }
    const R d = w[c][c];
    for (int k = 0; k < 2 * n; ++k)
      w[c][k] /= d;
    for (int r = 0; r < n; ++r) {
      if (r == c)
        continue;
      const R f = w[r][c];
      for (int k = 0; k < 2 * n; ++k)
        w[r][k] -= f * w[c][k];
    }
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      a[i][j] = w[i][n + j];
}

}  // namespace strapbench::math
