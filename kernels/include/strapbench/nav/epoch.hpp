// Where in an update interval (t_{k−1}, t_k] an algorithm evaluates the Earth terms.
#pragma once

namespace strapbench {

enum class Epoch {
  previous,  ///< at t_{k−1}: known exactly, first-order error in the rates' variation
  midpoint,  ///< at t_{k−1/2}, as the velocity algorithm estimated it (extrapolated or two-pass)
};

}  // namespace strapbench
