// Coning compensation: the body rotation vector ϕ_k of one update from the gyro increments.
#pragma once

#include <cstddef>
#include <span>

#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"

namespace strapbench::coning {

/// One-plus-previous: ϕ_k = Δθ_k + (1/12) Δθ_{k−1} × Δθ_k  (NOTES.md §4; Savage, JGCD 21(1), 1998, Part 1).
/// Classical coning drift α²Ω(Ωh)⁴/60: fourth order in the sample interval h.
template <class T>
inline Vec3<T> one_plus_previous(const Vec3<T>& dtheta_prev, const Vec3<T>& dtheta) {
  return mul_add(T(1.0 / 12.0), cross(dtheta_prev, dtheta), dtheta);
}

// ---- Coning policies: the body rotation vector ϕ over one navigation update of N samples. ----

/// ϕ = ΣΔθ_i: no coning compensation. Classical coning drift α²Ω(ΩT)²/12 (T = N h): second order.
struct None {
  static constexpr int kOrder = 2;
  template <class T, std::size_t N>
  static Vec3<T> rotation_vector(const NavState<T>& /*s*/, std::span<const Increment<T>, N> in) {
    Vec3<T> phi = in[0].dtheta;
    for (std::size_t i = 1; i < N; ++i)
      phi += in[i].dtheta;
    return phi;
  }
};

/// The seed's one-plus-previous form (above), one sample per update. Drift α²Ω(Ωh)⁴/60: fourth order.
struct OnePlusPrevious {
  static constexpr int kOrder = 4;
  template <class T, std::size_t N>
  static Vec3<T> rotation_vector(const NavState<T>& s, std::span<const Increment<T>, N> in) {
    static_assert(N == 1, "one-plus-previous takes one sample per update");
    return one_plus_previous(s.dtheta_prev, in[0].dtheta);
  }
};

/// Coefficients k_1 … k_{N−1} of the N-sample compressed forms, the optimum for classical coning of the
/// polynomial-fit family (Ignagni, JGCD 13(2), 1990, "Optimal strapdown attitude integration algorithms";
/// Savage, JGCD 21(1), 1998). Index [N][i−1].
inline constexpr double kMultiSample[6][4] = {{},
                                              {},
                                              {2.0 / 3.0},
                                              {9.0 / 20.0, 27.0 / 20.0},
                                              {54.0 / 105.0, 92.0 / 105.0, 214.0 / 105.0},
                                              {250.0 / 504.0, 525.0 / 504.0, 650.0 / 504.0, 1375.0 / 504.0}};

/// ϕ = ΣΔθ_i + (Σ_{i<N} k_i Δθ_i) × Δθ_N over N samples (same sources). Classical coning drift
/// ρ_N α²Ω(ΩT)^{2N}, ρ_2 = 1/960, ρ_3 = 1/204120, ρ_4 = 1/82575360, ρ_5 = 1/54140625000 (the last from the
/// same expansion; kernels/tests/coning_test.cpp measures all of them): order 2N in the sample interval.
template <int N>
struct MultiSample {
  static_assert(N >= 2 && N <= 5, "multi-sample coning coefficients are tabulated for 2 to 5 samples");
  static constexpr int kOrder = 2 * N;
  template <class T, std::size_t M>
  static Vec3<T> rotation_vector(const NavState<T>& /*s*/, std::span<const Increment<T>, M> in) {
    static_assert(M == std::size_t(N), "the update must carry exactly N samples");
    Vec3<T> sum = in[0].dtheta;
    Vec3<T> weighted = T(kMultiSample[N][0]) * in[0].dtheta;
    for (int i = 1; i < N - 1; ++i) {
      sum += in[i].dtheta;
      weighted += T(kMultiSample[N][i]) * in[i].dtheta;
    }
    const Vec3<T>& last = in[N - 1].dtheta;
    return sum + last + cross(weighted, last);
  }
};

}  // namespace strapbench::coning
