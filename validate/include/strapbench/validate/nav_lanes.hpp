// End-to-end navigation errors of one kernel over several references at once, one per lane of the batch
// engine: the same bits as the scalar driver (kernels/README.md, the floating-point rule), so the same
// metrics as nav_metrics<K> for each. Included where OpenMP is on (the engine's pragmas), i.e. in
// strapbench::validate's own sources.
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>
#include <vector>

#include "strapbench/engine/catalogue_batches.hpp"
#include "strapbench/validate/nav_metrics.hpp"

namespace strapbench::validate {

/// Kernel K over several references at once, one per lane of the batch engine (one thread, epoch-major):
/// what nav_metrics<K> gives for each, bit for bit. The references may differ in motion parameters and
/// length (a shorter one's lane rests on resting increments past its end, unread); each needs at least one
/// update.
template <class K>
std::vector<NavMetrics> nav_metrics_lanes(std::span<const Reference* const> refs, int series_points) {
  constexpr std::size_t N = K::kSamples;
  const std::size_t n = refs.size();
  std::vector<std::size_t> updates(n);
  std::vector<NavState<double>> init(n);
  std::size_t epochs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    updates[i] = refs[i]->samples.size() / N;
    init[i] = refs[i]->initial;
    epochs = std::max(epochs, updates[i]);
  }
  batch::IncrementBlock in(n, epochs, int(N));
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < updates[i] * N; ++k)
      in.set(i, k, refs[i]->samples[k]);
  batch::VehicleBatch<K> b(init, {.threads = 1});
  std::vector<NavAccumulator> acc;
  acc.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    acc.emplace_back(long(updates[i]), series_points);
  for (std::size_t e = 0; e < epochs; ++e) {
    b.step(in, e);
    const std::size_t at = (e + 1) * N;  // the epoch after the update's last sample
    for (std::size_t i = 0; i < n; ++i)
      if (e < updates[i])
        acc[i].add(refs[i]->t[at], nav_error(refs[i]->truth[at], b.state(i)));
  }
  std::vector<NavMetrics> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(acc[i].finish(refs[i]->t[updates[i] * N] - refs[i]->t[0]));
  return out;
}

}  // namespace strapbench::validate
