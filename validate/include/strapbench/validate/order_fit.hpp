// The error order in the sample interval: least squares on log e against log h (Björck, Numerical Methods
// for Least Squares Problems, 1996, §1.1), over the points above the double-precision floor.
#pragma once

#include <span>

namespace strapbench::validate {

struct OrderFit {
  double order = 0;            ///< fitted exponent p of e ≈ c·h^p
  double log_coef = 0;         ///< ln c
  int points = 0;              ///< points used
  bool floor_reached = false;  ///< some point was left out: at or below its floor, or the error rose
  bool ok = false;             ///< at least `min_points` points
};

/// `h` in decreasing order (coarse to fine). A point is used while err > floor and err falls as h falls
/// (each finer point below 0.9 × its coarser neighbour); the first that fails ends the series: from there
/// on rounding, the reference, or a rate-independent term decides the error, not the algorithm's order.
OrderFit fit_order(std::span<const double> h, std::span<const double> err, std::span<const double> floor,
                   int min_points = 3);

}  // namespace strapbench::validate
