// The high-order algorithms (polynomial fit + Taylor series): exact for polynomial rates, against an
// independent fine Runge–Kutta solution; their classical coning and sculling orders; what they buy over
// quat4.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "motion_support.hpp"
#include "strapbench/attitude/quaternion_attitude.hpp"
#include "strapbench/attitude/taylor_attitude.hpp"
#include "strapbench/velocity/sculling.hpp"
#include "strapbench/velocity/taylor_velocity.hpp"

namespace strapbench {
namespace {

// A cubic, non-commuting body rate and specific force over [0, T].
Vec3<double> w_of(double t) {
  return {0.8 + 3.0 * t - 20.0 * t * t, -0.5 + 40.0 * t * t * t, 0.3 - 2.0 * t};
}
Vec3<double> f_of(double t) {
  return {1.0 - 5.0 * t * t, 2.0 + 30.0 * t, -9.8 + 100.0 * t * t * t};
}
Vec3<double> w_int(double a, double b) {  // ∫ w dt
  auto F = [](double t) {
    return Vec3<double>{0.8 * t + 1.5 * t * t - 20.0 / 3 * t * t * t, -0.5 * t + 10.0 * t * t * t * t,
                        0.3 * t - t * t};
  };
  return F(b) - F(a);
}
Vec3<double> f_int(double a, double b) {
  auto F = [](double t) {
    return Vec3<double>{t - 5.0 / 3 * t * t * t, 2.0 * t + 15.0 * t * t, -9.8 * t + 25.0 * t * t * t * t};
  };
  return F(b) - F(a);
}

TEST(HighOrder, ExactForACubicRateAndForce) {
  const double T = 0.08;  // |ϕ| ≈ 0.1 rad over the update
  Quat<double> q_ref = Quat<double>::identity();
  Vec3<double> v_ref = Vec3<double>::zero();
  test::rk4_attitude_velocity(w_of, f_of, 0.0, T, 256, q_ref,
                              v_ref);  // truncation < 1e-18; more steps would only add rounding
  std::array<Increment<double>, 4> in;
  for (int i = 0; i < 4; ++i)
    in[i] = {w_int(i * T / 4, (i + 1) * T / 4), f_int(i * T / 4, (i + 1) * T / 4), T / 4};
  NavState<double> s = NavState<double>::initial(Quat<double>::identity(), Vec3<double>::zero(), 0, 0, 0);
  const std::span<const Increment<double>, 4> sp(in);
  const Vec3<double> dv = sculling::PolynomialTaylor<4>::body_dv(s, sp);
  attitude::PolynomialTaylor<4>::update(s, sp, Vec3<double>::zero());
  const double att = test::attitude_error(s.q_bn, normalized(q_ref));
  const double vel = std::sqrt(norm2(dv - v_ref) / norm2(v_ref));
  // For contrast: the 4-sample compressed forms on the same increments.
  NavState<double> c = NavState<double>::initial(Quat<double>::identity(), Vec3<double>::zero(), 0, 0, 0);
  const Vec3<double> dv4 = sculling::MultiSample<4>::body_dv(c, sp);
  attitude::Quaternion<coning::MultiSample<4>>::update(c, sp, Vec3<double>::zero());
  std::printf(
      "  cubic rate, one update: taylor4 attitude %.2e rad, velocity %.2e rel; quat4 %.2e rad, %.2e rel\n",
      att, vel, test::attitude_error(c.q_bn, normalized(q_ref)),
      std::sqrt(norm2(dv4 - v_ref) / norm2(v_ref)));
  EXPECT_LT(att, 1e-15);
  EXPECT_LT(vel, 1e-14);
}

template <class Att, class Scul, std::size_t N>
double coning_drift(double alpha, int per_period) {
  const test::ClassicalConing m{alpha, 2.0 * M_PI};
  const auto r = test::run_inertial<Att, Scul, N>(m, per_period, 50, Vec3<double>::zero());
  return r.attitude_error / r.t;
}

TEST(HighOrder, ClassicalConingOrderAndTheAlphaFourFloorItDoesNotHave) {
  // α = 0.1 rad, where the compressed forms are limited by the α⁴ term they do not model (coning_test.cpp)
  // and the Taylor series, which models every order, is not.
  using Taylor = attitude::PolynomialTaylor<4>;
  using Quat4 = attitude::Quaternion<coning::MultiSample<4>>;
  const double t1 = coning_drift<Taylor, sculling::None<>, 4>(0.1, 16);
  const double t2 = coning_drift<Taylor, sculling::None<>, 4>(0.1, 32);
  const double c2 = coning_drift<Quat4, sculling::None<>, 4>(0.1, 32);
  std::printf("  alpha=0.1 OmegaT=%.3f: taylor4 drift %.3e, quat4 %.3e; taylor4 order %.3f\n", 2 * M_PI / 32,
              t2, c2, std::log2(t1 / t2));
  EXPECT_NEAR(std::log2(t1 / t2), Taylor::kConingOrder, 0.3);
  EXPECT_LT(t2, 0.1 * c2);
}

TEST(HighOrder, ClassicalScullingOrder) {
  const test::ClassicalSculling m{1e-3, 1.0, 2.0 * M_PI};
  using Att = attitude::Quaternion<coning::None>;
  auto rate = [&](int per_period) {
    const auto r = test::run_inertial<Att, sculling::PolynomialTaylor<4>, 4>(
        m, per_period, 100, Vec3<double>{0, 0, m.rectified_rate()});
    return std::abs(r.velocity_error.z) / r.t;
  };
  const double e1 = rate(6), e2 = rate(12);
  std::printf("  classical sculling taylor4: OmegaT=%.3f error %.3e, order %.3f\n", 2 * M_PI / 6, e1,
              std::log2(e1 / e2));
  EXPECT_NEAR(std::log2(e1 / e2), sculling::PolynomialTaylor<4>::kOrder, 0.3);
}

}  // namespace
}  // namespace strapbench
