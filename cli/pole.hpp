// Near the pole: a kernel that keeps NED is not run within its KernelInfo::pole_distance_m of the pole axis
// (kernels/README.md, "Poles"). mechanize checks its whole track (an epoch at a time); mechanize and
// propagate refuse a start there.
#pragma once

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/kernels/kernel_info.hpp"

namespace strapbench::cli {

/// (R_N + h) cos φ [m]: negative for a height below the Earth's centre (a diverged state, not a pole).
inline double pole_axis_distance(const io::NavRecord& r) {
  const double lat = r.lat_deg * std::numbers::pi / 180.0;
  return (wgs84::radii(lat).R_N + r.h) * std::cos(lat);
}

/// Whether a record lies within a NED kernel's pole distance. A negative distance is a height below the
/// Earth's centre (a diverged state, not a pole: the non-finite check or the output's absurdity says so).
inline bool within_pole_bound(const io::NavRecord& r, const KernelInfo& info) {
  const double d = pole_axis_distance(r);
  return info.pole_distance_m > 0 && d >= 0 && d < info.pole_distance_m;
}

/// Throws io::InputError naming `where` when a NED kernel would start within its pole distance.
inline void check_start_off_pole(const io::NavRecord& r, const KernelInfo& info, const std::string& where) {
  if (!within_pole_bound(r, info))
    return;
  char b[512];
  std::snprintf(
      b, sizeof b,
      "%s: %.4g m from the pole axis (lat %.9g deg), within %s's bound of %g m: it keeps its attitude "
      "and velocity in NED, singular at the pole (`strapbench kernels`, pole[m]); seed-wander "
      "navigates there",
      where.c_str(), pole_axis_distance(r), r.lat_deg, std::string(info.name).c_str(), info.pole_distance_m);
  throw io::InputError(b);
}

/// The pole check of a track an epoch at a time: the first epoch of a NED kernel's track within its pole
/// distance, before any whose distance is non-finite (the non-finite check names that). `source` names the
/// IMU file.
class PoleTrackScan {
 public:
  PoleTrackScan(const KernelInfo& info, const std::string& source)
      : info_(info), source_(source), done_(!(info.pole_distance_m > 0)) {}  // pole-safe: nothing to look for
  /// Epoch k of the track (the initial state is epoch 0), in order.
  void operator()(std::size_t k, const io::NavRecord& e) {
    if (done_)
      return;
    if (!std::isfinite(pole_axis_distance(e))) {
      done_ = true;
      return;
    }
    if (!within_pole_bound(e, info_))
      return;
    done_ = true;
    char b[1024];
    std::snprintf(
        b, sizeof b,
        "%s keeps its attitude and velocity in NED, singular at the pole: at epoch %zu (t = %.17g s, after "
        "IMU sample %zu of %s) the vehicle is %.4g m from the pole axis (lat %.9g deg), within the "
        "kernel's bound of %g m (`strapbench kernels`); seed-wander navigates over the pole; nothing "
        "written",
        std::string(info_.name).c_str(), k, e.t, k * std::size_t(info_.samples), source_.c_str(),
        pole_axis_distance(e), e.lat_deg, info_.pole_distance_m);
    problem_ = b;
  }
  /// The message, or empty when no epoch so far came within the bound.
  const std::string& problem() const { return problem_; }

 private:
  const KernelInfo& info_;
  std::string source_, problem_;
  bool done_;
};

}  // namespace strapbench::cli
