// The N-sample velocity algorithm with second-order terms accumulated per sample
// (velocity/second_order_sculling.hpp): exact for a constant rate and force; on a linear, non-commuting rate
// and force, one update against an independent fine Runge–Kutta solution, its error order in h (5 per
// update) against the first-order rotation term's (3) and the exact-on-totals term's (4), and its growth
// with N at a fixed sample interval (∝ N, the per-sample error summed) against theirs (∝ N^4, N^5).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "motion_support.hpp"
#include "strapbench/attitude/quaternion_attitude.hpp"
#include "strapbench/attitude/taylor_attitude.hpp"
#include "strapbench/velocity/sculling.hpp"
#include "strapbench/velocity/second_order_sculling.hpp"

namespace strapbench {
namespace {

// ω = a + b t, f = c + d t: the rate turns, so α, β and f do not commute.
// g_rate_scale scales ω: the second-order terms go as its square, the third-order ones as its cube.
const Vec3<double> kA{0.8, -0.5, 0.3}, kB{3.0, -4.0, 2.0}, kC{1.0, 2.0, -9.8}, kD{5.0, -3.0, 8.0};
double g_rate_scale = 1.0;
Vec3<double> w_of(double t) {
  return g_rate_scale * (kA + kB * t);
}
Vec3<double> f_of(double t) {
  return kC + kD * t;
}
Increment<double> increment(double t0, double t1) {
  const double h = t1 - t0, m2 = 0.5 * (t1 * t1 - t0 * t0);
  return {g_rate_scale * (kA * h + kB * m2), kC * h + kD * m2, h};
}

// ∫ C_{b(t)}^{b(t0)} f dt over [t0, t1] by classical RK4 on q̇ = ½ q ⊗ ω, v̇ = C(q) f with n steps.
Vec3<double> rk4_body_dv(double t0, double t1, int n) {
  Quat<double> q = Quat<double>::identity();
  Vec3<double> v = Vec3<double>::zero();
  test::rk4_attitude_velocity(w_of, f_of, t0, t1, n, q, v);
  return v;
}

// |Δv_b − truth| of one update of N samples of length h starting at t = 0.1, the previous sample before it.
template <class Scul, std::size_t N>
double update_error(double h) {
  const double t0 = 0.1;
  NavState<double> s = NavState<double>::initial(Quat<double>::identity(), Vec3<double>::zero(), 0, 0, 0);
  const Increment<double> prev = increment(t0 - h, t0);
  s.dtheta_prev = prev.dtheta;
  s.dvel_prev = prev.dvel;
  std::array<Increment<double>, N> in;
  for (std::size_t i = 0; i < N; ++i)
    in[i] = increment(t0 + i * h, t0 + (i + 1) * h);
  const Vec3<double> dv = Scul::body_dv(s, std::span<const Increment<double>, N>(in));
  return std::sqrt(norm2(dv - rk4_body_dv(t0, t0 + N * h, 400)));
}

template <class Scul, std::size_t N>
double order(const char* name, double h) {
  const double e1 = update_error<Scul, N>(h), e2 = update_error<Scul, N>(h / 2);
  std::printf("  %-28s h=%.4f error %.3e, h/2 %.3e: order %.2f\n", name, h, e1, e2, std::log2(e1 / e2));
  return std::log2(e1 / e2);
}

TEST(SecondOrderSculling, ExactForConstantRateAndForce) {
  const Vec3<double> w{0.7, -1.1, 0.4}, f{3.0, -1.0, -9.8};
  auto check = [&](auto tag, double h) {
    constexpr std::size_t N = decltype(tag)::value;
    const Vec3<double> dv = test::constant_body_dv<sculling::SecondOrder<N>, N>(w, f, h);
    // The closed form in long double: 1 − cos x in double would cost it ≈ 1e-14 at x = 5e-3.
    using L = long double;
    const L T = L(N) * h, x = std::sqrt(L(norm2(w))) * T;
    const L cc = (1 - std::cos(x)) / (x * x), ss = (1 - std::sin(x) / x) / (x * x);
    const Vec3<double> th = w * double(T), v = f * double(T), c = cross(th, v), cc2 = cross(th, c);
    const Vec3<double> exact{double(v.x + cc * c.x + ss * cc2.x), double(v.y + cc * c.y + ss * cc2.y),
                             double(v.z + cc * c.z + ss * cc2.z)};
    const double rel = std::sqrt(norm2(dv - exact) / norm2(v));
    EXPECT_LT(rel, 2e-15) << N << " samples, h = " << h;
  };
  for (double h : {0.002, 0.02, 0.05}) {
    check(std::integral_constant<std::size_t, 2>{}, h);
    check(std::integral_constant<std::size_t, 3>{}, h);
    check(std::integral_constant<std::size_t, 4>{}, h);
    check(std::integral_constant<std::size_t, 5>{}, h);
  }
}

TEST(SecondOrderSculling, ErrorOrderOnLinearRatesAgainstRungeKutta) {
  // One update's error: the first-order ½ α × υ leaves ⅙ α × (α × υ) ∝ T³; the exact term on the totals
  // leaves the non-constant second-order part ∝ Ω Ω̇ f T⁴; the per-sample accumulation leaves O(h⁵).
  const double h = 0.01;
  EXPECT_NEAR((order<sculling::MultiSample<4>, 4>("4-sample, 1/2 a x u", h)), 3.0, 0.15);
  EXPECT_NEAR((order<sculling::MultiSample<4, rotation::Exact>, 4>("4-sample, exact on totals", h)), 4.0,
              0.15);
  EXPECT_NEAR((order<sculling::SecondOrder<4, false>, 4>("4-sample, second order per sample", h)), 5.0, 0.3);
  EXPECT_NEAR((order<sculling::SecondOrder<2, false>, 2>("2-sample, second order per sample", h)), 5.0, 0.3);
  EXPECT_NEAR((order<sculling::SecondOrder<4>, 4>("4-sample, all per sample (recursive)", h)), 5.0, 0.3);
}

TEST(SecondOrderSculling, WhatRemainsIsThirdOrderInAngle) {
  // Scaling ω by 1/10 (f unchanged): the exact-on-totals term's error, second order in angle, falls 100×;
  // the per-sample form's falls 1000×: its second-order part is below its third-order one (Ω² Ω̇ f T⁵ per
  // update, the only place the update interval T = N h is left). At fixed h, N = 2 → 4 multiplies that
  // residue by ≈ 2⁵ and the exact-on-totals error by 2⁴; the per-sample form stays > 20× better at N = 4.
  const double h = 0.005;
  auto errors = [&](double scale) {
    g_rate_scale = scale;
    const std::array<double, 4> e{update_error<sculling::SecondOrder<4, false>, 4>(h),
                                  update_error<sculling::MultiSample<4, rotation::Exact>, 4>(h),
                                  update_error<sculling::SecondOrder<2, false>, 2>(h),
                                  update_error<sculling::MultiSample<2, rotation::Exact>, 2>(h)};
    g_rate_scale = 1.0;
    std::printf("  |w| x %.2f, h=%.3f: N=4 second order %.3e, exact on totals %.3e; N=2 %.3e, %.3e\n", scale,
                h, e[0], e[1], e[2], e[3]);
    return e;
  };
  const auto big = errors(1.0), small = errors(0.1);
  std::printf("  falls by (|w| / 10): second order %.0f, exact on totals %.0f; N=4 gain %.1f\n",
              big[0] / small[0], big[1] / small[1], big[1] / big[0]);
  EXPECT_NEAR(std::log10(big[0] / small[0]), 3.0, 0.1);
  EXPECT_NEAR(std::log10(big[1] / small[1]), 2.0, 0.1);
  EXPECT_GT(big[1] / big[0], 20.0);
}

TEST(SecondOrderSculling, ClassicalScullingKeepsTheNSampleClosedForm) {
  // Classical sculling is first order in A: the second-order terms must leave ρ_N A B (ΩT)^{2N} as it is.
  const test::ClassicalSculling m{1e-3, 1.0, 2.0 * M_PI};
  auto rate = [&](auto tag, int per_period) {
    constexpr std::size_t N = decltype(tag)::value;
    using Att = attitude::Quaternion<coning::None>;
    const auto r = test::run_inertial<Att, sculling::SecondOrder<N, false>, N>(
        m, per_period, 100, Vec3<double>{0, 0, m.rectified_rate()});
    return -r.velocity_error.z / r.t;
  };
  const int p2 = 16, p3 = 6;
  const double x2 = 2 * M_PI / p2, x3 = 2 * M_PI / p3;
  const double e2 = rate(std::integral_constant<std::size_t, 2>{}, p2),
               e2h = rate(std::integral_constant<std::size_t, 2>{}, 2 * p2);
  const double e3 = rate(std::integral_constant<std::size_t, 3>{}, p3),
               e3h = rate(std::integral_constant<std::size_t, 3>{}, 2 * p3);
  const double t2 = m.A * m.B * std::pow(x2, 4) / 960.0, t3 = m.A * m.B * std::pow(x3, 6) / 204120.0;
  std::printf(
      "  2-sample: ratio to rho_2 A B (OmegaT)^4 %.4f, order %.3f; 3-sample: ratio %.4f, order %.3f\n",
      e2 / t2, std::log2(e2 / e2h), e3 / t3, std::log2(e3 / e3h));
  EXPECT_NEAR(e2 / t2, 1.0, 0.05);
  EXPECT_NEAR(std::log2(e2 / e2h), (sculling::SecondOrder<2, false>::kOrder), 0.15);
  EXPECT_NEAR(e3 / t3, 1.0, 0.05);
  EXPECT_NEAR(std::log2(e3 / e3h), (sculling::SecondOrder<3, false>::kOrder), 0.15);
}

TEST(SecondOrderSculling, RecursiveFormHasTheSeedsClassicalScullingInTheSampleInterval) {
  // The catalogue's choice (kRecursive): one-plus-previous sculling per sample inside the update, so the
  // classical sculling error rate is A B (Ωh)⁴/60 with h the sample interval, for every N.
  const test::ClassicalSculling m{1e-3, 1.0, 2.0 * M_PI};
  auto rate = [&](auto tag, int per_period) {
    constexpr std::size_t N = decltype(tag)::value;
    using Att = attitude::Quaternion<coning::None>;
    const auto r = test::run_inertial<Att, sculling::SecondOrder<N>, N>(
        m, per_period, 100, Vec3<double>{0, 0, m.rectified_rate()});
    return -r.velocity_error.z / r.t;
  };
  const int per_sample_period = 32;  // Ωh = 2π/32
  const double theory = m.A * m.B * std::pow(2 * M_PI / per_sample_period, 4) / 60.0;
  const double e2 = rate(std::integral_constant<std::size_t, 2>{}, per_sample_period / 2),
               e4 = rate(std::integral_constant<std::size_t, 4>{}, per_sample_period / 4),
               e4h = rate(std::integral_constant<std::size_t, 4>{}, per_sample_period / 2);
  std::printf("  recursive: N=2 ratio to A B (Omega h)^4/60 %.4f, N=4 %.4f, order in h %.3f (declared %d)\n",
              e2 / theory, e4 / theory, std::log2(e4 / e4h), sculling::SecondOrder<4>::kOrder);
  EXPECT_NEAR(e2 / theory, 1.0, 0.05);
  EXPECT_NEAR(e4 / theory, 1.0, 0.05);
  EXPECT_NEAR(std::log2(e4 / e4h), sculling::SecondOrder<4>::kOrder, 0.15);
}

}  // namespace
}  // namespace strapbench
