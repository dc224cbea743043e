#include "strapbench/io/imu_file.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "strapbench/io/atomic_file.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/file_format.hpp"
#include "strapbench/io/large_buffer.hpp"
#include "strapbench/io/npy.hpp"
#include "strapbench/io/number_text.hpp"
#include "text_rows.hpp"

namespace strapbench::io {

namespace {

constexpr std::array<std::string_view, kImuColumns> kImuNames = {"time",   "dtheta_x", "dtheta_y", "dtheta_z",
                                                                 "dvel_x", "dvel_y",   "dvel_z"};
constexpr const char* kImuHeader =
    "# time[s] dtheta_x dtheta_y dtheta_z [rad] dvel_x dvel_y dvel_z [m/s], body FRD\n";

/// Where a record came from, for messages: a text file's line, or a .npy file's row (from 1).
struct Place {
  const std::string& path;
  bool npy;
  std::string at(long k, const std::string& what) const {
    return npy ? path + ": row " + std::to_string(k) + ": " + what : where(path, k, what);
  }
};

/// |v| without overflow for components near the largest double (a log's 1e308 must be named, not "inf").
double safe_norm(const Vec3<double>& v) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (m == 0)
    return 0;
  const Vec3<double> u = v * (1.0 / m);
  return m * std::sqrt(norm2(u));
}

void check_plausible(const Place& place, long line, const ImuRecord& r, double dt,
                     const ImuReadOptions& opt) {
  const double dtheta = safe_norm(r.dtheta), dvel = safe_norm(r.dvel);
  char buf[320];
  if (!(dtheta < M_PI)) {
    std::snprintf(
        buf, sizeof buf,
        "fields 2-4 (dtheta): |dtheta| = %.6g rad in one sample, not below pi: no coning or sculling "
        "algorithm tells such a rotation from its alias (a higher IMU rate is needed)",
        dtheta);
    throw InputError(place.at(line, buf));
  }
  if (dtheta > opt.max_rate_rad_s * dt) {
    std::snprintf(
        buf, sizeof buf,
        "fields 2-4 (dtheta): %.6g deg/s (|dtheta| = %.6g rad over %.6g s) exceeds the bound of %.6g "
        "deg/s (--max-rate-dps widens it)",
        dtheta / dt * 180.0 / M_PI, dtheta, dt, opt.max_rate_rad_s * 180.0 / M_PI);
    throw InputError(place.at(line, buf));
  }
  if (dvel > opt.max_accel_mps2 * dt) {
    std::snprintf(
        buf, sizeof buf,
        "fields 5-7 (dvel): %.6g m/s2 (|dvel| = %.6g m/s over %.6g s) exceeds the bound of %.6g m/s2 "
        "(--max-accel widens it)",
        dvel / dt, dvel, dt, opt.max_accel_mps2);
    throw InputError(place.at(line, buf));
  }
}

/// The checks of one record, in file order: time increases (from t0), and plausibility.
class RecordChecks {
 public:
  RecordChecks(const Place& place, const ImuReadOptions& opt) : place_(place), opt_(opt), t_prev_(opt.t0) {}
  void operator()(long line, const ImuRecord& r, bool first) {
    if (!(r.t > t_prev_))
      throw InputError(place_.at(line, "field 1 (time): " + std::to_string(r.t) +
                                           " does not increase (previous " + std::to_string(t_prev_) +
                                           (first ? ", the initial state's time)" : ")")));
    const double dt = r.t - t_prev_;
    t_prev_ = r.t;
    if (opt_.plausible)
      check_plausible(place_, line, r, dt, opt_);
  }

