#include "strapbench/io/gps_time.hpp"

#include <cmath>
#include <cstdio>

#include "strapbench/io/error.hpp"
#include "strapbench/io/text_table.hpp"

namespace strapbench::io {

double GpsClock::to_t(long week, double sow) {
  if (!start_)
    start_ = GpsTime{week, 0.0};
  return double(week - start_->week) * kSecondsPerWeek + (sow - start_->sow);
}

GpsTime GpsClock::to_gps(double t, const std::string& what) const {
  const GpsTime s = start_.value_or(GpsTime{});
  const double total = t + s.sow;  // seconds from the start of week s.week
  double k = std::floor(total / kSecondsPerWeek);
  double sow = total - k * kSecondsPerWeek;  // exact for total >= 604800 (Sterbenz), total itself below
  if (sow < 0.0)
    k -= 1.0, sow = total - k * kSecondsPerWeek;
  else if (sow >= kSecondsPerWeek)
    k += 1.0, sow = total - k * kSecondsPerWeek;
  if (sow >= kSecondsPerWeek)  // only a negative total within rounding of a week's end
    sow = std::nextafter(kSecondsPerWeek, 0.0);
  const double week = double(s.week) + k;
  if (!(week >= 0.0 && week < 2147483648.0)) {
    char buf[200];
    std::snprintf(buf, sizeof buf, ": t = %.17g s lies %s (--gps-start %ld,%.17g)", t,
                  week < 0 ? "before GPS week 0" : "past GPS week 2^31", s.week, s.sow);
    throw InputError(what + buf);
  }
  return {long(week), sow};
}

GpsTime parse_gps_time(std::string_view text, const std::string& what) {
  const std::vector<double> v = parse_list(text, 2, what);
  if (!(v[0] >= 0 && v[0] == std::floor(v[0]) && v[0] < 2147483648.0))
    throw InputError(what + ": the week must be a whole number >= 0, not " + std::string(text));
  if (!(v[1] >= 0 && v[1] < kSecondsPerWeek))
    throw InputError(what + ": the seconds of week must lie in [0, 604800), not " + std::string(text));
  return {long(v[0]), v[1]};
}

}  // namespace strapbench::io
