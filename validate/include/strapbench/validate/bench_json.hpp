// Timings from a strapbench_bench run: the Google Benchmark JSON it writes (--benchmark_format=json, or
// --benchmark_out=FILE), read for each catalogue kernel's scalar and batched time per vehicle-step (the
// `ns/vstep` counter of scalar/K/N:n and batch/K/{vehicle,epoch}/N:n/threads:t; bench/README.md). Parsed
// by nlohmann_json; every error names the file and the place (line:column) or the field.
#pragma once

#include <string>
#include <vector>

namespace strapbench::validate {

struct BenchTime {
  std::string benchmark;    ///< the benchmark it came from ("" when the file has none for this kernel)
  double ns_per_vstep = 0;  ///< [ns] per vehicle-step (one navigation update); 0 when none
};

struct BenchJson {
  std::string path;
  std::string machine;            ///< from the file's context: host, CPUs × MHz, date
  std::vector<BenchTime> scalar;  ///< per kernel_table() entry
  std::vector<BenchTime> batch;   ///< per kernel_table() entry: vehicle-major before epoch-major, 1 thread
                                  ///< before 2, then the N closest to 4096
};

/// Reads `path`. Throws io::InputError ("path: field: what", or "path:line:col:" for bad JSON) when the file
/// is unreadable, not JSON, not Google Benchmark's layout, names a benchmark strapbench_bench does not have
/// (an unknown family or kernel), lacks a kernel benchmark's `ns/vstep`, or holds no kernel benchmark at all.
BenchJson read_bench_json(const std::string& path);
/// The same on text already read (`path` only names it in messages).
BenchJson parse_bench_json(const std::string& text, const std::string& path);

/// The CPU model of this machine: /proc/cpuinfo's "model name" of the first CPU with its family and model
/// numbers, "unknown CPU" when there is none.
std::string cpu_model();

}  // namespace strapbench::validate
