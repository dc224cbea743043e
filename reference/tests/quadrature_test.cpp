// Gauss–Legendre rules and the convergence of every motion's increments: doubling the nodes (or the pieces)
// moves no increment by more than 1e-15 relative, at 10 Hz to 10 kHz, early and late in each motion.
#include <gtest/gtest.h>

#include <cstdio>

#include "strapbench/reference/generator.hpp"
#include "support.hpp"

namespace strapbench::reference {
namespace {

using test::norm;

TEST(ReferenceQuadrature, GaussLegendreIsExactForDegreeTwoNMinusOne) {
  for (int n = 1; n <= 64; ++n) {
    const GaussLegendre& g = gauss_legendre(n);
    for (int p = 0; p <= 2 * n - 1; ++p) {
      Real s = 0;
      for (int i = 0; i < n; ++i)
        s += g.w[i] * std::pow(g.x[i], Real(p));
      EXPECT_NEAR(double(s), 1.0 / (p + 1), 1e-17 * (p + 1)) << "n=" << n << " p=" << p;
    }
  }
}

TEST(ReferenceQuadrature, RuleGrowsWithTheMotionsSpeed) {
  EXPECT_EQ(choose_rule({}, 0.1).nodes, 3);
  EXPECT_EQ(choose_rule({}, 0.1).subintervals, 1);
  const QuadratureRule slow = choose_rule({10.0, 1e300}, 1e-3), fast = choose_rule({10.0, 1e300}, 0.1);
  EXPECT_LT(slow.nodes * slow.subintervals, fast.nodes * fast.subintervals);
  EXPECT_GT(choose_rule({1000.0, 1e300}, 0.1).subintervals, 1);
}

Vec3<double> rounded(const Vec3<Real>& v) {
  return test::to_double(v);
}
double diff(const Vec3<Real>& a, const Vec3<Real>& b) {
  return test::norm(rounded(a) - rounded(b));
}

// "Relative" is to the increment's scale, max(|Δ|, h · max|integrand|): over an interval where an oscillation
// cancels (sculling at 10 Hz integrates a 5 Hz roll rate over exactly half a period) |Δ| itself is near zero
// and no finite precision could meet a bound relative to it. Where nothing cancels (|Δ| ≥ h max|integrand|/2)
// the change is also reported relative to |Δ| alone.
TEST(ReferenceQuadrature, DoublingNodesOrPiecesMovesNoIncrementByMoreThan1em15) {
  double worst = 0, worst_strict = 0;
  test::for_each_motion([&](const auto& m) {
    using M = std::decay_t<decltype(m)>;
    const TrajectoryOf<M> tr(m);
    double worst_m = 0, strict_m = 0;
    for (const double rate : {10.0, 100.0, 1000.0, 10000.0}) {
      const QuadratureRule r = choose_rule(tr.spectrum(), 1.0 / rate);
      const QuadratureRule r_nodes{std::min(64, 2 * r.nodes), r.subintervals},
          r_pieces{r.nodes, 2 * r.subintervals};
      for (const double t_start : {0.0, 0.9 * M::kDefaultDuration}) {
        const long k0 = static_cast<long>(t_start * rate);
        for (long k = k0; k < k0 + 12; ++k) {
          const Real a = epoch(0.0, rate, k), b = epoch(0.0, rate, k + 1);
          const Increments i1 = integrate(tr, a, b, r), i2 = integrate(tr, a, b, r_nodes),
                           i3 = integrate(tr, a, b, r_pieces);
          double w_max = 0, f_max = 0;
          for (int j = 0; j <= 8; ++j) {
            const Kinematics kin = tr.at(a + (b - a) * j / 8);
            w_max = std::max(w_max, norm(kin.w_ib_b));
            f_max = std::max(f_max, norm(kin.f_b));
          }
          const double h = double(b - a);
          const double s_theta = std::max(norm(i1.dtheta), h * w_max),
                       s_vel = std::max(norm(i1.dvel), h * f_max);
          const double d_theta = std::max(diff(i1.dtheta, i2.dtheta), diff(i1.dtheta, i3.dtheta));
          const double d_vel = std::max(diff(i1.dvel, i2.dvel), diff(i1.dvel, i3.dvel));
          const double e = std::max(d_theta / s_theta, d_vel / s_vel);
          worst_m = std::max(worst_m, e);
          if (norm(i1.dtheta) >= 0.5 * h * w_max)
            strict_m = std::max(strict_m, d_theta / norm(i1.dtheta));
          if (norm(i1.dvel) >= 0.5 * h * f_max)
            strict_m = std::max(strict_m, d_vel / norm(i1.dvel));
          EXPECT_LE(e, 1e-15) << M::kName << " rate " << rate << " t " << double(a) << " rule " << r.nodes
                              << "x" << r.subintervals;
        }
      }
    }
    std::printf(
        "[ measured ] %-14s doubling nodes or pieces: max change %.2e of the scale, %.2e of |increment| "
        "where nothing cancels\n",
        M::kName, worst_m, strict_m);
    worst = std::max(worst, worst_m);
    worst_strict = std::max(worst_strict, strict_m);
  });
  std::printf("[ measured ] all motions: %.2e of the scale, %.2e of |increment|\n", worst, worst_strict);
  EXPECT_LE(worst_strict, 1e-15);
}

}  // namespace
}  // namespace strapbench::reference
