// The scalar driver: runs one kernel over a sequence of samples, grouping them by the kernel's N.
// Used by `strapbench mechanize`, validation and tests, so that every caller groups samples the same way.
#pragma once

#include <cstddef>
#include <span>

#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"

namespace strapbench {

/// Steps `s` through `samples` in groups of K::kSamples, calling on_epoch(last_sample_index, s) after each
/// navigation update. Returns the number of samples used; a tail shorter than one group is left unused
/// (the caller reports it: an N-sample algorithm cannot update on fewer than N samples).
template <class K, class F>
std::size_t mechanize(NavState<double>& s, std::span<const Increment<double>> samples, F&& on_epoch) {
  constexpr std::size_t N = K::kSamples;
  std::size_t i = 0;
  for (; i + N <= samples.size(); i += N) {
    K::template step<double>(s, std::span<const Increment<double>, N>(samples.data() + i, N));
    on_epoch(i + N - 1, s);
  }
  return i;
}

}  // namespace strapbench
