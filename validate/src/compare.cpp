#include "strapbench/validate/compare.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "strapbench/convert/attitude.hpp"
#include "strapbench/earth/wgs84.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/json.hpp"
#include "strapbench/lane/quat.hpp"

namespace strapbench::validate {

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kSameTime = 1e-9;  ///< [s]

Quat<double> attitude(const io::NavRecord& r) {
  return quat_from_euler(Euler<double>{r.roll_deg * kDeg, r.pitch_deg * kDeg, r.yaw_deg * kDeg});
}

/// Shortest-arc slerp from a to b at u in [0, 1].
Quat<double> slerp(Quat<double> a, const Quat<double>& b, double u) {
  double dot = a.w * b.w + a.x * b.x + a.y * b.y + a.z * b.z;
  if (dot < 0)
    a = Quat<double>{-a.w, -a.x, -a.y, -a.z}, dot = -dot;
  const double theta = std::acos(std::min(1.0, dot));
  // Below 1e-8 rad apart the linear blend is exact to rounding (sin θ ≈ θ to 1e-17).
  const double wa = theta < 1e-8 ? 1.0 - u : std::sin((1.0 - u) * theta) / std::sin(theta);
  const double wb = theta < 1e-8 ? u : std::sin(u * theta) / std::sin(theta);
  const Quat<double> q{wa * a.w + wb * b.w, wa * a.x + wb * b.x, wa * a.y + wb * b.y, wa * a.z + wb * b.z};
  const double n = std::sqrt(q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z);
  return {q.w / n, q.x / n, q.y / n, q.z / n};
}

double wrap_deg(double d) {
  return std::remainder(d, 360.0);
}

void check_increasing(const std::vector<io::NavRecord>& r, const std::string& name) {
  for (std::size_t i = 1; i < r.size(); ++i)
    if (!(r[i].t > r[i - 1].t))
      throw io::InputError(name + ":" + std::to_string(i + 1) +
                           ": field 1 (time): " + std::to_string(r[i].t) + " does not increase (previous " +
                           std::to_string(r[i - 1].t) + ")");
}

/// The truth at time t between records a and b (a.t ≤ t ≤ b.t): lat, lon, h, velocity linear, attitude
/// slerp; returned as a record with its attitude in q.
struct TruthAt {
  io::NavRecord r;
  Quat<double> q_bn;
};
TruthAt interpolate(const io::NavRecord& a, const io::NavRecord& b, double t) {
  const double u = (t - a.t) / (b.t - a.t);
  const auto lerp = [u](double x, double y) { return x + u * (y - x); };
  io::NavRecord r = a;
  r.t = t;
  r.lat_deg = lerp(a.lat_deg, b.lat_deg);
  r.lon_deg = a.lon_deg + u * wrap_deg(b.lon_deg - a.lon_deg);
  r.h = lerp(a.h, b.h);
  r.v_N = lerp(a.v_N, b.v_N);
  r.v_E = lerp(a.v_E, b.v_E);
  r.v_D = lerp(a.v_D, b.v_D);
  const Quat<double> q = slerp(attitude(a), attitude(b), u);
  const Euler<double> e = euler_from_quat(q);
  r.roll_deg = e.roll / kDeg, r.pitch_deg = e.pitch / kDeg, r.yaw_deg = e.yaw / kDeg;
  return {r, q};
}

EpochError error_of(const io::NavRecord& est, const TruthAt& truth, bool interpolated) {
  const io::NavRecord& t = truth.r;
  const double lat = t.lat_deg * kDeg;
  const auto radii = wgs84::radii(lat);
  const Quat<double> d = conj(truth.q_bn) * attitude(est);
  const double angle = 2.0 * std::atan2(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), std::abs(d.w));
  return {est.t,
          (est.lat_deg - t.lat_deg) * kDeg * (radii.R_M + t.h),
          wrap_deg(est.lon_deg - t.lon_deg) * kDeg * (radii.R_N + t.h) * std::cos(lat),
          -(est.h - t.h),
          est.v_N - t.v_N,
          est.v_E - t.v_E,
          est.v_D - t.v_D,
          angle,
          wrap_deg(est.roll_deg - t.roll_deg),
          wrap_deg(est.pitch_deg - t.pitch_deg),
          wrap_deg(est.yaw_deg - t.yaw_deg),
          interpolated};
}

}  // namespace

