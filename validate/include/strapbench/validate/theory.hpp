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

/// Why a closed form cannot be expected to hold at these values (empty when it should): "alpha^4 term",
/// "higher terms in WT", "floor".
std::string coning_theory_limit(const KernelInfo& k, double alpha, double omega, double h,
                                double drift_radps);

}  // namespace strapbench::validate
