#include "strapbench/io/imu_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "strapbench/io/error.hpp"
#include "strapbench/io/text_table.hpp"

namespace strapbench::io {

namespace {

/// |v| without overflow for components near the largest double (a log's 1e308 must be named, not "inf").
double safe_norm(const Vec3<double>& v) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (m == 0)
    return 0;
  const Vec3<double> u = v * (1.0 / m);
  return m * std::sqrt(norm2(u));
}

void check_plausible(const std::string& path, long line, const ImuRecord& r, double dt,
                     const ImuReadOptions& opt) {
  const double dtheta = safe_norm(r.dtheta), dvel = safe_norm(r.dvel);
  char buf[320];
  if (!(dtheta < M_PI)) {
    std::snprintf(
        buf, sizeof buf,
        "fields 2-4 (dtheta): |dtheta| = %.6g rad in one sample, not below pi: no coning or sculling "
        "algorithm tells such a rotation from its alias (a higher IMU rate is needed)",
        dtheta);
    throw InputError(where(path, line, buf));
  }
  if (dtheta > opt.max_rate_rad_s * dt) {
    std::snprintf(
        buf, sizeof buf,
        "fields 2-4 (dtheta): %.6g deg/s (|dtheta| = %.6g rad over %.6g s) exceeds the bound of %.6g "
        "deg/s (--max-rate-dps widens it)",
        dtheta / dt * 180.0 / M_PI, dtheta, dt, opt.max_rate_rad_s * 180.0 / M_PI);
    throw InputError(where(path, line, buf));
  }
  if (dvel > opt.max_accel_mps2 * dt) {
    std::snprintf(
        buf, sizeof buf,
        "fields 5-7 (dvel): %.6g m/s2 (|dvel| = %.6g m/s over %.6g s) exceeds the bound of %.6g m/s2 "
        "(--max-accel widens it)",
        dvel / dt, dvel, dt, opt.max_accel_mps2);
    throw InputError(where(path, line, buf));
  }
}

}  // namespace

std::vector<ImuRecord> read_imu_file(const std::string& path, const ImuReadOptions& opt) {
  std::vector<ImuRecord> out;
  std::vector<long> lines;
  double t_prev = opt.t0;
  read_table(path, {"time", "dtheta_x", "dtheta_y", "dtheta_z", "dvel_x", "dvel_y", "dvel_z"},
             [&](long line, const std::vector<double>& f) {
               if (opt.first_is_history && out.empty()) {
                 if (f[0] != opt.t0) {
                   char buf[200];
                   std::snprintf(buf, sizeof buf,
                                 "field 1 (time): %.17g is not the initial state's time %.17g: with "
                                 "--first-sample history the first record is the sample at t0",
                                 f[0], opt.t0);
                   throw InputError(where(path, line, buf));
                 }
                 out.push_back({f[0], {f[1], f[2], f[3]}, {f[4], f[5], f[6]}});
                 lines.push_back(line);
                 return;  // its interval lies before the file: checked below, over the first interval
               }
               if (!(f[0] > t_prev))
                 throw InputError(where(path, line,
                                        "field 1 (time): " + std::to_string(f[0]) +
                                            " does not increase (previous " + std::to_string(t_prev) +
                                            (out.empty() ? ", the initial state's time; a file whose first "
                                                           "record lies at t0 needs --first-sample history)"
                                                         : ")")));
               const double dt = f[0] - t_prev;
               t_prev = f[0];
               out.push_back({f[0], {f[1], f[2], f[3]}, {f[4], f[5], f[6]}});
               if (opt.plausible)
                 check_plausible(path, line, out.back(), dt, opt);
               lines.push_back(line);
             });
  if (opt.first_is_history && opt.plausible && out.size() >= 2)
    check_plausible(path, lines[0], out[0], out[1].t - out[0].t, opt);
  // Gaps: an interval far longer than the typical one means lost samples, whose increments are missing
  // from the data; integrating across them silently would be wrong.
  if (out.size() >= 3) {
    std::vector<double> dts;
    for (std::size_t i = 1; i < out.size(); ++i)
      dts.push_back(out[i].t - out[i - 1].t);
    std::vector<double> sorted = dts;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double median = sorted[sorted.size() / 2];
    for (std::size_t i = 0; i < dts.size(); ++i)
      if (dts[i] > opt.max_gap * median) {
        char buf[160];
        std::snprintf(buf, sizeof buf,
                      "field 1 (time): gap of %.6g s after t = %.17g, %.1f times the median interval", dts[i],
                      out[i].t, dts[i] / median);
        throw InputError(where(path, lines[i + 1], buf));
      }
  }
  return out;
}

ImuWithHistory split_history(const std::vector<ImuRecord>& records, double t0, const std::string& path) {
  if (records.empty() || records[0].t != t0)
    throw InputError(path + ": with --first-sample history the first record must lie at the initial time");
  if (records.size() < 2)
    throw InputError(path + ": only the history record at t0; no sample after it to mechanize");
  const std::vector<ImuRecord> rest(records.begin() + 1, records.end());
  const ImuRecord& h = records[0];
  return {{h.dtheta, h.dvel, records[1].t - h.t}, to_increments(rest, t0)};
}

std::vector<Increment<double>> to_increments(const std::vector<ImuRecord>& records, double t0) {
  std::vector<Increment<double>> out;
  out.reserve(records.size());
  double t_prev = t0;
  for (const auto& r : records) {
    out.push_back({r.dtheta, r.dvel, r.t - t_prev});
    t_prev = r.t;
  }
  return out;
}

std::string format_imu(const std::vector<ImuRecord>& records) {
  std::string s = "# time[s] dtheta_x dtheta_y dtheta_z [rad] dvel_x dvel_y dvel_z [m/s], body FRD\n";
  char buf[256];
  for (const auto& r : records) {
    std::snprintf(buf, sizeof buf, "%.17g %.17g %.17g %.17g %.17g %.17g %.17g\n", r.t, r.dtheta.x, r.dtheta.y,
                  r.dtheta.z, r.dvel.x, r.dvel.y, r.dvel.z);
    s += buf;
  }
  return s;
}

}  // namespace strapbench::io
