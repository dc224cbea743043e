// Near the pole: a kernel that keeps NED is not run within its KernelInfo::pole_distance_m of the pole axis
// (kernels/README.md, "Poles"). mechanize checks its whole track; mechanize and propagate refuse a start
// there.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/kernels/kernel_info.hpp"

namespace strapbench::cli {

/// (R_N + h) cos φ [m]: negative for a height below the Earth's centre (a diverged state, not a pole).
inline double pole_axis_distance(const io::NavRecord& r) {
  const double lat = r.lat_deg * M_PI / 180.0;
  return (wgs84::radii(lat).R_N + r.h) * std::cos(lat);
}

/// Throws io::InputError naming `where` when a NED kernel would start within its pole distance.
inline void check_start_off_pole(const io::NavRecord& r, const KernelInfo& info, const std::string& where) {
  const double d = pole_axis_distance(r);
  if (!(info.pole_distance_m > 0 && d >= 0 && d < info.pole_distance_m))
    return;
  char b[512];
  std::snprintf(
      b, sizeof b,
      "%s: %.4g m from the pole axis (lat %.9g deg), within %s's bound of %g m: it keeps its attitude "
      "and velocity in NED, singular at the pole (`strapbench kernels`, pole[m]); seed-wander "
      "navigates there",
      where.c_str(), d, r.lat_deg, std::string(info.name).c_str(), info.pole_distance_m);
  throw io::InputError(b);
}

}  // namespace strapbench::cli
