#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "strapbench/lane/quat.hpp"

namespace strapbench {
namespace {

TEST(SmallAngle, ExactAtZeroAndNeverNaN) {
  const auto [s, c] = half_sinc_cos(0.0);
  EXPECT_EQ(s, 0.5);
  EXPECT_EQ(c, 1.0);
  const auto [a, b] = sinc_cosc(0.0);
  EXPECT_EQ(a, 1.0);
  EXPECT_EQ(b, 0.5);
}

TEST(SmallAngle, SeriesMatchClosedFormsAcrossTheSwitch) {
  // Below, at and above the switch the functions agree with long-double closed forms to a few ulps.
  for (double x : {1e-8, 1e-4, 3e-3, 0.0099999, 0.01, 0.0100001, 0.05, 0.5, 2.0, 3.1}) {
    const long double xl = x;
    const auto [s, c] = half_sinc_cos(x * x);
    EXPECT_NEAR(s, static_cast<double>(std::sin(xl / 2) / xl), 4e-16) << x;
    EXPECT_NEAR(c, static_cast<double>(std::cos(xl / 2)), 4e-16) << x;
    const auto [a, b] = sinc_cosc(x * x);
    EXPECT_NEAR(a, static_cast<double>(std::sin(xl) / xl), 4e-16) << x;
    EXPECT_NEAR(b, static_cast<double>(2 * std::sin(xl / 2) * std::sin(xl / 2) / (xl * xl)), 4e-16) << x;
  }
}

TEST(SmallAngle, BatchLanesAreIndependent) {
  // Lane 0 zero rotation, lane 1 NaN (corrupt input), the others ordinary: only lane 1 may be NaN.
  alignas(64) double in[kLanes<Batch>];
  for (std::size_t i = 0; i < kLanes<Batch>; ++i)
    in[i] = 0.01 * double(i * i);
  in[0] = 0.0;
  in[1] = std::numeric_limits<double>::quiet_NaN();
  const auto [s, c] = half_sinc_cos(Batch::load_aligned(in));
  for (std::size_t i = 0; i < kLanes<Batch>; ++i) {
    const auto [s1, c1] = half_sinc_cos(in[i]);
    if (i == 1) {
      EXPECT_TRUE(std::isnan(lane_get(s, i)));
      continue;
    }
    // xsimd's sin/cos and libm's may differ in the last bit: two ulps of 1.
    EXPECT_NEAR(lane_get(s, i), s1, 2.3e-16);
    EXPECT_NEAR(lane_get(c, i), c1, 2.3e-16);
  }
}

TEST(Quat, RotvecMatchesDcmAndRotate) {
  const Vec3<double> phi{0.3, -0.2, 0.9};
  const Quat<double> q = quat_from_rotvec(phi);
  EXPECT_NEAR(norm2(q), 1.0, 1e-15);
  const Vec3<double> v{1.0, 2.0, -3.0};
  const Vec3<double> a = rotate(q, v), b = dcm_from_quat(q) * v;
  EXPECT_NEAR(a.x, b.x, 1e-14);
  EXPECT_NEAR(a.y, b.y, 1e-14);
  EXPECT_NEAR(a.z, b.z, 1e-14);
  // A rotation vector leaves itself fixed.
  const Vec3<double> p = rotate(q, phi);
  EXPECT_NEAR(p.x, phi.x, 1e-15);
  EXPECT_NEAR(p.z, phi.z, 1e-15);
  // Rodrigues: exp([ϕ×]) = I + sinc [ϕ×] + cosc [ϕ×]².
  const auto [sc, cc] = sinc_cosc(norm2(phi));
  const Mat3<double> K = Mat3<double>::skew(phi);
  const Mat3<double> R = Mat3<double>::identity() + sc * K + cc * (K * K);
  const Mat3<double> C = dcm_from_quat(q);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      EXPECT_NEAR(R(r, c), C(r, c), 1e-15);
}

}  // namespace
}  // namespace strapbench

namespace strapbench {
namespace {

// Each lane's sin and cos must be what that value gives alone, bit for bit, whatever the other lanes hold.
// xsimd picks its argument reduction from the largest lane (NaN counts as largest); this checks that the
// reductions it may pick agree to the bit on every angle a navigation kernel takes the sine of (|x| ≤ 20π),
// so that a NaN, Inf or huge neighbour cannot move an ordinary lane.
TEST(LaneIsolation, SincosOfOneLaneIgnoresItsNeighbours) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double pool[] = {0.0,  1e-300, 0.3, 0.785398, 1.0,   1.6, 3.0,  -2.5,
                         10.0, 60.0,   1e3, 1e7,      1e300, inf, -inf, nan};
  constexpr std::size_t n = sizeof(pool) / sizeof(pool[0]);
  for (std::size_t shift = 0; shift < n; ++shift) {
    alignas(64) double in[kLanes<Batch>];
    for (std::size_t i = 0; i < kLanes<Batch>; ++i)
      in[i] = pool[(shift + 3 * i) % n];
    const auto [s, c] = sincos(Batch::load_aligned(in));
    for (std::size_t i = 0; i < kLanes<Batch>; ++i) {
      if (!(std::abs(in[i]) <= 20.0 * M_PI))
        continue;                                  // beyond 20π only within 1 ulp is promised
      const auto [s1, c1] = sincos(Batch(in[i]));  // the same value in every lane
      EXPECT_EQ(lane_get(s, i), lane_get(s1, 0)) << in[i] << " shift " << shift;
      EXPECT_EQ(lane_get(c, i), lane_get(c1, 0)) << in[i] << " shift " << shift;
    }
  }
}

}  // namespace
}  // namespace strapbench
