// `strapbench compare NAV TRUTH`: the errors of any navigation file against any truth file, epoch by epoch,
// and their max / RMS / final. This is how a user compares strapbench with another INS's output.
//
// Time matching: a navigation epoch whose time equals a truth epoch's (to 1e-9 s) is compared with it;
// otherwise with the truth interpolated between its two neighbours, linearly in latitude, longitude,
// height and velocity and by slerp in attitude. Navigation epochs outside the truth's time span are not
// compared (counted and reported). With truth at the navigation rate, as `strapbench reference` writes it,
// every epoch matches exactly.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "strapbench/io/nav_file.hpp"

namespace strapbench::validate {

/// The errors of one epoch, estimate minus truth.
struct EpochError {
  double t;
  double north_m, east_m, down_m;           ///< position, on the truth's local radii [m]
  double v_N, v_E, v_D;                     ///< velocity [m/s]
  double att_rad;                           ///< angle of the rotation from the true to the estimated attitude
  double roll_deg, pitch_deg, heading_deg;  ///< Euler angle differences, wrapped into (−180, 180]
  bool interpolated;                        ///< false: a truth epoch at the same time
};

inline constexpr int kCompareFields = 10;
/// The names of EpochError's fields after t, in order, with their units.
inline constexpr std::array<const char*, kCompareFields> kCompareNames = {
    "north_m", "east_m",  "down_m",   "vN_mps",    "vE_mps",
    "vD_mps",  "att_rad", "roll_deg", "pitch_deg", "heading_deg"};
double field(const EpochError& e, int i);

struct Summary {
  std::array<double, kCompareFields> max_abs{}, rms{}, final{};
};

struct Comparison {
  std::vector<EpochError> epochs;
  std::size_t exact = 0, interpolated = 0, outside = 0;  ///< navigation epochs by how they were matched
  Summary summary;
};

/// Throws io::InputError when no navigation epoch lies within the truth's span, or when either file's
/// times do not increase (`nav_name`, `truth_name` name them).
Comparison compare(const std::vector<io::NavRecord>& nav, const std::vector<io::NavRecord>& truth,
                   const std::string& nav_name, const std::string& truth_name);

/// The summary as a text table, and the whole comparison as JSON (summary and per-epoch series).
std::string format_table(const Comparison& c);
std::string format_json(const Comparison& c, const std::string& nav_name, const std::string& truth_name);

}  // namespace strapbench::validate
