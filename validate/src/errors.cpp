#include "strapbench/validate/errors.hpp"

#include <algorithm>
#include <cmath>

#include "strapbench/convert/attitude.hpp"
#include "strapbench/earth/wgs84.hpp"

namespace strapbench::validate {

void NavErrors::absorb(const NavErrors& e) {
  att_rad = std::max(att_rad, e.att_rad);
  heading_rad = std::max(heading_rad, e.heading_rad);
  vel_mps = std::max(vel_mps, e.vel_mps);
  horiz_m = std::max(horiz_m, e.horiz_m);
  vert_m = std::max(vert_m, e.vert_m);
}

TruthEpoch truth_epoch(const io::NavRecord& truth) {
  constexpr double kDeg = M_PI / 180.0;
  const double lat = truth.lat_deg * kDeg;
  const auto r = wgs84::radii(lat);
  return {quat_from_euler(Euler<double>{truth.roll_deg * kDeg, truth.pitch_deg * kDeg, truth.yaw_deg * kDeg}),
          Vec3<double>{truth.v_N, truth.v_E, truth.v_D},
          lat,
          truth.lon_deg * kDeg,
          truth.h,
          r.R_M + truth.h,
          (r.R_N + truth.h) * std::cos(lat)};
}

NavErrors nav_error(const TruthEpoch& t, const NavState<double>& est) {
  // Rotation from truth to estimate; atan2 of the vector and scalar parts keeps small angles accurate.
  const Quat<double> d = conj(t.q_bn) * est.q_bn;
  const double angle = 2.0 * std::atan2(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), std::abs(d.w));
  // The same rotation in NED, q_est ⊗ q_true*: its rotation vector's down component is the heading error.
  const Quat<double> d_n = est.q_bn * conj(t.q_bn);
  const double s_n = std::sqrt(d_n.x * d_n.x + d_n.y * d_n.y + d_n.z * d_n.z);
  const double psi_d = s_n > 0 ? 2.0 * std::atan2(s_n, std::abs(d_n.w)) * std::abs(d_n.z) / s_n : 0.0;
  // Longitude difference wrapped into (−π, π], so a date-line crossing is not a 40 000 km error.
  const double dlon = std::remainder(est.lon - t.lon, 2.0 * M_PI);
  const double north = (est.lat - t.lat) * t.m_per_rad_north;
  const double east = dlon * t.m_per_rad_east;
  const Vec3<double> dv = est.v_n - t.v_n;
  return {angle, std::sqrt(norm2(dv)), std::hypot(north, east), std::abs(est.h - t.h), psi_d};
}

NavErrors nav_error(const io::NavRecord& truth, const NavState<double>& est) {
  return nav_error(truth_epoch(truth), est);
}

}  // namespace strapbench::validate
