// Closed forms of the classical coning drift (the part second order in the cone angle α):
//   uncompensated (ϕ = Δθ):           ρ_1 α² Ω (Ωh)²,        ρ_1 = 1/12
//   one-plus-previous (NOTES.md §4):  α² Ω (Ωh)⁴ / 60
//   N-sample (Ignagni, Navigation 45(2) 1998, Table 1 and eq. 25):  ρ_N α² Ω (ΩT)^{2N}, T = N h,
//     ρ_2 = 1/960, ρ_3 = 1/204120, ρ_4 = 1/82575360, ρ_5 = 1/54140625000
// and where they describe the measured drift: α small enough for the α⁴ term shared by every cross-product
// form (kernels/README.md, Orders) to stay ≲ 1% of it, ΩT small enough for the leading term to be within
// ~3% of the series, and a drift per update far above rounding (kernels/tests/coning_test.cpp measures the
// same bounds).
#pragma once

#include <optional>
#include <string>

#include "strapbench/kernels/kernel_info.hpp"

namespace strapbench::validate {

struct ConingTheory {
  double drift_radps;  ///< the closed form [rad/s]
  std::string form;    ///< which one, e.g. "rho_4 a^2 W (WT)^8"
};

/// The closed form for a kernel's coning compensation (from its declared order and N), or none (the
/// polynomial/Taylor kernel's fit has no closed form here). omega [rad/s], alpha [rad], h [s].
std::optional<ConingTheory> coning_theory(const KernelInfo& k, double alpha, double omega, double h);

/// Why a closed form cannot be expected to hold at given values (none: it should). to_string indexes its
/// text by this order.
enum class TheoryLimit { none, no_closed_form, floor, alpha4_term, higher_terms };
/// The text of results.json and the CSV files: "" (none), "no closed form", "floor", "alpha^4 term",
/// "higher terms in WT".
std::string to_string(TheoryLimit limit);

/// Why a closed form cannot be expected to hold at these values: alpha4_term, higher_terms (in ΩT), floor
/// (the drift per update below the rounding floor); no_closed_form for a kernel without one.
TheoryLimit coning_theory_limit(const KernelInfo& k, double alpha, double omega, double h,
                                double drift_radps);

// Closed forms of the per-update Δv drift on the `sculling` motion (roll θ(t) = θ0 sin Ωt about x, horizontal
// acceleration A sin Ωt along y, in phase; reference/motions/sculling.hpp), along the axis it rectifies on
// (down). X = ΩT, T = N h. Leading terms, by the sculling–coning equivalence (Savage, JGCD 21(2) 1998, Part
// 2: ω ∝ cos Ωt about x and f ∝ sin Ωt along y is coning's quadrature pair, α²Ω ↦ θ0 B) and, for what gravity
// adds, by validate/derive_sculling.py (sympy: the algorithms in the roll plane, to second order in θ0,
// averaged over the phase, in series of X):
//   one-plus-previous, closed-form rotation term:  θ0 B X⁴/60,  B = A − γθ0   (next term −θ0 B X⁶/504)
//     B is the in-phase specific force along body y: f_y = A cos θ sin Ωt − γ sin θ ≈ (A − γθ0) sin Ωt, the
//     gravity reaction leaning into body y as the body rolls; the true rectification is ½θ0B (sin² averages
//     ½), and the algorithm leaves (X⁴/30) of it, as one-plus-previous coning leaves (Ωh)⁴/30 of ½α²Ω.
//   none, first-order rotation term:  θ0 (A + γθ0/2) X²/12
//     (uncompensated sculling θ0 (A − γθ0/2) X²/12 plus the residual below: B = A − γθ0 is special to the
//     one-plus-previous form, not a general rule)
//   any form with the first-order rotation term ½Δθ×Δv:  γθ0² X²/12
//     its residual ⅙Δθ×(Δθ×Δv) on the gravity reaction, second order, above every sculling term; the
//     sculling term's own θ0 A X⁴/60 (one-plus-previous) or ρ_N θ0 A X^{2N} (Ignagni 1998) enters only the
//     next terms (kNextFirstOrder in theory.cpp).
// The polynomial/Taylor kernel has no closed form here; N-sample forms with the closed-form rotation term
// (none in the catalogue) would drift at X⁴ from gravity (the rotation term is exact only for constant ω).

struct ScullingTheory {
  double drift_mps2;  ///< the closed form [m/s²]
  std::string form;   ///< which one, e.g. "th0 (A - g th0) (WT)^4 / 60"
  double next_rel;    ///< the next term of the series relative to this one (its limit of validity)
};

/// The closed form for a kernel's velocity algorithm on `sculling`, or none. rotation_exact: the kernel's
/// rotation term is the closed form (KernelEntry::rotation_exact). theta0 [rad], accel [m/s²], gamma (normal
/// gravity) [m/s²], omega [rad/s], h [s].
std::optional<ScullingTheory> sculling_theory(const KernelInfo& k, bool rotation_exact, double theta0,
                                              double accel, double gamma, double omega, double h);

/// Why the closed form cannot be expected to hold: higher_terms (the next term above 3% of it), floor
/// (measured drift below 30 x the rounding floor `floor_mps2`).
TheoryLimit sculling_theory_limit(const ScullingTheory& th, double measured_mps2, double floor_mps2);

}  // namespace strapbench::validate
