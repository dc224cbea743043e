// strapbench_bench: every catalogue kernel, scalar (T = double) and batched (T = Batch, both orders,
// 1 and 2 threads, N from 1 to 10^6), beside three baselines measured in the same run: the plain Eigen
// per-vehicle seed, this CPU's FMA peak and its STREAM-triad bandwidth. Kernels are enumerated from the
// Catalogue at registration, so a kernel added there is benchmarked with no edit here.
//
// Default run: a short preset (a minute or two on 2 cores). `--full` runs the whole sweep;
// any --benchmark_filter replaces the preset; `--targets` measures the speed targets (targets.hpp). Counters,
// per benchmark:
//   vsteps/s, ns/vstep      vehicle-steps (navigation updates of one vehicle, kSamples samples each)
//   flops/vstep             exact, from the kernel instantiated with a counting scalar
//   (strapbench/census/counting.hpp) GFLOP/s, frac_fma_peak  arithmetic throughput and its fraction of the
//   measured FMA peak (same threads) B/vstep, frac_triad_bw  modelled memory traffic per vehicle-step and its
//   fraction of the triad bandwidth
#include "strapbench/census/counting.hpp"

#include <benchmark/benchmark.h>
#include <omp.h>
#include <CLI/CLI.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include "baselines.hpp"
#include "divider_probe.hpp"
#include "eigen_seed.hpp"
#include "io_bench.hpp"
#include "limits.hpp"
#include "strapbench/batch/time_batch.hpp"
#include "strapbench/convert/attitude.hpp"
#include "strapbench/engine/catalogue_batches.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/montecarlo/driver.hpp"
#include "strapbench/sensors/grades.hpp"
#include "strapbench/validate/bench_json.hpp"
#include "strapbench/validate/catalogue_census.hpp"
#include "strapbench/validate/plugin.hpp"
#include "targets.hpp"
#include "workload.hpp"

namespace strapbench::bench {
namespace {

using batch::IncrementBlock;
using batch::Order;
using batch::VehicleBatch;
using benchmark::Counter;

constexpr double kDt = kWorkloadDt;  ///< the workload's sample interval [s] (workload.hpp)
/// Every iteration flies the vehicles through the same increments once more, so a long benchmark would take
/// them where the workload no longer stands for anything (heights of tens of km, then over the pole:
/// quat4 at N = 64 went non-finite after ~7000 s). After this much flight they restart, untimed.
constexpr double kMaxFlight_s = 300.0;
/// Counts a benchmark's iterations and, after kMaxFlight_s of flight, runs its restart with the timer paused.
class Restarts {
 public:
  explicit Restarts(int samples)
      : every_(std::max<std::size_t>(1, std::size_t(kMaxFlight_s / (double(kEpochs) * samples * kDt)))) {}
  template <class F>
  void tick(benchmark::State& st, F&& restart) {
    if (++since_ < every_)
      return;
    st.PauseTiming();
    restart();
    since_ = 0;
    st.ResumeTiming();
  }

