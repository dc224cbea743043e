// Cost of every catalogue kernel per navigation update: the operation census (census/counting.hpp; exact and
// data-independent, the kernels being branch-free) and short scalar and batched timings (machine- and
// load-dependent).
#include <algorithm>
#include <array>
#include <chrono>

#include "strapbench/census/counting.hpp"
#include "strapbench/engine/catalogue_batches.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/validate/kernel_table.hpp"

namespace strapbench::validate::detail {

namespace {

template <class K>
KernelCensus census_of() {
  // Any valid state and increments give the same count (no data-dependent branch); a moving vehicle.
  const NavState<double> s =
      NavState<double>::initial(Quat<double>::identity(), Vec3<double>{100.0, 20.0, -1.0}, 0.7, 0.1, 1000.0);
  std::array<Increment<double>, K::kSamples> in;
  for (int k = 0; k < K::kSamples; ++k)
    in[k] = {Vec3<double>{1e-3, -2e-3, 5e-4 * (k + 1)}, Vec3<double>{0.1, 0.05, -0.098}, 0.01};
  const bench::CountedStep c = bench::count_step<K>(s, in);
  return {c.ops.flops(), c.ops.transcendentals()};
}

volatile double g_sink = 0;

template <class K>
double time_scalar_ns(const Reference& ref, int repeats) {
  double best = 1e300;
  double sink = 0;
  for (int r = 0; r < repeats; ++r) {
    NavState<double> s = ref.initial;
    const auto t0 = std::chrono::steady_clock::now();
    const std::size_t used = mechanize<K>(s, ref.samples, [](std::size_t, const NavState<double>&) {});
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
    sink += s.h;
    best = std::min(best, ns / double(std::max<std::size_t>(1, used / K::kSamples)));
  }
  g_sink = sink;  // keeps the runs from being optimized away
  return best;
}

/// The batch engine on one thread over kBatchTimingPacks packs of vehicles (kernel_table.hpp), each lane fed
/// the reference's stream (batch/increment_block.hpp: set_all), vehicle-major: ns per vehicle-step, best of
/// `repeats` runs.

template <class K>
double time_batch_ns(const Reference& ref, int repeats) {
  const std::size_t n = kBatchTimingPacks * batch::kPack;
  const std::size_t epochs = ref.samples.size() / K::kSamples;
  if (epochs == 0)
    return 0.0;
  batch::IncrementBlock in(n, epochs, K::kSamples);
  for (std::size_t k = 0; k < epochs * K::kSamples; ++k)
    in.set_all(k, ref.samples[k]);
  const std::vector<NavState<double>> init(n, ref.initial);
  batch::VehicleBatch<K> b(init, {.threads = 1});
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    for (std::size_t i = 0; i < n; ++i)
      b.set_state(i, init[i]);
    const auto t0 = std::chrono::steady_clock::now();
    b.run(in, batch::Order::vehicle_major);
    const double ns = std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count();
    best = std::min(best, ns / double(n * epochs));
  }
  g_sink = b.state(0).h;  // keeps the runs from being optimized away
  return best;
}

}  // namespace

std::vector<KernelCensus> censuses() {
  std::vector<KernelCensus> c;
  for_each_kernel([&]<class K>() { c.push_back(census_of<K>()); });
  return c;
}

std::vector<TimeFn> timing_functions() {
  std::vector<TimeFn> f;
  for_each_kernel([&]<class K>() { f.push_back(&time_scalar_ns<K>); });
  return f;
}

std::vector<TimeFn> batch_timing_functions() {
  std::vector<TimeFn> f;
  for_each_kernel([&]<class K>() { f.push_back(&time_batch_ns<K>); });
  return f;
}

}  // namespace strapbench::validate::detail
