#include "strapbench/io/imu_file.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstring>

#include "strapbench/io/error.hpp"
#include "strapbench/io/file_format.hpp"
#include "strapbench/io/large_buffer.hpp"
#include "strapbench/io/npy.hpp"
#include "strapbench/io/number_text.hpp"
#include "strapbench/io/record_checks.hpp"
#include "text_rows.hpp"
#include "write_rows.hpp"

namespace strapbench::io {

namespace {

constexpr std::array<std::string_view, kImuColumns> kImuNames = {"time",   "dtheta_x", "dtheta_y", "dtheta_z",
                                                                 "dvel_x", "dvel_y",   "dvel_z"};
constexpr const char* kImuHeader =
    "# time[s] dtheta_x dtheta_y dtheta_z [rad] dvel_x dvel_y dvel_z [m/s], body FRD\n";

/// Room for a .npy file's rows, for read_npy and parse_npy.
auto npy_storage(std::vector<ImuRecord>& out) {
  return [&out](std::size_t rows) {
    reserve_large(out, rows);
    out.resize(rows);
    return reinterpret_cast<double*>(out.data());
  };
}

/// A .npy file's records, each checked as a text line is (record_checks.hpp), at "file: row R" (from 1).
void check_npy_records(const std::vector<ImuRecord>& out, const std::string& path,
                       const ImuReadOptions& opt) {
  if (out.empty())
    detail::throw_no_rows(path);
  check_imu_records(out, opt, [&](std::size_t i) { return path + ": row " + std::to_string(i + 1); });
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
  ImuSampleChecks checks(opt);
  detail::for_each_row(text, name, kImuNames, [&](long line, const double* f) {
    ImuRecord r;
    std::memcpy(&r, f, sizeof r);
    out.push_back(r);
    lines.push_back(line);
    if (const auto problem = checks(r))
      throw InputError(where(name, lines[problem->index], problem->reason));
  });
  if (const auto gap = imu_gap_problem(out, opt.max_gap))
    throw InputError(where(name, lines[gap->index], gap->reason));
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
  detail::write_rows(path, kImuHeader, reinterpret_cast<const double*>(records.data()), records.size(),
                     kImuColumns);
}

}  // namespace strapbench::io