 private:
  std::size_t every_, since_ = 0;
};

// The last two blocks built, kept for the next benchmarks of the same shapes: building 10^6 × 16 samples
// takes about a second, the sweep meets each shape several times in a row, and --targets interleaves
// N = 4096 with N = 10^6 at random (seven rebuilds of the large block, ~7 s, before this cache).
const IncrementBlock& block_for(std::size_t n, int samples) {
  static std::array<std::unique_ptr<IncrementBlock>, 2> cache;  // [0] the most recently used
  for (auto& c : cache)
    if (c && c->vehicles() == n && c->samples_per_epoch() == samples) {
      std::swap(c, cache[0]);
      return *cache[0];
    }
  // Two blocks of the full sweep's largest shapes (10^6 vehicles × 80 samples: 4.5 GB) are not kept together.
  const auto bytes = [](std::size_t vehicles, std::size_t samples_total) {
    return double(vehicles) * double(samples_total) * 8.0 * batch::field_count<Increment<double>>();
  };
  cache[1].reset();
  if (cache[0] && bytes(cache[0]->vehicles(), cache[0]->samples()) + bytes(n, kEpochs * samples) > 2e9)
    cache[0].reset();
  cache[1] = std::make_unique<IncrementBlock>(n, kEpochs, samples);
  IncrementBlock& in = *cache[1];
#pragma omp parallel for schedule(static, 64)
  for (std::size_t v = 0; v < n; ++v)
    for (std::size_t k = 0; k < in.samples(); ++k)
      in.set(v, k, vehicle_increment(v, k));
  std::swap(cache[0], cache[1]);
  return *cache[0];
}
// The same samples, array of structures per vehicle, for the scalar and Eigen loops.
const std::vector<Increment<double>>& aos_for(std::size_t n, int samples) {
  static std::vector<Increment<double>> cache;
  static std::size_t cached_n = 0;
  static int cached_s = 0;
  const std::size_t per = kEpochs * std::size_t(samples);
  if (cached_n != n || cached_s != samples) {
    cache.assign(n * per, {});
#pragma omp parallel for schedule(static, 64)
    for (std::size_t v = 0; v < n; ++v)
      for (std::size_t k = 0; k < per; ++k)
        cache[v * per + k] = vehicle_increment(v, k);
    cached_n = n, cached_s = samples;
  }
  return cache;
}
bool all_finite(const std::vector<NavState<double>>& states) {
  return std::all_of(states.begin(), states.end(),
                     [](const NavState<double>& s) { return batch::nonfinite_word(s) == 0.0; });
}
std::vector<NavState<double>> initial_states(std::size_t n) {
  std::vector<NavState<double>> s(n);
  for (std::size_t i = 0; i < n; ++i)
    s[i] = vehicle_initial(i);
  return s;
}

// --- Costs per vehicle-step ---
Limits g_limits;

/// Modelled DRAM/cache traffic per vehicle-step [bytes]: what the engine must move, with no reuse.
double bytes_per_vstep(Order order, int samples) {
  const double inc = 8.0 * samples * batch::field_count<Increment<double>>();
  const double state = 2.0 * 8.0 * (batch::field_count<NavState<double>>() + 1);  // read + write, + status
  return order == Order::epoch_major ? inc + state : inc + state / double(kEpochs);
}

void set_counters(benchmark::State& st, double vsteps_per_iter, const OpCounts& ops, double bytes,
                  int threads) {
  st.counters["vsteps/s"] = Counter(vsteps_per_iter, Counter::kIsIterationInvariantRate);
  st.counters["ns/vstep"] =
      Counter(vsteps_per_iter * 1e-9, Counter::kIsIterationInvariantRate | Counter::kInvert);
  st.counters["flops/vstep"] = double(ops.flops());
  st.counters["GFLOP/s"] =
      Counter(vsteps_per_iter * double(ops.flops()) * 1e-9, Counter::kIsIterationInvariantRate);
  st.counters["B/vstep"] = bytes;
  if (g_limits.fma_flops_per_s[threads] > 0) {  // not measured under --skip_limits
    st.counters["frac_fma_peak"] =
        Counter(vsteps_per_iter * double(ops.flops()) / g_limits.fma_flops_per_s[threads],
                Counter::kIsIterationInvariantRate);
    st.counters["frac_triad_bw"] = Counter(vsteps_per_iter * bytes / g_limits.triad_bytes_per_s[threads],
                                           Counter::kIsIterationInvariantRate);
  }
  st.counters["threads"] = threads;
}

// --- A slowdown on purpose, to calibrate the speed gate (ci/README.md) ---
/// --inject_slowdown=KERNEL:FRACTION: each iteration of that kernel's scalar and batched benchmarks also
/// runs the first FRACTION · N of its vehicles once more (their own copies: the measured vehicles are
/// unchanged), so it does that much more of its own work, exactly, in every iteration.
struct Injection {
  std::string kernel;
  double fraction = 0;
};
Injection g_inject;
std::size_t injected_vehicles(std::string_view kernel, std::size_t n) {
  return kernel == g_inject.kernel ? std::size_t(std::llround(g_inject.fraction * double(n))) : 0;
}

// --- The benchmarks ---
template <class K>
void bm_scalar(benchmark::State& st, std::size_t n, OpCounts ops) {
  constexpr int S = K::kSamples;
  const std::vector<NavState<double>> init = initial_states(n);
  std::vector<NavState<double>> s = init;
  const std::vector<Increment<double>>& in = aos_for(n, S);
  const ScalarRun run = scalar_run(K::kInfo.name);  // baselines.cpp: compiled without the engine's flags
  Restarts restarts(S);
  const std::vector<NavState<double>> extra_init(
      init.begin(), init.begin() + std::ptrdiff_t(injected_vehicles(K::kInfo.name, n)));
  std::vector<NavState<double>> extra = extra_init;
  bool finite = true;
  for (auto _ : st) {
    restarts.tick(st, [&] {
      finite = finite && all_finite(s);
      s = init;
      extra = extra_init;
    });
    run(s.data(), n, in.data());
    run(extra.data(), extra.size(), in.data());
    benchmark::DoNotOptimize(s.data());
    benchmark::ClobberMemory();
  }
  if (!finite || !all_finite(s))
    st.SkipWithError("non-finite vehicles in the benchmark workload");
  set_counters(st, double(n * kEpochs), ops, bytes_per_vstep(Order::vehicle_major, S), 1);
}

template <class K>
void bm_batch(benchmark::State& st, std::size_t n, Order order, int threads, OpCounts ops,
              int chunks_per_thread = batch::BatchOptions{}.chunks_per_thread) {
  const std::vector<NavState<double>> init = initial_states(n);
  VehicleBatch<K> b(init, {.threads = threads, .chunks_per_thread = chunks_per_thread});
  const IncrementBlock& in = block_for(n, K::kSamples);
  Restarts restarts(K::kSamples);
  const std::size_t m = injected_vehicles(K::kInfo.name, n);
  const std::vector<NavState<double>> extra_init(init.begin(), init.begin() + std::ptrdiff_t(m));
  std::unique_ptr<VehicleBatch<K>> extra;
  std::unique_ptr<IncrementBlock> extra_in;  // its own: block_for's cache may free a block for a new one
  if (m > 0) {
    extra = std::make_unique<VehicleBatch<K>>(extra_init, batch::BatchOptions{.threads = threads});
    extra_in = std::make_unique<IncrementBlock>(m, kEpochs, K::kSamples);
    for (std::size_t v = 0; v < m; ++v)
      for (std::size_t k = 0; k < extra_in->samples(); ++k)
        extra_in->set(v, k, vehicle_increment(v, k));
  }
  std::size_t went_nonfinite = 0;
  for (auto _ : st) {
    restarts.tick(st, [&] {
      went_nonfinite += b.nonfinite_count();  // set_state clears the record
      for (std::size_t i = 0; i < n; ++i)
        b.set_state(i, init[i]);
      for (std::size_t i = 0; i < m; ++i)
        extra->set_state(i, extra_init[i]);
    });
    if (order == Order::vehicle_major) {
      b.run(in, Order::vehicle_major);
      if (extra)
        extra->run(*extra_in, Order::vehicle_major);
    } else {
      for (std::size_t e = 0; e < kEpochs; ++e) {
        b.step(in, e);
        if (extra)
          extra->step(*extra_in, e);
      }
    }
    benchmark::ClobberMemory();
  }
  if (went_nonfinite + b.nonfinite_count() != 0)
    st.SkipWithError("non-finite vehicles in the benchmark workload");
  set_counters(st, double(n * kEpochs), ops, bytes_per_vstep(order, K::kSamples), b.thread_count());
}

/// The divider experiment's pack loop (VehicleBatch's, for Batch only): every pack through the block's
/// epochs, vehicle-major. Flattened as the engine's is.
template <class K, class P>
STRAPBENCH_FLATTEN void probe_packs(double* s, std::size_t stride, std::size_t np, const IncrementBlock& in) {
  const auto load = [](auto& x, const double* base, std::size_t pitch) {
    std::size_t j = 0;
    x.for_each_field([&](P& v) { v = P(Batch::load_aligned(base + pitch * j++)); });
  };
  NavState<P> x;
  std::array<Increment<P>, K::kSamples> m;
  for (std::size_t p = 0; p < np; ++p) {
    double* base = s + p * batch::kPack;
    load(x, base, stride);
    const double* src = in.pack_samples(p, 0);
    for (std::size_t e = 0; e < in.epochs(); ++e) {
      for (int k = 0; k < K::kSamples; ++k, src += in.sample_pitch())
        load(m[std::size_t(k)], src, batch::kPack);
      K::template step<P>(x, std::span<const Increment<P>, K::kSamples>(m));
    }
    std::size_t j = 0;
    x.for_each_field([&](P& v) { v.v.store_aligned(base + stride * j++); });
  }
}

/// The divider experiment (divider_probe.hpp): kernel K's batched step on ProbeLane<kDiv, kSqrt>, one
/// thread, vehicle-major: the same workload and pack order as bm_batch.
template <class K, bool kDiv, bool kSqrt>
void bm_divider_probe(benchmark::State& st, std::size_t n, OpCounts ops) {
  const std::size_t stride = batch::row_stride(n), np = batch::packs_for(n);
  const int fields = batch::field_count<NavState<double>>();
  batch::AlignedDoubles init(std::size_t(fields) * stride), s;
  for (std::size_t i = 0; i < stride; ++i)
    batch::store_lane(vehicle_initial(i % n), init.data() + i, stride);
  s = init;
  const IncrementBlock& in = block_for(n, K::kSamples);
  Restarts restarts(K::kSamples);
  for (auto _ : st) {
    restarts.tick(st, [&] { s = init; });
    probe_packs<K, ProbeLane<kDiv, kSqrt>>(s.data(), stride, np, in);
    benchmark::ClobberMemory();
  }
  set_counters(st, double(n * kEpochs), ops, bytes_per_vstep(Order::vehicle_major, K::kSamples), 1);
}

void bm_eigen_seed(benchmark::State& st, std::size_t n, OpCounts ops) {
  std::vector<eigen_seed::EigenSeedState> init(n);
  for (std::size_t i = 0; i < n; ++i) {
    const NavState<double> d = vehicle_initial(i);
    init[i] = eigen_seed::eigen_seed_initial(Eigen::Quaterniond(d.q_bn.w, d.q_bn.x, d.q_bn.y, d.q_bn.z),
                                             Eigen::Vector3d(d.v_n.x, d.v_n.y, d.v_n.z), d.lat, d.lon, d.h);
  }
  std::vector<eigen_seed::EigenSeedState> s = init;
  const std::vector<Increment<double>>& in = aos_for(n, 1);
  Restarts restarts(1);
  for (auto _ : st) {
    restarts.tick(st, [&] { s = init; });
    eigen_seed_run(s.data(), n, in.data());  // baselines.cpp, as the scalar runs
    benchmark::DoNotOptimize(s.data());
    benchmark::ClobberMemory();
  }
  // Same equations as `seed`: its flop count is the seed's (Eigen's own count differs a little).
  set_counters(st, double(n * kEpochs), ops, bytes_per_vstep(Order::vehicle_major, 1), 1);
}

void bm_fma_peak(benchmark::State& st, int threads) {
  constexpr std::size_t iters = 100'000;
  volatile double sink = 0.0;
  for (auto _ : st) {
#pragma omp parallel num_threads(threads)
    {
      const double r = fma_loop(iters);
#pragma omp critical
      sink = sink + r;
    }
  }
  st.counters["GFLOP/s"] = Counter(double(threads) * double(iters) * fma_flops_per_iter() * 1e-9,
                                   Counter::kIsIterationInvariantRate);
  st.counters["threads"] = threads;
}

void bm_triad(benchmark::State& st, int threads) {
  constexpr std::size_t n = std::size_t(1) << 23;
  batch::AlignedDoubles a(n), b(n), c(n);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t i = 0; i < n; ++i)
    a[i] = 0.0, b[i] = 1.0, c[i] = 2.0;
  for (auto _ : st) {
    triad(a.data(), b.data(), c.data(), n, threads);
    benchmark::ClobberMemory();
  }
  st.counters["GB/s"] = Counter(24.0 * double(n) * 1e-9, Counter::kIsIterationInvariantRate);
  st.counters["threads"] = threads;
}

/// The cost of one fork/join of an empty parallel region: what epoch-major pays per step on top of its work.
void bm_fork_join(benchmark::State& st, int threads) {
  for (auto _ : st) {
#pragma omp parallel num_threads(threads)
    benchmark::DoNotOptimize(omp_get_thread_num());
  }
  st.counters["threads"] = threads;
}

/// Updates per MonteCarloBatch::advance call: what `strapbench montecarlo` runs between two outputs at its
/// defaults (--every 1 s at --rate 100 Hz). Each call streams every vehicle's navigation and error state
/// (70 doubles) through memory once, so the call length is part of the workload: at kEpochs (16) updates
/// per call that traffic alone would cost the Monte Carlo a large share of its rate (montecarlo/README.md).
constexpr std::size_t kMcUpdatesPerCall = 100;

/// The Monte Carlo workload (issue 15): N vehicles on one shared stream of exact increments, each with its
/// own draw of a grade's errors applied on the fly (montecarlo/driver.hpp), kMcUpdatesPerCall updates per
/// iteration (the sample counter runs on, so every iteration draws new noise). `grade` empty: the batch
/// engine itself (VehicleBatch) on the same shared stream and starts, at its own kEpochs per call with
/// per-vehicle increments (its standard rate, which the Monte Carlo is compared with).
template <class K>
void bm_montecarlo(benchmark::State& st, std::size_t n, const std::string& grade, OpCounts ops) {
  constexpr int S = K::kSamples;
  const NavState<double> init = vehicle_initial(3);
  const std::size_t updates = grade.empty() ? kEpochs : kMcUpdatesPerCall;
  std::vector<Increment<double>> shared(updates * S);
  for (std::size_t k = 0; k < shared.size(); ++k)
    shared[k] = vehicle_increment(3, k);
  Restarts restarts(S);
  bool finite = true;
  if (grade.empty()) {
    VehicleBatch<K> b(n, init, {.threads = 1});
    IncrementBlock in = b.make_increments(kEpochs);
    for (std::size_t k = 0; k < shared.size(); ++k)
      in.set_all(k, shared[k]);
    for (auto _ : st) {
      restarts.tick(st, [&] {
        finite = finite && b.nonfinite_count() == 0;
        b = VehicleBatch<K>(n, init, {.threads = 1});
      });
      b.run(in, Order::vehicle_major);
      benchmark::ClobberMemory();
    }
    finite = finite && b.nonfinite_count() == 0;
  } else {
    const sensors::ImuErrorSpec spec = sensors::find_imu_grade(grade)->spec;
    auto mc = std::make_unique<montecarlo::MonteCarloBatch<K>>(n, init, spec, kDt, 15, 1);
    std::uint32_t k0 = 0;
    for (auto _ : st) {
      restarts.tick(st, [&] {
        finite = finite && batch::nonfinite_word(mc->state(0)) == 0.0;
        mc = std::make_unique<montecarlo::MonteCarloBatch<K>>(n, init, spec, kDt, 15, 1);
        k0 = 0;
      });
      mc->advance(shared, k0);
      k0 += std::uint32_t(shared.size());
      benchmark::ClobberMemory();
    }
    finite = finite && batch::nonfinite_word(mc->state(n - 1)) == 0.0;
  }
  if (!finite)
    st.SkipWithError("non-finite vehicles in the benchmark workload");
  // The Monte Carlo reads the one shared stream (cache-resident) and moves each vehicle's state in and out
  // once per call; the engine also reads each vehicle's own increments.
  const double mc_bytes =
      2.0 * 8.0 *
      double(batch::field_count<NavState<double>>() + batch::field_count<sensors::ImuErrorState<double>>()) /
      double(updates);
  set_counters(st, double(n * updates), ops,
               grade.empty() ? bytes_per_vstep(Order::vehicle_major, S) : mc_bytes, 1);
}

// --- Registration ---
std::vector<std::string> g_preset;  // names of the default run

template <class F>
void add(const std::string& name, bool preset, F&& f) {
  benchmark::RegisterBenchmark(name.c_str(), std::forward<F>(f))
      ->UseRealTime()
      ->Unit(benchmark::kMicrosecond);
  if (preset)
    g_preset.push_back(name);
}
std::string nname(std::size_t n) {
  return "N:" + std::to_string(n);
}

// --- Plugins (--plugin FILE.so): their kernels beside the built-in code they stand for ---
/// A plugin kernel on bm_scalar's workload: one call of the ABI per vehicle, each over its kEpochs updates.
/// Against scalar/seed and eigen/seed, what the plugin route costs per step.
void bm_plugin_scalar(benchmark::State& st, const strapbench_kernel_entry_v1& e, std::size_t n) {
  const std::size_t per = kEpochs * std::size_t(e.samples);
  const std::vector<NavState<double>> init = initial_states(n);
  std::vector<NavState<double>> s = init;
  const std::vector<Increment<double>>& in = aos_for(n, e.samples);
  Restarts restarts(e.samples);
  for (auto _ : st) {
    restarts.tick(st, [&] { s = init; });
    for (std::size_t v = 0; v < n; ++v)
      e.run(&s[v], in.data() + v * per, per, nullptr, nullptr);
    benchmark::DoNotOptimize(s.data());
    benchmark::ClobberMemory();
  }
  if (!all_finite(s))
    st.SkipWithError("non-finite vehicles in the benchmark workload");
  const OpCounts none{};
  set_counters(st, double(n * kEpochs), none, bytes_per_vstep(Order::vehicle_major, e.samples), 1);
}

/// The batch engine with one stream for every vehicle, vehicle-major (batch/time_batch.hpp), timed inside
/// `time_ns` (ns per vehicle-step, one run): a plugin's engine and the same engine built in run this same
/// code, so their ratio is the route's alone.
template <class F>
void bm_shared_batch(benchmark::State& st, std::size_t n, int threads, F&& time_ns) {
  double total = 0;
  for (auto _ : st) {
    const double ns = time_ns();
    total += ns;
    st.SetIterationTime(ns * 1e-9 * double(n * kEpochs));
  }
  st.counters["ns/vstep"] = total / double(std::max<benchmark::IterationCount>(1, st.iterations()));
  st.counters["threads"] = threads;
}

void add_manual(const std::string& name, const std::function<void(benchmark::State&)>& f) {
  benchmark::RegisterBenchmark(name.c_str(), f)->UseManualTime()->Unit(benchmark::kMicrosecond);
  g_preset.push_back(name);
}

/// Every loaded plugin kernel: scalar at N = 4096, and for a lane-generic one the shared-stream engine on
/// 1 and 2 threads, with the built-in seed's shared-stream engine beside it (lane-seed's counterpart).
void register_plugins() {
  const std::vector<const strapbench_kernel_entry_v1*>& entries = validate::plugin_entries();
  if (entries.empty())
    return;
  constexpr std::size_t n = 4096;
  for (const strapbench_kernel_entry_v1* e : entries) {
    const std::string base = "plugin/" + std::string(e->name) + "/";
    add(base + "scalar/" + nname(n), true, [e](benchmark::State& st) { bm_plugin_scalar(st, *e, n); });
    if (e->kind != STRAPBENCH_LANE_GENERIC)
      continue;
    for (int t = 1; t <= 2; ++t)
      add_manual(base + "shared/vehicle/" + nname(n) + "/threads:" + std::to_string(t),
                 [e, t](benchmark::State& st) {
                   const std::vector<Increment<double>>& in = aos_for(n, e->samples);
                   const NavState<double> init = vehicle_initial(0);
                   bm_shared_batch(st, n, t, [&] {
                     return e->time_batch(&init, in.data(), kEpochs * std::size_t(e->samples), n, t, 1);
                   });
                 });
  }
  for (int t = 1; t <= 2; ++t)
    add_manual("shared/seed/vehicle/" + nname(n) + "/threads:" + std::to_string(t),
               [t](benchmark::State& st) {
                 const std::vector<Increment<double>>& in = aos_for(n, 1);
                 const NavState<double> init = vehicle_initial(0);
                 bm_shared_batch(st, n, t, [&] {
                   return batch::best_batch_ns<SeedKernel>(std::span(in.data(), kEpochs), init, n, t, 1);
                 });
               });
}

void register_all(std::map<std::string, std::string>& context) {
  register_io_benchmarks();
  for (int t = 1; t <= 2; ++t) {
    const std::string ts = "/threads:" + std::to_string(t);
    add("limit/fma" + ts, true, [t](benchmark::State& st) { bm_fma_peak(st, t); });
    add("limit/triad" + ts, true, [t](benchmark::State& st) { bm_triad(st, t); });
    add("omp/fork_join" + ts, true, [t](benchmark::State& st) { bm_fork_join(st, t); });
  }
  const std::vector<std::size_t> sizes = {1, 7, 64, 512, 4096, 32768, 262144, 1000000};
  // The census as validate counted it (any moving state gives the same counts: census/counting.hpp).
  const std::vector<OpCounts> census = validate::catalogue_op_counts();
  std::size_t kernel_index = 0;
  for_each_kernel([&]<class K>() {
    const std::string kn(K::kInfo.name);
    const OpCounts ops = census[kernel_index++];
    context["ops/" + kn] = ops.summary();
    const bool seed = kn == "seed";
    for (std::size_t n :
         {std::size_t(1), std::size_t(64), std::size_t(4096), std::size_t(65536), std::size_t(1000000)})
      add("scalar/" + kn + "/" + nname(n), n == 4096,
          [n, ops](benchmark::State& st) { bm_scalar<K>(st, n, ops); });
    for (Order order : {Order::epoch_major, Order::vehicle_major})
      for (std::size_t n : sizes)
        for (int t = 1; t <= 2; ++t) {
          const std::string name = "batch/" + kn + (order == Order::epoch_major ? "/epoch/" : "/vehicle/") +
                                   nname(n) + "/threads:" + std::to_string(t);
          const bool preset = (n == 4096 && t == 1) || (seed && (n == 1 || n == 4096 || n == 1000000));
          add(name, preset, [n, order, t, ops](benchmark::State& st) { bm_batch<K>(st, n, order, t, ops); });
        }
    if constexpr (std::is_same_v<K, SeedKernel> || std::is_same_v<K, Quat4> || std::is_same_v<K, Dcm4Exact>) {
      // The divider experiment (issue 14): the kernel as it is, with divisions and/or square roots replaced
      // by multiplications by estimates (divider_probe.hpp), interleaved by the caller.
      const std::string base = "probe/" + kn + "/";
      add(base + "exact/N:4096", false,
          [ops](benchmark::State& st) { bm_divider_probe<K, false, false>(st, 4096, ops); });
      add(base + "div_as_mul/N:4096", false,
          [ops](benchmark::State& st) { bm_divider_probe<K, true, false>(st, 4096, ops); });
      add(base + "sqrt_as_mul/N:4096", false,
          [ops](benchmark::State& st) { bm_divider_probe<K, false, true>(st, 4096, ops); });
      add(base + "both_as_mul/N:4096", false,
          [ops](benchmark::State& st) { bm_divider_probe<K, true, true>(st, 4096, ops); });
    }
    // At compile time: these instantiate the Monte Carlo driver and the engine's variants for the seed alone.
    if constexpr (std::is_same_v<K, SeedKernel>) {
      // The Monte Carlo (issue 15) against the engine alone: N = 10^4, one thread.
      for (const char* grade : {"", "tactical"})
        add(std::string("montecarlo/seed/") + (*grade ? grade : "engine") + "/N:10000/threads:1", true,
            [grade, ops](benchmark::State& st) { bm_montecarlo<K>(st, 10000, grade, ops); });
      for (std::size_t n : {std::size_t(4096), std::size_t(1000000)})
        add("eigen/seed/" + nname(n), n == 4096,
            [n, ops](benchmark::State& st) { bm_eigen_seed(st, n, ops); });
      // The engine's default (guided) against one equal static range per thread.
      for (Order order : {Order::epoch_major, Order::vehicle_major})
        for (std::size_t n : {std::size_t(4096), std::size_t(1000000)})
          add(std::string("omp/seed/") + (order == Order::epoch_major ? "epoch" : "vehicle") + "_static/" +
                  nname(n) + "/threads:2",
              n == 4096, [n, order, ops](benchmark::State& st) { bm_batch<K>(st, n, order, 2, ops, 1); });
      // Fine-grained work sharing: the engine's own dynamic schedule with chunks of 1 or 8 packs.
      for (std::size_t n : {std::size_t(512), std::size_t(4096)})
        for (int chunk : {1, 8}) {
          const int per_thread =
              int(std::max<std::size_t>(1, batch::packs_for(n) / (2 * std::size_t(chunk))));
          add("omp/seed/epoch_dynamic" + std::to_string(chunk) + "/" + nname(n) + "/threads:2", n == 4096,
              [n, per_thread, ops](benchmark::State& st) {
                bm_batch<K>(st, n, Order::epoch_major, 2, ops, per_thread);
              });
        }
    }
  });
}

/// The bench's own flags; every other argument (Google Benchmark's --benchmark_*) passes through to it.
struct BenchFlags {
  bool skip_limits = false, full = false, targets = false;
  std::string inject;                ///< --inject_slowdown=KERNEL:FRACTION
  std::vector<std::string> plugins;  ///< --plugin FILE.so, repeatable
  std::vector<std::string> rest;     ///< for benchmark::Initialize, argv[0] first
};

/// Reads the bench's flags; false (after the message) when they are malformed: exit 2.
bool read_flags(int argc, char** argv, BenchFlags& flags) {
  CLI::App app;
  app.set_help_flag();  // --help is Google Benchmark's
  app.allow_extras();
  app.option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  app.add_flag("--skip_limits", flags.skip_limits, "no FMA-peak and triad runs first");
  app.add_option("--inject_slowdown", flags.inject, "KERNEL:FRACTION (see Injection)");
  app.add_flag("--full", flags.full, "the whole sweep instead of the preset");
  app.add_flag("--targets", flags.targets, "the speed targets (targets.hpp)");
  app.add_option("--plugin", flags.plugins, "a kernel plugin: its kernels beside the built-in (repeatable)")
      ->allow_extra_args(false)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  std::vector<std::string> args;  // CLI11 takes them last first
  for (int i = argc - 1; i >= 1; --i)
    args.emplace_back(argv[i]);
  try {
    app.parse(std::move(args));
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "strapbench_bench: %s\n", e.what());
    return false;
  }
  flags.rest = app.remaining();
  flags.rest.insert(flags.rest.begin(), argv[0]);
  if (app.count("--inject_slowdown") == 0)
    return true;
  const char* spec = flags.inject.c_str();
  const char* colon = std::strchr(spec, ':');
  char* end = nullptr;
  const double f = colon ? std::strtod(colon + 1, &end) : -1.0;
  if (!colon || colon == spec || *end != '\0' || !(f >= 0.0 && f <= 1.0)) {
    std::fprintf(stderr,
                 "strapbench_bench: --inject_slowdown=%s: must be KERNEL:FRACTION, 0 <= FRACTION <= 1\n",
                 spec);
    return false;
  }
  g_inject = {std::string(spec, colon), f};
  return true;
}

}  // namespace
}  // namespace strapbench::bench

