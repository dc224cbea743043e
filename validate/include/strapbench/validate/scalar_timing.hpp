// A short timing of a scalar run over a reference: best of `repeats` runs, in ns per navigation update. One
// definition for the catalogue's kernels (kernel_table_cost.cpp) and the loaded ones (plugin.cpp), so that
// both are measured alike. Machine- and load-dependent: a figure, not a result.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>

#include "strapbench/validate/reference_set.hpp"

namespace strapbench::validate {

namespace detail {
inline volatile double g_scalar_sink = 0;  // keeps the timed runs from being optimized away
}  // namespace detail

/// `run(s)` steps s from the reference's first epoch through its samples and returns the samples used.
template <class Run>
double best_scalar_ns(const Reference& ref, int repeats, int samples_per_update, Run&& run) {
  double best = 1e300;
  double sink = 0;
  for (int r = 0; r < repeats; ++r) {
    NavState<double> s = ref.initial;
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t used = run(s);
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
    sink += s.h;
    best = std::min(best, ns / double(std::max<std::size_t>(1, used / std::size_t(samples_per_update))));
  }
  detail::g_scalar_sink = sink;
  return best;
}

}  // namespace strapbench::validate
