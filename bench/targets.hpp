// --targets: the batch engine's speed targets (issue 14, "Speed on every x86 core"), measured as ratios
// within one run of this binary: the benchmarks they compare are interleaved at random, repetition by
// repetition, so that a slow spell of a shared machine falls on both sides of a ratio.
#pragma once

#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

namespace strapbench::bench {

/// The benchmarks the targets compare (a --benchmark_filter value): the seed's, the Monte Carlo's and every
/// catalogue kernel at N = 4096 and N = 10^6, vehicle-major, one thread.
std::string targets_filter();

/// Passes every run to the console and keeps each benchmark's median vehicle-steps per second.
class TargetReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override;
  const std::map<std::string, double>& medians() const { return medians_; }

 private:
  std::map<std::string, double> medians_;  // run name without "/real_time" -> vsteps/s
};

/// Prints each target, its measured ratio or rate and whether it is met, then one summary line naming the
/// CPU; returns the number not met.
int print_targets(const std::map<std::string, double>& medians, const std::string& cpu);

}  // namespace strapbench::bench
