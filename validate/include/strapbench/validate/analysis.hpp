// What the report concludes from the matrix: fitted orders beside the declared ones, the closed-form coning
// and sculling checks, the accuracy–cost Pareto fronts, the recommendation table, and every mismatch with its
// reason. Pure functions of MatrixResults: deterministic, and testable without running a matrix.
#pragma once

#include <string>
#include <vector>

#include "strapbench/validate/matrix.hpp"
#include "strapbench/validate/order_fit.hpp"
#include "strapbench/validate/theory.hpp"

namespace strapbench::validate {

/// An order mismatch beyond this is flagged (issue #12).
inline constexpr double kOrderTolerance = 0.3;
/// A closed form missed by more than this (relative) is flagged.
inline constexpr double kClosedFormTolerance = 0.05;

/// What an order is fitted to: per-update drifts (coning, attitude update, Δv) or end-to-end largest errors.
/// to_string indexes its text by this order.
enum class Metric { coning_drift, att_update_drift, dv_drift, att_max, vel_max };
/// The name in results.json and orders.csv: "coning_drift", "att_update_drift", "dv_drift", "att_max",
/// "vel_max".
std::string to_string(Metric metric);

struct OrderRow {
  int kernel = 0, case_index = 0;
  Metric metric = Metric::att_max;
  int declared = -1;  ///< the catalogue's order for this metric; −1 when theory states none for this motion
  OrderFit fit;
  bool flagged = false;
  std::string note;  ///< why a flagged row differs (or what limited the fit)
};

struct ClosedFormRow {
  int kernel = 0, case_index = 0;
  double imu_rate = 0, alpha_rad = 0, omega_radps = 0, omega_T = 0;
  std::string form;
  double theory_radps = 0, measured_radps = 0, ratio = 0;
  TheoryLimit limit = TheoryLimit::none;  ///< why the closed form is not expected to hold here
  bool flagged = false;
  std::string note;
};

/// The per-update Δv drift on a `sculling` case against its closed form (theory.hpp), rate by rate.
struct ScullingFormRow {
  int kernel = 0, case_index = 0;
  double imu_rate = 0, theta0_rad = 0, accel_mps2 = 0, gamma_mps2 = 0, omega_radps = 0, omega_T = 0;
  std::string form;
  double theory_mps2 = 0;
  double measured_mps2 = 0;  ///< AlgorithmErrors::dv_drift_down_mps2, the rectification axis
  double ratio = 0;
  double next_rel = 0;                    ///< the series' next term relative to the closed form
  TheoryLimit limit = TheoryLimit::none;  ///< why the closed form is not expected to hold here
  bool flagged = false;
  std::string note;
};

struct Recommendation {
  int case_index = 0;
  std::string need;  ///< e.g. "att <= 1e-06 rad, vel <= 1e-04 m/s"
  double att_rad = 0, vel_mps = 0;
  int run = -1;  ///< cheapest run (flops per second) meeting both over the run, −1 when none
};

struct Analysis {
  std::vector<OrderRow> orders;
  std::vector<ClosedFormRow> closed_forms;
  std::vector<ScullingFormRow> sculling_forms;
  /// Per case: the runs on the front of (flops per second, max attitude error) and of (…, max velocity
  /// error).
  std::vector<std::vector<int>> pareto_att, pareto_vel;
  std::vector<Recommendation> recommendations;
  int unexplained = 0;  ///< flagged rows no known reason explains (a bug to chase)
};

Analysis analyse(const MatrixResults& m);

/// Rounding floors below which an error says nothing about the algorithm's order (analysis.cpp states how
/// each is estimated).
double error_floor(const RunResult& r, Metric metric);

}  // namespace strapbench::validate
