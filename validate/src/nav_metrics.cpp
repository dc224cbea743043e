#include "strapbench/validate/nav_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace strapbench::validate {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

template <class F>
void for_each_error(NavErrors& e, F&& f) {
  f(e.att_rad), f(e.heading_rad), f(e.vel_mps), f(e.horiz_m), f(e.vert_m);
}

}  // namespace

NavAccumulator::NavAccumulator(long updates, int series_points)
    : stride_(series_points > 0 ? std::max(1L, updates / series_points) : 0) {
  if (series_points > 0)
    m_.series.reserve(std::size_t(series_points) + 2);
}

void NavAccumulator::add(double t, const NavErrors& e) {
  m_.att_rad.max = std::max(m_.att_rad.max, e.att_rad);
  m_.heading_rad.max = std::max(m_.heading_rad.max, e.heading_rad);
  m_.vel_mps.max = std::max(m_.vel_mps.max, e.vel_mps);
  m_.horiz_m.max = std::max(m_.horiz_m.max, e.horiz_m);
  m_.vert_m.max = std::max(m_.vert_m.max, e.vert_m);
  sum2_.att_rad += e.att_rad * e.att_rad;
  sum2_.heading_rad += e.heading_rad * e.heading_rad;
  sum2_.vel_mps += e.vel_mps * e.vel_mps;
  sum2_.horiz_m += e.horiz_m * e.horiz_m;
  sum2_.vert_m += e.vert_m * e.vert_m;
  NavErrors copy = e;
  bool finite = true;
  for_each_error(copy, [&](double v) { finite = finite && std::isfinite(v); });
  if (!finite && m_.finite)
    m_.finite = false, m_.nonfinite_t = t;
  ++count_;
  if (stride_ > 0 && count_ % stride_ == 0)
    m_.series.push_back({t, e.att_rad, e.vel_mps, std::hypot(e.horiz_m, e.vert_m)});
  last_ = e;
}

LanesScore::LanesScore(std::span<const Reference* const> refs, std::size_t samples_per_update,
                       int series_points)
    : refs_(refs), n_(samples_per_update), updates_(refs.size()) {
  acc_.reserve(refs.size());
  for (std::size_t i = 0; i < refs.size(); ++i) {
    updates_[i] = refs[i]->samples.size() / n_;
    epochs_ = std::max(epochs_, updates_[i]);
    acc_.emplace_back(long(updates_[i]), series_points);
  }
}

void LanesScore::add(std::size_t epoch, std::size_t lane, const NavState<double>& s) {
  const std::size_t at = (epoch + 1) * n_;  // the epoch after the update's last sample
  if (epoch < updates_[lane])
    acc_[lane].add(refs_[lane]->t[at], nav_error(refs_[lane]->truth[at], s));
}

std::vector<NavMetrics> LanesScore::finish() {
  std::vector<NavMetrics> out;
  out.reserve(refs_.size());
  for (std::size_t i = 0; i < refs_.size(); ++i)
    out.push_back(acc_[i].finish(refs_[i]->t[updates_[i] * n_] - refs_[i]->t[0]));
  return out;
}

NavMetrics NavAccumulator::finish(double run_seconds) {
  const double n = double(std::max(1L, count_));
  m_.att_rad.rms = std::sqrt(sum2_.att_rad / n);
  m_.heading_rad.rms = std::sqrt(sum2_.heading_rad / n);
  m_.vel_mps.rms = std::sqrt(sum2_.vel_mps / n);
  m_.horiz_m.rms = std::sqrt(sum2_.horiz_m / n);
  m_.vert_m.rms = std::sqrt(sum2_.vert_m / n);
  m_.att_rad.final = last_.att_rad;
  m_.heading_rad.final = last_.heading_rad;
  m_.vel_mps.final = last_.vel_mps;
  m_.horiz_m.final = last_.horiz_m;
  m_.vert_m.final = last_.vert_m;
  const double hours = run_seconds / 3600.0;
  if (hours > 0) {
    m_.att_drift_deg_h = last_.att_rad * kDegPerRad / hours;
    m_.heading_drift_deg_h = last_.heading_rad * kDegPerRad / hours;
    m_.vel_drift_mps_h = last_.vel_mps / hours;
    m_.horiz_drift_m_h = last_.horiz_m / hours;
  }
  m_.updates = count_;
  // A diverged run's error is unbounded: +inf, not the maxima of its epochs before (std::max passes NaN
  // over), so that no table, fit or recommendation takes it for an accurate run.
  if (!m_.finite) {
    constexpr double kInf = std::numeric_limits<double>::infinity();
    for (ErrorStats* st : {&m_.att_rad, &m_.heading_rad, &m_.vel_mps, &m_.horiz_m, &m_.vert_m})
      *st = {kInf, kInf, kInf};
    m_.att_drift_deg_h = m_.heading_drift_deg_h = m_.vel_drift_mps_h = m_.horiz_drift_m_h = kInf;
  }
  return std::move(m_);
}

}  // namespace strapbench::validate
