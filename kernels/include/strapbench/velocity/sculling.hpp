// Specific-force velocity increment in the start-of-update body frame b(k−1): Δv + rotation + sculling.
#pragma once

#include <cstddef>
#include <span>

#include "strapbench/attitude/coning.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"
#include "strapbench/velocity/rotation_term.hpp"

namespace strapbench::sculling {

/// Rotation term ½ Δθ × Δv and one-plus-previous sculling (1/12)(Δθ_{k−1} × Δv_k + Δv_{k−1} × Δθ_k)
/// (NOTES.md §5; Savage, JGCD 21(2), 1998, Part 2, in its one-plus-previous form).
/// Sculling error fourth order in h, like its coning twin.
template <class T>
inline Vec3<T> one_plus_previous(const Vec3<T>& dtheta_prev, const Vec3<T>& dvel_prev, const Vec3<T>& dtheta,
                                 const Vec3<T>& dvel) {
  // dvel + ½ Δθ×Δv + (1/12)(Δθ_{k−1}×Δv + Δv_{k−1}×Δθ), the two scaled terms fused in.
  const Vec3<T> scul = cross(dtheta_prev, dvel) + cross(dvel_prev, dtheta);
  return mul_add(T(0.5), cross(dtheta, dvel), mul_add(T(1.0 / 12.0), scul, dvel));
}

}  // namespace strapbench::sculling

// ---- Sculling policies: the specific-force increment Δv_b in b(k−1) over one update of N samples. ----

namespace strapbench::sculling {

/// ΣΔv + rotation term, no sculling compensation: classical sculling error ρ_1 A B (ΩT)² (ρ_1 = 1/12),
/// order 2.
template <class Rot = rotation::FirstOrder>
struct None {
  static constexpr int kOrder = 2;
  template <class T, std::size_t N>
  static Vec3<T> body_dv(const NavState<T>& /*s*/, std::span<const Increment<T>, N> in) {
    Vec3<T> dth = in[0].dtheta, dv = in[0].dvel;
    for (std::size_t i = 1; i < N; ++i) {
      dth += in[i].dtheta;
      dv += in[i].dvel;
    }
    return dv + Rot::term(dth, dv);
  }
};

/// The seed's form (above): one sample per update, error A B (Ωh)⁴/60, order 4.
template <class Rot = rotation::FirstOrder>
struct OnePlusPrevious {
  static constexpr int kOrder = 4;
  template <class T, std::size_t N>
  static Vec3<T> body_dv(const NavState<T>& s, std::span<const Increment<T>, N> in) {
    static_assert(N == 1, "one-plus-previous takes one sample per update");
    const Increment<T>& m = in[0];
    const Vec3<T> scul = T(1.0 / 12.0) * (cross(s.dtheta_prev, m.dvel) + cross(s.dvel_prev, m.dtheta));
    return m.dvel + Rot::term(m.dtheta, m.dvel) + scul;
  }
};

/// N-sample form with the coning coefficients (the sculling–coning duality: Ignagni, Navigation 45(2), 1998;
/// Savage, JGCD 21(2), 1998): Δv_scul = (Σ_{i<N} k_i Δθ_i) × Δv_N + (Σ_{i<N} k_i Δv_i) × Δθ_N, the rotation
/// term over the whole update. Classical sculling error ρ_N A B (ΩT)^{2N} with the coning ρ_N: order 2N.
template <int N, class Rot = rotation::FirstOrder>
struct MultiSample {
  static_assert(N >= 2 && N <= 5, "multi-sample sculling uses the coning coefficients: 2 to 5 samples");
  static constexpr int kOrder = 2 * N;
  template <class T, std::size_t M>
  static Vec3<T> body_dv(const NavState<T>& /*s*/, std::span<const Increment<T>, M> in) {
    static_assert(M == std::size_t(N), "the update must carry exactly N samples");
    Vec3<T> dth = in[0].dtheta, dv = in[0].dvel;
    Vec3<T> kth = T(coning::kMultiSample[N][0]) * in[0].dtheta,
            kdv = T(coning::kMultiSample[N][0]) * in[0].dvel;
    for (int i = 1; i < N - 1; ++i) {
      dth += in[i].dtheta;
      dv += in[i].dvel;
      kth += T(coning::kMultiSample[N][i]) * in[i].dtheta;
      kdv += T(coning::kMultiSample[N][i]) * in[i].dvel;
    }
    const Increment<T>& last = in[N - 1];
    dth += last.dtheta;
    dv += last.dvel;
    return dv + Rot::term(dth, dv) + (cross(kth, last.dvel) + cross(kdv, last.dtheta));
  }
};

}  // namespace strapbench::sculling
