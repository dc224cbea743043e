// The kernels as the matrix runner, the report and the gates see them: the compiled catalogue, then the
// kernels loaded at run time (plugins: validate/plugin.hpp). Per kernel its metadata and the runs made for
// it (end-to-end errors, per-update algorithm errors, operation census, short timings), so that every
// consumer loops over plain data and treats a loaded kernel as a catalogue one. The catalogue's runs are
// instantiated in a few translation units (kernel_table_*.cpp) to keep each compile small.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "strapbench/kernels/kernel_info.hpp"
#include "strapbench/validate/algorithm_errors.hpp"
#include "strapbench/validate/nav_metrics.hpp"

namespace strapbench::validate {

struct KernelCensus {
  std::int64_t flops = 0;  ///< per navigation update (census/counting.hpp: + − × ÷ √ one each, fma two)
  std::int64_t transcendentals = 0;  ///< libm calls per update (the kernels' own sin_cos counts in flops)
};

/// Where a kernel comes from.
enum class KernelKind {
  catalogue,  ///< compiled into strapbench
  plugin,     ///< a lane-generic kernel of a shared library (--plugin): batch engine and census as built in
  plugin_scalar,  ///< a scalar-only kernel of a shared library: no batch engine, no census
  program,        ///< an external program (--program): run once per reference, timed by its CPU time
  python,         ///< a Python function of the module's report and gate_accuracy: once per reference
};
/// "catalogue", "plugin", "plugin-scalar", "program", "python": in listings, report.md and results.json.
const char* kind_name(KernelKind k);

/// Called after each navigation update with the index of its last sample and the state after it.
using EpochFn = std::function<void(std::size_t last_sample, const NavState<double>&)>;

struct KernelEntry {
  const KernelInfo* info;
  KernelKind kind = KernelKind::catalogue;
  std::string origin;   ///< the plugin's file or the program's command; empty for the catalogue
  bool rotation_exact;  ///< the velocity algorithm's rotation term is exact for constant ω, f (Savage 1998)
  std::function<NavMetrics(const Reference&, int series_points)> nav;
  /// The same over several references, one per lane of the batch engine (nav_lanes.hpp); empty for a
  /// kernel without one (scalar-only plugins).
  std::function<std::vector<NavMetrics>(std::span<const Reference* const>, int series_points)> nav_lanes;
  /// Per-update algorithm errors (algorithm_errors.hpp): they need the kernel's coning and sculling parts
  /// apart, which only the catalogue's composed kernels expose. Empty for loaded kernels.
  std::function<AlgorithmErrors(Reference&)> algorithm;
  KernelCensus census;
  bool has_census = true;  ///< census counted (false: scalar-only plugins, whose step is not lane-generic)
  /// Scalar time per navigation update [ns], best of `repeats` runs over `ref` (not deterministic).
  std::function<double(const Reference& ref, int repeats)> time_scalar_ns;
  /// Batched time per vehicle-step [ns]: the batch engine, one thread, a few packs of vehicles each fed
  /// `ref`'s stream, best of `repeats` runs (not deterministic). Empty without a batch engine.
  std::function<double(const Reference& ref, int repeats)> time_batch_ns;
  /// Loaded kernels only (the catalogue's run through with_kernel, inlined): steps s through the whole
  /// updates of `samples`, on_epoch after each; returns the samples used. For `mechanize`.
  std::function<std::size_t(NavState<double>& s, std::span<const Increment<double>> samples, const EpochFn&)>
      run;
};

/// Packs of vehicles in KernelEntry::time_batch_ns: few enough for a short reference's stream to stay in
/// cache, as in strapbench_bench's batch/K/vehicle/N:4096/threads:1.
inline constexpr std::size_t kBatchTimingPacks = 4;

/// The catalogue in its order, then the loaded kernels in the order they were added.
const std::vector<KernelEntry>& kernel_table();

/// The kernel named `name` (catalogue or loaded), or nullptr.
const KernelEntry* find_kernel(std::string_view name);

/// The kernel named `name` (catalogue or loaded); io::InputError naming --kernel otherwise.
const KernelEntry& loaded_kernel(std::string_view name);

/// Adds a loaded kernel; throws io::InputError when its name is taken, naming both sources. Not while a
/// run reads the table (the CLI adds before it starts).
void add_kernel(KernelEntry e);

/// Removes the loaded kernel named `name` (nothing for a catalogue name or an unknown one): the Python
/// module's functions, whose kernels live for one call. Not while a run reads the table.
void remove_kernel(std::string_view name);

namespace detail {
using NavFn = NavMetrics (*)(const Reference&, int);
using NavLanesFn = std::vector<NavMetrics> (*)(std::span<const Reference* const>, int);
using AlgFn = AlgorithmErrors (*)(Reference&);
using TimeFn = double (*)(const Reference&, int);
std::vector<NavFn> nav_functions();
std::vector<NavLanesFn> nav_lanes_functions();
std::vector<AlgFn> algorithm_functions();
std::vector<KernelCensus> censuses();
std::vector<TimeFn> timing_functions();
std::vector<TimeFn> batch_timing_functions();
std::vector<bool> rotation_exact_flags();
}  // namespace detail

}  // namespace strapbench::validate
