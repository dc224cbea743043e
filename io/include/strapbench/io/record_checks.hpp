// The checks of the readers, on records already in memory: read_imu_file and read_nav_file apply them to a
// file's lines, the Python module to numpy arrays, so that both refuse the same data with the same reasons.
// Each *_problem function returns the reason (empty when there is none); the caller puts the place in front
// ("file:line: ", "imu[3]: ").
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/kernels/kernel_info.hpp"

namespace strapbench::io {

/// Why sample `r`, after one at `t_prev`, is refused: time that does not increase (`first`: t_prev is the
/// initial state's time); with opt.plausible also |Δθ| ≥ π and the rate and acceleration bounds.
std::string imu_sample_problem(const ImuRecord& r, double t_prev, bool first, const ImuReadOptions& opt);

/// A record's refusal: the index (from 0) of the record it names, and the reason.
struct ImuProblem {
  std::size_t index;
  std::string reason;
};

/// The per-sample checks of an IMU stream, one record at a time in file order: the one source of them for
/// the text reader (as it parses), the .npy reader and check_imu_records. imu_sample_problem for each
/// record after the one before (the first after opt.t0). With opt.first_is_history the first record must
/// lie at t0, and its own bounds are checked over the first interval once the second record is known (the
/// problem then names record 0).
class ImuSampleChecks {
 public:
  explicit ImuSampleChecks(const ImuReadOptions& opt) : opt_(opt), t_prev_(opt.t0) {}
  /// Record `r`, the next of the stream (finite fields): the first problem found, or none.
  std::optional<ImuProblem> operator()(const ImuRecord& r);

 private:
  const ImuReadOptions& opt_;
  double t_prev_;
  std::size_t count_ = 0;
  bool history_pending_ = false;
  ImuRecord history_{};
};

/// The first gap of `records` (an interval longer than max_gap times the median): the index of the sample
/// that closes it and the reason.
struct ImuGap {
  std::size_t index;
  std::string reason;
};
std::optional<ImuGap> imu_gap_problem(std::span<const ImuRecord> records, double max_gap);
/// The same over the records' time tags alone.
std::optional<ImuGap> imu_gap_problem(std::span<const double> times, double max_gap);

/// "field 2 (dtheta_x): 'nan' is not finite" for a record's first non-finite field, or empty.
std::string imu_nonfinite_problem(const ImuRecord& r);

/// Why a navigation record is refused as data: latitude outside [−90, 90] deg. `lat_field`: the latitude's
/// column in the file (2, or 3 in the 11-column layout).
std::string nav_record_problem(const NavRecord& r, int lat_field = 2);

/// `place(i)` names record i in a message, e.g. "imu[3]".
using Place = std::function<std::string(std::size_t)>;

/// Everything read_imu_file checks, on samples in memory: finite fields (what the text parser ensures),
/// then ImuSampleChecks per sample and the gaps. Throws InputError "place(i): reason".
void check_imu_records(std::span<const ImuRecord> records, const ImuReadOptions& opt, const Place& place);

/// Finite fields and nav_record_problem for each record. Throws InputError "place(i): reason".
void check_nav_records(std::span<const NavRecord> records, const Place& place);

/// The catalogue entry named `name`; InputError "`what`: unknown kernel 'x' (see `strapbench kernels`)"
/// otherwise (`what`: the option or argument that gave it, "--kernel" on the command line).
const KernelInfo& require_kernel(std::string_view name, const std::string& what);

/// InputError "`what`: must be greater than 1" unless max_gap > 1.
void check_max_gap(double max_gap, const std::string& what);

/// The first epoch of a mechanized track with a non-finite field, as mechanize reports it ("the navigation
/// went non-finite at epoch k (t = …, after IMU sample … of `source`): lat = nan; nothing written"), or
/// empty. `samples_per_epoch`: the kernel's N.
std::string nonfinite_track_problem(std::span<const NavRecord> epochs, int samples_per_epoch,
                                    const std::string& source);
/// The same of epoch `k` of a track alone (the track's problem is its first epoch's).
std::string nonfinite_epoch_problem(const NavRecord& e, std::size_t k, int samples_per_epoch,
                                    const std::string& source);

}  // namespace strapbench::io
