// The order fit (validate/order_fit.hpp) on synthetic error series: the exponent is recovered, points at or
// below their floor and points where the error stops falling are left out, and too few points are not a fit.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "strapbench/validate/order_fit.hpp"

namespace strapbench::validate {
namespace {

struct Series {
  std::vector<double> h, e, floor;
};

Series power_law(double c, double p, int n, double noise = 0.0) {
  Series s;
  for (int i = 0; i < n; ++i) {
    const double h = 0.01 / std::pow(2.0, i);
    // A deterministic ±noise relative wiggle, so the fit is not trivially exact.
    s.h.push_back(h);
    s.e.push_back(c * std::pow(h, p) * (1.0 + noise * ((i % 2) ? 1.0 : -1.0)));
    s.floor.push_back(1e-300);
  }
  return s;
}

TEST(OrderFit, RecoversTheExponentOfAPowerLaw) {
  for (double p : {1.0, 2.0, 4.0, 6.0, 8.0}) {
    const Series s = power_law(3.0, p, 6);
    const OrderFit f = fit_order(s.h, s.e, s.floor);
    ASSERT_TRUE(f.ok) << p;
    EXPECT_NEAR(f.order, p, 1e-12) << p;
    EXPECT_NEAR(f.log_coef, std::log(3.0), 1e-9) << p;
    EXPECT_EQ(f.points, 6);
    EXPECT_FALSE(f.floor_reached);
  }
  const Series noisy = power_law(1.0, 4.0, 6, 0.05);
  EXPECT_NEAR(fit_order(noisy.h, noisy.e, noisy.floor).order, 4.0, 0.05);
}

TEST(OrderFit, StopsAtTheFloorAndWhereTheErrorStopsFalling) {
  Series s = power_law(1.0, 4.0, 6);
  // A rounding plateau from the fifth point on: the fit must not see it.
  s.e[4] = s.e[3] * 1.1;
  s.e[5] = s.e[3] * 0.95;
  OrderFit f = fit_order(s.h, s.e, s.floor);
  EXPECT_EQ(f.points, 4);
  EXPECT_TRUE(f.floor_reached);
  EXPECT_NEAR(f.order, 4.0, 1e-12);
  // A floor above the fourth point: three points left.
  s = power_law(1.0, 4.0, 6);
  for (double& x : s.floor)
    x = s.e[3];
  f = fit_order(s.h, s.e, s.floor);
  EXPECT_EQ(f.points, 3);
  EXPECT_TRUE(f.ok);
  // Two points are a slope, not a fit.
  f = fit_order(std::vector<double>(s.h.begin(), s.h.begin() + 2),
                std::vector<double>(s.e.begin(), s.e.begin() + 2), std::vector<double>(2, 0.0));
  EXPECT_FALSE(f.ok);
  EXPECT_NEAR(f.order, 4.0, 1e-12);
  // Zero, NaN and Inf errors end the series.
  s = power_law(1.0, 2.0, 4);
  s.e[1] = std::nan("");
  EXPECT_EQ(fit_order(s.h, s.e, s.floor).points, 1);
}

TEST(OrderFit, RejectsSeriesOfDifferentLengths) {
  const std::vector<double> a{1, 2}, b{1};
  EXPECT_THROW(fit_order(a, b, a), std::invalid_argument);
}

}  // namespace
}  // namespace strapbench::validate
