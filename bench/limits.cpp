#include "limits.hpp"

#include <algorithm>
#include <chrono>
#include <vector>

#include <omp.h>

#include "strapbench/batch/soa.hpp"

namespace strapbench::bench {

namespace {
// 16 independent chains of 4-cycle FMAs feed two FMA pipes with room to spare (8 would just cover them).
constexpr int kChains = 16;
}  // namespace

double fma_flops_per_iter() {
  return 2.0 * kChains * double(kLanes<Batch>);
}

double fma_loop(std::size_t iters) {
  Batch acc[kChains];
  for (int i = 0; i < kChains; ++i)
    acc[i] = Batch(1.0 + 1e-3 * i);
  // x ← 0.999999 x + 1e-6 converges to 1: no overflow, no subnormal, whatever the length.
  const Batch a(0.999999), b(1e-6);
  for (std::size_t it = 0; it < iters; ++it)
    for (int i = 0; i < kChains; ++i)
      acc[i] = xsimd::fma(acc[i], a, b);
  Batch sum(0.0);
  for (int i = 0; i < kChains; ++i)
    sum += acc[i];
  return xsimd::hadd(sum);
}

void triad(double* a, const double* b, const double* c, std::size_t n, int threads) {
  const double s = 3.0;
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i)
    a[i] = b[i] + s * c[i];
}

namespace {
template <class F>
double best_seconds(int reps, F&& f) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}
}  // namespace

Limits measure_limits() {
  Limits L;
  volatile double sink = 0.0;
  for (int t = 1; t <= 2; ++t) {
    constexpr std::size_t iters = 2'000'000;
    const double s = best_seconds(5, [&] {
#pragma omp parallel num_threads(t)
      {
        const double r = fma_loop(iters);
#pragma omp critical
        sink = sink + r;
      }
    });
    L.fma_flops_per_s[t] = double(t) * double(iters) * fma_flops_per_iter() / s;
  }
  // 3 × 64 MiB: eight times any L3 this code will meet.
  constexpr std::size_t n = std::size_t(1) << 23;
  batch::AlignedDoubles a(n), b(n), c(n);
  for (int t = 1; t <= 2; ++t) {
#pragma omp parallel for schedule(static) num_threads(t)
    for (std::size_t i = 0; i < n; ++i)
      a[i] = 0.0, b[i] = 1.0, c[i] = 2.0;
    const double s = best_seconds(5, [&] { triad(a.data(), b.data(), c.data(), n, t); });
    L.triad_bytes_per_s[t] = 24.0 * double(n) / s;
  }
  return L;
}

}  // namespace strapbench::bench
