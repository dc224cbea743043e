#include <cmath>

#include <gtest/gtest.h>

#include "strapbench/convert/attitude.hpp"
#include "strapbench/earth/wgs84.hpp"
#include "strapbench/validate/errors.hpp"

namespace strapbench::validate {
namespace {

constexpr double kDeg = M_PI / 180.0;

io::NavRecord truth() {
  return {10.0, 45.0, 179.9999, 500.0, 10.0, -20.0, 1.0, 5.0, -3.0, 120.0};
}

TEST(NavError, ZeroForTheTruthItself) {
  const NavErrors e = nav_error(truth(), io::to_state(truth()));
  EXPECT_LT(e.att_rad, 1e-15);
  EXPECT_EQ(e.vel_mps, 0.0);
  EXPECT_LT(e.horiz_m, 1e-8);
  EXPECT_EQ(e.vert_m, 0.0);
}

TEST(NavError, EachMetricSeesItsOwnOffset) {
  NavState<double> s = io::to_state(truth());
  const auto r = wgs84::radii(45.0 * kDeg);
  s.lat += 3.0 / (r.R_M + 500.0);                            // 3 m north
  s.lon += 4.0 / ((r.R_N + 500.0) * std::cos(45.0 * kDeg));  // 4 m east, across the date line
  s.lon = std::remainder(s.lon, 2.0 * M_PI);
  s.h -= 2.0;
  s.v_n += Vec3<double>{0.3, 0.0, -0.4};
  s.q_bn = s.q_bn * quat_from_rotvec(Vec3<double>{0.0, 1e-6, 0.0});  // 1 µrad about body y
  const NavErrors e = nav_error(truth(), s);
  EXPECT_NEAR(e.horiz_m, 5.0, 1e-6);
  EXPECT_NEAR(e.vert_m, 2.0, 1e-9);
  EXPECT_NEAR(e.vel_mps, 0.5, 1e-12);
  EXPECT_NEAR(e.att_rad, 1e-6, 1e-12);
}

TEST(NavError, HeadingIsTheDownComponentOfTheAttitudeError) {
  const io::NavRecord t = truth();
  NavState<double> s = io::to_state(t);
  // 2 µrad about NED down (a heading error), then 3 µrad about NED north (a tilt): heading sees only the
  // first.
  s.q_bn = quat_from_rotvec(Vec3<double>{3e-6, 0.0, 0.0}) * quat_from_rotvec(Vec3<double>{0.0, 0.0, 2e-6}) *
           s.q_bn;
  const NavErrors e = nav_error(t, s);
  EXPECT_NEAR(e.heading_rad, 2e-6, 1e-11);
  EXPECT_NEAR(e.att_rad, std::hypot(2e-6, 3e-6), 1e-11);
  NavState<double> tilt = io::to_state(t);
  tilt.q_bn = quat_from_rotvec(Vec3<double>{0.0, 4e-6, 0.0}) * tilt.q_bn;
  EXPECT_LT(nav_error(t, tilt).heading_rad, 1e-15);
}

TEST(NavError, AbsorbKeepsTheWorstOfEach) {
  NavErrors a{1, 5, 2, 0}, b{3, 1, 2, 7};
  a.absorb(b);
  EXPECT_EQ(a.att_rad, 3);
  EXPECT_EQ(a.vel_mps, 5);
  EXPECT_EQ(a.vert_m, 7);
}

}  // namespace
}  // namespace strapbench::validate
