// End-to-end navigation errors of one kernel over one reference: max, RMS and final value of each error,
// the final value as a drift rate in the units the field quotes (deg/h, m/s per h, m/h), and a short error
// history for plots. The kernel runs on the scalar driver (run/mechanize.hpp) from the truth's first epoch,
// or on the batch engine with one reference per lane (nav_metrics_lanes): the same bits (kernels/README.md,
// the floating-point rule), so the same metrics.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "strapbench/run/mechanize.hpp"
#include "strapbench/validate/errors.hpp"
#include "strapbench/validate/reference_set.hpp"

namespace strapbench::validate {

struct ErrorStats {
  double max = 0, rms = 0, final = 0;  ///< over the navigation epochs of a run
};

struct SeriesPoint {
  double t, att_rad, vel_mps, pos_m;  ///< [s], [rad], [m/s], [m] (horizontal and vertical combined)
};

struct NavMetrics {
  ErrorStats att_rad, heading_rad, vel_mps, horiz_m, vert_m;
  double att_drift_deg_h = 0;      ///< final attitude error / run time [deg/h]
  double heading_drift_deg_h = 0;  ///< final heading error / run time [deg/h]
  double vel_drift_mps_h = 0;      ///< final velocity error / run time [m/s per h]
  double horiz_drift_m_h = 0;      ///< final horizontal error / run time [m/h]
  long updates = 0;
  bool finite = true;      ///< every epoch's errors finite; if not, every statistic above is +inf
  double nonfinite_t = 0;  ///< the first epoch whose errors are not finite [s] (when !finite)
  /// Why a run of an external kernel failed (it exited non-zero, timed out, wrote no or unreadable
  /// output, skipped an epoch): then !finite and nonfinite_t is where it went wrong. Empty otherwise.
  std::string problem;
  std::vector<SeriesPoint> series;
};

/// Accumulates the errors of successive epochs; keeps about `series_points` evenly spaced epochs.
class NavAccumulator {
 public:
  NavAccumulator(long updates, int series_points);
  void add(double t, const NavErrors& e);
  NavMetrics finish(double run_seconds);

 private:
  NavMetrics m_;
  NavErrors sum2_, last_;
  long stride_, count_ = 0;
};

/// The metrics of several references run at once, one per lane (the batch engine's, or a plugin's): each
/// lane's updates are its reference's whole updates of `samples_per_update`; the longest sets the epochs.
class LanesScore {
 public:
  LanesScore(std::span<const Reference* const> refs, std::size_t samples_per_update, int series_points);
  std::size_t lanes() const { return refs_.size(); }
  std::size_t epochs() const { return epochs_; }
  std::size_t updates(std::size_t lane) const { return updates_[lane]; }
  /// Lane `lane`'s state after update `epoch` (ignored past its reference's end).
  void add(std::size_t epoch, std::size_t lane, const NavState<double>& s);
  std::vector<NavMetrics> finish();

 private:
  std::span<const Reference* const> refs_;
  std::size_t n_, epochs_ = 0;
  std::vector<std::size_t> updates_;
  std::vector<NavAccumulator> acc_;
};

/// A run over the whole reference: `run(s, on_epoch)` steps s from the truth's first epoch through the
/// samples, calling on_epoch(last_sample_index, state) after each update, and returns the samples used; the
/// metrics of its epochs. `updates` sizes the history (`series_points` = 0 keeps none).
template <class Run>
NavMetrics nav_metrics_of_run(const Reference& ref, long updates, int series_points, Run&& run) {
  NavState<double> s = ref.initial;
  NavAccumulator acc(updates, series_points);
  const std::size_t used = run(s, [&](std::size_t last, const NavState<double>& st) {
    acc.add(ref.t[last + 1], nav_error(ref.truth[last + 1], st));
  });
  return acc.finish(ref.t[used] - ref.t[0]);
}

/// Kernel K over the whole reference on the scalar driver.
template <class K>
NavMetrics nav_metrics(const Reference& ref, int series_points) {
  return nav_metrics_of_run(
      ref, long(ref.samples.size()) / K::kSamples, series_points,
      [&](NavState<double>& s, auto&& on_epoch) { return mechanize<K>(s, ref.samples, on_epoch); });
}

}  // namespace strapbench::validate
