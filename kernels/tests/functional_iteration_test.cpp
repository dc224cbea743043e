// The functional-iteration kernels (kernels/functional_iteration.hpp, attitude/chebyshev_picard.hpp): the
// collocation tables against closed forms; exactness for polynomial rates and forces against an independent
// fine Runge–Kutta solution; the declared coning and sculling orders on a rate sweep; the fixed iteration
// counts converged (one more pass changes nothing beyond rounding); scalar = batch lane by lane; lane
// isolation; the census (the same count on any input, no libm trigonometry).
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <utility>

#include <gtest/gtest.h>

#include "motion_support.hpp"
#include "strapbench/attitude/quaternion_attitude.hpp"
#include "strapbench/census/counting.hpp"
#include "strapbench/kernels/functional_iteration.hpp"
#include "strapbench/velocity/sculling.hpp"
#include "test_support.hpp"

namespace strapbench {
namespace {

using test::kDeg;
constexpr double kPi = std::numbers::pi;

TEST(ChebyshevTables, IntegrateAndFitPolynomialsExactly) {
  constexpr auto& tb = chebyshev::kTables<8, 13>;
  double e_int = 0, e_fit = 0, e_node = 0;
  for (int m = 0; m < 13; ++m) {
    e_node = std::max(e_node, std::abs(tb.tau[m] - 0.5 * (1 - std::cos(kPi * m / 12))));
    // ∫_0^τ 13 s^12 ds = τ^13: the interpolant of degree 12 is exact.
    double s = 0;
    for (int j = 0; j < 13; ++j)
      s += tb.integ[m][j] * 13 * std::pow(tb.tau[j], 12);
    e_int = std::max(e_int, std::abs(s - std::pow(tb.tau[m], 13)));
    // Increments of τ^8 over the 8 cells fit the rate 8 τ^7 (degree 7 = M − 1) exactly.
    double r = 0;
    for (int i = 0; i < 8; ++i)
      r += tb.fit[m][i] * (std::pow((i + 1) / 8.0, 8) - std::pow(i / 8.0, 8));
    e_fit = std::max(e_fit, std::abs(r - 8 * std::pow(tb.tau[m], 7)));
  }
  std::printf("  tables M=8 K=13: nodes %.1e, integration of tau^12 %.1e, fit of tau^7 %.1e\n", e_node, e_int,
              e_fit);
  EXPECT_LT(e_node, 2e-16);
  EXPECT_LT(e_int, 1e-15);
  EXPECT_LT(e_fit, 1e-14);
}

// A degree-7, non-commuting body rate and specific force over [0, T].
Vec3<double> w_of(double t) {
  return {0.8 + 3.0 * t - 20.0 * t * t + 4e7 * std::pow(t, 7), -0.5 + 40.0 * t * t * t - 3e5 * std::pow(t, 5),
          0.3 - 2.0 * t + 1e6 * std::pow(t, 6)};
}
Vec3<double> f_of(double t) {
  return {1.0 - 5.0 * t * t + 2e7 * std::pow(t, 7), 2.0 + 30.0 * t, -9.8 + 100.0 * t * t * t};
}
Vec3<double> w_int(double a, double b) {
  auto F = [](double t) {
    return Vec3<double>{0.8 * t + 1.5 * t * t - 20.0 / 3 * t * t * t + 5e6 * std::pow(t, 8),
                        -0.5 * t + 10.0 * std::pow(t, 4) - 5e4 * std::pow(t, 6),
                        0.3 * t - t * t + 1e6 / 7 * std::pow(t, 7)};
  };
  return F(b) - F(a);
}
Vec3<double> f_int(double a, double b) {
  auto F = [](double t) {
    return Vec3<double>{t - 5.0 / 3 * t * t * t + 2.5e6 * std::pow(t, 8), 2.0 * t + 15.0 * t * t,
                        -9.8 * t + 25.0 * std::pow(t, 4)};
  };
  return F(b) - F(a);
}

template <class K>
std::pair<double, double> polynomial_errors(const Quat<double>& q_ref, const Vec3<double>& v_ref,
                                            const std::array<Increment<double>, 8>& in) {
  NavState<double> s = NavState<double>::initial(Quat<double>::identity(), Vec3<double>::zero(), 0, 0, 0);
  const std::span<const Increment<double>, 8> sp(in);
  const Vec3<double> dv = K::velocity_type::sculling_type::body_dv(s, sp);
  K::attitude_type::update(s, sp, Vec3<double>::zero());
  return {test::attitude_error(s.q_bn, normalized(q_ref)), std::sqrt(norm2(dv - v_ref) / norm2(v_ref))};
}

// Exact for a degree-7 rate and force once the collocation resolves the solution: q(τ) is not a polynomial
// ((∫ω)² alone has degree 16), so the degree-(K − 1) collocation truncates it. With a strong degree-7 part
// (ω's t⁷ term 0.84 rad/s at the end) K = 25 is exact to rounding; the catalogue's K = 13, chosen on the
// references' smooth motions (TheFixedIterationCountsHaveConverged: K = 15 changes nothing there), is not.
TEST(FunctionalIteration, ExactForADegreeSevenRateAndForce) {
  const double T = 0.08;  // 8 samples at 100 Hz; |ϕ| ≈ 0.1 rad over the update
  Quat<double> q_ref = Quat<double>::identity();
  Vec3<double> v_ref = Vec3<double>::zero();
  test::rk4_attitude_velocity(w_of, f_of, 0.0, T, 4096, q_ref, v_ref);
  std::array<Increment<double>, 8> in;
  for (int i = 0; i < 8; ++i)
    in[i] = {w_int(i * T / 8, (i + 1) * T / 8), f_int(i * T / 8, (i + 1) * T / 8), T / 8};
  const auto [att, vel] = polynomial_errors<FunctionalIteration<8, 25, 14, 3>>(q_ref, v_ref, in);
  const auto [att13, vel13] = polynomial_errors<FIter8>(q_ref, v_ref, in);
  std::printf(
      "  degree-7 rate and force, one update: K=25 attitude %.2e rad, velocity %.2e rel; "
      "K=13 (fiter8) %.2e rad, %.2e rel\n",
      att, vel, att13, vel13);
  EXPECT_LT(att, 2e-15);
  EXPECT_LT(vel, 1e-14);
}

template <class K>
double coning_drift(double alpha, int per_period) {
  const test::ClassicalConing m{alpha, 2.0 * kPi};
  const auto r = test::run_inertial<typename K::attitude_type, sculling::None<>, K::kSamples>(
      m, per_period, 40, Vec3<double>::zero());
  return r.attitude_error / r.t;
}
template <class K>
double sculling_error(int per_period) {
  const test::ClassicalSculling m{1e-3, 1.0, 2.0 * kPi};
  using Att = attitude::Quaternion<coning::None>;
  const auto r = test::run_inertial<Att, typename K::velocity_type::sculling_type, K::kSamples>(
      m, per_period, 40, Vec3<double>{0, 0, m.rectified_rate()});
  return std::abs(r.velocity_error.z) / r.t;
}

// M = 4 and M = 8 windows; their classical coning and sculling drifts fall as h^{M+2} (α = 0.1 rad; from
// ΩT = 0.79 and 1.57 rad per update, where M = 8 is still above the rounding floor).
struct FIter4 : FunctionalIteration<4, 9, 14, 3> {
  static constexpr KernelInfo kInfo{.name = "fiter4 (test only)",
                                    .description = "",
                                    .source = "",
                                    .coning_order = kConingOrder,
                                    .sculling_order = kScullingOrder,
                                    .samples = kSamples,
                                    .max_phi = 0.876};
};

TEST(FunctionalIteration, DeclaredConingAndScullingOrdersOnARateSweep) {
  auto check = [](const char* name, auto coning, auto scul, int declared, int n1, int n2) {
    const double c1 = coning(n1), c2 = coning(n2), s1 = scul(n1), s2 = scul(n2);
    const double pc = std::log(c1 / c2) / std::log(double(n2) / n1),
                 ps = std::log(s1 / s2) / std::log(double(n2) / n1);
    std::printf(
        "  %s: coning drift %.3e -> %.3e rad/s (order %.2f), sculling %.3e -> %.3e m/s2 (order %.2f); "
        "declared %d\n",
        name, c1, c2, pc, s1, s2, ps, declared);
    EXPECT_NEAR(pc, declared, 0.3) << name;
    EXPECT_NEAR(ps, declared, 0.3) << name;
  };
  check(
      "fiter4 (M=4)", [](int n) { return coning_drift<FIter4>(0.1, n); },
      [](int n) { return sculling_error<FIter4>(n); }, FIter4::kConingOrder, 8, 16);
  check(
      "fiter8 (M=8)", [](int n) { return coning_drift<FIter8>(0.1, n); },
      [](int n) { return sculling_error<FIter8>(n); }, FIter8::kConingOrder, 4, 6);
  EXPECT_EQ(FIter8::kInfo.coning_order, 10);
  EXPECT_EQ(FIter10::kInfo.coning_order, 12);
  EXPECT_EQ(FIter16::kInfo.coning_order, 18);
}

// A fast roll (flight's: 360°/s peak, tanh onset of τ = 0.5 s) on a body that also cones at 2 Hz, flying
// east at 200 m/s with a 2 m/s² north acceleration: increments by fine Simpson quadrature of the rate
// (commuting enough to be a test input, not a reference: the convergence test needs only realistic data).
Increment<double> roll_increment(double t0, double t1) {
  auto w = [](double t) {
    const double tau = 0.5, y = 2.0 * (t - 1.0) / tau, sech = 1.0 / std::cosh(y);
    const double roll = 2 * kPi * sech * sech / tau;  // d/dt of 2π σ(t)
    return Vec3<double>{roll, 0.2 * std::cos(4 * kPi * t), 0.2 * std::sin(4 * kPi * t)};
  };
  auto f = [](double t) { return Vec3<double>{2.0 + 0.5 * std::sin(3 * t), 0.3 * std::cos(5 * t), -9.8}; };
  Vec3<double> dth = Vec3<double>::zero(), dv = dth;
  const int n = 64;
  const double hh = (t1 - t0) / n;
  for (int i = 0; i <= n; ++i) {
    const double c = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
    dth += (c * hh / 3) * w(t0 + i * hh);
    dv += (c * hh / 3) * f(t0 + i * hh);
  }
  return {dth, dv, t1 - t0};
}
Increment<double> coning_increment(double t0, double t1) {
  return test::ClassicalConing{1.0 * kDeg, 4 * kPi}.increment(t0, t1);
}

template <class A, class B, class Inc>
void expect_converged(const char* what, Inc inc, const NavState<double>& start, double seconds) {
  constexpr int N = A::kSamples;
  const double h = 0.01;
  NavState<double> s = start;
  double d_att = 0, d_v = 0, d_lat = 0, d_lon = 0, d_h = 0;
  for (int k = 0; k < int(seconds / (N * h)); ++k) {
    std::array<Increment<double>, N> in;
    for (int i = 0; i < N; ++i)
      in[i] = inc((k * N + i) * h, (k * N + i + 1) * h);
    NavState<double> a = s, b = s;
    A::template step<double>(a, std::span<const Increment<double>, N>(in));
    B::template step<double>(b, std::span<const Increment<double>, N>(in));
    d_att = std::max(d_att, test::attitude_error(a.q_bn, b.q_bn));
    d_v = std::max(d_v, std::sqrt(norm2(a.v_n - b.v_n)));
    d_lat = std::max(d_lat, std::abs(a.lat - b.lat));
    d_lon = std::max(d_lon, std::abs(a.lon - b.lon));
    d_h = std::max(d_h, std::abs(a.h - b.h));
    s = a;
  }
  std::printf(
      "  %s, one more pass, per update: attitude %.1e rad, velocity %.1e m/s, lat %.1e, lon %.1e rad, "
      "h %.1e m\n",
      what, d_att, d_v, d_lat, d_lon, d_h);
  // Rounding: a few ulps of the values (|v| ≈ 200 m/s: 2.8e-14; lat, lon ≈ 1: 2.2e-16; h ≈ 3000 m: 4.5e-13).
  EXPECT_LT(d_att, 1e-15) << what;
  EXPECT_LT(d_v, 2e-13) << what;
  EXPECT_LT(d_lat, 1e-15) << what;
  EXPECT_LT(d_lon, 1e-15) << what;
  EXPECT_LT(d_h, 3e-12) << what;
}

TEST(FunctionalIteration, TheFixedIterationCountsHaveConverged) {
  const NavState<double> fly = NavState<double>::initial(
      quat_from_euler(Euler<double>{0.0, 0.05, 1.5}), Vec3<double>{0.0, 200.0, -5.0}, 45 * kDeg, 0.1, 3000.0);
  const NavState<double> rest =
      NavState<double>::initial(Quat<double>::identity(), Vec3<double>::zero(), 45 * kDeg, 0.0, 0.0);
  // One more attitude pass and one more navigation pass than the catalogue's counts.
  expect_converged<FIter8, FunctionalIteration<8, 13, 15, 4>>("fiter8, 360 deg/s roll", roll_increment, fly,
                                                              3.0);
  expect_converged<FIter8, FunctionalIteration<8, 13, 15, 4>>("fiter8, coning 1 deg 2 Hz", coning_increment,
                                                              rest, 3.0);
  expect_converged<FIter10, FunctionalIteration<10, 15, 17, 4>>("fiter10, 360 deg/s roll", roll_increment,
                                                                fly, 3.0);
  expect_converged<FIter10, FunctionalIteration<10, 15, 17, 4>>("fiter10, coning 1 deg 2 Hz",
                                                                coning_increment, rest, 3.0);
  expect_converged<FIter16, FunctionalIteration<16, 21, 19, 4>>("fiter16, 360 deg/s roll", roll_increment,
                                                                fly, 3.0);
  expect_converged<FIter16, FunctionalIteration<16, 21, 19, 4>>("fiter16, coning 1 deg 2 Hz",
                                                                coning_increment, rest, 3.0);
  // Two more nodes (a degree-14 collocation): the collocation has converged too.
  expect_converged<FIter8, FunctionalIteration<8, 15, 14, 3>>("fiter8 K=15, 360 deg/s roll", roll_increment,
                                                              fly, 3.0);
}

constexpr std::size_t L = kLanes<Batch>;

// Lane motions: zero rotation at rest, the fast roll, coning, and a NaN / zero-dt lane for isolation.
Increment<double> lane_increment(std::size_t lane, int k, double dt) {
  const double t0 = k * dt, t1 = t0 + dt;
  switch (lane % 3) {
    case 0:
      return {Vec3<double>::zero(), Vec3<double>{0.0, 0.0, -9.8 * dt}, dt};
    case 1:
      return roll_increment(t0, t1);
    default:
      return coning_increment(t0, t1);
  }
}

template <class K>
void scalar_equals_batch() {
  constexpr int N = K::kSamples;
  std::array<NavState<double>, L> scalar;
  for (std::size_t i = 0; i < L; ++i)
    scalar[i] = NavState<double>::initial(quat_from_euler(Euler<double>{0.1 * i, -0.05, 0.3 * i}),
                                          Vec3<double>{10.0 * i, 200.0, 0.1}, (-60.0 + 15.0 * i) * kDeg,
                                          0.2 * i, 100.0 * i);
  NavState<Batch> batch = test::pack(scalar);
  for (int k = 0; k < 400 / N; ++k) {
    std::array<Increment<Batch>, N> in_b;
    std::array<std::array<Increment<double>, N>, L> in_s;
    for (int j = 0; j < N; ++j) {
      std::array<Increment<double>, L> lanes;
      for (std::size_t i = 0; i < L; ++i)
        lanes[i] = in_s[i][j] = lane_increment(i, k * N + j, 0.01);
      in_b[j] = test::pack(lanes);
    }
    for (std::size_t i = 0; i < L; ++i)
      K::template step<double>(scalar[i], std::span<const Increment<double>, N>(in_s[i]));
    K::template step<Batch>(batch, std::span<const Increment<Batch>, N>(in_b));
  }
  for (std::size_t i = 0; i < L; ++i) {
    std::vector<double> expect, got;
    auto a = scalar[i];
    a.for_each_field([&](double& v) { expect.push_back(v); });
    auto b = batch;
    b.for_each_field([&](Batch& v) { got.push_back(lane_get(v, i)); });
    for (std::size_t f = 0; f < got.size(); ++f)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(got[f]), std::bit_cast<std::uint64_t>(expect[f]))
          << K::kInfo.name << " lane " << i << " field " << f;
  }
}

TEST(FunctionalIteration, ScalarEqualsBatchLaneByLaneBitForBit) {
  scalar_equals_batch<FIter8>();
  scalar_equals_batch<FIter10>();
  scalar_equals_batch<FIter16>();
  scalar_equals_batch<FIter4>();
}

template <class K>
void lane_isolation() {
  constexpr int N = K::kSamples;
  std::array<NavState<double>, L> init;
  for (std::size_t i = 0; i < L; ++i)
    init[i] =
        NavState<double>::initial(Quat<double>::identity(), Vec3<double>{0.0, 100.0, 0.0}, 0.7, 0.1, 10.0);
  NavState<Batch> clean = test::pack(init), dirty = clean;
  for (int k = 0; k < 200 / N; ++k) {
    std::array<Increment<Batch>, N> in_c, in_d;
    for (int j = 0; j < N; ++j) {
      std::array<Increment<double>, L> lanes;
      for (std::size_t i = 0; i < L; ++i)
        lanes[i] = lane_increment(i, k * N + j, 0.01);
      in_c[j] = test::pack(lanes);
      lanes[1].dtheta.x = std::numeric_limits<double>::quiet_NaN();  // an odd lane: NaN, then zero dt
      lanes[L - 1].dt = 0.0;
      lanes[L - 1].dvel.y = std::numeric_limits<double>::infinity();
      in_d[j] = test::pack(lanes);
    }
    K::template step<Batch>(clean, std::span<const Increment<Batch>, N>(in_c));
    K::template step<Batch>(dirty, std::span<const Increment<Batch>, N>(in_d));
  }
  for (std::size_t i = 0; i < L; ++i) {
    if (i == 1 || i == L - 1)
      continue;
    std::vector<double> c, d;
    auto a = clean, b = dirty;
    a.for_each_field([&](Batch& v) { c.push_back(lane_get(v, i)); });
    b.for_each_field([&](Batch& v) { d.push_back(lane_get(v, i)); });
    for (std::size_t f = 0; f < c.size(); ++f)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(c[f]), std::bit_cast<std::uint64_t>(d[f]))
          << K::kInfo.name << " lane " << i << " field " << f;
  }
  EXPECT_TRUE(std::isnan(lane_get(dirty.q_bn.w, 1))) << K::kInfo.name;
}

