// What the catalogue says about each kernel; validation and benchmarks print and check against it.
#pragma once

#include <string_view>

namespace strapbench {

struct KernelInfo {
  std::string_view name;         ///< stable identifier, used on the command line and in reports
  std::string_view description;  ///< one line
  std::string_view source;       ///< where the equations come from (notes section, paper or book, equation)
  int coning_order;  ///< declared order p: classical coning drift ∝ h^p (0 where the form is not compensated)
  int sculling_order;  ///< declared order p of the sculling error, likewise
  int samples;         ///< raw IMU samples per navigation update (N); navigation rate = IMU rate / N
};

}  // namespace strapbench
