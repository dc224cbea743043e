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

std::string coning_theory_limit(const KernelInfo& k, double alpha, double omega, double h,
                                double drift_radps) {
  const int f = family(k);
  const int n = f == -1 ? 1 : f;
  if (n <= 0)
    return "no closed form";
  const double T = h * k.samples;
  if (drift_radps * T < kFloorPerUpdate)
    return "floor";
  if (alpha > kAlphaMax[n] * (f == -1 ? 1.0 : 1.0))
    return "alpha^4 term";
  if (omega * T > kXMax[n])
    return "higher terms in WT";
  return "";
}

}  // namespace strapbench::validate
