// The rotation term of the specific-force increment: Δv_b = Δv + rot(Δθ, Δv) + sculling, over a whole update
// (Δθ, Δv the sums of its samples). Savage, JGCD 21(2), 1998, Part 2.
#pragma once

#include "strapbench/lane/trig.hpp"
#include "strapbench/lane/vec3.hpp"

namespace strapbench::rotation {

/// ½ Δθ × Δv (NOTES.md §5): the first term of the exact form below. For a constant rate and specific force it
/// leaves ⅙ Δθ × (Δθ × Δv) + O(x⁴) per update uncompensated.
struct FirstOrder {
  template <class T>
  static Vec3<T> term(const Vec3<T>& dtheta, const Vec3<T>& dvel) {
    return T(0.5) * cross(dtheta, dvel);
  }
};

/// ((1 − cos x)/x²) Δθ × Δv + ((1 − sin x/x)/x²) Δθ × (Δθ × Δv), x = |Δθ|: ∫₀ᵀ exp([ωt×]) f dt exactly for
/// constant ω and f, so with it every sculling form below is exact for that motion. Series for x² < 1e-2,
/// where the dropped terms are < 1e-20 relative; above, 1 − sin x / x loses at most 3 digits of a term
/// that is itself ≤ x²/6 of Δv.
struct Exact {
  template <class T>
  static Vec3<T> term(const Vec3<T>& dtheta, const Vec3<T>& dvel) {
    using std::sqrt;
    const T x2 = norm2(dtheta);
    const auto [sinc, cosc] = sinc_cosc(x2);
    const auto small = x2 < T(1e-2);
    const T x2_safe = select(small, T(1.0), x2);
    const T series =
        T(1.0 / 6.0) + x2 * (T(-1.0 / 120.0) +
                             x2 * (T(1.0 / 5040.0) + x2 * (T(-1.0 / 362880.0) + x2 * T(1.0 / 39916800.0))));
    const T b2 = select(small, series, (T(1.0) - sinc) / x2_safe);
    const Vec3<T> c = cross(dtheta, dvel);
    return mul_add(cosc, c, b2 * cross(dtheta, c));
  }
};

}  // namespace strapbench::rotation
