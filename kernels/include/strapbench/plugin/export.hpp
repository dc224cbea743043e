// Builds a plugin's table (plugin/abi.h) from kernel types and exports it. In one source file of the plugin:
//
//   #include <strapbench/plugin/export.hpp>
//   STRAPBENCH_EXPORT_KERNELS(MyLaneKernel, MyEigenKernel)
//
// (strapbench_add_kernel_plugin writes that file from its KERNELS argument). Two kinds of kernel type:
//   lane-generic  a catalogue-style struct: kInfo, kSamples and `template <class T> static void
//                 step(NavState<T>&, std::span<const Increment<T>, kSamples>)`. The plugin instantiates the
//                 scalar driver, the batch engine and the census for it here, in the plugin, so strapbench
//                 calls it once per run, never per lane: the same bits, census and speed as in the catalogue.
//   scalar-only   kInfo, kSamples and `static void step(State&, std::span<const Increment<double>>)` on a
//                 state of its own: `using State = …;` with `static State load(const NavState<double>&)`
//                 (once per run) and `static void store(const State&, NavState<double>&)` (the solution
//                 part: q_bn, v_n, lat, lon, h; per reported epoch only), or NavState<double> itself.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "strapbench/batch/time_batch.hpp"
#include "strapbench/batch/vehicle_batch.hpp"
#include "strapbench/census/counting.hpp"
#include "strapbench/kernels/kernel_info.hpp"
#include "strapbench/plugin/abi.h"
#include "strapbench/run/mechanize.hpp"

