// The IMU increment file: 7 columns, one sample per line,
//   time [s]  dθ_x dθ_y dθ_z [rad]  dv_x dv_y dv_z [m/s]     (body axes forward-right-down)
// where the increments integrate over (t_{k−1}, t_k]. The first sample's interval starts at the initial
// state's time. Whitespace or commas separate fields; '#' starts a comment. As .npy (by the file's
// extension, io/README.md): a rows × 7 float64 matrix of the same columns.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "strapbench/lane/vec3.hpp"
#include "strapbench/nav/increment.hpp"

namespace strapbench::io {

struct ImuRecord {
  double t;
  Vec3<double> dtheta, dvel;
};
/// Columns of the file; a record is these doubles, in this order (read and written as one block).
constexpr std::size_t kImuColumns = 7;
static_assert(sizeof(ImuRecord) == kImuColumns * sizeof(double),
              "a record is read and written as one block of kImuColumns doubles: no padding");

struct ImuReadOptions {
  double t0;             ///< time of the initial state: the first interval is (t0, t_1]
  double max_gap = 5.0;  ///< an interval longer than this many times the median interval is an error
  /// Physical plausibility (off by default: the library reads what it is given). |Δθ| ≥ π in one sample is
  /// always an error when `plausible` is set: no coning or sculling algorithm can tell a rotation from its
  /// alias there. Beyond that, |Δθ|/Δt and |Δv|/Δt are bounded by these (sensor full scales, widened by the
  /// CLI's --max-rate-dps and --max-accel).
  bool plausible = false;
  double max_rate_rad_s = 0;
  double max_accel_mps2 = 0;
  /// The first record lies at t0 and is the previous sample of the first update (the convention of
  /// KF-GINS-style files, `--first-sample history`): its time must equal t0, and it is returned first.
  bool first_is_history = false;
};

/// Reads and checks the whole file: column count, finite numbers, strictly increasing time, no gaps, and
/// (with `plausible`) the increments' bounds, each error at its file:line and field (a .npy file's at
/// "file: row R: field"). Text or .npy by the extension (file_format.hpp).
std::vector<ImuRecord> read_imu_file(const std::string& path, const ImuReadOptions& opt);

/// The history record of a `first_is_history` file, as the state's previous sample (its Δθ, Δv; Δt = t_1 −
/// t_0, the first interval, since its own started before the file), and the increments after it.
struct ImuWithHistory {
  Increment<double> previous;
  std::vector<Increment<double>> samples;
};
/// records[0] must lie at t0 and at least one record follow it (InputError naming `path` otherwise).
ImuWithHistory split_history(const std::vector<ImuRecord>& records, double t0, const std::string& path);
/// The same reading and checks of text in memory; `name` stands for the file in messages.
std::vector<ImuRecord> parse_imu_text(std::string_view text, const std::string& name,
                                      const ImuReadOptions& opt);
/// The same of a .npy file's bytes in memory.
std::vector<ImuRecord> parse_imu_npy(std::string_view bytes, const std::string& name,
                                     const ImuReadOptions& opt);

/// Increments with their own Δt from the time tags (the first from t0).
std::vector<Increment<double>> to_increments(const std::vector<ImuRecord>& records, double t0);

/// A header comment, then one line per record, each number the shortest text that reads back to the same
/// double (std::to_chars): bit for bit.
std::string format_imu(const std::vector<ImuRecord>& records);

/// Writes the records to `path`, as text or as .npy by its extension, atomically (nothing half-written).
void write_imu_file(const std::string& path, const std::vector<ImuRecord>& records);

}  // namespace strapbench::io
