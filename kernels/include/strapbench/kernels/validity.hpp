// Up to which rotation per update |ϕ| [rad] each algorithm family holds to its declared error order: where
// the first term the algorithm drops is still at most 10% of the last one it keeps (or, for a truncated
// series, where its error is within 10% of its stated leading term). A kernel's bound is the least of its
// algorithms' (KernelInfo::max_phi); `mechanize` warns when an input exceeds it. The series figures come
// from kernels/validity.py (kernels/README.md, "Validity").
#pragma once

namespace strapbench::validity {

/// Cross-product coning (none, one-plus-previous, N-sample; the sculling forms built the same way): they
/// keep ½ϕ×ω of the Bortz equation ϕ̇ = ω + ½ϕ×ω + (1/12)ϕ×(ϕ×ω) + …, whose next term is |ϕ|/6 of it
/// (Bortz, IEEE Trans. AES 7(1), 1971; Savage, JGCD 21(1), 1998): 10% at |ϕ| = 0.6 rad.
inline constexpr double kCrossProductConing = 0.6;
/// Rotation compensation ½Δθ×Δv: the closed form's next term ⅙Δθ×(Δθ×Δv) is |Δθ|/3 of it (Savage,
/// JGCD 21(2), 1998): 10% at |ϕ| = 0.3 rad. The closed form (rotation::Exact) has no such bound.
inline constexpr double kRotationHalf = 0.3;
/// q(ϕ) series: angle error x³/24 (2nd order) and −x⁵/1920 (4th order) within 10% up to these.
inline constexpr double kQuatSeries2 = 1.10;
inline constexpr double kQuatSeries4 = 1.07;
/// exp([ϕ×]) truncated at 1st, 2nd, 3rd order: matrix error within 10% of its leading term up to these.
inline constexpr double kDcmExp1 = 1.94;
inline constexpr double kDcmExp2 = 2.37;
inline constexpr double kDcmExp3 = 2.84;
/// Degree-20 Taylor series (taylor4): the first dropped term x²¹/21! reaches 2⁻⁵³ at x = 1.51 rad.
inline constexpr double kTaylor20 = 1.51;
/// Picard iteration of the attitude with n passes from q = 1 (fiter8: 14, fiter10: 16, fiter16: 18): the
/// remainder of the n-th pass is bounded by (|ϕ|/2)^n/n!, which reaches 2⁻⁵³ at these |ϕ|.
inline constexpr double kPicard14 = 0.876;
inline constexpr double kPicard16 = 1.37;
inline constexpr double kPicard18 = 1.96;

constexpr double least(double a, double b) {
  return a < b ? a : b;
}

}  // namespace strapbench::validity
