// This CPU's two limits, measured rather than taken from a datasheet (a shared VM's clock and memory are
// whatever they are today):
//   compute: a dependency-free loop of AVX-512 FMAs over many independent accumulators (enough to cover the
//            FMA latency on both FMA pipes), in flops/s, fused multiply-add counting as two;
//   memory:  the STREAM triad a[i] = b[i] + s·c[i] over arrays far larger than the last-level cache,
//            in bytes/s with STREAM's convention of 24 bytes per element (write-allocate traffic not
//            counted).
// These are measurement baselines, not kernels: the one place in strapbench with hand-written SIMD loops.
#pragma once

#include <cstddef>

namespace strapbench::bench {

/// One thread's share of the FMA loop: `iters` rounds over the accumulators. Returns a checksum to defeat
/// dead-code elimination. Flops done: iters · fma_flops_per_iter().
double fma_loop(std::size_t iters);
double fma_flops_per_iter();

/// One triad pass over n elements on `threads` OpenMP threads (static schedule, as first touched).
void triad(double* a, const double* b, const double* c, std::size_t n, int threads);

/// Quick measurements (about 0.1 s each) for the fractions printed by every kernel benchmark.
struct Limits {
  double fma_flops_per_s[3] = {0, 0, 0};  ///< by thread count 1 and 2 (index 0 unused)
  double triad_bytes_per_s[3] = {0, 0, 0};
};
Limits measure_limits();

}  // namespace strapbench::bench
