#include "strapbench/io/nav_file.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <utility>

#include "strapbench/convert/attitude.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/file_format.hpp"
#include "strapbench/io/large_buffer.hpp"
#include "strapbench/io/npy.hpp"
#include "strapbench/io/number_text.hpp"
#include "strapbench/io/record_checks.hpp"
#include "strapbench/io/text_table.hpp"
#include "text_rows.hpp"
#include "write_rows.hpp"

namespace strapbench::io {

namespace {
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr std::array<std::string_view, kNavColumns> kNavNames = {"time", "lat", "lon",  "h",     "v_N",
                                                                 "v_E",  "v_D", "roll", "pitch", "yaw"};
constexpr const char* kNavHeader = "# time[s] lat lon [deg] h[m] v_N v_E v_D [m/s] roll pitch yaw [deg]\n";
constexpr std::size_t kGpsColumns = 11;
constexpr std::array<std::string_view, kGpsColumns> kGpsNames = {"week", "sow", "lat",  "lon",   "h",  "v_N",
                                                                 "v_E",  "v_D", "roll", "pitch", "yaw"};
constexpr const char* kGpsHeader =
    "# GPS week, seconds of week [s], lat lon [deg] h[m] v_N v_E v_D [m/s] roll pitch yaw [deg] (KF-GINS)\n";

std::string shortest(double x) {
  char buf[kMaxDoubleChars + 1];
  *format_shortest(buf, x) = '\0';
  return buf;
}

NavRecord from_fields(const double* f) {
  NavRecord r;
  std::memcpy(&r, f, sizeof r);
  return r;
}

auto npy_storage(std::vector<NavRecord>& out) {
  return [&out](std::size_t rows) {
    reserve_large(out, rows);
    out.resize(rows);
    return reinterpret_cast<double*>(out.data());
  };
}

/// A .npy file's records, each checked as a text line is (record_checks.hpp), at "file: row R" (from 1).
void check_npy_records(const std::vector<NavRecord>& out, const std::string& path) {
  if (out.empty())
    detail::throw_no_rows(path);
  check_nav_records(out, [&](std::size_t i) { return path + ": row " + std::to_string(i + 1); });
}

std::vector<NavRecord> read_nav_npy(const std::string& path, std::size_t max_rows) {
  std::vector<NavRecord> out;
  read_npy(path, kNavColumns, npy_storage(out), max_rows);
  check_npy_records(out, path);
  return out;
}

bool has_data(std::string_view line) {
  line = line.substr(0, std::min(line.find('#'), line.size()));
  return line.find_first_not_of(" \t,\r") != std::string_view::npos;
}

/// The end (past its '\n') of the first data line of `text`, looking at the lines from `scanned` on (the
/// earlier ones are known to hold none); 0 if no complete line holds data, `scanned` then set past the last
/// complete line.
std::size_t first_data_line_end(std::string_view text, std::size_t& scanned) {
  for (std::size_t eol; (eol = text.find('\n', scanned)) != std::string_view::npos; scanned = eol + 1)
    if (has_data(text.substr(scanned, eol - scanned)))
      return eol + 1;
  return 0;
}

/// The text up to the end of its first data line, read 64 KiB at a time (not the whole file).
std::string first_data_line(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f)
    throw InputError(where(path, 0, std::string("cannot open: ") + std::strerror(errno)));
  std::string text;
  std::size_t scanned = 0;
  char buf[1 << 16];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, f.get())) > 0;) {
    text.append(buf, n);
    if (const std::size_t end = first_data_line_end(text, scanned)) {
      text.resize(end);
      return text;
    }
  }
  if (std::ferror(f.get()))
    throw InputError(where(path, 0, std::string("read error: ") + std::strerror(errno)));
  return text;
}

}  // namespace

std::vector<NavRecord> parse_nav_text(std::string_view text, const std::string& name) {
  std::vector<NavRecord> out;
  reserve_large(out, text.size() / 180 + 16);
  detail::for_each_row(text, name, kNavNames, [&](long line, const double* f) {
    const NavRecord r = from_fields(f);
    if (const std::string why = nav_record_problem(r); !why.empty())
      throw InputError(where(name, line, why));
    out.push_back(r);
  });
  return out;
}

