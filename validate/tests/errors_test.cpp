#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include "strapbench/convert/attitude.hpp"
#include "strapbench/convert/ecef.hpp"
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
  const auto r = wgs84::radii(45.0 * kDeg);
  const double dlat = 3.0 / (r.R_M + 500.0), dlon = 4.0 / ((r.R_N + 500.0) * std::cos(45.0 * kDeg));
  NavState<double> pos = io::to_state(truth());
  pos.lat += dlat;                                       // 3 m north
  pos.lon = std::remainder(pos.lon + dlon, 2.0 * M_PI);  // 4 m east, across the date line
  const NavErrors ep = nav_error(truth(), pos);
  // 3 m and 4 m to first order: the east offset is taken at the moved latitude (4 sin φ δφ ≈ 1e-6 m less).
  EXPECT_NEAR(ep.horiz_m, 5.0, 2e-6);
  EXPECT_EQ(ep.vert_m, 0.0);
  // The estimate's NED frame is the truth's turned by (δλ cos φ, −δφ, −δλ sin φ): with the same C_b^n and
  // v^n, the attitude error is that frame rotation and the velocity error that rotation of v.
  EXPECT_NEAR(ep.att_rad, std::hypot(dlat, dlon), 1e-12);
  const Vec3<double> v{10.0, -20.0, 1.0},
      w{dlon * std::cos(45.0 * kDeg), -dlat, -dlon * std::sin(45.0 * kDeg)};
  EXPECT_NEAR(ep.vel_mps, std::sqrt(norm2(cross(w, v))), 1e-11);
  EXPECT_NEAR(ep.heading_rad, dlon * std::sin(45.0 * kDeg), 1e-12);

  NavState<double> down = io::to_state(truth());
  down.h -= 2.0;
  EXPECT_EQ(nav_error(truth(), down).vert_m, 2.0);
  EXPECT_LT(nav_error(truth(), down).horiz_m, 1e-12);

  NavState<double> vel = io::to_state(truth());
  vel.v_n += Vec3<double>{0.3, 0.0, -0.4};
  EXPECT_NEAR(nav_error(truth(), vel).vel_mps, 0.5, 1e-12);
  EXPECT_EQ(nav_error(truth(), vel).horiz_m, 0.0);

  NavState<double> att = io::to_state(truth());
  att.q_bn = att.q_bn * quat_from_rotvec(Vec3<double>{0.0, 1e-6, 0.0});  // 1 µrad about body y
  EXPECT_NEAR(nav_error(truth(), att).att_rad, 1e-6, 1e-12);
}

// At the pole, NED's north has no direction: two records of one physical state may differ in λ (and so in
// yaw and in v_N, v_E). The metrics must see no error between them, and a real offset as its distance.
TEST(NavError, AtThePoleTwoDescriptionsOfOneStateDifferByNothing) {
  const io::NavRecord t{0.0, 90.0, 0.0, 1000.0, 30.0, 40.0, 0.5, 2.0, -1.0, 10.0};
  for (double lon_deg : {0.0, 37.0, -120.0, 180.0}) {
    // At the north pole q_ne(90°, λ) = q_y(−π) ⊗ q_z(−λ) = q_ne(90°, 0) ⊗ q_z(−λ) (R_y(π) R_z(λ) R_y(−π) =
    // R_z(−λ)): the same C_b^e, v^e need C_b^n(λ) = R_z(λ) C_b^n(0), v^n(λ) = R_z(λ) v^n(0).
    const Quat<double> q_nn = quat_from_rotvec(Vec3<double>{0.0, 0.0, lon_deg * kDeg});
    NavState<double> s = io::to_state(t);
    s.lon = lon_deg * kDeg;
    s.q_bn = q_nn * s.q_bn;
    s.v_n = rotate(q_nn, s.v_n);
    const NavErrors e = nav_error(t, s);
    EXPECT_LT(e.att_rad, 1e-15) << lon_deg;
    EXPECT_LT(e.vel_mps, 1e-13) << lon_deg;
    EXPECT_LT(e.horiz_m, 1e-9) << lon_deg;
    EXPECT_EQ(e.vert_m, 0.0);
    EXPECT_LT(e.heading_rad, 1e-15) << lon_deg;
  }
  // 2 m from the pole on meridian 135°: the chord, however λ differs.
  const auto r = wgs84::radii(M_PI / 2);
  NavState<double> off = io::to_state(t);
  off.lat = M_PI / 2 - 2.0 / (r.R_M + 1000.0);
  off.lon = 135.0 * kDeg;
  EXPECT_NEAR(nav_error(t, off).horiz_m, 2.0, 1e-9);
}

