// The seed kernel: stationary accuracy, the worked example in motion, and one step against plain Eigen.
#include <cmath>
#include <random>
#include <span>

#include <gtest/gtest.h>

#include "eigen_seed.hpp"
#include "strapbench/kernels/seed.hpp"
#include "test_support.hpp"

namespace strapbench {
namespace {

using test::kDeg;

void step(NavState<double>& s, const Increment<double>& in) {
  SeedKernel::step<double>(s, std::span<const Increment<double>, 1>(&in, 1));
}

class SeedStationary : public ::testing::TestWithParam<double> {};

TEST_P(SeedStationary, OneHourAt100HzStaysPut) {
  const double lat = GetParam() * kDeg, lon = 0.3, h = 250.0, dt = 0.01;
  const Quat<double> q0 = quat_from_euler(Euler<double>{2 * kDeg, -3 * kDeg, 130 * kDeg});
  const Increment<double> in = test::resting_increment(q0, lat, h, dt);
  NavState<double> s = NavState<double>::initial(q0, Vec3<double>::zero(), lat, lon, h);
  for (int k = 0; k < 360000; ++k)
    step(s, in);
  const auto r = wgs84::radii(lat);
  EXPECT_LT(std::abs(s.lat - lat) * (r.R_M + h), 1e-3);
  EXPECT_LT(std::abs(s.lon - lon) * (r.R_N + h) * std::cos(lat), 1e-3);
  EXPECT_LT(std::abs(s.h - h), 1e-2);
  EXPECT_LT(std::hypot(s.v_n.x, s.v_n.y), 1e-6);
  EXPECT_LT(std::abs(s.v_n.z), 1e-6);
  EXPECT_LT(test::attitude_error(s.q_bn, q0), 1e-8);
}
INSTANTIATE_TEST_SUITE_P(Latitudes, SeedStationary, ::testing::Values(0.0, 45.0, 80.0));

TEST(Seed, WorkedExampleAlignedWithNedMovingEast) {
  // NOTES.md §3: b aligned with NED, constant v_E at constant height and latitude. Its gyros read
  // ω_in^n = ω_ie^n + ω_en^n and its accelerometers (2ω_ie^n + ω_en^n) × v − g, both constant, so the exact
  // increments are those rates times Δt. The vehicle must keep its attitude, speed, latitude and height,
  // and its longitude must advance at v_E / ((R_N + h) cos φ).
  const double lat = 30 * kDeg, lon = 0.1, h = 3000.0, dt = 0.01, vE = 200.0;
  const Vec3<double> v{0.0, vE, 0.0};
  const LocalEarth<double> e = local_earth(lat, h, v);
  const Vec3<double> f = cross(2.0 * e.w_ie_n + e.w_en_n, v) - Vec3<double>{0.0, 0.0, e.gravity};
  const Increment<double> in{e.w_in_n() * dt, f * dt, dt};
  NavState<double> s = NavState<double>::initial(Quat<double>::identity(), v, lat, lon, h);
  const int n = 100 * 600;  // 10 minutes
  for (int k = 0; k < n; ++k)
    step(s, in);
  EXPECT_LT(test::attitude_error(s.q_bn, Quat<double>::identity()), 1e-9);
  EXPECT_NEAR(s.v_n.y, vE, 1e-6);
  EXPECT_NEAR(s.v_n.x, 0.0, 1e-6);
  EXPECT_NEAR(s.v_n.z, 0.0, 1e-6);
  EXPECT_LT(std::abs(s.lat - lat) * e.radii.R_M, 1e-3);
  EXPECT_NEAR(s.h, h, 1e-2);
  const double lon_expected = lon + vE * n * dt / ((e.radii.R_N + h) * std::cos(lat));
  EXPECT_LT(std::abs(s.lon - lon_expected) * e.radii.R_N * std::cos(lat), 1e-3);
}

// One seed step, lane-generic template against the plain Eigen version, from random states with history.
TEST(Seed, OneStepAgreesWithPlainEigen) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double lat = 85 * kDeg * u(rng), lon = 3 * u(rng), h = 5000 * (1 + u(rng)),
                 dt = 0.005 * (1.5 + u(rng));
    const Quat<double> q = quat_from_euler(Euler<double>{3 * u(rng), 1.5 * u(rng), 3 * u(rng)});
    const Vec3<double> v{300 * u(rng), 300 * u(rng), 20 * u(rng)};
    const Vec3<double> dth{0.02 * u(rng), 0.02 * u(rng), 0.02 * u(rng)},
        dv{0.1 * u(rng), 0.1 * u(rng), -0.05};
    NavState<double> s = NavState<double>::initial(q, v, lat, lon, h);
    s.dtheta_prev = {0.02 * u(rng), 0.02 * u(rng), 0.02 * u(rng)};
    s.dvel_prev = {0.1 * u(rng), 0.1 * u(rng), -0.05};
    s.v_n_prev = v + Vec3<double>{u(rng), u(rng), 0.1 * u(rng)};
    s.lat_prev = lat + 1e-6 * u(rng);
    s.h_prev = h + u(rng);
    s.dt_prev = 0.005 * (1.5 + u(rng));

