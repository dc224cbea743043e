#include "strapbench/validate/order_fit.hpp"

#include <cmath>
#include <stdexcept>

namespace strapbench::validate {

OrderFit fit_order(std::span<const double> h, std::span<const double> err, std::span<const double> floor,
                   int min_points) {
  if (h.size() != err.size() || h.size() != floor.size())
    throw std::invalid_argument("fit_order: h, err and floor differ in length");
  OrderFit f;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < h.size(); ++i) {
    const bool above = std::isfinite(err[i]) && err[i] > floor[i] && err[i] > 0 && h[i] > 0;
    const bool falls = f.points == 0 || err[i] < 0.9 * err[i - 1];
    if (!above || !falls) {
      f.floor_reached = true;
      break;
    }
    const double x = std::log(h[i]), y = std::log(err[i]);
    sx += x, sy += y, sxx += x * x, sxy += x * y;
    ++f.points;
  }
  if (f.points >= 2) {
    const double n = f.points, d = n * sxx - sx * sx;
    f.order = (n * sxy - sx * sy) / d;
    f.log_coef = (sy - f.order * sx) / n;
  }
  f.ok = f.points >= std::max(2, min_points);
  return f;
}

}  // namespace strapbench::validate
