// Position algorithms: the q_ne conversions, each algorithm's order on a closed-form path, and a pass at or
// near the pole.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "strapbench/convert/ecef.hpp"
#include "strapbench/convert/ne_quaternion.hpp"
#include "strapbench/position/midpoint.hpp"
#include "strapbench/position/ne_quaternion.hpp"
#include "strapbench/position/rectangular.hpp"
#include "strapbench/position/trapezoidal.hpp"
#include "test_support.hpp"

namespace strapbench {
namespace {

using test::kDeg;

TEST(NeQuaternion, IsTheNedFrameAndComesBack) {
  for (double lat_deg : {-90.0, -89.9999, -45.0, 0.0, 30.0, 89.99999, 90.0})
    for (double lon_deg : {-179.0, -30.0, 0.0, 100.0, 180.0}) {
      const double lat = lat_deg * kDeg, lon = lon_deg * kDeg;
      const Quat<double> q = quat_ne_from_geodetic(lat, lon);
      const Mat3<double> C = dcm_from_quat(q);  // columns: N, E, D in e
      const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
      const double N[3] = {-sl * co, -sl * so, cl}, E[3] = {-so, co, 0}, D[3] = {-cl * co, -cl * so, -sl};
      for (int r = 0; r < 3; ++r) {
        EXPECT_NEAR(C.m[r][0], N[r], 1e-15);
        EXPECT_NEAR(C.m[r][1], E[r], 1e-15);
        EXPECT_NEAR(C.m[r][2], D[r], 1e-15);
      }
      const NePosition<double> p = geodetic_from_quat_ne(q);
      EXPECT_NEAR(p.lat, lat, 1e-15) << lat_deg;
      if (std::abs(lat_deg) < 90.0) {
        EXPECT_NEAR(std::remainder(p.lon - lon, 2 * M_PI), 0.0, 1e-9) << lat_deg << " " << lon_deg;
        EXPECT_NEAR(p.cos_wa, 1.0, 1e-9);
        EXPECT_NEAR(p.sin_wa, 0.0, 1e-9);
      }
      EXPECT_TRUE(std::isfinite(p.lon) && std::isfinite(p.cos_wa) && std::isfinite(p.sin_wa));
      // −q is the same rotation.
      const NePosition<double> m = geodetic_from_quat_ne(Quat<double>{-q.w, -q.x, -q.y, -q.z});
      EXPECT_NEAR(m.lat, p.lat, 1e-15);
    }
}

// A path given as lat(t), lon(t), h(t) in closed form, and its exact NED velocity.
struct Path {
  double lat(double t) const { return 0.6 + 2e-4 * std::sin(0.05 * t); }
  double lon(double t) const { return 0.2 + 3e-5 * t + 1e-4 * std::cos(0.03 * t); }
  double h(double t) const { return 500.0 + 20.0 * std::sin(0.02 * t); }
  Vec3<double> v(double t) const {
    const auto r = wgs84::radii(lat(t));
    const double dlat = 2e-4 * 0.05 * std::cos(0.05 * t), dlon = 3e-5 - 1e-4 * 0.03 * std::sin(0.03 * t);
    return {(r.R_M + h(t)) * dlat, (r.R_N + h(t)) * std::cos(lat(t)) * dlon,
            -20.0 * 0.02 * std::cos(0.02 * t)};
  }
};

// Runs a position algorithm over [0, 200 s] with exact velocities; the Earth terms at t_{k−1} and at the true
// mid-point (what a two-pass velocity algorithm supplies). Returns the end position error [m].
template <class P>
double path_error(double dt) {
  const Path path;
  NavState<double> s =
      NavState<double>::initial(Quat<double>::identity(), path.v(0), path.lat(0), path.lon(0), path.h(0));
  const int n = int(std::lround(200.0 / dt));
  for (int k = 0; k < n; ++k) {
    const double t = k * dt;
    const Vec3<double> v_new = path.v(t + dt);
    const LocalEarth<double> e_prev = local_earth(s.lat, s.h, s.v_n);
    const LocalEarth<double> e_mid =
        local_earth(path.lat(t + dt / 2), path.h(t + dt / 2), path.v(t + dt / 2));
    const position::Geodetic<double> p = P::update(s, v_new, dt, e_prev, e_mid);
    s.lat = p.lat;
    s.lon = p.lon;
    s.h = p.h;
    s.v_n = v_new;
  }
  const double T = n * dt;
  const Vec3<double> a = ecef_from_geodetic(s.lat, s.lon, s.h),
                     b = ecef_from_geodetic(path.lat(T), path.lon(T), path.h(T));
  return std::sqrt(norm2(a - b));
}

template <class P>
void check_order(const char* name, double order) {
  const double e1 = path_error<P>(2.0), e2 = path_error<P>(1.0);
  std::printf("  %-12s error %.3e m at dt = 2 s, order %.3f\n", name, e1, std::log2(e1 / e2));
  EXPECT_NEAR(std::log2(e1 / e2), order, 0.15) << name;
}

TEST(Position, OrdersOnAClosedFormPath) {
  check_order<position::Rectangular>("rectangular", 1.0);
  check_order<position::Midpoint>("midpoint", 2.0);
  check_order<position::Trapezoidal>("trapezoidal", 2.0);
  check_order<position::NeQuaternion>("q_ne", 2.0);
}

// A pass by the north pole at closest distance d: in polar coordinates about the pole, colatitude
// c(t) = √(d² + (v t)²)/R_p and λ(t) = λ₀ + atan2(v t, d); its exact NED velocity from the derivatives.
struct PolarPass {
  double d, v = 100.0, lon0 = 0.4;
  double Rp = wgs84::kA * wgs84::kA / wgs84::kB;
  double lat(double t) const { return 0.5 * M_PI - std::hypot(d, v * t) / Rp; }
  double lon(double t) const { return lon0 + std::atan2(v * t, d); }
  Vec3<double> vel(double t) const {
    const auto r = wgs84::radii(lat(t));
    const double rho = std::hypot(d, v * t);
    const double dlat = -(v * v * t) / (rho * Rp), dlon = v * d / (rho * rho);
    return {r.R_M * dlat, r.R_N * std::cos(lat(t)) * dlon, 0.0};
  }
};

template <class P>
double pole_pass_error(double d) {
  const PolarPass path{d};
  const double dt = 0.01, t0 = -5.0;
  NavState<double> s =
      NavState<double>::initial(Quat<double>::identity(), path.vel(t0), path.lat(t0), path.lon(t0), 0.0);
  double worst = 0;
  for (int k = 0; k < 1000; ++k) {
    const double t = t0 + k * dt;
    const Vec3<double> v_new = path.vel(t + dt);
    const LocalEarth<double> e_prev = local_earth(s.lat, s.h, s.v_n);
    const LocalEarth<double> e_mid = local_earth(path.lat(t + dt / 2), 0.0, path.vel(t + dt / 2));
    const position::Geodetic<double> p = P::update(s, v_new, dt, e_prev, e_mid);
    s.lat = p.lat;
    s.lon = p.lon;
    s.h = p.h;
    s.v_n = v_new;
    const Vec3<double> a = ecef_from_geodetic(s.lat, s.lon, s.h);
    const Vec3<double> b = ecef_from_geodetic(path.lat(t + dt), path.lon(t + dt), 0.0);
    worst = std::max(worst, std::isfinite(a.x) ? std::sqrt(norm2(a - b)) : INFINITY);
  }
  return worst;
}

TEST(Position, QneCrossesThePoleWhereTheLatLonFormsFail) {
  // 100 m/s, 1 m per step, passing the pole at 1 km, 1 m and 1 cm: the NED frame turns by up to 180° in one
  // step at the closest pass.
  for (double d : {1000.0, 1.0, 0.01}) {
    const double qne = pole_pass_error<position::NeQuaternion>(d);
    const double mid = pole_pass_error<position::Midpoint>(d);
    std::printf("  pole pass at %g m: q_ne worst error %.3e m, midpoint %.3e m\n", d, qne, mid);
    EXPECT_LT(qne, 1e-3) << d;
  }
  EXPECT_GT(pole_pass_error<position::Midpoint>(0.01), 1.0);  // the lat/lon form does fail there
}

}  // namespace
}  // namespace strapbench
