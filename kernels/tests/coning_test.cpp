// Coning compensation: exactness for a constant rate, the classical coning drift of every form against its
// closed form ρ_N α² Ω (ΩT)^{2N}, and the declared order by step halving.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "motion_support.hpp"
#include "strapbench/attitude/quaternion_attitude.hpp"
#include "strapbench/attitude/taylor_attitude.hpp"
#include "strapbench/velocity/sculling.hpp"

namespace strapbench {
namespace {

using test::ClassicalConing;

template <class Coning>
using QuatAtt = attitude::Quaternion<Coning>;
using NoScul = sculling::None<>;

TEST(ClassicalConingMotion, RateIsTwiceConjugateTimesDerivative) {
  // The increments' closed form rests on ω = 2 q* ⊗ q̇; check it by central differences of q(t).
  const ClassicalConing m{0.3, 2.0};
  for (double t : {0.0, 0.4, 1.7}) {
    const double e = 1e-5;
    const Quat<double> qa = m.q(t - e), qb = m.q(t + e), q = m.q(t);
    const Quat<double> dq{(qb.w - qa.w) / (2 * e), (qb.x - qa.x) / (2 * e), (qb.y - qa.y) / (2 * e),
                          (qb.z - qa.z) / (2 * e)};
    const Quat<double> w = conj(q) * dq;
    const Vec3<double> r = m.rate(t);
    EXPECT_NEAR(2 * w.w, 0.0, 1e-9);
    EXPECT_NEAR(2 * w.x, r.x, 1e-9);
    EXPECT_NEAR(2 * w.y, r.y, 1e-9);
    EXPECT_NEAR(2 * w.z, r.z, 1e-9);
  }
  // And the increments integrate that rate (Simpson on a fine grid).
  const Increment<double> in = m.increment(0.2, 0.5);
  Vec3<double> sum = Vec3<double>::zero();
  const int n = 2000;
  for (int i = 0; i <= n; ++i) {
    const double wgt = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
    sum += (wgt * 0.3 / (3.0 * n)) * m.rate(0.2 + 0.3 * i / n);
  }
  EXPECT_NEAR(sum.x, in.dtheta.x, 1e-13);
  EXPECT_NEAR(sum.y, in.dtheta.y, 1e-13);
  EXPECT_NEAR(sum.z, in.dtheta.z, 1e-13);
}

// Constant rate: every cross-product term vanishes and ϕ = ωT; the exact q(ϕ) is then the exact rotation.
template <class Att, std::size_t N>
double constant_rate_error(const Vec3<double>& w, double h) {
  NavState<double> s = NavState<double>::initial(Quat<double>::identity(), Vec3<double>::zero(), 0, 0, 0);
  s.dtheta_prev = w * h;
  std::array<Increment<double>, N> in;
  for (auto& m : in)
    m = {w * h, Vec3<double>::zero(), h};
  const int updates = 50;
  for (int k = 0; k < updates; ++k)
    Att::update(s, std::span<const Increment<double>, N>(in), Vec3<double>::zero());
  return test::attitude_error(s.q_bn, quat_from_rotvec(w * (updates * N * h)));
}

TEST(Coning, EveryFormIsExactForAConstantRate) {
  const Vec3<double> w{0.7, -1.1, 0.4};  // |ω| ≈ 1.4 rad/s, ≈ 0.014-0.07 rad per update
  const double h = 0.01, tol = 2e-15;
  EXPECT_LT((constant_rate_error<QuatAtt<coning::None>, 1>(w, h)), tol);
  EXPECT_LT((constant_rate_error<QuatAtt<coning::OnePlusPrevious>, 1>(w, h)), tol);
  EXPECT_LT((constant_rate_error<QuatAtt<coning::MultiSample<2>>, 2>(w, h)), tol);
  EXPECT_LT((constant_rate_error<QuatAtt<coning::MultiSample<3>>, 3>(w, h)), tol);
  EXPECT_LT((constant_rate_error<QuatAtt<coning::MultiSample<4>>, 4>(w, h)), tol);
  EXPECT_LT((constant_rate_error<QuatAtt<coning::MultiSample<5>>, 5>(w, h)), tol);
  EXPECT_LT((constant_rate_error<attitude::PolynomialTaylor<4>, 4>(w, h)), tol);
  EXPECT_LT((constant_rate_error<attitude::PolynomialTaylor<6>, 6>(w, h)), tol);
}

TEST(Coning, ZeroRotationIsExactlyIdentity) {
  NavState<double> s =
      NavState<double>::initial(Quat<double>{0.5, 0.5, -0.5, 0.5}, Vec3<double>::zero(), 0, 0, 0);
  const std::array<Increment<double>, 4> in{};
  attitude::PolynomialTaylor<4>::update(s, std::span<const Increment<double>, 4>(in), Vec3<double>::zero());
  EXPECT_EQ(s.q_bn.w, 0.5);
  EXPECT_EQ(s.q_bn.y, -0.5);
  QuatAtt<coning::MultiSample<4>>::update(s, std::span<const Increment<double>, 4>(in), Vec3<double>::zero());
  EXPECT_EQ(s.q_bn.x, 0.5);
  EXPECT_EQ(s.q_bn.z, 0.5);
}

// Classical coning drift [rad/s] of an attitude algorithm over whole coning periods.
template <class Att, std::size_t N>
double drift(const ClassicalConing& m, int per_period, int periods) {
  const auto r = test::run_inertial<Att, NoScul, N>(m, per_period, periods, Vec3<double>::zero());
  return r.attitude_error / r.t;
}

// The closed form ε_N = ρ_N α² Ω (ΩT)^{2N} is the part of the drift second order in α. Every cross-product
// form also drifts at fourth order in α, from the rotation vector's third-order terms that none of them
// models (measured below; at α = 0.1 it is 10⁴ times ε_4). So each case takes α small enough for that term
// to be ≲ 1% of ε_N and ΩT where the leading term of ε_N is within 3% of the whole, with the drift per update
// still ≥ 5e-15 rad (tens of times the rounding of one update).
template <std::size_t N, class Coning>
void check_drift(double rho, double alpha, int per_period, const char* name) {
  const ClassicalConing m{alpha, 2.0 * M_PI};  // 1 Hz
  const double x = 2.0 * M_PI / per_period;
  const double expected = rho * alpha * alpha * m.Omega * std::pow(x, 2 * N);
  const double measured = drift<QuatAtt<Coning>, N>(m, per_period, 200);
  std::printf("  %-18s N=%zu alpha=%.0e OmegaT=%.3f drift=%.4e theory=%.4e ratio=%.4f\n", name, N, alpha, x,
              measured, expected, measured / expected);
  EXPECT_NEAR(measured / expected, 1.0, 0.05) << name;
}

TEST(Coning, ClassicalDriftMatchesTheClosedForm) {
  check_drift<1, coning::None>(1.0 / 12.0, 0.02, 32, "none (rho_1)");
  check_drift<2, coning::MultiSample<2>>(1.0 / 960.0, 0.02, 16, "2-sample (rho_2)");
  check_drift<3, coning::MultiSample<3>>(1.0 / 204120.0, 3e-3, 8, "3-sample (rho_3)");
  check_drift<4, coning::MultiSample<4>>(1.0 / 82575360.0, 3e-4, 5, "4-sample (rho_4)");
}

TEST(Coning, OnePlusPreviousDriftsOneSixtiethOfOmegaHToTheFourth) {
  const ClassicalConing m{0.02, 2.0 * M_PI};
  const int per_period = 32;
  const double x = 2.0 * M_PI / per_period;  // Ωh
  const double expected = m.alpha * m.alpha * m.Omega * std::pow(x, 4) / 60.0;
  const double measured = drift<QuatAtt<coning::OnePlusPrevious>, 1>(m, per_period, 200);
  std::printf("  one-plus-previous Omega h=%.3f drift=%.4e theory=%.4e ratio=%.4f\n", x, measured, expected,
              measured / expected);
  EXPECT_NEAR(measured / expected, 1.0, 0.05);
}

TEST(Coning, ThirdOrderDriftScalesAsAlphaToTheFourth) {
  // At α = 0.1 the 4-sample form's drift is no longer its ρ_4 term but the α⁴ term shared by all
  // cross-product forms: halving α divides it by 16; halving ΩT by ≈ 2^4.3 (printed, not a claim).
  const ClassicalConing a{0.1, 2.0 * M_PI}, b{0.05, 2.0 * M_PI};
  const double d_a = drift<QuatAtt<coning::MultiSample<4>>, 4>(a, 16, 50);
  const double d_b = drift<QuatAtt<coning::MultiSample<4>>, 4>(b, 16, 50);
  const double d_c = drift<QuatAtt<coning::MultiSample<4>>, 4>(a, 32, 50);
  const double x = 2.0 * M_PI / 16;
  std::printf("  4-sample alpha=0.1 OmegaT=%.3f drift=%.4e; alpha/2: /%.2f, OmegaT/2: /%.2f\n", x, d_a,
              d_a / d_b, d_a / d_c);
  EXPECT_NEAR(d_a / d_b, 16.0, 1.0);
  EXPECT_GT(d_a / (1.0 / 82575360.0 * 0.01 * a.Omega * std::pow(x, 8)), 1e3);  // not the ρ_4 term
}

// The second-order part of one update's error, from the rotation vector itself: with the closed-form
// increments, ϕ_x − ∫ω_x − ½ sin²α (ΩT − sin ΩT) is the whole O(α²) error, free of the α⁴ term, so ρ_N and
// the order can be checked for every N (ρ_5 = 1/54140625000 from the same series as the others).
template <class Coning, std::size_t N>
double second_order_error(double x) {
  const ClassicalConing m{0.1, 1.0};
  const double h = x / N;
  NavState<double> s = test::inertial_initial(m, h);
  const auto in = test::samples<N>(m, 0, h);
  const Vec3<double> phi = Coning::rotation_vector(s, std::span<const Increment<double>, N>(in));
  const double sa = std::sin(m.alpha);
  const double truth = -2.0 * std::pow(std::sin(0.5 * m.alpha), 2) * x + 0.5 * sa * sa * (x - std::sin(x));
  return (phi.x - truth) / (sa * sa);
}

template <class Coning, std::size_t N>
void check_second_order(double rho, int order, double x, const char* name) {
  const double e1 = second_order_error<Coning, N>(x), e2 = second_order_error<Coning, N>(0.5 * x);
  const double expected = -rho * std::pow(x, order + 1);
  const double measured_order = std::log2(e1 / e2) - 1.0;  // per update x^{p+1}; drift per unit time x^p
  std::printf("  %-18s OmegaT=%.2f error/theory=%.4f order %.3f (declared %d)\n", name, x, e1 / expected,
              measured_order, order);
  EXPECT_NEAR(e1 / expected, 1.0, 0.05) << name;
  EXPECT_NEAR(measured_order, order, 0.1) << name;
}

TEST(Coning, SecondOrderErrorOfOneUpdateAndItsOrder) {
  check_second_order<coning::None, 1>(1.0 / 12.0, coning::None::kOrder, 0.2, "none");
  check_second_order<coning::OnePlusPrevious, 1>(1.0 / 60.0, coning::OnePlusPrevious::kOrder, 0.2,
                                                 "one-plus-previous");
  check_second_order<coning::MultiSample<2>, 2>(1.0 / 960.0, coning::MultiSample<2>::kOrder, 0.4, "2-sample");
  check_second_order<coning::MultiSample<3>, 3>(1.0 / 204120.0, coning::MultiSample<3>::kOrder, 0.6,
                                                "3-sample");
  check_second_order<coning::MultiSample<4>, 4>(1.0 / 82575360.0, coning::MultiSample<4>::kOrder, 0.8,
                                                "4-sample");
  check_second_order<coning::MultiSample<5>, 5>(1.0 / 54140625000.0, coning::MultiSample<5>::kOrder, 1.0,
                                                "5-sample");
}

// Order by halving of the whole drift, where the ρ_N term dominates and is well above rounding.
TEST(Coning, DeclaredOrderOfTheDriftByStepHalving) {
  const ClassicalConing low{0.02, 2.0 * M_PI}, tiny{3e-3, 2.0 * M_PI};
  auto order = [](double d1, double d2) { return std::log2(d1 / d2); };
  const double o1 =
      order(drift<QuatAtt<coning::None>, 1>(low, 32, 20), drift<QuatAtt<coning::None>, 1>(low, 64, 20));
  const double op = order(drift<QuatAtt<coning::OnePlusPrevious>, 1>(low, 16, 20),
                          drift<QuatAtt<coning::OnePlusPrevious>, 1>(low, 32, 20));
  const double o2 = order(drift<QuatAtt<coning::MultiSample<2>>, 2>(low, 8, 20),
                          drift<QuatAtt<coning::MultiSample<2>>, 2>(low, 16, 20));
  const double o3 = order(drift<QuatAtt<coning::MultiSample<3>>, 3>(tiny, 5, 40),
                          drift<QuatAtt<coning::MultiSample<3>>, 3>(tiny, 10, 40));
  std::printf("  drift orders: none %.3f, one-plus-previous %.3f, 2-sample %.3f, 3-sample %.3f\n", o1, op, o2,
              o3);
  EXPECT_NEAR(o1, 2.0, 0.15);
  EXPECT_NEAR(op, 4.0, 0.15);
  EXPECT_NEAR(o2, 4.0, 0.15);
  EXPECT_NEAR(o3, 6.0, 0.3);
}

}  // namespace
}  // namespace strapbench
