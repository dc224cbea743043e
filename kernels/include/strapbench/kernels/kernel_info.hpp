// What the catalogue says about each kernel; validation and benchmarks print and check against it.
#pragma once

#include <string_view>

namespace strapbench {

struct KernelInfo {
  std::string_view name;         ///< stable identifier, used on the command line and in reports
  std::string_view description;  ///< one line
  std::string_view source;       ///< where the equations come from (notes section, paper or book, equation)
  /// Declared order p of the coning compensation: the part of the classical coning drift second order in
  /// the coning angle α is ∝ h^p (2 when uncompensated). A truncated q(ϕ) or exp([ϕ×]) series adds a
  /// separate error along ϕ, fourth order in α for classical coning (rotvec_quat.hpp, dcm_exponential.hpp),
  /// which this number does not include.
  int coning_order;
  int sculling_order;  ///< declared order p of the classical sculling error (its part first order in A),
                       ///< likewise
  int samples;         ///< raw IMU samples per navigation update (N); navigation rate = IMU rate / N
  /// Rotation per update |ϕ| [rad] up to which the kernel's algorithms hold to their declared orders: the
  /// least of its algorithms' bounds (kernels/validity.hpp). `mechanize` warns past it.
  double max_phi;
  /// Distance from the pole axis [m] within which the kernel is not to be run: its attitude and velocity
  /// (or position) are kept in NED, whose ω_en,D = −v_E tan φ/(R_N + h) and λ̇ = v_E/((R_N + h) cos φ) grow
  /// without bound there. 0 for a kernel without tan φ or 1/cos φ (pole-safe). `mechanize` stops a run that
  /// comes closer with a named error; the validation report's polar table measures what happens inside it.
  double pole_distance_m = kNedPoleDistance;
  /// The NED kernels' bound (the report's polar section, `validate_polar_test`, at 100 Hz): at 1 km from the
  /// axis they are still at their mid-latitude accuracy (round the pole at 20 m/s: the seed's position error
  /// no larger than seed-wander's; on a meridian pass at 250 m/s still 100 m before the pole), the fiter
  /// kernels go non-finite 60–120 m from it, and every NED kernel loses 10²–10⁷ m at the crossing itself.
  static constexpr double kNedPoleDistance = 1000.0;
};

}  // namespace strapbench
