// The same seed source as T = double and as T = xsimd::batch<double>: lane by lane agreement, and lane
// isolation (a corrupt lane disturbs no neighbour).
#include <array>
#include <cmath>
#include <limits>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "strapbench/kernels/seed.hpp"
#include "test_support.hpp"

namespace strapbench {
namespace {

using test::kDeg;
constexpr std::size_t L = kLanes<Batch>;

// Per-lane motion: a body rate (constant + oscillating) and a specific force, by lane index.
Increment<double> lane_increment(std::size_t lane, int k, double dt) {
  const double t = k * dt;
  const double w = lane * 0.4;  // lane 0: zero rotation
  switch (lane % 4) {
    case 0:
      return {Vec3<double>{0.0, 0.0, 0.0}, Vec3<double>{0.0, 0.0, -9.8 * dt}, dt};
    case 1:  // tiny rates, near the small-angle switch of the series
      return {Vec3<double>{1e-9, -2e-9, 5e-10} * dt * double(lane), Vec3<double>{0.01, 0.0, -9.8} * dt, dt};
    case 2:  // 3 rad/s tumbling about a wandering axis
      return {Vec3<double>{3.0 * std::cos(0.7 * t), 3.0 * std::sin(0.7 * t), 1.0} * dt,
              Vec3<double>{2.0 * std::sin(t), 1.0, -9.0} * dt, dt};
    default:
      return {Vec3<double>{0.1 * std::sin(w * t), 0.05, -0.02 * std::cos(t)} * dt,
              Vec3<double>{0.5, -0.3 * std::cos(t), -9.81} * dt, dt};
  }
}

NavState<double> lane_initial(std::size_t lane) {
  const double lat = (-70.0 + 20.0 * double(lane)) * kDeg;  // different latitudes
  return NavState<double>::initial(quat_from_euler(Euler<double>{0.1 * lane, -0.05 * lane, 0.3 * lane}),
                                   Vec3<double>{10.0 * lane, -5.0, 0.1}, lat, 0.2 * lane, 100.0 * lane);
}

template <class T>
void step(NavState<T>& s, const Increment<T>& in) {
  SeedKernel::step<T>(s, std::span<const Increment<T>, 1>(&in, 1));
}

using test::pack;

Quat<double> lane_q(const NavState<Batch>& s, std::size_t i) {
  return {lane_get(s.q_bn.w, i), lane_get(s.q_bn.x, i), lane_get(s.q_bn.y, i), lane_get(s.q_bn.z, i)};
}

TEST(SeedLanes, ScalarAndBatchAgreeAfter10kSteps) {
  const double dt = 0.01;
  std::array<NavState<double>, L> scalar;
  for (std::size_t i = 0; i < L; ++i)
    scalar[i] = lane_initial(i);
  NavState<Batch> batch = pack(scalar);
  for (int k = 0; k < 10000; ++k) {
    std::array<Increment<double>, L> in;
    for (std::size_t i = 0; i < L; ++i) {
      in[i] = lane_increment(i, k, dt);
      step(scalar[i], in[i]);
    }
    step(batch, pack(in));
  }
  // Bit for bit (the floating-point rule, kernels/README.md), after 10 000 steps of different motions.
  for (std::size_t i = 0; i < L; ++i) {
    const Quat<double> q = lane_q(batch, i);
    EXPECT_EQ(q.w, scalar[i].q_bn.w) << "lane " << i;
    EXPECT_EQ(q.x, scalar[i].q_bn.x) << "lane " << i;
    EXPECT_EQ(q.y, scalar[i].q_bn.y) << "lane " << i;
    EXPECT_EQ(q.z, scalar[i].q_bn.z) << "lane " << i;
    EXPECT_EQ(lane_get(batch.v_n.x, i), scalar[i].v_n.x) << "lane " << i;
    EXPECT_EQ(lane_get(batch.v_n.y, i), scalar[i].v_n.y) << "lane " << i;
    EXPECT_EQ(lane_get(batch.v_n.z, i), scalar[i].v_n.z) << "lane " << i;
    EXPECT_EQ(lane_get(batch.lat, i), scalar[i].lat) << "lane " << i;
    EXPECT_EQ(lane_get(batch.lon, i), scalar[i].lon) << "lane " << i;
    EXPECT_EQ(lane_get(batch.h, i), scalar[i].h) << "lane " << i;
  }
}

TEST(SeedLanes, CorruptLaneDisturbsNoNeighbour) {
  const double dt = 0.01;
  std::array<NavState<double>, L> init;
  for (std::size_t i = 0; i < L; ++i)
    init[i] = lane_initial(i);
  NavState<Batch> clean = pack(init), dirty = pack(init);
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
  for (int k = 0; k < 1000; ++k) {
    std::array<Increment<double>, L> in;
    for (std::size_t i = 0; i < L; ++i)
      in[i] = lane_increment(i, k, dt);
    step(clean, pack(in));
    in[2].dtheta.y = bad[k % 2];  // lane 2 gets NaN and Inf alternately
    in[3].dt = 0.0;               // lane 3 gets a zero interval (division by Δt_prev next step)
    step(dirty, pack(in));
  }
  for (std::size_t i = 0; i < L; ++i) {
    if (i == 2 || i == 3)
      continue;
    EXPECT_EQ(lane_get(dirty.lat, i), lane_get(clean.lat, i)) << "lane " << i;
    EXPECT_EQ(lane_get(dirty.v_n.y, i), lane_get(clean.v_n.y, i)) << "lane " << i;
    EXPECT_EQ(lane_get(dirty.q_bn.z, i), lane_get(clean.q_bn.z, i)) << "lane " << i;
  }
  EXPECT_TRUE(std::isnan(lane_get(dirty.q_bn.w, 2)));
}

}  // namespace
}  // namespace strapbench
