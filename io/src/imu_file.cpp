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
#include "strapbench/io/record_checks.hpp"
#include "text_rows.hpp"

namespace strapbench::io {

namespace {

constexpr std::array<std::string_view, kImuColumns> kImuNames = {"time",   "dtheta_x", "dtheta_y", "dtheta_z",
                                                                 "dvel_x", "dvel_y",   "dvel_z"};
constexpr const char* kImuHeader =
    "# time[s] dtheta_x dtheta_y dtheta_z [rad] dvel_x dvel_y dvel_z [m/s], body FRD\n";

/// Where a record came from, for messages: a text file's line, or a .npy file's row (from 1).
struct SourcePlace {
  const std::string& path;
  bool npy;
  std::string at(long k, const std::string& what) const {
    return npy ? path + ": row " + std::to_string(k) + ": " + what : where(path, k, what);
  }
};

/// The checks of one record, in file order (record_checks.hpp: the same reasons as the Python module's):
/// time increases from t0, and plausibility. With `first_is_history` the first record must lie at t0 and
/// is checked over the first interval once the second record is known (`finish`).
class RecordChecks {
 public:
  RecordChecks(const SourcePlace& place, const ImuReadOptions& opt)
      : place_(place), opt_(opt), t_prev_(opt.t0) {}
  void operator()(long line, const ImuRecord& r, bool first) {
    if (opt_.first_is_history && first) {
      if (r.t != opt_.t0) {
        char buf[200];
        std::snprintf(buf, sizeof buf,
                      "field 1 (time): %.17g is not the initial state's time %.17g: with --first-sample "
                      "history the first record is the sample at t0",
                      r.t, opt_.t0);
        throw InputError(place_.at(line, buf));
      }
      history_ = r, history_line_ = line;
      return;
    }
    if (const std::string why = imu_sample_problem(r, t_prev_, first, opt_); !why.empty())
      throw InputError(place_.at(line, why));
    if (history_line_ > 0) {  // the history record's bounds over the first interval
      const double dt = r.t - history_.t;
      if (const std::string why = imu_sample_problem(history_, history_.t - dt, false, opt_); !why.empty())
        throw InputError(place_.at(history_line_, why));
      history_line_ = 0;
    }
    t_prev_ = r.t;
  }

 private:
  const SourcePlace& place_;
  const ImuReadOptions& opt_;
  double t_prev_;
  ImuRecord history_{};
  long history_line_ = 0;
};

/// Gaps (record_checks.hpp): `line(i)` is record i's place.
template <class Line>
void check_gaps(const SourcePlace& place, const std::vector<ImuRecord>& out, const ImuReadOptions& opt,
                Line&& line) {
  if (const auto gap = imu_gap_problem(out, opt.max_gap))
    throw InputError(place.at(line(gap->index), gap->reason));
}

/// Room for a .npy file's rows, for read_npy and parse_npy.
auto npy_storage(std::vector<ImuRecord>& out) {
  return [&out](std::size_t rows) {
    reserve_large(out, rows);
    out.resize(rows);
    return reinterpret_cast<double*>(out.data());
  };
}

/// The checks of a .npy file's records, each as a text line's, at "path: row R".
void check_npy_records(const std::vector<ImuRecord>& out, const std::string& path,
                       const ImuReadOptions& opt) {
  if (out.empty())
    detail::throw_no_rows(path);
  const SourcePlace place{path, true};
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
}

std::vector<ImuRecord> read_imu_npy(const std::string& path, const ImuReadOptions& opt) {
  std::vector<ImuRecord> out;
  read_npy(path, kImuColumns, npy_storage(out));
  check_npy_records(out, path, opt);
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
  const SourcePlace place{name, false};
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

std::vector<ImuRecord> parse_imu_npy(std::string_view bytes, const std::string& name,
                                     const ImuReadOptions& opt) {
  std::vector<ImuRecord> out;
  parse_npy(bytes, name, kImuColumns, npy_storage(out));
  check_npy_records(out, name, opt);
  return out;
}

std::vector<ImuRecord> read_imu_file(const std::string& path, const ImuReadOptions& opt) {
  if (format_of(path) == FileFormat::npy)
    return read_imu_npy(path, opt);
  const ByteBuffer text = read_whole_file(path);
  return parse_imu_text(std::string_view(text.data(), text.size()), path, opt);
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
