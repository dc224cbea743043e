#include "strapbench/io/record_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "strapbench/io/error.hpp"
#include "strapbench/io/large_buffer.hpp"
#include "strapbench/kernels/catalogue.hpp"

namespace strapbench::io {

namespace {

/// |v| without overflow for components near the largest double (a log's 1e308 must be named, not "inf").
double safe_norm(const Vec3<double>& v) {
  const double m = std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
  if (m == 0)
    return 0;
  const Vec3<double> u = v * (1.0 / m);
  return m * std::sqrt(norm2(u));
}

/// "field 2 (dtheta_x): 'nan' is not finite" (read_table's words) for the first non-finite of `values`, or
/// empty.
std::string nonfinite_field(const double* values, std::span<const std::string_view> names) {
  for (std::size_t j = 0; j < names.size(); ++j)
    if (!std::isfinite(values[j])) {
      char buf[160];
      std::snprintf(buf, sizeof buf, "field %zu (%.*s): '%g' is not finite", j + 1, int(names[j].size()),
                    names[j].data(), values[j]);
      return buf;
    }
  return {};
}

constexpr std::string_view kImuNames[] = {"time",   "dtheta_x", "dtheta_y", "dtheta_z",
                                          "dvel_x", "dvel_y",   "dvel_z"};
constexpr std::string_view kNavNames[] = {"time", "lat", "lon",  "h",     "v_N",
                                          "v_E",  "v_D", "roll", "pitch", "yaw"};

}  // namespace

std::string imu_sample_problem(const ImuRecord& r, double t_prev, bool first, const ImuReadOptions& opt) {
  if (!(r.t > t_prev))
    return "field 1 (time): " + std::to_string(r.t) + " does not increase (previous " +
           std::to_string(t_prev) +
           (first ? ", the initial state's time; a file whose first record lies at t0 needs --first-sample "
                    "history)"
                  : ")");
  if (!opt.plausible)
    return {};
  const double dt = r.t - t_prev;
  const double dtheta = safe_norm(r.dtheta), dvel = safe_norm(r.dvel);
  char buf[320];
  if (!(dtheta < std::numbers::pi)) {
    std::snprintf(
        buf, sizeof buf,
        "fields 2-4 (dtheta): |dtheta| = %.6g rad in one sample, not below pi: no coning or sculling "
        "algorithm tells such a rotation from its alias (a higher IMU rate is needed)",
        dtheta);
    return buf;
  }
  if (dtheta > opt.max_rate_rad_s * dt) {
    std::snprintf(
        buf, sizeof buf,
        "fields 2-4 (dtheta): %.6g deg/s (|dtheta| = %.6g rad over %.6g s) exceeds the bound of %.6g "
        "deg/s (--max-rate-dps widens it)",
        dtheta / dt * 180.0 / std::numbers::pi, dtheta, dt, opt.max_rate_rad_s * 180.0 / std::numbers::pi);
    return buf;
  }
  if (dvel > opt.max_accel_mps2 * dt) {
    std::snprintf(
        buf, sizeof buf,
        "fields 5-7 (dvel): %.6g m/s2 (|dvel| = %.6g m/s over %.6g s) exceeds the bound of %.6g m/s2 "
        "(--max-accel widens it)",
        dvel / dt, dvel, dt, opt.max_accel_mps2);
    return buf;
  }
  return {};
}

std::optional<ImuProblem> ImuSampleChecks::operator()(const ImuRecord& r) {
  const std::size_t k = count_++;
  if (opt_.first_is_history && k == 0) {
    if (r.t != opt_.t0) {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "field 1 (time): %.17g is not the initial state's time %.17g: with --first-sample "
                    "history the first record is the sample at t0",
                    r.t, opt_.t0);
      return ImuProblem{0, buf};
    }
    history_ = r, history_pending_ = true;
    return std::nullopt;
  }
  if (std::string why = imu_sample_problem(r, t_prev_, k == 0, opt_); !why.empty())
    return ImuProblem{k, std::move(why)};
  if (history_pending_) {  // the history record's bounds over the first interval
    history_pending_ = false;
    const double dt = r.t - history_.t;
    if (std::string why = imu_sample_problem(history_, history_.t - dt, false, opt_); !why.empty())
      return ImuProblem{0, std::move(why)};
  }
  t_prev_ = r.t;
  return std::nullopt;
}

