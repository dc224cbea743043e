#include "strapbench/io/imu_file.hpp"

#include <cstdio>

#include "strapbench/io/error.hpp"
#include "strapbench/io/record_checks.hpp"
#include "strapbench/io/text_table.hpp"

namespace strapbench::io {

std::vector<ImuRecord> read_imu_file(const std::string& path, const ImuReadOptions& opt) {
  std::vector<ImuRecord> out;
  std::vector<long> lines;
  double t_prev = opt.t0;
  read_table(path, {"time", "dtheta_x", "dtheta_y", "dtheta_z", "dvel_x", "dvel_y", "dvel_z"},
             [&](long line, const std::vector<double>& f) {
               const ImuRecord r{f[0], {f[1], f[2], f[3]}, {f[4], f[5], f[6]}};
               if (opt.first_is_history && out.empty()) {
                 if (r.t != opt.t0) {
                   char buf[200];
                   std::snprintf(buf, sizeof buf,
                                 "field 1 (time): %.17g is not the initial state's time %.17g: with "
                                 "--first-sample history the first record is the sample at t0",
                                 r.t, opt.t0);
                   throw InputError(where(path, line, buf));
                 }
                 out.push_back(r);
                 lines.push_back(line);
                 return;  // its interval lies before the file: checked below, over the first interval
               }
               if (const std::string why = imu_sample_problem(r, t_prev, out.empty(), opt); !why.empty())
                 throw InputError(where(path, line, why));
               t_prev = r.t;
               out.push_back(r);
               lines.push_back(line);
             });
  // The history record's bounds over the first interval (its own began before the file).
  if (opt.first_is_history && out.size() >= 2)
    if (const std::string why = imu_sample_problem(out[0], 2 * out[0].t - out[1].t, false, opt); !why.empty())
      throw InputError(where(path, lines[0], why));
  if (const auto gap = imu_gap_problem(out, opt.max_gap))
    throw InputError(where(path, lines[gap->index], gap->reason));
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