namespace {

/// The field count of the first data line of `text` and its line number (0 fields: no data line).
std::pair<std::size_t, long> first_line_fields(std::string_view text) {
  long line = 0;
  for (std::size_t at = 0; at < text.size();) {
    ++line;
    std::size_t eol = text.find('\n', at);
    if (eol == std::string_view::npos)
      eol = text.size();
    std::string_view s = text.substr(at, eol - at);
    s = s.substr(0, std::min(s.find('#'), s.size()));
    std::size_t fields = 0;
    for (std::size_t i = 0; i < s.size();) {
      while (i < s.size() && detail::is_sep(s[i]))
        ++i;
      if (i == s.size())
        break;
      ++fields;
      while (i < s.size() && !detail::is_sep(s[i]))
        ++i;
    }
    if (fields > 0)
      return {fields, line};
    at = eol + 1;
  }
  return {0, 0};
}

/// text or kf_gins by the first data line's column count; InputError for any other count.
FileFormat detect_text_format(std::string_view text, const std::string& path) {
  const auto [fields, line] = first_line_fields(text);
  if (fields == 0)
    detail::throw_no_rows(path);
  if (fields == kNavColumns)
    return FileFormat::text;
  if (fields == kGpsColumns)
    return FileFormat::kf_gins;
  throw InputError(
      where(path, line,
            "expected 10 columns (strapbench: time, lat, lon, h, v_N, v_E, v_D, roll, pitch, yaw) or "
            "11 (KF-GINS: GPS week, seconds of week, then the same nine), got " +
                std::to_string(fields)));
}

/// The 11-column records of `text`: week whole, >= 0 and never decreasing; seconds of week in
/// [0, 604800); |lat| <= 90; times through `clock`.
std::vector<NavRecord> parse_gps_text(std::string_view text, const std::string& path, GpsClock& clock) {
  std::vector<NavRecord> out;
  reserve_large(out, text.size() / 180 + 16);
  double week_prev = 0.0;
  long line_prev = 0;
  detail::for_each_row(text, path, kGpsNames, [&](long line, const double* f) {
    if (!(f[0] >= 0.0 && f[0] == std::floor(f[0]) && f[0] < 2147483648.0))
      throw InputError(
          where(path, line, "field 1 (week): " + shortest(f[0]) + " is not a whole number >= 0"));
    if (!(f[1] >= 0.0 && f[1] < kSecondsPerWeek))
      throw InputError(where(path, line,
                             "field 2 (sow): " + shortest(f[1]) +
                                 " s is outside [0, 604800): past the end of a week its number rolls over"));
    if (line_prev > 0 && f[0] < week_prev)
      throw InputError(where(path, line,
                             "field 1 (week): " + shortest(f[0]) + " decreases (line " +
                                 std::to_string(line_prev) + " has week " + shortest(week_prev) + ")"));
    week_prev = f[0], line_prev = line;
    NavRecord r;
    r.t = clock.to_t(long(f[0]), f[1]);
    std::memcpy(&r.lat_deg, f + 2, (kNavColumns - 1) * sizeof(double));
    if (const std::string why = nav_record_problem(r, 3); !why.empty())
      throw InputError(where(path, line, why));
    out.push_back(r);
  });
  return out;
}

/// A forced format against the file's name: npy only for a `.npy` name, the text formats only for another.
void check_read_format(FileFormat f, const std::string& path) {
  const bool npy_name = format_of(path) == FileFormat::npy;
  if (f == FileFormat::npy && !npy_name)
    throw InputError(where(path, 0, "read as npy, but the name does not end in .npy"));
  if (f != FileFormat::npy && npy_name)
    throw InputError(where(
        path, 0, std::string("read as ") + format_name(f) + ", but the name ends in .npy (NumPy's format)"));
}

std::vector<NavRecord> parse_text(std::string_view text, const std::string& path, GpsClock& clock,
                                  std::optional<FileFormat> format) {
  const FileFormat f = format ? *format : detect_text_format(text, path);
  return f == FileFormat::kf_gins ? parse_gps_text(text, path, clock) : parse_nav_text(text, path);
}

}  // namespace