 private:
  const Place& place_;
  const ImuReadOptions& opt_;
  double t_prev_;
};

/// Gaps: an interval far longer than the typical one means lost samples, whose increments are missing
/// from the data; integrating across them silently would be wrong. `line(i)` is record i's place.
template <class Line>
void check_gaps(const Place& place, const std::vector<ImuRecord>& out, const ImuReadOptions& opt,
                Line&& line) {
  if (out.size() < 3)
    return;
  std::vector<double> dts(out.size() - 1);
  for (std::size_t i = 1; i < out.size(); ++i)
    dts[i - 1] = out[i].t - out[i - 1].t;
  std::vector<double> sorted = dts;
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (std::size_t i = 0; i < dts.size(); ++i)
    if (dts[i] > opt.max_gap * median) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "field 1 (time): gap of %.6g s after t = %.17g, %.1f times the median interval", dts[i],
                    out[i].t, dts[i] / median);
      throw InputError(place.at(line(i + 1), buf));
    }
}

std::vector<ImuRecord> read_imu_npy(const std::string& path, const ImuReadOptions& opt) {
  std::vector<ImuRecord> out;
  read_npy(path, kImuColumns, [&](std::size_t rows) {
    reserve_large(out, rows);
    out.resize(rows);
    return reinterpret_cast<double*>(out.data());
  });
  if (out.empty())
    detail::throw_no_rows(path);
  const Place place{path, true};
  RecordChecks checks(place, opt);
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double* f = reinterpret_cast<const double*>(&out[i]);
    for (std::size_t c = 0; c < kImuColumns; ++c)
      if (!std::isfinite(f[c])) {
        char buf[32];
        *format_shortest(buf, f[c]) = '\0';
        throw InputError(place.at(long(i + 1), "field " + std::to_string(c + 1) + " (" +
                                                   std::string(kImuNames[c]) + "): " + buf +
                                                   " is not finite"));
      }
    checks(long(i + 1), out[i], i == 0);
  }
  check_gaps(place, out, opt, [](std::size_t i) { return long(i + 1); });
  return out;
}

}  // namespace

std::vector<ImuRecord> parse_imu_text(std::string_view text, const std::string& name,
                                      const ImuReadOptions& opt) {
  std::vector<ImuRecord> out;
  std::vector<long> lines;
  // About 150 bytes a line at full precision; a guess, so that a large file is not copied as it grows.
  reserve_large(out, text.size() / 128 + 16);
  reserve_large(lines, text.size() / 128 + 16);
  const Place place{name, false};
  RecordChecks checks(place, opt);
  detail::for_each_row(text, name, kImuNames, [&](long line, const double* f) {
    ImuRecord r;
    std::memcpy(&r, f, sizeof r);
    checks(line, r, out.empty());
    out.push_back(r);
    lines.push_back(line);
  });
  check_gaps(place, out, opt, [&](std::size_t i) { return lines[i]; });
  return out;
}

std::vector<ImuRecord> read_imu_file(const std::string& path, const ImuReadOptions& opt) {
  if (format_of(path) == FileFormat::npy)
    return read_imu_npy(path, opt);
  const ByteBuffer text = read_whole_file(path);
  return parse_imu_text(std::string_view(text.data(), text.size()), path, opt);
}

std::vector<Increment<double>> to_increments(const std::vector<ImuRecord>& records, double t0) {
  std::vector<Increment<double>> out;
  reserve_large(out, records.size());
  double t_prev = t0;
  for (const auto& r : records) {
    out.push_back({r.dtheta, r.dvel, r.t - t_prev});
    t_prev = r.t;
  }
  return out;
}

std::string format_imu(const std::vector<ImuRecord>& records) {
  return format_table(kImuHeader, reinterpret_cast<const double*>(records.data()), records.size(),
                      kImuColumns);
}

void write_imu_file(const std::string& path, const std::vector<ImuRecord>& records) {
  AtomicFile out(path);
  const auto* data = reinterpret_cast<const double*>(records.data());
  if (format_of(path) == FileFormat::npy)
    write_npy(out, data, records.size(), kImuColumns);
  else
    write_table(out, kImuHeader, data, records.size(), kImuColumns);
  out.commit();
}

}  // namespace strapbench::io
