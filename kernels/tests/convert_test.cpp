#include <cmath>

#include <gtest/gtest.h>

#include "strapbench/convert/attitude.hpp"
#include "strapbench/convert/ecef.hpp"
#include "test_support.hpp"

namespace strapbench {
namespace {

using test::kDeg;

TEST(Convert, EulerQuatDcmRoundTrip) {
  for (double r : {-179.0, -30.0, 0.0, 45.0, 170.0})
    for (double p : {-89.9, -45.0, 0.0, 10.0, 89.99})
      for (double y : {-170.0, 0.0, 90.0, 179.0}) {
        const Euler<double> e{r * kDeg, p * kDeg, y * kDeg};
        const Quat<double> q = quat_from_euler(e);
        const Euler<double> back = euler_from_quat(q);
        const double tol = std::abs(p) > 89.0 ? 1e-9 : 1e-13;  // roll and yaw couple near gimbal lock
        EXPECT_NEAR(back.roll, e.roll, tol) << r << " " << p << " " << y;
        EXPECT_NEAR(back.pitch, e.pitch, 1e-13);
        EXPECT_NEAR(back.yaw, e.yaw, tol);
        EXPECT_LT(test::attitude_error(quat_from_dcm(dcm_from_quat(q)), q), 1e-15);
      }
}

TEST(Convert, EulerIsZyx) {
  // yaw 90°: body x (forward) points east.
  const Quat<double> q = quat_from_euler(Euler<double>{0.0, 0.0, 90 * kDeg});
  const Vec3<double> fwd = rotate(q, Vec3<double>{1.0, 0.0, 0.0});
  EXPECT_NEAR(fwd.y, 1.0, 1e-15);
  // pitch 30° nose up: forward has a negative down component.
  const Vec3<double> up =
      rotate(quat_from_euler(Euler<double>{0.0, 30 * kDeg, 0.0}), Vec3<double>{1.0, 0.0, 0.0});
  EXPECT_NEAR(up.z, -0.5, 1e-15);
}

TEST(Convert, ShepperdTakesEveryPivot) {
  // Rotations of 179° about each axis make x, y, z in turn the largest component; identity makes w.
  for (const Vec3<double>& phi : {Vec3<double>{0, 0, 0}, Vec3<double>{3.12, 0, 0}, Vec3<double>{0, 3.12, 0},
                                  Vec3<double>{0, 0, 3.12}, Vec3<double>{2.0, -1.5, 1.0}}) {
    const Quat<double> q = quat_from_rotvec(phi);
    EXPECT_LT(test::attitude_error(quat_from_dcm(dcm_from_quat(q)), q), 1e-15);
  }
}

TEST(Convert, EcefRoundTripIncludingPoles) {
  for (double lat : {-90.0, -60.0, 0.0, 33.3, 89.9999, 90.0})
    for (double h : {-400.0, 0.0, 12000.0, 400e3}) {
      const Vec3<double> r = ecef_from_geodetic(lat * kDeg, 0.4, h);
      double lat2, lon2, h2;
      geodetic_from_ecef(r, lat2, lon2, h2);
      EXPECT_NEAR(lat2, lat * kDeg, 1e-14) << lat << " " << h;
      EXPECT_NEAR(h2, h, 1e-8) << lat << " " << h;
      if (std::abs(lat) < 90.0) {
        EXPECT_NEAR(lon2, 0.4, 1e-14);
      }
    }
}

TEST(Convert, EcefKnownPoints) {
  const Vec3<double> eq = ecef_from_geodetic(0.0, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(eq.x, wgs84::kA);
  const Vec3<double> np = ecef_from_geodetic(M_PI / 2, 0.0, 0.0);
  EXPECT_NEAR(np.z, wgs84::kB, 1e-8);
}

}  // namespace
}  // namespace strapbench
