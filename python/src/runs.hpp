// The Python module's computations, free of Python types: they read and write the caller's buffers (numpy
// arrays' memory, viewed as the CLI's records) and apply the CLI's checks through the io library.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "strapbench/batch/vehicle_batch.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"

namespace strapbench::python {

/// What `strapbench mechanize` takes besides its files (its options' defaults).
struct MechanizeOptions {
  double max_gap = 5.0;
  double max_rate_dps = 10000.0;
  double max_accel = 2000.0;
  double max_height = 100000.0;
};

/// The checks `strapbench mechanize` applies before any work: options, kernel, initial state, samples.
/// Returns the number of output epochs (the initial one included). Throws io::InputError.
std::size_t check_mechanize(std::span<const io::ImuRecord> imu, const io::NavRecord& init,
                            const std::string& kernel, const MechanizeOptions& opt);

/// Runs `kernel` over `imu` from `init` (checked by check_mechanize) into `out` (the epochs it named), as
/// `strapbench mechanize` does. Returns the samples used; a non-finite epoch: its message, else empty.
std::size_t mechanize_into(std::span<const io::ImuRecord> imu, const io::NavRecord& init,
                           const std::string& kernel, std::span<io::NavRecord> out, std::string* nonfinite);

/// What `strapbench propagate` takes besides its files.
struct PropagateOptions {
  int threads = 0;
  batch::Order order = batch::Order::vehicle_major;
  /// Epochs per increment block; 0: auto_block().
  std::size_t block = 0;
  double max_gap = 5.0;
};

/// Epochs per block when none is asked for: a block of about 4 MiB, so that the transpose writes it into
/// the cache the engine then reads it from (at least 8 epochs, at most 256, the CLI's default). A shared
/// stream's block stores one pack whatever the vehicles (batch/increment_block.hpp): pass 1 for them, and
/// it gets 256 epochs, the fewest reloads of the engine's states (python/README.md).
std::size_t auto_block(std::size_t vehicles, int samples_per_epoch);

/// One IMU stream shared by every vehicle (`streams` = 1) or one per vehicle, `samples` records each,
/// stream v at imu[v · samples].
struct ImuStreams {
  std::span<const io::ImuRecord> imu;
  std::size_t streams, samples;
  std::span<const io::ImuRecord> stream(std::size_t v) const {
    return imu.subspan((streams == 1 ? 0 : v) * samples, samples);
  }
};

/// The checks of `strapbench propagate`: options, kernel, initial states (one per vehicle, or one for all
/// when `inits` has one record and `n` vehicles), every stream. Throws io::InputError.
void check_propagate(const ImuStreams& imu, std::span<const io::NavRecord> inits, const std::string& kernel,
                     const PropagateOptions& opt);

/// Seconds spent, as `strapbench propagate --timing` reports them.
struct Timing {
  double engine = 0;  ///< in VehicleBatch::run
  double total = 0;   ///< with filling the increment blocks
};

/// `n` vehicles (inits: one each, or one record for all) through `kernel` on the batch engine, as
/// `strapbench propagate` runs them; final states into `finals` (n records), non-finite flags into `bad`.
/// Returns the samples used per vehicle (whole epochs of the kernel).
std::size_t propagate_into(const ImuStreams& imu, std::span<const io::NavRecord> inits, std::size_t n,
                           const std::string& kernel, const PropagateOptions& opt,
                           std::span<io::NavRecord> finals, std::vector<bool>& bad, Timing& timing);

}  // namespace strapbench::python
