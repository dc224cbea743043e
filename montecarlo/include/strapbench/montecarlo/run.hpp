// `strapbench montecarlo`: N vehicles, each with its own draw of one IMU grade's errors, over one reference
// motion through one catalogue kernel (driver.hpp), their navigation errors' sample mean and covariance
// over time beside the error-state model's P (errorstate/model.hpp), and the agreement test.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "strapbench/io/json_fwd.hpp"
#include "strapbench/sensors/grades.hpp"

namespace strapbench::montecarlo {

struct Options {
  std::string motion = "cruise";
  std::string params;       ///< the motion's parameters, "name=value,..." (reference's syntax)
  double rate = 100.0;      ///< [Hz]
  double duration = 600.0;  ///< [s]
  std::string kernel = "seed";
  sensors::ImuGrade grade;
  std::uint64_t seed = 1;
  std::size_t n = 10000;
  int threads = 1;  ///< OpenMP threads per rank
  /// Vehicles per block (a multiple of 8): the unit of the decomposition over MPI ranks and of the
  /// statistics' sums, which are summed in block order. The result depends on it (the order of the
  /// sums), not on the number of ranks or threads.
  std::size_t vehicle_block = 1024;
  double every = 1.0;    ///< output interval [s]
  bool progress = true;  ///< on standard error
};

/// The nine error components in order: δr_N, δr_E, δr_D [m], δv_N, δv_E, δv_D [m/s], φ_N, φ_E, φ_D [rad].
inline constexpr const char* kComponents[9] = {"dr_N", "dr_E",  "dr_D",  "dv_N", "dv_E",
                                               "dv_D", "phi_N", "phi_E", "phi_D"};
/// The components the acceptance test checks: horizontal position and velocity, and attitude.
inline constexpr int kChecked[7] = {0, 1, 3, 4, 6, 7, 8};

struct Result {
  std::vector<double> t;                        ///< output times [s]
  std::vector<std::array<double, 9>> mean;      ///< sample mean
  std::vector<std::array<double, 9>> sigma_mc;  ///< sample standard deviation (N − 1)
  std::vector<std::array<double, 9>> sigma_p;   ///< √diag(P)
  std::vector<std::array<double, 81>> cov_mc;   ///< sample covariance, row-major
  std::vector<std::uint64_t> nonfinite;         ///< vehicles whose errors are NaN or infinite
  std::size_t samples = 0, epochs = 0;
  int ranks = 1;  ///< MPI ranks (parallel/world.hpp); the statistics are complete on rank 0 only
  double engine_seconds = 0.0, total_seconds = 0.0;
  // The test: at every output time after the first, each checked component's σ_MC/√P inside the
  // two-sided interval of √(χ²_{N−1}/(N−1)) at family-wise level 99% (Bonferroni over all checks).
  double ratio_lo = 0.0, ratio_hi = 0.0, per_check_level = 0.0;
  std::size_t checks = 0, outside = 0;
  double first_outside_t = -1.0;  ///< −1: none
  std::string first_outside_component;
};

/// Throws io::InputError for a bad option (motion, kernel, ...), before any work.
void check(const Options& opt);
/// The run over every rank of the job (parallel/world.hpp), each with its blocks of vehicles: collective.
/// The statistics (mean, covariance, non-finite counts) are reduced in block order on rank 0.
Result run(const Options& opt);

/// Quantile of χ²_k (Wilson–Hilferty: 1.7e-4 relative in the 0.5% tails at k = 100, less for larger k).
double chi2_quantile(double p, double k);

/// montecarlo.json: the options, the grade, the test's verdict, the timings and, last, the statistics per
/// output time (io::json_text with expand 2 writes each output time on one line).
io::Json result_json(const Options& opt, const Result& r);
std::string summary_text(const Options& opt, const Result& r);
/// Per output time: t, the non-finite count, the mean (9) and the covariance (81, row-major), 17
/// significant digits (every double as it is): the file that shows bit-identity between runs.
std::string statistics_text(const Result& r);

}  // namespace strapbench::montecarlo
