#include "strapbench/validate/theory.hpp"

#include <cmath>

namespace strapbench::validate {

namespace {

constexpr double kRho[] = {0, 1.0 / 12.0, 1.0 / 960.0, 1.0 / 204120.0, 1.0 / 82575360.0, 1.0 / 54140625000.0};
// Largest α [rad] and ΩT where the ρ_N term is the drift within a few percent (kernels/tests/coning_test.cpp:
// α = 0.02, 0.02, 3e-3, 3e-4 with ΩT = 0.20, 0.39, 0.79, 1.26 for N = 1…4; N = 5 by the same ratio).
constexpr double kAlphaMax[] = {0, 0.02, 0.02, 3e-3, 3e-4, 3e-5};
constexpr double kXMax[] = {0, 0.2, 0.4, 0.8, 1.3, 1.6};
constexpr double kFloorPerUpdate = 5e-15;  ///< [rad]: tens of times the rounding of one update

int family(const KernelInfo& k) {  // the ρ index, 0 when no closed form
  if (k.samples == 1 && k.coning_order == 2)
    return 1;
  if (k.samples == 1 && k.coning_order == 4)
    return -1;  // one-plus-previous
  if (k.samples >= 2 && k.samples <= 5 && k.coning_order == 2 * k.samples)
    return k.samples;
  if (k.samples >= 2 && k.samples <= 5 && k.coning_order == 4 && k.samples == 2)
    return 2;  // quat2-series2: the 2-sample coning vector, q(ϕ) series apart
  return 0;
}

}  // namespace

std::optional<ConingTheory> coning_theory(const KernelInfo& k, double alpha, double omega, double h) {
  const int f = family(k);
  if (f == 0)
    return std::nullopt;
  const double a2w = alpha * alpha * omega;
  if (f == -1)
    return ConingTheory{a2w * std::pow(omega * h, 4) / 60.0, "a^2 W (Wh)^4 / 60"};
  const double x = omega * h * k.samples;
  return ConingTheory{kRho[f] * a2w * std::pow(x, 2 * f),
                      "rho_" + std::to_string(f) + " a^2 W (WT)^" + std::to_string(2 * f)};
}

std::string to_string(TheoryLimit limit) {
  static constexpr const char* kText[] = {"", "no closed form", "floor", "alpha^4 term",
                                          "higher terms in WT"};
  return kText[int(limit)];
}

TheoryLimit coning_theory_limit(const KernelInfo& k, double alpha, double omega, double h,
                                double drift_radps) {
  const int f = family(k);
  const int n = f == -1 ? 1 : f;
  if (n <= 0)
    return TheoryLimit::no_closed_form;
  const double T = h * k.samples;
  if (drift_radps * T < kFloorPerUpdate)
    return TheoryLimit::floor;
  if (alpha > kAlphaMax[n] * (f == -1 ? 1.0 : 1.0))
    return TheoryLimit::alpha4_term;
  if (omega * T > kXMax[n])
    return TheoryLimit::higher_terms;
  return TheoryLimit::none;
}

// Next terms of the sculling series with the first-order rotation term, per N: the drift is
// γθ0² X²/12 + (c_A A + c_γ γθ0) θ0 X⁴ + …  (validate/derive_sculling.py; c_A = ρ_N for N ≤ 2, the sculling
// term itself, and 0 for N ≥ 3, whose sculling term is at X^{2N}).
struct NextTerm {
  double c_accel, c_gamma;
};
constexpr NextTerm kNextFirstOrder[] = {{0, 0},
                                        {1.0 / 60.0, -17.0 / 720.0},
                                        {1.0 / 960.0, -31.0 / 5760.0},
                                        {0.0, -7.0 / 3240.0},
                                        {0.0, -109.0 / 92160.0},
                                        {0.0, -151.0 / 252000.0}};

std::optional<ScullingTheory> sculling_theory(const KernelInfo& k, bool rotation_exact, double theta0,
                                              double accel, double gamma, double omega, double h) {
  const int n = k.samples;
  const double X = omega * h * n, X2 = X * X;
  const double lean = gamma * theta0;  // the gravity reaction's in-phase part along body y, per unit θ0
  if (rotation_exact) {
    if (n != 1 || k.sculling_order != 4)
      // the polynomial/Taylor kernel; N-sample forms with the closed-form rotation term. quatN-rot2 (sculling
      // per sample) measures order 4.00 but 1.08-1.13 x th0 |A - g th0| (Wh)^4 / 60: its per-sample
      // second-order terms add a g th0^2 part that this closed form does not model (not derived).
      return std::nullopt;
    const double B = accel - lean;
    return ScullingTheory{theta0 * std::abs(B) * X2 * X2 / 60.0, "th0 |A - g th0| (Wh)^4 / 60",
                          -(60.0 / 504.0) * X2};
  }
  if (n == 1 && k.sculling_order == 2) {  // no sculling term: uncompensated sculling plus the residual
    const double lead = theta0 * (accel + 0.5 * lean) / 12.0;
    const double next = -theta0 * (accel / 240.0 + lean / 160.0);
    return ScullingTheory{std::abs(lead) * X2, "th0 (A + g th0 / 2) (Wh)^2 / 12", next / lead * X2};
  }
  const bool known = (n == 1 && k.sculling_order == 4) || (n >= 2 && n <= 5 && k.sculling_order == 2 * n);
  if (!known || lean == 0)
    return std::nullopt;
  const NextTerm c = kNextFirstOrder[n];
  return ScullingTheory{lean * theta0 * X2 / 12.0, "g th0^2 (WT)^2 / 12 (rotation-term residual)",
                        12.0 * (c.c_accel * accel / lean + c.c_gamma) * X2};
}

TheoryLimit sculling_theory_limit(const ScullingTheory& th, double measured_mps2, double floor_mps2) {
  if (measured_mps2 < 30.0 * floor_mps2)
    return TheoryLimit::floor;
  if (std::abs(th.next_rel) > 0.03)
    return TheoryLimit::higher_terms;
  return TheoryLimit::none;
}

}  // namespace strapbench::validate
