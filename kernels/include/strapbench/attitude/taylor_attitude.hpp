// High-order attitude algorithm: fit the body rate over the update with a polynomial of degree N−1 (exact
// for the N increments, attitude/polynomial_fit.hpp) and integrate dq/dτ = ½ q ⊗ ω(τ) with that rate by its
// Taylor series to degree M — Picard iteration solved exactly in the monomial basis, the functional-iteration
// idea of Wu's iNavFIter (Y. Wu, IEEE Trans. AES 56(3), 2020) with monomials instead of Chebyshev
// polynomials:
//   a_0 = 1,  a_{j+1} = 1/(2(j+1)) Σ_i a_{j−i} ⊗ c_i,   q_{b(k)}^{b(k−1)} = Σ_{j≤M} a_j.
// Errors: the fit (zero when ω is a polynomial of degree < N) and the truncation. The series converges
// like the coefficients of exp(Σ |c_i| τ^{i+1} / (2(i+1))), so the top coefficient sets M: a_j falls only
// as (|c_{N−1}|/2N)^{j/N}; M = 20 keeps the truncation < 1e-16 for |c_3| ≲ 0.01 rad (a cubic part of 1e-2
// rad over the update) and |ϕ| ≲ 1 rad, where M = 12 left 1e-13 (high_order_test.cpp). Classical coning drift
// measured ∝ h^{2N−2} (h⁶ for N = 4): the plain fit is not the coning-optimal one (Ignagni, JGCD 13(2), 1990,
// shows the same of Miller's fit), so at the second order in α the compressed form is better. What the series
// buys is every order in α: the compressed forms drift at α⁴ too, this one does not, and it is exact for
// polynomial rates (kernels/tests/high_order_test.cpp: at α = 0.1, ΩT = 0.2 it drifts ≈ 15 times less than
// quat4). Cost, N = 4, M = 20: 74 quaternion-by-vector products + the fit, ≈ 1700 flops against ≈ 60 for the
// 4-sample compressed form; no transcendental function.
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "strapbench/attitude/polynomial_fit.hpp"
#include "strapbench/lane/quat.hpp"
#include "strapbench/nav/epoch.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"

namespace strapbench::attitude {

/// a ⊗ (0, v).
template <class T>
inline Quat<T> mul_pure(const Quat<T>& a, const Vec3<T>& v) {
  return {-mul_add(a.x, v.x, mul_add(a.y, v.y, a.z * v.z)), mul_add(a.w, v.x, mul_sub(a.y, v.z, a.z * v.y)),
          mul_add(a.w, v.y, mul_sub(a.z, v.x, a.x * v.z)), mul_add(a.w, v.z, mul_sub(a.x, v.y, a.y * v.x))};
}

/// q_{b(1)}^{b(0)} of the rate Σ c_i τ^i over τ ∈ [0, 1], Taylor series to degree M.
template <int N, int M, class T>
inline Quat<T> taylor_body_quat(const std::array<Vec3<T>, N>& c) {
  std::array<Quat<T>, M + 1> a;
  a[0] = Quat<T>::identity();
  Quat<T> sum = a[0];
  for (int j = 0; j < M; ++j) {
    Quat<T> acc = mul_pure(a[j], c[0]);
    for (int i = 1; i < N && i <= j; ++i) {
      const Quat<T> t = mul_pure(a[j - i], c[i]);
      acc = {acc.w + t.w, acc.x + t.x, acc.y + t.y, acc.z + t.z};
    }
    const T f = T(0.5 / double(j + 1));
    a[j + 1] = {f * acc.w, f * acc.x, f * acc.y, f * acc.z};
    sum = {sum.w + a[j + 1].w, sum.x + a[j + 1].x, sum.y + a[j + 1].y, sum.z + a[j + 1].z};
  }
  return sum;
}

template <int N, int M = 20, Epoch Z = Epoch::midpoint>
struct PolynomialTaylor {
  static constexpr Epoch kZeta = Z;
  static constexpr int kConingOrder = 2 * N - 2;  ///< measured in kernels/tests/high_order_test.cpp

  template <class T>
  static Vec3<T> to_nav(const NavState<T>& s, const Vec3<T>& v_b) {
    return rotate(s.q_bn, v_b);
  }

  template <class T, std::size_t K>
  static void update(NavState<T>& s, std::span<const Increment<T>, K> in, const Vec3<T>& zeta) {
    static_assert(K == std::size_t(N), "the update must carry exactly N samples");
    const auto c = polyfit::fit<N, T>([&](int i) { return in[i].dtheta; });
    const Quat<T> q_b = taylor_body_quat<N, M>(c);
    s.q_bn = renormalized(quat_from_small_rotvec_series(-zeta) * (s.q_bn * q_b));  // |ζ| ≪ 1 rad
  }
};

}  // namespace strapbench::attitude