namespace strapbench::plugin {

static_assert(sizeof(NavState<double>) == STRAPBENCH_STATE_DOUBLES * sizeof(double),
              "NavState<double> is the ABI's state: 36 doubles, no padding");
static_assert(sizeof(Increment<double>) == STRAPBENCH_INCREMENT_DOUBLES * sizeof(double),
              "Increment<double> is the ABI's sample: 7 doubles, no padding");

template <class K>
concept LaneGeneric = requires(NavState<Batch>& s, std::span<const Increment<Batch>, K::kSamples> in) {
  K::template step<Batch>(s, in);
};

/// A scalar-only kernel's state and its conversions (see the top of this file).
template <class K>
struct StateOf {
  using type = NavState<double>;
  static type load(const NavState<double>& s) { return s; }
  static void store(const type& f, NavState<double>& s) { s = f; }
};
template <class K>
requires requires {
  typename K::State;
}
struct StateOf<K> {
  using type = typename K::State;
  static type load(const NavState<double>& s) { return K::load(s); }
  static void store(const type& f, NavState<double>& s) { K::store(f, s); }
};

template <class K>
concept ScalarOnly =
    !LaneGeneric<K> && requires(typename StateOf<K>::type & s, std::span<const Increment<double>> in) {
  K::step(s, in);
};

namespace detail {

template <class K>
std::size_t run_lane_generic(void* state, const void* samples, std::size_t n, strapbench_epoch_fn on_epoch,
                             void* ctx) {
  auto& s = *static_cast<NavState<double>*>(state);
  const std::span<const Increment<double>> in(static_cast<const Increment<double>*>(samples), n);
  if (on_epoch == nullptr)
    return mechanize<K>(s, in, [](std::size_t, const NavState<double>&) {});
  return mechanize<K>(s, in, [&](std::size_t last, const NavState<double>& st) { on_epoch(ctx, last, &st); });
}

template <class K>
std::size_t run_scalar_only(void* state, const void* samples, std::size_t n, strapbench_epoch_fn on_epoch,
                            void* ctx) {
  using S = StateOf<K>;
  constexpr std::size_t N = K::kSamples;
  auto& s = *static_cast<NavState<double>*>(state);
  const auto* in = static_cast<const Increment<double>*>(samples);
  typename S::type own = S::load(s);  // once per run
  std::size_t i = 0;
  for (; i + N <= n; i += N) {
    K::step(own, std::span<const Increment<double>>(in + i, N));
    if (on_epoch != nullptr) {
      S::store(own, s);
      on_epoch(ctx, i + N - 1, &s);
    }
  }
  S::store(own, s);
  return i;
}

template <class K>
void run_lanes(void* states, std::size_t lanes, const void* samples, std::size_t epochs,
               strapbench_lanes_epoch_fn on_epoch, void* ctx) {
  constexpr std::size_t N = K::kSamples;
  auto* st = static_cast<NavState<double>*>(states);
  const auto* in = static_cast<const Increment<double>*>(samples);
  batch::IncrementBlock block(lanes, epochs, int(N));
  for (std::size_t i = 0; i < lanes; ++i)
    for (std::size_t k = 0; k < epochs * N; ++k)
      block.set(i, k, in[i * epochs * N + k]);
  batch::VehicleBatch<K> b(std::span<const NavState<double>>(st, lanes), {.threads = 1});
  for (std::size_t e = 0; e < epochs; ++e) {
    b.step(block, e);
    for (std::size_t i = 0; i < lanes; ++i)
      st[i] = b.state(i);
    if (on_epoch != nullptr)
      on_epoch(ctx, e, st);
  }
}

template <class K>
double time_batch(const void* initial, const void* samples, std::size_t n, std::size_t vehicles,
                  std::int32_t threads, std::int32_t repeats) {
  return batch::best_batch_ns<K>(std::span(static_cast<const Increment<double>*>(samples), n),
                                 *static_cast<const NavState<double>*>(initial), vehicles, threads, repeats);
}

template <class K>
strapbench_kernel_entry_v1 entry() {
  static_assert(LaneGeneric<K> || ScalarOnly<K>,
                "a plugin kernel has a lane-generic `template <class T> step(NavState<T>&, span)` or a "
                "scalar `step(State&, span<const Increment<double>>)` (plugin/export.hpp)");
  const KernelInfo& i = K::kInfo;
  strapbench_kernel_entry_v1 e{};
  e.name = i.name.data();  // the kernels' names and texts are string literals: NUL-terminated
  e.description = i.description.data();
  e.source = i.source.data();
  e.coning_order = i.coning_order;
  e.sculling_order = i.sculling_order;
  e.samples = K::kSamples;
  e.max_phi = i.max_phi;
  e.pole_distance_m = i.pole_distance_m;
  e.census_flops = e.census_transcendentals = -1;
  if constexpr (LaneGeneric<K>) {
    e.kind = STRAPBENCH_LANE_GENERIC;
    const bench::OpCounts ops = bench::census_of<K>();
    e.census_flops = ops.flops();
    e.census_transcendentals = ops.transcendentals();
    e.run = &run_lane_generic<K>;
    e.run_lanes = &run_lanes<K>;
    e.time_batch = &time_batch<K>;
  } else {
    e.kind = STRAPBENCH_SCALAR_ONLY;
    e.run = &run_scalar_only<K>;
  }
  if constexpr (requires { K::kRotationExact; })
    e.rotation_exact = K::kRotationExact ? 1 : 0;
  return e;
}

/// a * b + c under this translation unit's floating-point flags: the loader's contraction check.
inline double fp_probe(double a, double b, double c) {
  return a * b + c;
}

template <class... K>
const strapbench_plugin_table_v1* table() {
  static const std::vector<strapbench_kernel_entry_v1> kernels{entry<K>()...};
  static const strapbench_plugin_table_v1 t{
      .abi_version = STRAPBENCH_PLUGIN_ABI_VERSION,
      .state_doubles = STRAPBENCH_STATE_DOUBLES,
      .increment_doubles = STRAPBENCH_INCREMENT_DOUBLES,
      .lane_width = std::uint32_t(Batch::size),
#ifdef __FAST_MATH__
      .fp_rule = 0,
#else
      .fp_rule = STRAPBENCH_FP_RULE,
#endif
      .fp_probe = &fp_probe,
      .kernel_count = std::uint32_t(kernels.size()),
      .kernels = kernels.data(),
  };
  return &t;
}

}  // namespace detail

}  // namespace strapbench::plugin

/// Exports the plugin's table of the given kernel types (at namespace scope, in one source file).
#define STRAPBENCH_EXPORT_KERNELS(...)                                                \
  extern "C" __attribute__((visibility("default"))) const strapbench_plugin_table_v1* \
  strapbench_plugin_v1() {                                                            \
    return ::strapbench::plugin::detail::table<__VA_ARGS__>();                        \
  }
