// The plugin loader (plugin.hpp): dlopen, the checks of plugin/abi.h, and a KernelEntry per kernel whose
// runs go through the plugin's functions, one call per run.
#include "strapbench/validate/plugin.hpp"

#include <dlfcn.h>
#include <xmmintrin.h>

#include <cmath>
#include <cstring>
#include <deque>

#include "strapbench/batch/soa.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/lane/lane.hpp"
#include "strapbench/plugin/abi.h"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/scalar_timing.hpp"

namespace strapbench::validate {

namespace {

using Entry = strapbench_kernel_entry_v1;

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw io::InputError("--plugin " + path + ": " + what);
}

/// Flush-to-zero and denormals-are-zero in MXCSR: a library built with -ffast-math sets them for the whole
/// process when it is loaded (GCC links crtfastmath.o into it).
constexpr unsigned kFtzDaz = 0x8040;

const strapbench_plugin_table_v1& open_table(const std::string& path) {
  const unsigned csr = _mm_getcsr();
  void* lib = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (lib == nullptr) {
    const char* why = dlerror();
    fail(path, std::string("not a loadable shared library (") + (why ? why : "dlopen failed") + ")");
  }
  if ((_mm_getcsr() & kFtzDaz) != (csr & kFtzDaz)) {
    _mm_setcsr(csr);
    fail(path,
         "loading it switched on flush-to-zero: built with -ffast-math, which breaks the floating-point "
         "rule for the whole process (kernels/README.md)");
  }
  auto* get = reinterpret_cast<strapbench_plugin_v1_fn>(dlsym(lib, STRAPBENCH_PLUGIN_SYMBOL));
  if (get == nullptr)
    fail(path, "no symbol " STRAPBENCH_PLUGIN_SYMBOL
               ": not a strapbench plugin (build it with "
               "strapbench_add_kernel_plugin, or export STRAPBENCH_EXPORT_KERNELS)");
  const strapbench_plugin_table_v1* t = get();
  if (t == nullptr)
    fail(path, STRAPBENCH_PLUGIN_SYMBOL "() returned no table");
  return *t;
}

void check_table(const std::string& path, const strapbench_plugin_table_v1& t) {
  if (t.abi_version != STRAPBENCH_PLUGIN_ABI_VERSION)
    fail(path, "plugin ABI version " + std::to_string(t.abi_version) + ", this strapbench reads version " +
                   std::to_string(STRAPBENCH_PLUGIN_ABI_VERSION) + ": rebuild it against this strapbench");
  if (t.state_doubles != STRAPBENCH_STATE_DOUBLES || t.increment_doubles != STRAPBENCH_INCREMENT_DOUBLES)
    fail(path, "built with a state of " + std::to_string(t.state_doubles) + " and a sample of " +
                   std::to_string(t.increment_doubles) + " doubles, this strapbench has " +
                   std::to_string(STRAPBENCH_STATE_DOUBLES) + " and " +
                   std::to_string(STRAPBENCH_INCREMENT_DOUBLES) + ": rebuild it against this strapbench");
  if (t.lane_width != Batch::size)
    fail(path, "built for " + std::to_string(t.lane_width) + " doubles per SIMD batch, this strapbench for " +
                   std::to_string(Batch::size) +
                   ": build it with the same -march (strapbench_add_kernel_plugin "
                   "takes the installed package's)");
  if (t.fp_rule != STRAPBENCH_FP_RULE)
    fail(path, "built with -ffast-math: the floating-point rule (kernels/README.md) forbids it");
  // (1 + 2⁻²⁷)(1 − 2⁻²⁷) − 1 = −2⁻⁵⁴ exactly, which a fused multiply-add keeps; rounded product first, 0.
  const double a = 1.0 + std::ldexp(1.0, -27), b = 1.0 - std::ldexp(1.0, -27);
  if (t.fp_probe == nullptr || t.fp_probe(a, b, -1.0) != 0.0)
    fail(path,
         "built with floating-point contraction on: the floating-point rule needs -ffp-contract=off "
         "(strapbench::kernels sets it; GNU mode's default is fast)");
  if (t.kernel_count > 0 && t.kernels == nullptr)
    fail(path, "its table lists " + std::to_string(t.kernel_count) + " kernels but no entries");
}

void check_entry(const std::string& path, const Entry& e, unsigned index) {
  const std::string at = "kernel " + std::to_string(index);
  if (e.name == nullptr || e.name[0] == '\0')
    fail(path, at + " has no name");
  const std::string who = "kernel '" + std::string(e.name) + "'";
  if (e.samples < 1 || e.samples > 1024)
    fail(path, who + ": samples per update " + std::to_string(e.samples) + ", must be 1 to 1024");
  if (e.kind != STRAPBENCH_LANE_GENERIC && e.kind != STRAPBENCH_SCALAR_ONLY)
    fail(path, who + ": kind " + std::to_string(e.kind) + " is neither lane-generic (1) nor scalar-only (2)");
  if (e.run == nullptr)
    fail(path, who + ": no run function");
  if (e.kind == STRAPBENCH_LANE_GENERIC && (e.run_lanes == nullptr || e.time_batch == nullptr))
    fail(path, who + ": lane-generic without run_lanes and time_batch");
  if (!(e.max_phi > 0) || !(e.pole_distance_m >= 0))
    fail(path, who + ": max_phi must be > 0 and pole_distance_m >= 0");
}

/// The state of one scalar run through the ABI: the callback's context.
struct ScalarRun {
  const EpochFn* on_epoch;
  std::size_t expected_next;  ///< the last sample the next update must end on
  std::size_t step;
  bool out_of_order = false;
};

void scalar_epoch(void* ctx, std::size_t last, const void* state) {
  auto& r = *static_cast<ScalarRun*>(ctx);
  if (last != r.expected_next || r.out_of_order) {
    r.out_of_order = true;  // reported when the run returns: no exception through the plugin's frames
    return;
  }
  r.expected_next += r.step;
  (*r.on_epoch)(last, *static_cast<const NavState<double>*>(state));
}

/// One run of `e` over `samples` from s, through the ABI; its updates must come in order, each N on.
std::size_t run_through(const Entry& e, const std::string& path, std::span<const Increment<double>> samples,
                        NavState<double>& s, const EpochFn& on_epoch) {
  const std::size_t n = samples.size(), N = std::size_t(e.samples);
  ScalarRun r{&on_epoch, N - 1, N};
  const std::size_t used = e.run(&s, samples.data(), n, &scalar_epoch, &r);
  if (r.out_of_order || used > n || used % N != 0 || (used > 0 && r.expected_next != used + N - 1))
    fail(path, "kernel '" + std::string(e.name) + "' reported its updates out of order or past the " +
                   std::to_string(n) + " samples it was given");
  return used;
}

void lanes_epoch(void* ctx, std::size_t epoch, const void* states) {
  auto& score = *static_cast<LanesScore*>(ctx);
  const auto* st = static_cast<const NavState<double>*>(states);
  for (std::size_t i = 0; i < score.lanes(); ++i)
    score.add(epoch, i, st[i]);
}

/// nav_metrics_lanes (nav_lanes.hpp) through the plugin's own batch engine: lane i's samples at
/// i × epochs × N, resting increments past its reference's end, as an IncrementBlock starts.
std::vector<NavMetrics> lanes_through(const Entry& e, std::span<const Reference* const> refs,
                                      int series_points) {
  const std::size_t N = std::size_t(e.samples);
  LanesScore score(refs, N, series_points);
  const std::size_t n = score.lanes(), epochs = score.epochs();
  std::vector<NavState<double>> states(n);
  std::vector<Increment<double>> samples(n * epochs * N, batch::resting_increment());
  for (std::size_t i = 0; i < n; ++i) {
    states[i] = refs[i]->initial;
    std::copy_n(refs[i]->samples.begin(), score.updates(i) * N,
                samples.begin() + std::ptrdiff_t(i * epochs * N));
  }
  e.run_lanes(states.data(), n, samples.data(), epochs, &lanes_epoch, &score);
  return score.finish();
}

KernelEntry entry_of(const Entry& e, const std::string& path, std::deque<KernelInfo>& infos) {
  infos.push_back({.name = e.name,
                   .description = e.description ? e.description : "",
                   .source = e.source ? e.source : "",
                   .coning_order = e.coning_order,
                   .sculling_order = e.sculling_order,
                   .samples = e.samples,
                   .max_phi = e.max_phi,
                   .pole_distance_m = e.pole_distance_m});
  const bool lanes = e.kind == STRAPBENCH_LANE_GENERIC;
  KernelEntry k{
      .info = &infos.back(),
      .kind = lanes ? KernelKind::plugin : KernelKind::plugin_scalar,
      .origin = path,
      .rotation_exact = e.rotation_exact != 0,
      .nav =
          [&e, path](const Reference& ref, int series_points) {
            return nav_metrics_of_run(ref, long(ref.samples.size()) / e.samples, series_points,
                                      [&](NavState<double>& s, auto&& on_epoch) {
                                        return run_through(e, path, ref.samples, s, EpochFn(on_epoch));
                                      });
          },
      .nav_lanes = {},
      .algorithm = {},  // needs the kernel's parts (kernel_table.hpp)
      .census = {e.census_flops, e.census_transcendentals},
      .has_census = e.census_flops >= 0,
      .time_scalar_ns =
          [&e](const Reference& ref, int repeats) {
            return best_scalar_ns(ref, repeats, e.samples, [&](NavState<double>& s) {
              return e.run(&s, ref.samples.data(), ref.samples.size(), nullptr, nullptr);
            });
          },
      .time_batch_ns = {},
      .run = [&e, path](NavState<double>& s, std::span<const Increment<double>> samples,
                        const EpochFn& on_epoch) { return run_through(e, path, samples, s, on_epoch); }};
  if (lanes) {
    k.nav_lanes = [&e](std::span<const Reference* const> refs, int series_points) {
      return lanes_through(e, refs, series_points);
    };
    k.time_batch_ns = [&e](const Reference& ref, int repeats) {
      return e.time_batch(&ref.initial, ref.samples.data(), ref.samples.size(),
                          kBatchTimingPacks * batch::kPack, 1, repeats);
    };
  }
  return k;
}

std::vector<const Entry*>& entries() {
  static std::vector<const Entry*> e;
  return e;
}

}  // namespace

const std::vector<const strapbench_kernel_entry_v1*>& plugin_entries() {
  return entries();
}

void load_plugin(const std::string& path) {
  static std::deque<KernelInfo> infos;  // the loaded kernels' metadata, at stable addresses
  const strapbench_plugin_table_v1& t = open_table(path);
  check_table(path, t);
  if (t.kernel_count == 0)
    fail(path, "its table lists no kernel");
  for (unsigned i = 0; i < t.kernel_count; ++i)
    check_entry(path, t.kernels[i], i);
  for (unsigned i = 0; i < t.kernel_count; ++i) {
    add_kernel(entry_of(t.kernels[i], path, infos));
    entries().push_back(&t.kernels[i]);
  }
}

void load_plugins(const std::vector<std::string>& paths) {
  for (const std::string& p : paths)
    load_plugin(p);
}

}  // namespace strapbench::validate