int main(int argc, char** argv) {
  using namespace strapbench::bench;
  BenchFlags flags;
  if (!read_flags(argc, argv, flags))
    return 2;
  const bool full = flags.full, targets = flags.targets, skip_limits = flags.skip_limits;
  bool filtered = false, repeated = false;
  std::vector<char*> args;
  for (std::string& a : flags.rest) {
    repeated = repeated || a.rfind("--benchmark_repetitions", 0) == 0;
    filtered = filtered || a.rfind("--benchmark_filter", 0) == 0;
    args.push_back(a.data());
  }
  if (!skip_limits)
    g_limits = measure_limits();
  try {
    strapbench::validate::load_plugins(flags.plugins);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "strapbench_bench: %s\n", e.what());
    return 2;
  }
  std::map<std::string, std::string> context;
  register_all(context);
  register_plugins();
  if (!g_inject.kernel.empty() && !strapbench::find_kernel_info(g_inject.kernel)) {
    std::fprintf(stderr, "strapbench_bench: --inject_slowdown: no kernel named '%s'\n",
                 g_inject.kernel.c_str());
    return 2;
  }
  std::string filter;
  std::vector<std::string> target_args;
  if (targets) {
    target_args = {"--benchmark_filter=" + targets_filter(), "--benchmark_enable_random_interleaving=true",
                   "--benchmark_report_aggregates_only=true"};
    if (!repeated)
      target_args.push_back("--benchmark_repetitions=7");
    for (std::string& a : target_args)
      args.push_back(a.data());
  } else if (!full && !filtered) {
    filter = "--benchmark_filter=^(";
    for (std::size_t i = 0; i < g_preset.size(); ++i)
      filter += (i ? "|" : "") + g_preset[i];
    filter += ")(/real_time)?$";
    args.push_back(filter.data());
  }
  int ac = int(args.size());
  benchmark::Initialize(&ac, args.data());
  if (benchmark::ReportUnrecognizedArguments(ac, args.data()))
    return 1;
  char buf[64];
  for (int t = 1; t <= 2; ++t) {
    std::snprintf(buf, sizeof buf, "%.1f", g_limits.fma_flops_per_s[t] * 1e-9);
    benchmark::AddCustomContext("fma_peak_GFLOPs_threads" + std::to_string(t), buf);
    std::snprintf(buf, sizeof buf, "%.1f", g_limits.triad_bytes_per_s[t] * 1e-9);
    benchmark::AddCustomContext("triad_GBs_threads" + std::to_string(t), buf);
  }
  for (const auto& [k, v] : context)
    benchmark::AddCustomContext(k, v);
  if (targets) {
    TargetReporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    print_targets(reporter.medians(), strapbench::validate::cpu_model());
  } else {
    benchmark::RunSpecifiedBenchmarks();
  }
  benchmark::Shutdown();
  return 0;
}