std::vector<NavRecord> parse_nav_npy(std::string_view bytes, const std::string& name, std::size_t max_rows) {
  std::vector<NavRecord> out;
  parse_npy(bytes, name, kNavColumns, npy_storage(out), max_rows);
  check_npy_records(out, name);
  return out;
}

std::vector<NavRecord> parse_nav_text(std::string_view text, const std::string& name, GpsClock& clock,
                                      std::optional<FileFormat> format) {
  return parse_text(text, name, clock, format);
}

NavRecord parse_first_nav_record(std::string_view text, const std::string& name) {
  std::size_t scanned = 0;
  const std::size_t end = first_data_line_end(text, scanned);
  return parse_nav_text(end ? text.substr(0, end) : text, name).front();
}

NavRecord to_record(const NavParts& s) {
  const Euler<double> e = euler_from_quat(s.q_bn);
  return {s.t,     s.lat / kDeg,  s.lon / kDeg,   s.h,         s.v_n.x, s.v_n.y,
          s.v_n.z, e.roll / kDeg, e.pitch / kDeg, e.yaw / kDeg};
}

NavRecord to_record(double t, const NavState<double>& s) {
  return to_record(nav_parts(t, s));
}

NavState<double> to_state(const NavRecord& r) {
  const Quat<double> q =
      quat_from_euler(Euler<double>{r.roll_deg * kDeg, r.pitch_deg * kDeg, r.yaw_deg * kDeg});
  return NavState<double>::initial(q, {r.v_N, r.v_E, r.v_D}, r.lat_deg * kDeg, r.lon_deg * kDeg, r.h);
}

NavRecord parse_nav_record(std::string_view text, const std::string& what) {
  const NavRecord r = from_fields(parse_list(text, kNavColumns, what).data());
  if (std::abs(r.lat_deg) > 90.0)
    throw InputError(what + ": latitude " + std::to_string(r.lat_deg) + " deg outside [-90, 90]");
  return r;
}

std::vector<NavRecord> read_nav_file(const std::string& path, GpsClock& clock,
                                     std::optional<FileFormat> format) {
  if (format)
    check_read_format(*format, path);
  if (format_of(path) == FileFormat::npy)
    return read_nav_npy(path, 0);
  const ByteBuffer text = read_whole_file(path);
  return parse_text(std::string_view(text.data(), text.size()), path, clock, format);
}

std::vector<NavRecord> read_nav_file(const std::string& path) {
  GpsClock clock;
  return read_nav_file(path, clock);
}

NavRecord read_first_nav_record(const std::string& path, GpsClock& clock, std::optional<FileFormat> format) {
  if (format)
    check_read_format(*format, path);
  if (format_of(path) == FileFormat::npy)
    return read_nav_npy(path, 1).front();
  return parse_text(first_data_line(path), path, clock, format).front();
}

NavRecord read_first_nav_record(const std::string& path) {
  GpsClock clock;
  return read_first_nav_record(path, clock);
}

FileFormat nav_format_of(const std::string& path, std::optional<FileFormat> format) {
  if (format) {
    check_read_format(*format, path);
    return *format;
  }
  if (format_of(path) == FileFormat::npy)
    return FileFormat::npy;
  return detect_text_format(first_data_line(path), path);
}

void check_plausible(const NavRecord& r, const std::string& what, const StateBounds& b) {
  char buf[256];
  if (!(r.h >= b.min_h && r.h <= b.max_h)) {
    std::snprintf(buf, sizeof buf,
                  ": h = %.6g m outside [%.6g, %.6g] m (--max-height widens the upper bound)", r.h, b.min_h,
                  b.max_h);
    throw InputError(what + buf);
  }
  const std::pair<const char*, double> angles[] = {
      {"roll", r.roll_deg}, {"pitch", r.pitch_deg}, {"yaw", r.yaw_deg}};
  for (const auto& [name, deg] : angles)
    if (!(std::abs(deg) <= b.max_angle_deg)) {
      std::snprintf(buf, sizeof buf, ": %s = %.6g deg outside [-%.6g, %.6g] deg", name, deg, b.max_angle_deg,
                    b.max_angle_deg);
      throw InputError(what + buf);
    }
  const double speed = std::sqrt(r.v_N * r.v_N + r.v_E * r.v_E + r.v_D * r.v_D);
  if (!(speed <= b.max_speed)) {
    std::snprintf(buf, sizeof buf, ": speed |v| = %.6g m/s above %.6g m/s", speed, b.max_speed);
    throw InputError(what + buf);
  }
}