namespace {
/// imu_gap_problem over n time tags, the i-th t(i).
template <class Time>
std::optional<ImuGap> gap_problem(std::size_t n, Time&& t, double max_gap) {
  // Gaps: an interval far longer than the typical one means lost samples, whose increments are missing
  // from the data; integrating across them silently would be wrong.
  if (n < 3)
    return std::nullopt;
  std::vector<double> dts, sorted;
  reserve_large(dts, n - 1);
  for (std::size_t i = 1; i < n; ++i)
    dts.push_back(t(i) - t(i - 1));
  reserve_large(sorted, n - 1);
  sorted.assign(dts.begin(), dts.end());
  std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (std::size_t i = 0; i < dts.size(); ++i)
    if (dts[i] > max_gap * median) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "field 1 (time): gap of %.6g s after t = %.17g, %.1f times the median interval", dts[i],
                    t(i), dts[i] / median);
      return ImuGap{i + 1, buf};
    }
  return std::nullopt;
}
}  // namespace

std::optional<ImuGap> imu_gap_problem(std::span<const ImuRecord> records, double max_gap) {
  return gap_problem(
      records.size(), [&](std::size_t i) { return records[i].t; }, max_gap);
}

std::optional<ImuGap> imu_gap_problem(std::span<const double> times, double max_gap) {
  return gap_problem(
      times.size(), [&](std::size_t i) { return times[i]; }, max_gap);
}

std::string imu_nonfinite_problem(const ImuRecord& r) {
  const double values[7] = {r.t, r.dtheta.x, r.dtheta.y, r.dtheta.z, r.dvel.x, r.dvel.y, r.dvel.z};
  return nonfinite_field(values, kImuNames);
}

std::string nav_record_problem(const NavRecord& r, int lat_field) {
  if (std::abs(r.lat_deg) > 90.0)
    return "field " + std::to_string(lat_field) + " (lat): outside [-90, 90] deg";
  return {};
}

void check_imu_records(std::span<const ImuRecord> records, const ImuReadOptions& opt, const Place& place) {
  static_assert(sizeof(ImuRecord) == 7 * sizeof(double), "a record is its doubles");
  if (records.empty())
    throw InputError(place(0) + ": no samples");
  ImuSampleChecks checks(opt);
  for (std::size_t i = 0; i < records.size(); ++i) {
    const ImuRecord& r = records[i];
    if (const std::string why = imu_nonfinite_problem(r); !why.empty())
      throw InputError(place(i) + ": " + why);
    if (const auto problem = checks(r))
      throw InputError(place(problem->index) + ": " + problem->reason);
  }
  if (const auto gap = imu_gap_problem(records, opt.max_gap))
    throw InputError(place(gap->index) + ": " + gap->reason);
}

void check_nav_records(std::span<const NavRecord> records, const Place& place) {
  static_assert(sizeof(NavRecord) == 10 * sizeof(double), "a record is its doubles");
  for (std::size_t i = 0; i < records.size(); ++i) {
    std::string why = nonfinite_field(&records[i].t, kNavNames);
    if (why.empty())
      why = nav_record_problem(records[i]);
    if (!why.empty())
      throw InputError(place(i) + ": " + why);
  }
}

const KernelInfo& require_kernel(std::string_view name, const std::string& what) {
  const KernelInfo* info = find_kernel_info(name);
  if (!info)
    throw InputError(what + ": unknown kernel '" + std::string(name) + "' (see `strapbench kernels`)");
  return *info;
}

void check_max_gap(double max_gap, const std::string& what) {
  if (!(max_gap > 1.0))
    throw InputError(what + ": must be greater than 1");
}

std::string nonfinite_track_problem(std::span<const NavRecord> epochs, int samples_per_epoch,
                                    const std::string& source) {
  for (std::size_t k = 0; k < epochs.size(); ++k)
    if (std::string why = nonfinite_epoch_problem(epochs[k], k, samples_per_epoch, source); !why.empty())
      return why;
  return {};
}

std::string nonfinite_epoch_problem(const NavRecord& e, std::size_t k, int samples_per_epoch,
                                    const std::string& source) {
  const double fields[] = {e.lat_deg, e.lon_deg,  e.h,         e.v_N,    e.v_E,
                           e.v_D,     e.roll_deg, e.pitch_deg, e.yaw_deg};
  const char* names[] = {"lat", "lon", "h", "vN", "vE", "vD", "roll", "pitch", "yaw"};
  for (int f = 0; f < 9; ++f)
    if (!std::isfinite(fields[f])) {
      const char* format =
          "the navigation went non-finite at epoch %zu (t = %.17g s, after IMU sample %zu of %s): %s = %g; "
          "nothing written";
      const std::size_t sample = k * std::size_t(samples_per_epoch);
      std::string out(
          std::size_t(std::snprintf(nullptr, 0, format, k, e.t, sample, source.c_str(), names[f], fields[f])),
          '\0');
      std::snprintf(out.data(), out.size() + 1, format, k, e.t, sample, source.c_str(), names[f], fields[f]);
      return out;
    }
  return {};
}

}  // namespace strapbench::io
