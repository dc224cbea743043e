// The report's polar section (issue 20): every kernel over the pole and at it, where NED is singular, with
// the pole-safe metrics of errors.hpp. Shows where the NED kernels' errors grow as they approach the pole
// (at which distance, as which power of it), what the q_ne position kernels keep and lose, and whether a
// kernel keeps its mid-latitude accuracy across the pole (a mid-latitude cruise of the same length and speed
// beside it).
#pragma once

#include <string>
#include <vector>

#include "strapbench/validate/matrix.hpp"

namespace strapbench::validate {

/// One polar or comparison run of a kernel.
struct PolarRun {
  int kernel = 0;       ///< index in kernel_table()
  std::string case_id;  ///< "transpolar", "cruise-45", "pole-rest", "pole-circle-<radius>m"
  double pos_max_m = 0, vel_max_mps = 0, att_max_rad = 0;  ///< over the run; +inf if it went non-finite
  /// transpolar: the position error when the vehicle first comes within kBeforePole of the pole; else NaN.
  double pos_before_pole_m = 0;
  bool finite = true;
  double nonfinite_t = 0;           ///< [s] from the run's start
  double nonfinite_distance_m = 0;  ///< the truth's distance from the pole axis there [m]
};

inline constexpr double kBeforePole = 100.0;  ///< [m]
/// Radii of the pole-circle runs [m], at 20 m/s: the NED frame turns at v/d about down.
inline const std::vector<double> kCircleRadii = {1e4, 1e3, 1e2, 1e1};

struct PolarResults {
  double rate = 100.0;                                ///< IMU rate [Hz]
  double transpolar_s = 0, circle_s = 0, rest_s = 0;  ///< run lengths [s]
  std::vector<PolarRun> runs;
};

/// Runs `kernels` (indices in kernel_table()) on the polar cases at 100 Hz; `quick` shortens them.
PolarResults run_polar(const std::vector<int>& kernels, bool quick, const Progress& progress);

/// The report section (markdown) and a flat table (CSV) of the same numbers.
std::string polar_markdown(const PolarResults& r);
std::string polar_csv(const PolarResults& r);

}  // namespace strapbench::validate
