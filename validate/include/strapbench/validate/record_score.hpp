// An outside mechanization's navigation records scored against a reference, epoch by epoch, as a catalogue
// kernel's run is (nav_metrics.hpp): the one scoring of the routes that hand in records rather than a step
// (--program, Python functions). A run that fails — records that skip, repeat or reorder epochs, stop early
// or run past the end — is a finding of that run: its NavMetrics are not finite and say why
// (NavMetrics::problem), never an exception.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "strapbench/io/nav_file.hpp"
#include "strapbench/validate/nav_metrics.hpp"
#include "strapbench/validate/reference_set.hpp"

namespace strapbench::validate {

/// The metrics of a run that failed before its first epoch: not finite from t on, `problem` the reason.
NavMetrics failed_run(double t, const std::string& problem);

/// `recs` against `ref`'s epochs, one per N samples: a first record at the initial epoch is skipped; a
/// record more than a thousandth of an update away from the epoch it stands for is a skipped, repeated or
/// out-of-order epoch. `unread`: why the records stop early (the first unreadable line or row), the run's
/// problem at the first epoch they do not reach.
NavMetrics score_records(const std::vector<io::NavRecord>& recs, const Reference& ref, std::size_t N,
                         int series_points, const std::string& unread);

/// The cost of such a route: the best of `repeats` runs over `ref` in ns per update of N samples.
/// `run_seconds` runs once and returns its time, or NaN when the run failed (the result is then NaN).
double best_ns_per_update(const Reference& ref, std::size_t N, int repeats,
                          const std::function<double()>& run_seconds);

}  // namespace strapbench::validate
