// The file formats' benchmarks (io/): parse and format of a 600 000-sample IMU file, text and .npy, beside
// a plain fread/fwrite of the same bytes in the same run.
#pragma once

namespace strapbench::bench {

/// Registers io/... (not in the default preset: `strapbench_bench --benchmark_filter=^io/`).
void register_io_benchmarks();

}  // namespace strapbench::bench
