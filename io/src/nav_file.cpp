#include "strapbench/io/nav_file.hpp"

#include <cmath>
#include <cstdio>

#include "strapbench/convert/attitude.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/record_checks.hpp"
#include "strapbench/io/text_table.hpp"

namespace strapbench::io {

namespace {
constexpr double kDeg = M_PI / 180.0;
const std::vector<std::string_view> kNavColumns = {"time", "lat", "lon",  "h",     "v_N",
                                                   "v_E",  "v_D", "roll", "pitch", "yaw"};

NavRecord from_fields(const std::vector<double>& f) {
  return {f[0], f[1], f[2], f[3], f[4], f[5], f[6], f[7], f[8], f[9]};
}
}  // namespace

NavRecord to_record(double t, const NavState<double>& s) {
  const Euler<double> e = euler_from_quat(s.q_bn);
  return {t,       s.lat / kDeg,  s.lon / kDeg,   s.h,         s.v_n.x, s.v_n.y,
          s.v_n.z, e.roll / kDeg, e.pitch / kDeg, e.yaw / kDeg};
}

NavState<double> to_state(const NavRecord& r) {
  const Quat<double> q =
      quat_from_euler(Euler<double>{r.roll_deg * kDeg, r.pitch_deg * kDeg, r.yaw_deg * kDeg});
  return NavState<double>::initial(q, {r.v_N, r.v_E, r.v_D}, r.lat_deg * kDeg, r.lon_deg * kDeg, r.h);
}

NavRecord parse_nav_record(std::string_view text, const std::string& what) {
  const NavRecord r = from_fields(parse_list(text, kNavColumns.size(), what));
  if (std::abs(r.lat_deg) > 90.0)
    throw InputError(what + ": latitude " + std::to_string(r.lat_deg) + " deg outside [-90, 90]");
  return r;
}

std::vector<NavRecord> read_nav_file(const std::string& path) {
  std::vector<NavRecord> out;
  read_table(path, kNavColumns, [&](long line, const std::vector<double>& f) {
    const NavRecord r = from_fields(f);
    if (const std::string why = nav_record_problem(r); !why.empty())
      throw InputError(where(path, line, why));
    out.push_back(r);
  });
  return out;
}

void check_plausible(const NavRecord& r, const std::string& what, const StateBounds& b) {
  char buf[256];
  if (!(r.h >= b.min_h && r.h <= b.max_h)) {
    std::snprintf(buf, sizeof buf,
                  ": h = %.6g m outside [%.6g, %.6g] m (--max-height widens the upper bound)", r.h, b.min_h,
                  b.max_h);
    throw InputError(what + buf);
  }
  const double speed = std::sqrt(r.v_N * r.v_N + r.v_E * r.v_E + r.v_D * r.v_D);
  if (!(speed <= b.max_speed)) {
    std::snprintf(buf, sizeof buf, ": speed |v| = %.6g m/s above %.6g m/s", speed, b.max_speed);
    throw InputError(what + buf);
  }
}

std::string format_nav(const std::vector<NavRecord>& records) {
  std::string s = "# time[s] lat lon [deg] h[m] v_N v_E v_D [m/s] roll pitch yaw [deg]\n";
  char buf[400];
  for (const auto& r : records) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", r.t,
                  r.lat_deg, r.lon_deg, r.h, r.v_N, r.v_E, r.v_D, r.roll_deg, r.pitch_deg, r.yaw_deg);
    s += buf;
  }
  return s;
}

}  // namespace strapbench::io
