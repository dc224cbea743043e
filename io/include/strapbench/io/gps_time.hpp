// GPS time (week, seconds of week) against strapbench's time t [s], for the 11-column navigation layout
// (KF-GINS' navigation result and ground-truth files: week, seconds of week, then the nine state columns).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace strapbench::io {

/// Seconds in a GPS week.
constexpr double kSecondsPerWeek = 604800.0;

/// A GPS time: the week number (whole, >= 0) and the seconds of that week, in [0, 604800).
struct GpsTime {
  long week = 0;
  double sow = 0.0;  ///< [s]
};

/// The mapping between t and GPS time that every navigation file of one command shares:
///
///   t = (week − start.week)·604800 + (sow − start.sow),   start: the GPS time of t = 0.
///
/// The start is `--gps-start WEEK,SOW`; unset, the first 11-column record read sets it to {its week, 0},
/// so that t is the seconds from the start of that week (the time a KF-GINS-style IMU file carries), and
/// a writer with nothing read takes {0, 0} (week 0, as files without a real week write it).
/// Exact both ways while start.sow = 0 and t >= 0: seconds of week t − k·604800 and back (Sterbenz).
class GpsClock {
 public:
  GpsClock() = default;
  explicit GpsClock(GpsTime start) : start_(start) {}
  /// t of a GPS time; an unset start becomes {week, 0} first.
  double to_t(long week, double sow);
  /// The GPS time of t: the seconds of week in [0, 604800), the week rolled over each time they pass
  /// its end. InputError "`what`: t = … s lies before GPS week 0 (--gps-start …)" before week 0.
  GpsTime to_gps(double t, const std::string& what) const;
  const std::optional<GpsTime>& start() const { return start_; }

 private:
  std::optional<GpsTime> start_;
};

/// "WEEK,SOW" (commas or spaces): a whole week >= 0 and seconds in [0, 604800); `what` names the option.
GpsTime parse_gps_time(std::string_view text, const std::string& what);

}  // namespace strapbench::io
