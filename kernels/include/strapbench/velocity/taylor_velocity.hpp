// High-order specific-force increment, the velocity twin of attitude/taylor_attitude.hpp: fit ω(τ) and f(τ)
// over the update with polynomials of degree N−1, expand R(τ) = C_{b(τ)}^{b(k−1)} by its Taylor series
// (dR/dτ = R [ω×]: R_0 = I, R_{j+1} = 1/(j+1) Σ_i R_{j−i} [c_i×]) and integrate exactly:
//   Δv_b = ∫₀¹ R(τ) f(τ) dτ = Σ_j R_j g_j,   g_j = Σ_i d_i / (i + j + 1).
// Rotation and sculling together, exact when ω and f are polynomials of degree < N (up to the truncation
// at degree M); classical sculling error measured ∝ h^{2N−2}, as its attitude twin. Cost, N = 4, M = 20: ≈
// 222 cross products and 21 matrix-vector products, ≈ 3500 flops; it does not share the attitude's series (a
// different one: R, not q).
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "strapbench/attitude/polynomial_fit.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"

namespace strapbench::sculling {

template <int N, int M = 20>
struct PolynomialTaylor {
  static constexpr int kOrder = 2 * N - 2;
  template <class T, std::size_t K>
  static Vec3<T> body_dv(const NavState<T>& /*s*/, std::span<const Increment<T>, K> in) {
    static_assert(K == std::size_t(N), "the update must carry exactly N samples");
    const auto c = polyfit::fit<N, T>([&](int i) { return in[i].dtheta; });
    const auto d = polyfit::fit<N, T>([&](int i) { return in[i].dvel; });
    // Rows of R_j; row r of R[c×] is (row_r × c), so each term costs three cross products.
    std::array<std::array<Vec3<T>, 3>, M + 1> R;
    R[0] = {Vec3<T>{T(1.0), T(0.0), T(0.0)}, Vec3<T>{T(0.0), T(1.0), T(0.0)},
            Vec3<T>{T(0.0), T(0.0), T(1.0)}};
    for (int j = 0; j < M; ++j) {
      const T f = T(1.0 / double(j + 1));
      for (int r = 0; r < 3; ++r) {
        Vec3<T> acc = cross(R[j][r], c[0]);
        for (int i = 1; i < N && i <= j; ++i)
          acc += cross(R[j - i][r], c[i]);
        R[j + 1][r] = f * acc;
      }
    }
    Vec3<T> dv = Vec3<T>::zero();
    for (int j = 0; j <= M; ++j) {
      Vec3<T> g = T(1.0 / double(j + 1)) * d[0];
      for (int i = 1; i < N; ++i)
        g = mul_add(T(1.0 / double(i + j + 1)), d[i], g);
      dv += Vec3<T>{dot(R[j][0], g), dot(R[j][1], g), dot(R[j][2], g)};
    }
    return dv;
  }
};

}  // namespace strapbench::sculling