namespace {
/// The records as 11 columns (week, seconds of week through `clock`, then the nine), appended to `rows`;
/// `what` names the destination in an error.
void append_gps_rows(std::vector<double>& rows, std::span<const NavRecord> records, const GpsClock& clock,
                     const std::string& what) {
  for (const NavRecord& r : records) {
    const GpsTime g = clock.to_gps(r.t, what);
    rows.push_back(double(g.week));
    rows.push_back(g.sow);
    rows.insert(rows.end(), &r.lat_deg, &r.lat_deg + (kNavColumns - 1));
  }
}

std::vector<double> gps_rows(const std::vector<NavRecord>& records, const GpsClock& clock,
                             const std::string& what) {
  std::vector<double> rows;
  reserve_large(rows, records.size() * kGpsColumns);
  append_gps_rows(rows, records, clock, what);
  return rows;
}
}  // namespace

std::string format_nav(const std::vector<NavRecord>& records, FileFormat format, const GpsClock& clock) {
  if (format == FileFormat::npy)
    throw std::logic_error("format_nav: .npy is binary, not text");
  if (format == FileFormat::kf_gins) {
    const std::vector<double> rows = gps_rows(records, clock, "kf-gins output");
    return format_table(kGpsHeader, rows.data(), records.size(), kGpsColumns);
  }
  return format_table(kNavHeader, reinterpret_cast<const double*>(records.data()), records.size(),
                      kNavColumns);
}

void write_nav_file(const std::string& path, const std::vector<NavRecord>& records) {
  detail::write_rows(path, kNavHeader, reinterpret_cast<const double*>(records.data()), records.size(),
                     kNavColumns);
}

void write_nav_file(const std::string& path, const std::vector<NavRecord>& records, FileFormat format,
                    const GpsClock& clock) {
  check_format_path(format, path, path);
  if (format != FileFormat::kf_gins)
    return write_nav_file(path, records);
  const std::vector<double> rows = gps_rows(records, clock, path);
  detail::write_rows(path, kGpsHeader, rows.data(), records.size(), kGpsColumns);
}

NavWriter::NavWriter(const std::string& path, FileFormat format, const GpsClock& clock, std::size_t rows)
    : out_((check_format_path(format, path, path), path)), format_(format), clock_(clock), rows_(rows) {
  if (format_ == FileFormat::npy) {
    const std::string h = npy_header(rows_, kNavColumns);
    out_.write(h.data(), h.size());
  } else {
    const std::string_view header = format_ == FileFormat::kf_gins ? kGpsHeader : kNavHeader;
    out_.write(header.data(), header.size());
  }
}

void NavWriter::write(std::span<const NavRecord> epochs) {
  written_ += epochs.size();
  if (format_ == FileFormat::npy) {
    out_.write(reinterpret_cast<const char*>(epochs.data()), epochs.size() * sizeof(NavRecord));
    return;
  }
  const double* rows = reinterpret_cast<const double*>(epochs.data());
  std::size_t cols = kNavColumns;
  if (format_ == FileFormat::kf_gins) {
    gps_.clear();
    append_gps_rows(gps_, epochs, clock_, out_.path());
    rows = gps_.data(), cols = kGpsColumns;
  }
  text_.resize(std::max(text_.size(), epochs.size() * cols * (kMaxDoubleChars + 1)));
  out_.write(text_.data(), format_rows(text_.data(), rows, 0, epochs.size(), cols));
}

void NavWriter::commit() {
  if (format_ == FileFormat::npy && written_ != rows_)
    throw std::logic_error("NavWriter: " + std::to_string(written_) + " rows written to " + out_.path() +
                           ", its header says " + std::to_string(rows_));
  out_.commit();
}

}  // namespace strapbench::io