// The difference of two ECEF positions against the same difference in long double from the closed form
// r_e = ((R_N + h) cφ cλ, (R_N + h) cφ sλ, (R_N (1 − e²) + h) sφ): from 1 mm to 1000 km apart, at the
// equator, mid latitudes, near and at the poles and across the date line.
TEST(EcefDifference, MatchesTheLongDoubleDifferenceOfTheClosedForm) {
  auto ecef = [](long double lat, long double lon, long double h) {
    const long double s = std::sin(lat), c = std::cos(lat);
    const long double RN = wgs84::kA / std::sqrt(1.0L - (long double)wgs84::kE2 * s * s);
    return std::array<long double, 3>{(RN + h) * c * std::cos(lon), (RN + h) * c * std::sin(lon),
                                      (RN * (1.0L - (long double)wgs84::kE2) + h) * s};
  };
  double worst = 0;
  for (double lat_deg : {0.0, 30.0, -45.0, 89.99999, 90.0, -90.0})
    for (double lon_deg : {0.0, 100.0, 179.99999, -180.0})
      for (double sep : {1e-3, 1.0, 1e3, 1e6}) {
        const double lat = lat_deg * kDeg, lon = lon_deg * kDeg, d = sep / wgs84::kA;
        const double lat2 = std::clamp(lat - 0.6 * d, -M_PI / 2, M_PI / 2);
        const double lon2 = std::remainder(lon + 0.8 * d / std::max(std::cos(lat), 1e-3), 2 * M_PI);
        const double h = 250.0, h2 = 250.0 + 0.3 * sep;
        const Vec3<double> dr = ecef_difference(lat, lon, h, lat2, lon2, h2);
        const auto a = ecef(lat, lon, h), b = ecef(lat2, lon2, h2);
        const long double ex = a[0] - b[0], ey = a[1] - b[1], ez = a[2] - b[2];
        const long double n = std::sqrt(ex * ex + ey * ey + ez * ez);
        const double err = double(
            std::sqrt((dr.x - ex) * (dr.x - ex) + (dr.y - ey) * (dr.y - ey) + (dr.z - ez) * (dr.z - ez)) / n);
        worst = std::max(worst, err);
        // The long double reference itself carries ~ulp(6.4e6 m) = 4.5e-13 m (the worst case, 1 mm apart on
        // the equator, is that); the plain double difference would carry 9.3e-10 m.
        EXPECT_LT(err, 1e-14 + 2e-12 / double(n)) << lat_deg << " " << lon_deg << " " << sep;
      }
  std::printf("[ measured ] ecef_difference vs long double: worst relative %.2e\n", worst);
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

// A diverged attitude alone (position and velocity still finite) must not read as a zero attitude error.
TEST(NavError, ANonFiniteAttitudeIsANonFiniteError) {
  NavState<double> s = io::to_state(truth());
  s.q_bn = Quat<double>{std::nan(""), 0.0, 0.0, 0.0};
  const NavErrors e = nav_error(truth(), s);
  EXPECT_FALSE(std::isfinite(e.att_rad));
  EXPECT_FALSE(std::isfinite(e.heading_rad));
  s.q_bn.w = 0.0, s.q_bn.x = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(std::isfinite(nav_error(truth(), s).att_rad));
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