    eigen_seed::EigenSeedState b =
        eigen_seed::eigen_seed_initial({q.w, q.x, q.y, q.z}, {v.x, v.y, v.z}, lat, lon, h);
    b.dtheta_prev = {s.dtheta_prev.x, s.dtheta_prev.y, s.dtheta_prev.z};
    b.dvel_prev = {s.dvel_prev.x, s.dvel_prev.y, s.dvel_prev.z};
    b.v_n_prev = {s.v_n_prev.x, s.v_n_prev.y, s.v_n_prev.z};
    b.lat_prev = s.lat_prev;
    b.h_prev = s.h_prev;
    b.dt_prev = s.dt_prev;

    step(s, Increment<double>{dth, dv, dt});
    eigen_seed::eigen_seed_step(b, {dth.x, dth.y, dth.z}, {dv.x, dv.y, dv.z}, dt);

    const Quat<double> qb{b.q_bn.w(), b.q_bn.x(), b.q_bn.y(), b.q_bn.z()};
    EXPECT_LT(test::attitude_error(s.q_bn, qb), 1e-14) << trial;
    EXPECT_NEAR(s.v_n.x, b.v_n.x(), 1e-14 * std::max(1.0, std::abs(b.v_n.x()))) << trial;
    EXPECT_NEAR(s.v_n.y, b.v_n.y(), 1e-14 * std::max(1.0, std::abs(b.v_n.y()))) << trial;
    EXPECT_NEAR(s.v_n.z, b.v_n.z(), 1e-14 * std::max(1.0, std::abs(b.v_n.z()))) << trial;
    EXPECT_NEAR(s.lat, b.lat, 1e-14) << trial;
    EXPECT_NEAR(s.lon, b.lon, 1e-14 * std::max(1.0, std::abs(b.lon))) << trial;
    EXPECT_NEAR(s.h, b.h, 1e-14 * std::max(1.0, std::abs(b.h))) << trial;
  }
}

TEST(Seed, NonUniformStepsUseTheirOwnIntervals) {
  // Alternating 5 ms / 15 ms samples of a resting IMU: the time-tagged Δt (not a fixed rate) keeps it at
  // rest.
  const double lat = 45 * kDeg, h = 0.0;
  const Quat<double> q0 = quat_from_euler(Euler<double>{0.0, 0.0, 0.5});
  NavState<double> s = NavState<double>::initial(q0, Vec3<double>::zero(), lat, 0.0, h);
  for (int k = 0; k < 36000; ++k)
    step(s, test::resting_increment(q0, lat, h, k % 2 ? 0.005 : 0.015));
  EXPECT_LT(std::hypot(s.v_n.x, s.v_n.y), 1e-8);
  EXPECT_LT(test::attitude_error(s.q_bn, q0), 1e-10);
}

}  // namespace
}  // namespace strapbench
