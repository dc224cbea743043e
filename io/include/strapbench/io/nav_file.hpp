// The navigation file: one epoch per line, 10 columns,
//   time [s]  lat lon [deg]  h [m]  v_N v_E v_D [m/s]  roll pitch yaw [deg]
// written as the shortest text that reads back bit for bit. The same layout describes an initial state
// (`--init`) and reference truth. As .npy (by the file's extension, io/README.md): a rows × 10 float64
// matrix.
#pragma once

#include <string>
#include <string_view>
#include <vector>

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
/// A NavState at rest in its history (NavState::initial) from a record.
NavState<double> to_state(const NavRecord& r);

/// "t,lat,lon,h,vN,vE,vD,roll,pitch,yaw" (commas or spaces); `what` names the source in messages.
NavRecord parse_nav_record(std::string_view text, const std::string& what);

/// Every epoch of a navigation file (text, or .npy by its extension): finite numbers, |lat| <= 90.
std::vector<NavRecord> read_nav_file(const std::string& path);
/// Only the first epoch (an initial state): the rest of the file is not read.
NavRecord read_first_nav_record(const std::string& path);
/// The same readers of a whole file in memory (text, or a .npy file's bytes; `max_rows` > 0 reads only the
/// first rows); `name` stands for the file in messages.
std::vector<NavRecord> parse_nav_text(std::string_view text, const std::string& name);
std::vector<NavRecord> parse_nav_npy(std::string_view bytes, const std::string& name,
                                     std::size_t max_rows = 0);
/// The first epoch of text in memory, as read_first_nav_record reads a file (only its first data line).
NavRecord parse_first_nav_record(std::string_view text, const std::string& name);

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
std::string format_nav(const std::vector<NavRecord>& records);
/// Writes the records to `path`, as text or as .npy by its extension, atomically (nothing half-written).
void write_nav_file(const std::string& path, const std::vector<NavRecord>& records);

}  // namespace strapbench::io
