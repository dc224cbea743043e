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
};

}  // namespace strapbench
