#include "targets.hpp"

#include <cstdio>
#include <cstdlib>

#include "strapbench/kernels/catalogue.hpp"

namespace strapbench::bench {
namespace {

constexpr const char* kScalar = "scalar/seed/N:4096";
constexpr const char* kEigen = "eigen/seed/N:4096";
constexpr const char* kBatch1 = "batch/seed/vehicle/N:4096/threads:1";
constexpr const char* kBatch2 = "batch/seed/vehicle/N:4096/threads:2";
constexpr const char* kMcEngine = "montecarlo/seed/engine/N:10000/threads:1";
constexpr const char* kMcTactical = "montecarlo/seed/tactical/N:10000/threads:1";

/// The large-N check times the kernels of up to five samples per update. The functional-iteration kernels
/// (8-16 samples) are left out: at N = 10^6 their block of 16 epochs' increments is 7-14 GB, and with
/// 36-104 kflop per update (75-111 flop per byte the engine moves, far above a core's FMA peak over its
/// triad bandwidth, both measured by bench/limits.hpp) they are compute-bound at any N.
constexpr int kLargeNMaxSamples = 5;

std::string batch_name(const std::string& kernel, const char* n) {
  return "batch/" + kernel + "/vehicle/N:" + n + "/threads:1";
}

/// The OpenMP wait policy the two-thread figure was taken under: it sets what a fork costs (a passive
/// worker wakes late after the fork, a visible share of the work per thread; bench/README.md, "Threads").
std::string wait_policy() {
  std::string out;
  for (const char* var : {"OMP_WAIT_POLICY", "GOMP_SPINCOUNT"})
    if (const char* v = std::getenv(var))
      out += (out.empty() ? "" : " ") + std::string(var) + "=" + v;
  return out.empty() ? "the libgomp default wait policy" : out;
}

std::string strip_suffix(std::string name) {
  const std::string suffix = "/real_time";
  if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
    name.resize(name.size() - suffix.size());
  return name;
}

}  // namespace

std::string targets_filter() {
  std::string f = std::string("^(") + kScalar + "|" + kEigen + "|" + kBatch2 + "|" + kMcEngine + "|" +
                  kMcTactical + "|batch/(";
  bool first = true;
  for_each_kernel([&]<class K>() {
    if (K::kSamples > kLargeNMaxSamples)
      return;
    f += (first ? "" : "|") + std::string(K::kInfo.name);
    first = false;
  });
  return f + ")/vehicle/N:(4096|1000000)/threads:1)(/real_time)?$";
}

void TargetReporter::ReportRuns(const std::vector<Run>& runs) {
  for (const Run& r : runs) {
    const auto it = r.counters.find("vsteps/s");
    if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median" && it != r.counters.end())
      medians_[strip_suffix(r.run_name.str())] = it->second.value;
  }
  ConsoleReporter::ReportRuns(runs);
}

int print_targets(const std::map<std::string, double>& m, const std::string& cpu) {
  const auto get = [&](const std::string& name) {
    const auto it = m.find(name);
    return it == m.end() ? 0.0 : it->second;
  };
  struct Target {
    std::string what;
    double measured, required;
    const char* unit;
  };
  const double scalar = get(kScalar), eigen = get(kEigen), b1 = get(kBatch1), b2 = get(kBatch2),
               mc_engine = get(kMcEngine), mc = get(kMcTactical);
  std::vector<Target> targets = {
      {"batched rate, 1 thread, N = 4096 [M vehicle-steps/s]", b1 * 1e-6, 100.0, ""},
      {"batched vs its own scalar (seed, N = 4096, 1 thread)", scalar > 0 ? b1 / scalar : 0.0, 7.0, "x"},
      {"batched vs the plain Eigen per-vehicle seed", eigen > 0 ? b1 / eigen : 0.0, 25.0, "x"},
      {"2 threads vs 1 thread (N = 4096, vehicle-major)", b1 > 0 ? b2 / b1 : 0.0, 1.9, "x"},
  };
  // Every catalogue kernel at N = 10^6 against itself at N = 4096 (vehicle-major, one thread).
  int large_met = 0, large_all = 0;
  std::string worst;
  double worst_ratio = 1e300;
  std::string untimed;
  for_each_kernel([&]<class K>() {
    const std::string kn(K::kInfo.name);
    if (K::kSamples > kLargeNMaxSamples) {
      untimed += (untimed.empty() ? "" : ", ") + kn;
      return;
    }
    const double small = get(batch_name(kn, "4096")), big = get(batch_name(kn, "1000000"));
    const double ratio = small > 0 ? big / small : 0.0;
    targets.push_back({"N = 10^6 vs N = 4096: " + kn, ratio, 0.9, ""});
    ++large_all;
    large_met += ratio >= 0.9;
    if (ratio < worst_ratio) {
      worst_ratio = ratio;
      worst = kn;
    }
  });
  targets.push_back({"Monte Carlo, tactical errors on the fly, vs the engine (N = 10^4)",
                     mc_engine > 0 ? mc / mc_engine : 0.0, 0.70, ""});
  int missed = 0;
  std::printf("\n%-64s %10s %10s  %s\n", "target (medians of this run)", "measured", "required", "met");
  for (const Target& t : targets) {
    const bool met = t.measured >= t.required;
    missed += !met;
    std::printf("%-64s %9.2f%s %9.2f%s  %s\n", t.what.c_str(), t.measured, t.unit, t.required, t.unit,
                met ? "yes" : "NO");
  }
  std::printf("not timed at N = 10^6 (compute-bound, blocks of 7-14 GB: targets.cpp): %s\n", untimed.c_str());
  std::printf(
      "summary: %d of %zu targets met on %s; seed batched %.1f M vehicle-steps/s, %.2fx scalar, "
      "%.1fx Eigen, 2 threads %.2fx (%s); N = 10^6 >= 0.9 for %d of %d kernels (lowest %s %.2f)\n",
      int(targets.size()) - missed, targets.size(), cpu.c_str(), b1 * 1e-6, scalar > 0 ? b1 / scalar : 0.0,
      eigen > 0 ? b1 / eigen : 0.0, b1 > 0 ? b2 / b1 : 0.0, wait_policy().c_str(), large_met, large_all,
      worst.c_str(), worst_ratio);
  return missed;
}

}  // namespace strapbench::bench