TEST(FunctionalIteration, AnOddLaneDisturbsNoNeighbour) {
  static_assert(L >= 3, "needs a clean lane between the odd ones");
  lane_isolation<FIter8>();
  lane_isolation<FIter10>();
  lane_isolation<FIter16>();
}

template <class K>
bench::OpCounts census(const NavState<double>& s, const Increment<double>& inc) {
  std::array<Increment<double>, K::kSamples> in;
  in.fill(inc);
  return bench::count_step<K>(s, in).ops;
}

TEST(FunctionalIteration, CensusIsDataIndependentWithNoLibmTrigonometry) {
  const NavState<double> a =
      NavState<double>::initial(Quat<double>::identity(), Vec3<double>::zero(), 45 * kDeg, 0.0, 0.0);
  const NavState<double> b =
      NavState<double>::initial(quat_from_euler(Euler<double>{2.0, 0.5, -2.5}),
                                Vec3<double>{250.0, 100.0, -3.0}, -80 * kDeg, 2.0, 9000.0);
  const Increment<double> rest{Vec3<double>::zero(), Vec3<double>{0, 0, -0.098}, 0.01};
  const Increment<double> roll{Vec3<double>{0.06, -0.01, 0.002}, Vec3<double>{0.03, -0.02, -0.09}, 0.01};
  auto check = [&]<class K>(int nav_passes) {
    const bench::OpCounts c = census<K>(a, rest);
    std::printf("  %s census: %s\n", std::string(K::kInfo.name).c_str(), c.summary().c_str());
    EXPECT_EQ(census<K>(b, roll), c) << K::kInfo.name;  // branch-free: the count does not depend on data
    EXPECT_EQ(c.sin + c.cos + c.atan2 + c.other_math, 0) << K::kInfo.name;
    // The Earth terms' own sin_cos only: at t_{k−1}, then mid-point and end of every pass after the first.
    EXPECT_EQ(c.sincos, 1 + 2 * (nav_passes - 1)) << K::kInfo.name;
  };
  check.template operator()<FIter8>(FIter8::kNavIter);
  check.template operator()<FIter10>(FIter10::kNavIter);
  check.template operator()<FIter16>(FIter16::kNavIter);
}

}  // namespace
}  // namespace strapbench