double field(const EpochError& e, int i) {
  const double v[kCompareFields] = {e.north_m, e.east_m,  e.down_m,   e.v_N,       e.v_E,
                                    e.v_D,     e.att_rad, e.roll_deg, e.pitch_deg, e.heading_deg};
  return v[i];
}

Comparison compare(const std::vector<io::NavRecord>& nav, const std::vector<io::NavRecord>& truth,
                   const std::string& nav_name, const std::string& truth_name) {
  check_increasing(nav, nav_name);
  check_increasing(truth, truth_name);
  Comparison c;
  std::size_t j = 0;  // truth[j].t ≤ t < truth[j + 1].t as t advances
  for (const io::NavRecord& e : nav) {
    while (j + 1 < truth.size() && truth[j + 1].t <= e.t + kSameTime)
      ++j;
    if (truth.empty() || e.t < truth.front().t - kSameTime || e.t > truth.back().t + kSameTime) {
      ++c.outside;
      continue;
    }
    if (std::abs(truth[j].t - e.t) <= kSameTime) {
      c.epochs.push_back(error_of(e, {truth[j], attitude(truth[j])}, false));
      ++c.exact;
    } else {
      c.epochs.push_back(error_of(e, interpolate(truth[j], truth[j + 1], e.t), true));
      ++c.interpolated;
    }
  }
  if (c.epochs.empty())
    throw io::InputError(
        nav_name + ": no epoch lies within the time span of " + truth_name + " (" +
        (truth.empty() ? std::string("empty")
                       : std::to_string(truth.front().t) + " to " + std::to_string(truth.back().t) + " s") +
        ")");
  for (int i = 0; i < kCompareFields; ++i) {
    double sum2 = 0;
    for (const EpochError& e : c.epochs) {
      const double x = field(e, i);
      c.summary.max_abs[std::size_t(i)] = std::max(c.summary.max_abs[std::size_t(i)], std::abs(x));
      sum2 += x * x;
    }
    c.summary.rms[std::size_t(i)] = std::sqrt(sum2 / double(c.epochs.size()));
    c.summary.final[std::size_t(i)] = field(c.epochs.back(), i);
  }
  return c;
}

std::string format_table(const Comparison& c) {
  std::string s;
  char buf[200];
  std::snprintf(
      buf, sizeof buf,
      "%zu epochs compared (%zu at a truth epoch's time, %zu interpolated), %zu outside the truth\n",
      c.epochs.size(), c.exact, c.interpolated, c.outside);
  s += buf;
  std::snprintf(buf, sizeof buf, "%-12s %14s %14s %14s\n", "error", "max |e|", "RMS", "final");
  s += buf;
  for (int i = 0; i < kCompareFields; ++i) {
    std::snprintf(buf, sizeof buf, "%-12s %14.6e %14.6e %14.6e\n", kCompareNames[std::size_t(i)],
                  c.summary.max_abs[std::size_t(i)], c.summary.rms[std::size_t(i)],
                  c.summary.final[std::size_t(i)]);
    s += buf;
  }
  return s;
}

std::string format_json(const Comparison& c, const std::string& nav_name, const std::string& truth_name) {
  using io::Json;
  Json summary = Json::object(), series = Json::object();
  for (int i = 0; i < kCompareFields; ++i) {
    const std::size_t f = std::size_t(i);
    summary[kCompareNames[f]] = {
        {"max_abs", c.summary.max_abs[f]}, {"rms", c.summary.rms[f]}, {"final", c.summary.final[f]}};
  }
  Json t = Json::array();
  for (const auto& e : c.epochs)
    t.push_back(e.t);
  series["t"] = std::move(t);
  for (int i = 0; i < kCompareFields; ++i) {
    Json v = Json::array();
    for (const auto& e : c.epochs)
      v.push_back(field(e, i));
    series[kCompareNames[std::size_t(i)]] = std::move(v);
  }
  const Json j = {{"nav", nav_name},
                  {"truth", truth_name},
                  {"matching", "exact time (1e-9 s) or linear / slerp interpolation of the truth"},
                  {"epochs",
                   {{"compared", c.epochs.size()},
                    {"exact", c.exact},
                    {"interpolated", c.interpolated},
                    {"outside", c.outside}}},
                  {"summary", summary},
                  {"series", series}};
  return io::json_text(j, 2);
}

}  // namespace strapbench::validate
