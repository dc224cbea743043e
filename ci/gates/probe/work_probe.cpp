// strapbench_work_probe: a fixed workload of one catalogue kernel, scalar or batched, for the work gate to
// count under Valgrind (ci/gates/src/work.cpp), and the kernel's operation census. Small on purpose: the
// gate starts it four times per kernel, and Valgrind's start-up grows with what is linked.
//   --info                                  lanes and -march of this build
//   --list                                  "name samples" per kernel
//   --census NAME                           "flops transcendentals" per navigation update
//   --run NAME --mode scalar|batched --repeat R
//                                           R passes of 16 epochs over 64 vehicles (1 thread)
// Built with STRAPBENCH_PROBE_SELFTEST = 1 or 2 it has instead the test-only kernel `selftest-seed` alone (2:
// with about 10% more work), the work gate's self-test (ci/gates/tests).
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "strapbench/batch/increment_block.hpp"
#include "strapbench/batch/vehicle_batch.hpp"
#include "strapbench/census/counting.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "workload.hpp"

#ifndef STRAPBENCH_PROBE_ARCH
#define STRAPBENCH_PROBE_ARCH "default"
#endif

namespace strapbench::probe {
namespace {

#if defined(STRAPBENCH_PROBE_SELFTEST) && STRAPBENCH_PROBE_SELFTEST > 0
/// The seed, and with STRAPBENCH_PROBE_SELFTEST == 2 one more normalization of q_bn and the DCM rebuilt from
/// it and averaged with the seed's: 706 flops against the seed's 644, 9.6% more (work_selftest.py).
struct SelftestSeed {
  static constexpr int kSamples = 1;
  static constexpr KernelInfo kInfo{.name = "selftest-seed",
                                    .description = "the seed (test-only)",
                                    .source = "ci/gates/tests",
                                    .coning_order = 4,
                                    .sculling_order = 4,
                                    .samples = kSamples,
                                    .max_phi = SeedKernel::kInfo.max_phi};
  template <class T>
  static void step(NavState<T>& s, std::span<const Increment<T>, kSamples> in) {
    SeedKernel::step(s, in);
#if STRAPBENCH_PROBE_SELFTEST == 2
    // Every result stays live (the seed's own C_bn too), so the compiler cannot drop any of it.
    s.q_bn = normalized(s.q_bn);
    s.C_bn = T(0.5) * (s.C_bn + dcm_from_quat(s.q_bn));
#endif
  }
};
#endif

/// The catalogue; the self-test's probes hold `selftest-seed` alone (the self-test gates nothing else, and a
/// probe of one kernel compiles in a fraction of the time).
template <class F>
void each_kernel(F&& f) {
#if defined(STRAPBENCH_PROBE_SELFTEST) && STRAPBENCH_PROBE_SELFTEST > 0
  f.template operator()<SelftestSeed>();
#else
  for_each_kernel(f);
#endif
}

template <class F>
bool with(std::string_view name, F&& f) {
  bool found = false;
  each_kernel([&]<class K>() {
    if (!found && K::kInfo.name == name) {
      found = true;
      f.template operator()<K>();
    }
  });
  return found;
}

constexpr std::size_t kVehicles = 64, kEpochs = 16;

using bench::vehicle_increment;  // the bench's workload
using bench::vehicle_initial;

template <class K>
double run_scalar(int repeat) {
  constexpr int S = K::kSamples;
  std::vector<NavState<double>> s(kVehicles);
  std::vector<Increment<double>> in(kVehicles * kEpochs * S);
  for (std::size_t v = 0; v < kVehicles; ++v) {
    s[v] = vehicle_initial(v);
    for (std::size_t k = 0; k < kEpochs * S; ++k)
      in[v * kEpochs * S + k] = vehicle_increment(v, k);
  }
  for (int r = 0; r < repeat; ++r)
    for (std::size_t v = 0; v < kVehicles; ++v)
      bench::scalar_vehicle<K, kEpochs>(s[v], &in[v * kEpochs * S]);
  double sum = 0;
  for (const auto& x : s)
    sum += x.h;
  return sum;
}

template <class K>
double run_batched(int repeat) {
  std::vector<NavState<double>> init(kVehicles);
  for (std::size_t v = 0; v < kVehicles; ++v)
    init[v] = vehicle_initial(v);
  batch::VehicleBatch<K> b(init, {.threads = 1});
  batch::IncrementBlock in(kVehicles, kEpochs, K::kSamples);
  for (std::size_t v = 0; v < kVehicles; ++v)
    for (std::size_t k = 0; k < in.samples(); ++k)
      in.set(v, k, vehicle_increment(v, k));
  for (int r = 0; r < repeat; ++r)
    b.run(in, batch::Order::vehicle_major);
  double sum = 0;
  for (std::size_t v = 0; v < kVehicles; ++v)
    sum += b.state(v).h;
  return sum;
}

int usage() {
  std::fprintf(stderr,
               "usage: strapbench_work_probe --info | --list | --census NAME | --run NAME --mode "
               "scalar|batched --repeat R\n");
  return 2;
}

}  // namespace
}  // namespace strapbench::probe

int main(int argc, char** argv) {
  using namespace strapbench;
  using namespace strapbench::probe;
  if (argc == 2 && std::strcmp(argv[1], "--info") == 0) {
    std::printf("lanes %zu\narch %s\nvehicles %zu\nepochs %zu\n", kLanes<Batch>, STRAPBENCH_PROBE_ARCH,
                kVehicles, kEpochs);
    return 0;
  }
  if (argc == 2 && std::strcmp(argv[1], "--list") == 0) {
    each_kernel([]<class K>() { std::printf("%s %d\n", std::string(K::kInfo.name).c_str(), K::kSamples); });
    return 0;
  }
  if (argc == 3 && std::strcmp(argv[1], "--census") == 0) {
    const bool found = with(argv[2], []<class K>() {
      // Any valid state and increments give the same count: the kernels are branch-free.
      std::array<Increment<double>, K::kSamples> in;
      for (int k = 0; k < K::kSamples; ++k)
        in[std::size_t(k)] = vehicle_increment(0, std::size_t(k));
      const bench::CountedStep c = bench::count_step<K>(vehicle_initial(5), in);
      std::printf("%lld %lld\n", static_cast<long long>(c.ops.flops()),
                  static_cast<long long>(c.ops.transcendentals()));
    });
    if (!found)
      std::fprintf(stderr, "strapbench_work_probe: --census: no kernel named '%s'\n", argv[2]);
    return found ? 0 : 2;
  }
  if (argc == 7 && std::strcmp(argv[1], "--run") == 0 && std::strcmp(argv[3], "--mode") == 0 &&
      std::strcmp(argv[5], "--repeat") == 0) {
    const std::string_view mode = argv[4];
    char* end = nullptr;
    const long repeat = std::strtol(argv[6], &end, 10);
    if (*end != '\0' || repeat < 0 || repeat > 100000 || (mode != "scalar" && mode != "batched")) {
      std::fprintf(stderr, "strapbench_work_probe: --mode must be scalar or batched, --repeat 0..100000\n");
      return 2;
    }
    double sum = 0;
    const bool found = with(argv[2], [&]<class K>() {
      sum = mode == "scalar" ? run_scalar<K>(int(repeat)) : run_batched<K>(int(repeat));
    });
    if (!found) {
      std::fprintf(stderr, "strapbench_work_probe: --run: no kernel named '%s'\n", argv[2]);
      return 2;
    }
    std::printf("%.17g\n", sum);  // uses the result, so no pass is optimized away
    return 0;
  }
  return usage();
}
