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
  LanesScore score(refs, N, series_points);
  std::vector<NavState<double>> init(score.lanes());
  batch::IncrementBlock in(score.lanes(), score.epochs(), int(N));
  for (std::size_t i = 0; i < score.lanes(); ++i) {
    init[i] = refs[i]->initial;
    for (std::size_t k = 0; k < score.updates(i) * N; ++k)
      in.set(i, k, refs[i]->samples[k]);
  }
  batch::VehicleBatch<K> b(init, {.threads = 1});
  for (std::size_t e = 0; e < score.epochs(); ++e) {
    b.step(in, e);
    for (std::size_t i = 0; i < score.lanes(); ++i)
      score.add(e, i, b.state(i));
  }
  return score.finish();
}

}  // namespace strapbench::validate
