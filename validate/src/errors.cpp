#include "strapbench/validate/errors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "strapbench/convert/attitude.hpp"
#include "strapbench/convert/ecef.hpp"
#include "strapbench/convert/ne_quaternion.hpp"
#include "strapbench/earth/wgs84.hpp"
#include "strapbench/lane/trig.hpp"

namespace strapbench::validate {

void NavErrors::absorb(const NavErrors& e) {
  att_rad = std::max(att_rad, e.att_rad);
  heading_rad = std::max(heading_rad, e.heading_rad);
  vel_mps = std::max(vel_mps, e.vel_mps);
  horiz_m = std::max(horiz_m, e.horiz_m);
  vert_m = std::max(vert_m, e.vert_m);
}

namespace {
/// C_n^e v^n: the NED axes' ECEF components N = (−sφ cλ, −sφ sλ, cφ), E = (−sλ, cλ, 0),
/// D = (−cφ cλ, −cφ sλ, −sφ) (convert/ne_quaternion.hpp's q_ne).
Vec3<double> ecef_velocity(double lat, double lon, const Vec3<double>& v_n) {
  const auto [s, c] = sin_cos(lat);
  const auto [sl, cl] = sin_cos(lon);
  return {-s * cl * v_n.x - sl * v_n.y - c * cl * v_n.z, -s * sl * v_n.x + cl * v_n.y - c * sl * v_n.z,
          c * v_n.x - s * v_n.z};
}

/// Rotation vector of a unit quaternion, the shorter way round; atan2 keeps small angles accurate. A
/// non-finite quaternion gives a non-finite vector (never a zero error).
Vec3<double> rotvec(const Quat<double>& q) {
  const double sgn = q.w < 0 ? -1.0 : 1.0;
  const Vec3<double> u = sgn * q.vec();
  const double s = std::sqrt(norm2(u));
  if (s == 0)
    return Vec3<double>::zero();
  return (2.0 * std::atan2(s, sgn * q.w) / s) * u;
}
}  // namespace

TruthEpoch truth_epoch(const io::NavRecord& truth) {
  constexpr double kDeg = std::numbers::pi / 180.0;
  const double lat = truth.lat_deg * kDeg, lon = truth.lon_deg * kDeg;
  const Quat<double> q_bn =
      quat_from_euler(Euler<double>{truth.roll_deg * kDeg, truth.pitch_deg * kDeg, truth.yaw_deg * kDeg});
  const Vec3<double> v_n{truth.v_N, truth.v_E, truth.v_D};
  const auto [s, c] = sin_cos(lat);
  const auto [sl, cl] = sin_cos(lon);
  return {q_bn,
          v_n,
          lat,
          lon,
          truth.h,
          quat_ne_from_geodetic(lat, lon) * q_bn,
          ecef_velocity(lat, lon, v_n),
          Vec3<double>{c * cl, c * sl, s}};
}

NavErrors nav_error(const TruthEpoch& t, const NavState<double>& est) {
  const Quat<double> q_be = quat_ne_from_geodetic(est.lat, est.lon) * est.q_bn;
  // The rotation from the true to the estimated attitude, in ECEF: q_be,est = q(ψ^e) ⊗ q_be,true.
  const Vec3<double> psi_e = rotvec(q_be * conj(t.q_be));
  const Vec3<double> dr = ecef_difference(est.lat, est.lon, est.h, t.lat, t.lon, t.h);
  const Vec3<double> dr_h = dr - dot(dr, t.up_e) * t.up_e;
  const Vec3<double> dv = ecef_velocity(est.lat, est.lon, est.v_n) - t.v_e;
  return {std::sqrt(norm2(psi_e)), std::sqrt(norm2(dv)), std::sqrt(norm2(dr_h)), std::abs(est.h - t.h),
          std::abs(dot(psi_e, t.up_e))};
}

NavErrors nav_error(const io::NavRecord& truth, const NavState<double>& est) {
  return nav_error(truth_epoch(truth), est);
}

}  // namespace strapbench::validate
