// The reference generator: IMU increments and truth at every sample epoch of a motion, at any rate.
#pragma once

#include <string>
#include <vector>

#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/reference/quadrature.hpp"

namespace strapbench::reference {

struct GenerateOptions {
  double rate = 1000.0;        ///< samples per second [Hz]
  double duration = 60.0;      ///< [s]
  double t0 = 0.0;             ///< time of the initial epoch [s]
  int node_factor = 1;         ///< multiplies the chosen rule's nodes (convergence checks)
  int subinterval_factor = 1;  ///< multiplies its pieces
};

inline constexpr double kMinRate = 1.0, kMaxRate = 1e6;  ///< [Hz]
inline constexpr double kMaxDuration = 1e6;              ///< [s]
inline constexpr long kMaxSamples = 50'000'000;          ///< files are built in memory, then written at once

/// Pole-safe truth (truth_ecef.txt): ECEF position, Earth-relative velocity in ECEF axes, body→ECEF attitude.
struct EcefRecord {
  double t;               ///< [s]
  Vec3<double> r_e;       ///< [m]
  Vec3<double> v_e;       ///< [m/s]
  double qw, qx, qy, qz;  ///< q_be
};
static_assert(sizeof(EcefRecord) == 11 * sizeof(double), "EcefRecord is written as 11 packed doubles");

struct ReferenceData {
  std::vector<io::ImuRecord> imu;      ///< one per sample: t_k and the increments over (t_{k−1}, t_k]
  std::vector<io::NavRecord> truth;    ///< the initial epoch t0, then one per sample
  std::vector<EcefRecord> truth_ecef;  ///< the same epochs as `truth`
  QuadratureRule rule;
};

/// Number of samples for a rate and duration; throws io::InputError when out of range.
long sample_count(double rate, double duration);

/// Sample epochs t_k = t0 + k/rate, rounded to double once: the increments integrate exactly between the
/// times the file states, and the truth is at exactly those times.
double epoch(double t0, double rate, long k);

/// Truth record of a state (degrees from radians in long double, then rounded once).
io::NavRecord nav_record(const Kinematics& k);
/// Pole-safe truth record of a state (rounded once from Real).
EcefRecord ecef_record(const Kinematics& k);

/// Runs in parallel over samples (OpenMP); results do not depend on the thread count.
ReferenceData generate(const Trajectory& tr, const GenerateOptions& opt);

}  // namespace strapbench::reference
