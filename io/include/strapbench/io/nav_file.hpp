// The navigation file: one epoch per line, 10 columns,
//   time [s]  lat lon [deg]  h [m]  v_N v_E v_D [m/s]  roll pitch yaw [deg]
// written as the shortest text that reads back bit for bit. The same layout describes an initial state
// (`--init`) and reference truth. As .npy (by the file's extension, io/README.md): a rows × 10 float64
// matrix. Or KF-GINS' 11 columns (FileFormat::kf_gins): GPS week, seconds of week [s], then the same nine;
// the time maps to t through the command's GpsClock (gps_time.hpp). In memory a record is always the
// 10 columns.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "strapbench/io/atomic_file.hpp"
#include "strapbench/io/file_format.hpp"
#include "strapbench/io/gps_time.hpp"
#include "strapbench/nav/state.hpp"

namespace strapbench::io {

struct NavRecord {
  double t;
  double lat_deg, lon_deg, h;
  double v_N, v_E, v_D;
  double roll_deg, pitch_deg, yaw_deg;
};
constexpr std::size_t kNavColumns = 10;
static_assert(sizeof(NavRecord) == kNavColumns * sizeof(double), "a record is its doubles");

NavRecord to_record(double t, const NavState<double>& s);
/// The parts of a NavState a record holds (its attitude, velocity and position), to convert later.
struct NavParts {
  double t;
  Quat<double> q_bn;
  Vec3<double> v_n;
  double lat, lon, h;  ///< [rad, rad, m]
};
inline NavParts nav_parts(double t, const NavState<double>& s) {
  return {t, s.q_bn, s.v_n, s.lat, s.lon, s.h};
}
/// The same record as to_record(t, s) of the state the parts are taken from.
NavRecord to_record(const NavParts& p);
/// A NavState at rest in its history (NavState::initial) from a record.
NavState<double> to_state(const NavRecord& r);

/// "t,lat,lon,h,vN,vE,vD,roll,pitch,yaw" (commas or spaces); `what` names the source in messages.
NavRecord parse_nav_record(std::string_view text, const std::string& what);

/// Every epoch of a navigation file (text, or .npy by its extension): finite numbers, |lat| <= 90.
/// The format: `format`, or (nullopt) detected: .npy by the extension, text by its first data line's
/// columns, 10 (strapbench) or 11 (kf_gins); any other count is an InputError naming the line and both.
/// kf_gins records: a whole week >= 0 that never decreases, seconds of week in [0, 604800), times
/// through `clock` (whose unset start the first record sets).
std::vector<NavRecord> read_nav_file(const std::string& path, GpsClock& clock,
                                     std::optional<FileFormat> format = std::nullopt);
/// The same with a clock of its own (the file's first week as the start, if it is kf_gins).
std::vector<NavRecord> read_nav_file(const std::string& path);
/// Only the first epoch (an initial state): the rest of the file is not read.
NavRecord read_first_nav_record(const std::string& path, GpsClock& clock,
                                std::optional<FileFormat> format = std::nullopt);
NavRecord read_first_nav_record(const std::string& path);
/// The same readers of a whole file in memory (text, or a .npy file's bytes; `max_rows` > 0 reads only the
/// first rows); `name` stands for the file in messages.
std::vector<NavRecord> parse_nav_text(std::string_view text, const std::string& name);
std::vector<NavRecord> parse_nav_npy(std::string_view bytes, const std::string& name,
                                     std::size_t max_rows = 0);
/// The first epoch of text in memory, as read_first_nav_record reads a file (only its first data line).
NavRecord parse_first_nav_record(std::string_view text, const std::string& name);
/// Text in memory in either layout, as read_nav_file reads a text file (`format` nullopt: detected).
std::vector<NavRecord> parse_nav_text(std::string_view text, const std::string& name, GpsClock& clock,
                                      std::optional<FileFormat> format);

/// The format a reader with `format` would take `path` for (detected when nullopt), without reading
/// past the first data line.
FileFormat nav_format_of(const std::string& path, std::optional<FileFormat> format = std::nullopt);

/// Bounds of a plausible initial state. Heights: from below the deepest ocean floor to 100 km, where the
/// normal-gravity height series (NIMA TR8350.2 eq. 4-3, second order in h) is meant for near-Earth use;
/// speed: below 12 km/s (beyond Earth's escape speed nothing navigates with these kernels' Earth model);
/// roll, pitch, yaw: within one turn either way (beyond, sin_cos loses the angle: NaN from about 1e16 rad).
struct StateBounds {
  double min_h = -12000.0, max_h = 100000.0;  ///< [m]
  double max_speed = 12000.0;                 ///< [m/s]
  double max_angle_deg = 360.0;               ///< |roll|, |pitch|, |yaw| [deg]
};
/// Throws InputError naming `what`, the field, the value and the bound.
void check_plausible(const NavRecord& r, const std::string& what, const StateBounds& b = {});
/// A header comment, then one line per record: 10 columns (text), or 11 (kf_gins: each time through
/// `clock`, the week rolled over as the seconds pass 604800). `format` npy: std::logic_error (binary).
std::string format_nav(const std::vector<NavRecord>& records, FileFormat format = FileFormat::text,
                       const GpsClock& clock = {});
/// Writes the records to `path`, as text or as .npy by its extension, atomically (nothing half-written).
void write_nav_file(const std::string& path, const std::vector<NavRecord>& records);
/// The same in `format` (npy only to a `.npy` name, the others only to another: check_format_path).
void write_nav_file(const std::string& path, const std::vector<NavRecord>& records, FileFormat format,
                    const GpsClock& clock);

/// A navigation file written a chunk of epochs at a time, as write_nav_file writes the whole track (the
/// same bytes), into `path.tmp`, renamed over `path` by commit() and removed if never committed.
class NavWriter {
 public:
  /// `format` as write_nav_file's; `rows`: the epochs that will be written, which a .npy header states
  /// before the data (the text formats ignore it). InputError as write_nav_file's.
  NavWriter(const std::string& path, FileFormat format, const GpsClock& clock, std::size_t rows = 0);
  /// Appends the epochs; InputError as write_nav_file's (a kf_gins time, a failed write).
  void write(std::span<const NavRecord> epochs);
  /// Renames the file into place; std::logic_error if a .npy file got other than `rows` epochs.
  void commit();

 private:
  AtomicFile out_;
  FileFormat format_;
  const GpsClock& clock_;
  std::size_t rows_, written_ = 0;
  std::vector<double> gps_;
  std::vector<char> text_;
};

}  // namespace strapbench::io
