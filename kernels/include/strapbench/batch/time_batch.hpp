// A short timing of the batch engine for one kernel: `vehicles` vehicles all fed one stream, vehicle-major,
// best of `repeats` runs, in ns per vehicle-step. One definition for the report's cost table
// (validate/src/kernel_table_cost.cpp) and for plugins (plugin/export.hpp), so that a plugin's figure is
// measured exactly as a catalogue kernel's. Machine- and load-dependent: a figure, not a result.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstddef>
#include <span>
#include <vector>

#include "strapbench/batch/vehicle_batch.hpp"

namespace strapbench::batch {

namespace detail {
inline volatile double g_time_sink = 0;  // keeps the timed runs from being optimized away
}  // namespace detail

template <class K>
double best_batch_ns(std::span<const Increment<double>> stream, const NavState<double>& initial,
                     std::size_t vehicles, int threads, int repeats) {
  const std::size_t epochs = stream.size() / K::kSamples;
  if (epochs == 0 || vehicles == 0)
    return 0.0;
  IncrementBlock in(vehicles, epochs, K::kSamples);
  for (std::size_t k = 0; k < epochs * K::kSamples; ++k)
    in.set_all(k, stream[k]);
  VehicleBatch<K> b(vehicles, initial, {.threads = threads});
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t i = 0; i < vehicles; ++i)
      b.set_state(i, initial);
    const auto t0 = std::chrono::steady_clock::now();
    b.run(in, Order::vehicle_major);
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, ns / double(vehicles * epochs));
  }
  detail::g_time_sink = b.state(0).h;
  return best;
}

}  // namespace strapbench::batch
