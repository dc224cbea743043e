#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "strapbench/lane/quat.hpp"
#include "strapbench/nav/extrapolate.hpp"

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
    // One sin_cos for both instantiations: the lanes are the scalar results exactly.
    EXPECT_EQ(lane_get(s, i), s1) << i;
    EXPECT_EQ(lane_get(c, i), c1) << i;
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

TEST(Quat, RenormalizedFollowsTheNewtonStepsClosedForm) {
  // q (3 − n²)/2 maps n² = 1 + ε to 1 − ¾ε² + ¼ε³ exactly (in exact arithmetic): checked for ε from
  // rounding size to 1e-2, the direction kept, and three steps from ε = 1e-2 reach unit norm to rounding.
  const Quat<double> dir = quat_from_rotvec(Vec3<double>{0.3, -0.2, 0.9});
  for (double eps : {2.2e-16, 1e-12, 1e-8, 1e-4, 1e-2, -1e-2}) {
    const double scale = std::sqrt(1.0 + eps);
    const Quat<double> q{dir.w * scale, dir.x * scale, dir.y * scale, dir.z * scale};
    const Quat<double> r = renormalized(q);
    const long double e = (long double)norm2(q) - 1.0L;
    const double expected = double(1.0L - 0.75L * e * e + 0.25L * e * e * e);
    EXPECT_NEAR(norm2(r), expected, 4e-16) << eps;
    EXPECT_NEAR(r.x / r.w, dir.x / dir.w, 4e-16 * std::abs(dir.x / dir.w)) << eps;
  }
  Quat<double> q{dir.w * 1.005, dir.x * 1.005, dir.y * 1.005, dir.z * 1.005};  // n² − 1 ≈ 1e-2
  for (int i = 0; i < 3; ++i)
    q = renormalized(q);
  EXPECT_NEAR(norm2(q), 1.0, 4.4e-16);
}

TEST(Extrapolate, HalfIntervalRatioIsTheQuotientBitForBit) {
  // The uniform fast path (equal intervals in every lane) returns what the division gives, and a pack with
  // one unequal lane takes the division for all: each lane equals the scalar quotient.
  for (double dt : {0.01, 0.005, 1.0 / 3.0, 0.0025, 1e-6})
    EXPECT_EQ(half_interval_ratio(dt, dt), 0.5 * dt / dt) << dt;
  EXPECT_EQ(half_interval_ratio(0.01, 0.02), 0.5 * 0.01 / 0.02);
  alignas(64) double dt[kLanes<Batch>], dt_prev[kLanes<Batch>], out[kLanes<Batch>];
  for (std::size_t i = 0; i < kLanes<Batch>; ++i)
    dt[i] = dt_prev[i] = 0.01 * double(i + 1) / 3.0;
  for (int unequal = -1; unequal < int(kLanes<Batch>); ++unequal) {
    if (unequal >= 0)
      dt_prev[unequal] = 0.7 * dt[unequal];
    half_interval_ratio(Batch::load_aligned(dt), Batch::load_aligned(dt_prev)).store_aligned(out);
    for (std::size_t i = 0; i < kLanes<Batch>; ++i)
      EXPECT_EQ(out[i], 0.5 * dt[i] / dt_prev[i]) << unequal << " " << i;
  }
}

}  // namespace
}  // namespace strapbench
