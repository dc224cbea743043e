// Rotation vector → quaternion series, DCM exponentials and re-orthonormalization: their local errors against
// the closed forms in the headers, and their orders by halving.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "strapbench/attitude/dcm_attitude.hpp"
#include "strapbench/attitude/rotvec_quat.hpp"
#include "test_support.hpp"

namespace strapbench {
namespace {

const Vec3<double> kAxis{0.48, -0.6, 0.64};  // unit

template <class Q>
double series_angle_error(double x) {
  const Quat<double> q = normalized(Q::quat(x * kAxis));
  const double angle = 2 * std::atan2(std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z), q.w);
  return angle - x;
}

TEST(RotvecSeries, AngleErrorsMatchTheirLeadingTermAndOrder) {
  for (double x : {0.1, 0.05}) {
    EXPECT_NEAR(series_angle_error<rotvec::Series2>(x) / (x * x * x / 24), 1.0, 0.01) << x;
    EXPECT_NEAR(series_angle_error<rotvec::Series4>(x) / (-std::pow(x, 5) / 1920), 1.0, 0.02) << x;
  }
  EXPECT_NEAR(std::log2(series_angle_error<rotvec::Series2>(0.1) / series_angle_error<rotvec::Series2>(0.05)),
              3.0, 0.02);
  EXPECT_NEAR(std::log2(series_angle_error<rotvec::Series4>(0.2) / series_angle_error<rotvec::Series4>(0.1)),
              5.0, 0.05);
  // The axis is kept exactly, and zero rotation is exactly the identity.
  const Quat<double> q = rotvec::Series2::quat(0.1 * kAxis);
  EXPECT_NEAR(q.x / q.z, kAxis.x / kAxis.z, 1e-15);
  const Quat<double> z = rotvec::Series4::quat(Vec3<double>::zero());
  EXPECT_EQ(z.w, 1.0);
  EXPECT_EQ(z.x, 0.0);
}

double max_abs(const Mat3<double>& a, const Mat3<double>& b) {
  double m = 0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      m = std::max(m, std::abs(a.m[r][c] - b.m[r][c]));
  return m;
}

template <class E>
double exp_error(double x) {
  return max_abs(E::matrix(x * kAxis), dcm_from_quat(quat_from_rotvec(x * kAxis)));
}

TEST(DcmExponential, RodriguesIsExactAndTruncationsHaveTheirOrder) {
  for (double x : {0.0, 1e-3, 0.009, 0.011, 0.3, 2.0})
    EXPECT_LT(exp_error<dcm::Rodrigues>(x), 1e-15) << x;
  // Error of the matrix per update: x^{p+1} for a truncation at [ϕ×]^p.
  EXPECT_NEAR(std::log2(exp_error<dcm::Order1>(0.02) / exp_error<dcm::Order1>(0.01)), 2.0, 0.05);
  EXPECT_NEAR(std::log2(exp_error<dcm::Order2>(0.02) / exp_error<dcm::Order2>(0.01)), 3.0, 0.05);
  EXPECT_NEAR(std::log2(exp_error<dcm::Order3>(0.02) / exp_error<dcm::Order3>(0.01)), 4.0, 0.05);
}

double orthogonality_error(const Mat3<double>& C) {
  return max_abs(C * transpose(C), Mat3<double>::identity());
}

TEST(DcmExponential, OrthonormalizationSquaresTheError) {
  // (I + [ϕ×])(I + [ϕ×])ᵀ − I = x²(I − uuᵀ): largest entry x²(1 − u_x²).
  const Mat3<double> C = dcm::Order1::matrix(0.01 * kAxis);
  const double e0 = orthogonality_error(C), e1 = orthogonality_error(dcm::orthonormalized(C));
  std::printf("  orthogonality error %.3e -> %.3e\n", e0, e1);
  EXPECT_NEAR(e0, 1e-4 * (1 - kAxis.x * kAxis.x), 1e-12);
  EXPECT_LT(e1, 2 * e0 * e0);
}

template <int Period>
double dcm_run_orthogonality() {
  using Att = attitude::Dcm<coning::None, dcm::Order1, Period>;
  NavState<double> s = NavState<double>::initial(Quat<double>::identity(), Vec3<double>::zero(), 0, 0, 0);
  const std::array<Increment<double>, 1> in{Increment<double>{Vec3<double>{0.003, -0.002, 0.001}, {}, 0.01}};
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    Att::update(s, std::span<const Increment<double>, 1>(in), Vec3<double>::zero());
    worst = std::max(worst, orthogonality_error(s.C_bn));
  }
  return worst;
}

TEST(DcmAttitude, ThePeriodBoundsTheLossOfOrthogonality) {
  // First-order exponential, x² ≈ 1.4e-5 per update: never re-orthonormalized it grows linearly; every
  // P updates it stays below ≈ P x².
  const double never = dcm_run_orthogonality<0>(), p16 = dcm_run_orthogonality<16>(),
               p1 = dcm_run_orthogonality<1>();
  std::printf("  worst orthogonality error over 1000 updates: never %.2e, every 16 %.2e, every 1 %.2e\n",
              never, p16, p1);
  EXPECT_GT(never, 500 * 1.4e-5);
  EXPECT_LT(p16, 17 * 1.4e-5);
  EXPECT_LT(p1, 1e-9);
}

}  // namespace
}  // namespace strapbench
