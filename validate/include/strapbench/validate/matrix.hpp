// The accuracy matrix: every catalogue kernel × motion cases (a motion with parameter values and a
// duration) × a rate sweep, compared at equal IMU sample rate (every kernel at each rate of the sweep) and
// at equal navigation-update rate (an N-sample kernel at N × each rate). References are generated once per
// (motion, parameters, rate, duration) and shared by all kernels; the runs of one case go in parallel
// (OpenMP), each into its own slot, so results do not depend on the thread count or the schedule.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "strapbench/validate/algorithm_errors.hpp"
#include "strapbench/validate/nav_metrics.hpp"

namespace strapbench::validate {

struct MotionCase {
  std::string id;          ///< unique, for tables and files, e.g. "coning-a0.02rad-2Hz"
  std::string motion;      ///< reference catalogue name
  std::string params;      ///< "name=value,…" (reference units)
  std::string what;        ///< one line for the report
  double duration;         ///< [s]
  double t0 = 0;           ///< first epoch [s] (where the motion's events are)
  bool algorithm = false;  ///< also the per-update algorithm errors against body_interval
  bool coning = false;     ///< classical coning: the closed-form drift checks and the coning-order fit
  bool sculling = false;   ///< classical sculling: the sculling-order fit on Δv
};

struct MatrixSpec {
  std::string preset;  ///< quick, default, full
  std::vector<MotionCase> cases;
  std::vector<double> rates;      ///< [Hz], ascending: the equal-IMU-rate sweep
  std::vector<double> nav_rates;  ///< [Hz], ascending: the equal-update-rate sweep (IMU rate N × these)
  double series_rate = 200;       ///< IMU rate whose runs keep an error history for plots [Hz]
  int series_points = 60;
  std::vector<std::string> kernels;  ///< empty: the whole catalogue
};

/// "quick", "default" or "full"; throws io::InputError otherwise.
MatrixSpec matrix_spec(const std::string& preset);

struct RunResult {
  int kernel = 0;                     ///< index in kernel_table()
  int case_index = 0;                 ///< index in spec.cases
  double imu_rate = 0, nav_rate = 0;  ///< [Hz]
  bool imu_view = false;              ///< imu_rate is in spec.rates
  bool nav_view = false;              ///< nav_rate is in spec.nav_rates
  NavMetrics nav;
  bool has_algorithm = false;
  AlgorithmErrors algorithm;
  double flops_per_second = 0;  ///< census flops per update × nav_rate: the cost of keeping up in real time
};

struct MatrixResults {
  MatrixSpec spec;
  std::vector<int> kernels;  ///< indices in kernel_table() that ran
  std::vector<RunResult> runs;
  double reference_seconds = 0, total_seconds = 0;  ///< wall time (not part of results.json)
};

using Progress = std::function<void(const std::string&)>;

/// Runs the matrix; `progress` (if set) receives one line per step: what runs, how far, time left.
MatrixResults run_matrix(const MatrixSpec& spec, const Progress& progress = {});

}  // namespace strapbench::validate
