// Kernels whose run is one call over a whole reference: the call gets the IMU samples and the initial state
// as strapbench's files hold them and returns navigation records, scored epoch by epoch as a --program's
// output (record_score.hpp). The Python module's route for a Python function (python/src/external.cpp);
// the call may come from any of the matrix's threads.
#pragma once

#include <functional>
#include <span>
#include <string>
#include <vector>

#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/validate/kernel_table.hpp"

namespace strapbench::validate {

/// What one call returned.
struct CallableRun {
  std::vector<io::NavRecord> records;  ///< one per update (a first one at the initial epoch is allowed)
  std::string unread;   ///< why the records stop early (the first row that is not a navigation record)
  std::string problem;  ///< the call failed (what it raised): the run is a finding, no record is scored
};

/// imu: one record per sample (t, dθ, dv: the columns of `strapbench reference`'s IMU file); init: the
/// initial state at imu's first t minus its first interval.
using CallableFn = std::function<CallableRun(std::span<const io::ImuRecord> imu, const io::NavRecord& init)>;

struct CallableSpec {
  std::string name;    ///< its kernel name in the report and the gate
  std::string origin;  ///< what it is, for messages and results.json (e.g. the function's qualified name)
  int samples = 1;     ///< IMU samples per navigation update it makes
  KernelKind kind = KernelKind::python;
  CallableFn fn;
};

/// Adds `spec` to kernel_table() (io::InputError when its name is taken or samples is outside 1..1024).
/// Its cost is the call's wall time per update, best of the timing runs.
void add_callable_kernel(CallableSpec spec);

}  // namespace strapbench::validate
