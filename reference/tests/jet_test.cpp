// The jets against closed-form derivatives, and the long-double argument reduction against sinl/cosl.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "strapbench/reference/jet.hpp"

namespace strapbench::reference {
namespace {

using J = Jet<Real, 3>;

// f and its derivatives f', f'', f''' at t, checked against the jet's coefficients.
void expect_derivs(const J& j, Real f0, Real f1, Real f2, Real f3, double tol) {
  EXPECT_NEAR(static_cast<double>(j.derivative(0)), static_cast<double>(f0),
              tol * (1 + std::abs((double)f0)));
  EXPECT_NEAR(static_cast<double>(j.derivative(1)), static_cast<double>(f1),
              tol * (1 + std::abs((double)f1)));
  EXPECT_NEAR(static_cast<double>(j.derivative(2)), static_cast<double>(f2),
              tol * (1 + std::abs((double)f2)));
  EXPECT_NEAR(static_cast<double>(j.derivative(3)), static_cast<double>(f3),
              tol * (1 + std::abs((double)f3)));
}

TEST(ReferenceJet, ElementaryFunctionsMatchClosedFormDerivatives) {
  const Real t = 0.7L;
  const J x = J::variable(t);
  const double tol = 1e-15;
  // sin(3t)
  expect_derivs(sin(3 * x), std::sin(3 * t), 3 * std::cos(3 * t), -9 * std::sin(3 * t), -27 * std::cos(3 * t),
                tol);
  // exp(2t)
  const Real e = std::exp(2 * t);
  expect_derivs(exp(2 * x), e, 2 * e, 4 * e, 8 * e, tol);
  // sqrt(t): t^{1/2}, ½ t^{−1/2}, −¼ t^{−3/2}, ⅜ t^{−5/2}
  expect_derivs(sqrt(x), std::sqrt(t), 0.5L / std::sqrt(t), -0.25L * std::pow(t, -1.5L),
                0.375L * std::pow(t, -2.5L), tol);
  // log(t)
  expect_derivs(log(x), std::log(t), 1 / t, -1 / (t * t), 2 / (t * t * t), tol);
  // 1/(1+t²) through division
  const Real d = 1 + t * t;
  expect_derivs(J(1) / (1 + x * x), 1 / d, -2 * t / (d * d), (6 * t * t - 2) / (d * d * d),
                24 * t * (1 - t * t) / (d * d * d * d), tol);
  // tanh(t): y' = 1 − y², y'' = −2 y y', y''' = −2 (y'² + y y'')
  const Real y = std::tanh(t), y1 = 1 - y * y, y2 = -2 * y * y1, y3 = -2 * (y1 * y1 + y * y2);
  expect_derivs(tanh(x), y, y1, y2, y3, tol);
  // atan(t): 1/(1+t²), −2t/(1+t²)², (6t² − 2)/(1+t²)³
  expect_derivs(atan(x), std::atan(t), 1 / d, -2 * t / (d * d), (6 * t * t - 2) / (d * d * d), tol);
  // atan2(sin t, cos t) = t
  expect_derivs(atan2(sin(x), cos(x)), t, 1, 0, 0, tol);
  // atanh(t/2): ½/(1 − t²/4) ...; check by the identity atanh(u) = ½ log((1+u)/(1−u))
  const J a = atanh(0.5 * x), b = 0.5 * log((1 + 0.5 * x) / (1 - 0.5 * x));
  for (int k = 0; k <= 3; ++k)
    EXPECT_NEAR(double(a.c[k]), double(b.c[k]), 1e-15);
  // log1p(t³): derivative 3t²/(1 + t³), checked against log(1 + t³)
  const J l1 = log1p(x * x * x), l2 = log(J(1) + x * x * x);
  for (int k = 0; k <= 3; ++k)
    EXPECT_NEAR(double(l1.c[k]), double(l2.c[k]), 1e-15);
}

TEST(ReferenceJet, NestedJetGivesDerivativeOfDerivative) {
  // f(u) = sin(u²) at u = s(t) = t³: d/dt [f'(s(t))] = f''(s) s'.
  const Real t = 0.9L;
  using J2 = Jet<Real, 2>;
  const J2 s = J2::variable(t) * J2::variable(t) * J2::variable(t);
  const auto fj = taylor<1>([](const auto& u) { return sin(u * u); }, s);
  const J2 fprime = fj.c[1];  // f'(s(t)) as a jet in t
  const Real sv = t * t * t;
  const Real f1 = 2 * sv * std::cos(sv * sv);
  const Real f2 = 2 * std::cos(sv * sv) - 4 * sv * sv * std::sin(sv * sv);
  EXPECT_NEAR(double(fprime.c[0]), double(f1), 1e-15);
  EXPECT_NEAR(double(fprime.c[1]), double(f2 * 3 * t * t), 1e-14);
}

TEST(ReferenceJet, ReducedSinCosIsAccurateForLargeArguments) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<long double> u(-1e6L, 1e6L);
  for (int i = 0; i < 2000; ++i) {
    const Real x = u(rng);
    const auto [s, c] = sin_cos(x);
    EXPECT_NEAR(double(s), double(sinl(x)), 3e-16);
    EXPECT_NEAR(double(c), double(cosl(x)), 3e-16);
  }
}

}  // namespace
}  // namespace strapbench::reference
