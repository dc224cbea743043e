#include "strapbench/validate/errors.hpp"

#include <algorithm>
#include <cmath>

#include "strapbench/convert/attitude.hpp"
#include "strapbench/earth/wgs84.hpp"

namespace strapbench::validate {

void NavErrors::absorb(const NavErrors& e) {
  att_rad = std::max(att_rad, e.att_rad);
  vel_mps = std::max(vel_mps, e.vel_mps);
  horiz_m = std::max(horiz_m, e.horiz_m);
  vert_m = std::max(vert_m, e.vert_m);
}

NavErrors nav_error(const io::NavRecord& truth, const NavState<double>& est) {
  constexpr double kDeg = M_PI / 180.0;
  const double lat = truth.lat_deg * kDeg;
  const auto r = wgs84::radii(lat);
  const Quat<double> q_true =
      quat_from_euler(Euler<double>{truth.roll_deg * kDeg, truth.pitch_deg * kDeg, truth.yaw_deg * kDeg});
  // Rotation from truth to estimate; atan2 of the vector and scalar parts keeps small angles accurate.
  const Quat<double> d = conj(q_true) * est.q_bn;
  const double angle = 2.0 * std::atan2(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), std::abs(d.w));
  // Longitude difference wrapped into (−π, π], so a date-line crossing is not a 40 000 km error.
  const double dlon = std::remainder(est.lon - truth.lon_deg * kDeg, 2.0 * M_PI);
  const double north = (est.lat - lat) * (r.R_M + truth.h);
  const double east = dlon * (r.R_N + truth.h) * std::cos(lat);
  const Vec3<double> dv = est.v_n - Vec3<double>{truth.v_N, truth.v_E, truth.v_D};
  return {angle, std::sqrt(norm2(dv)), std::hypot(north, east), std::abs(est.h - truth.h)};
}

}  // namespace strapbench::validate
