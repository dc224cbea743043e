#include "strapbench/io/nav_file.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <utility>

#include "strapbench/convert/attitude.hpp"
#include "strapbench/io/atomic_file.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/file_format.hpp"
#include "strapbench/io/large_buffer.hpp"
#include "strapbench/io/npy.hpp"
#include "strapbench/io/number_text.hpp"
#include "strapbench/io/record_checks.hpp"
#include "strapbench/io/text_table.hpp"
#include "text_rows.hpp"

namespace strapbench::io {

namespace {
constexpr double kDeg = M_PI / 180.0;
constexpr std::array<std::string_view, kNavColumns> kNavNames = {"time", "lat", "lon",  "h",     "v_N",
                                                                 "v_E",  "v_D", "roll", "pitch", "yaw"};
constexpr const char* kNavHeader = "# time[s] lat lon [deg] h[m] v_N v_E v_D [m/s] roll pitch yaw [deg]\n";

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

/// A .npy file's records, each checked as a text line is: finite fields, |lat| <= 90.
void check_npy_records(const std::vector<NavRecord>& out, const std::string& path) {
  if (out.empty())
    throw InputError(where(path, 0, "no data rows"));
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double* f = reinterpret_cast<const double*>(&out[i]);
    const std::string row = path + ": row " + std::to_string(i + 1) + ": ";
    for (std::size_t c = 0; c < kNavColumns; ++c)
      if (!std::isfinite(f[c])) {
        char buf[32];
        *format_shortest(buf, f[c]) = '\0';
        throw InputError(row + "field " + std::to_string(c + 1) + " (" + std::string(kNavNames[c]) +
                         "): " + buf + " is not finite");
      }
    if (const std::string why = nav_record_problem(out[i]); !why.empty())
      throw InputError(row + why);
  }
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

std::vector<NavRecord> parse_nav_npy(std::string_view bytes, const std::string& name, std::size_t max_rows) {
  std::vector<NavRecord> out;
  parse_npy(bytes, name, kNavColumns, npy_storage(out), max_rows);
  check_npy_records(out, name);
  return out;
}

NavRecord parse_first_nav_record(std::string_view text, const std::string& name) {
  std::size_t scanned = 0;
  const std::size_t end = first_data_line_end(text, scanned);
  return parse_nav_text(end ? text.substr(0, end) : text, name).front();
}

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
  const NavRecord r = from_fields(parse_list(text, kNavColumns, what).data());
  if (std::abs(r.lat_deg) > 90.0)
    throw InputError(what + ": latitude " + std::to_string(r.lat_deg) + " deg outside [-90, 90]");
  return r;
}

std::vector<NavRecord> read_nav_file(const std::string& path) {
  if (format_of(path) == FileFormat::npy)
    return read_nav_npy(path, 0);
  const ByteBuffer text = read_whole_file(path);
  return parse_nav_text(std::string_view(text.data(), text.size()), path);
}

NavRecord read_first_nav_record(const std::string& path) {
  if (format_of(path) == FileFormat::npy)
    return read_nav_npy(path, 1).front();
  return parse_nav_text(first_data_line(path), path).front();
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

std::string format_nav(const std::vector<NavRecord>& records) {
  return format_table(kNavHeader, reinterpret_cast<const double*>(records.data()), records.size(),
                      kNavColumns);
}

void write_nav_file(const std::string& path, const std::vector<NavRecord>& records) {
  AtomicFile out(path);
  const auto* data = reinterpret_cast<const double*>(records.data());
  if (format_of(path) == FileFormat::npy)
    write_npy(out, data, records.size(), kNavColumns);
  else
    write_table(out, kNavHeader, data, records.size(), kNavColumns);
  out.commit();
}

}  // namespace strapbench::io
