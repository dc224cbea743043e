// A good plugin for validate_plugin_test: the seed as a lane-generic kernel and as a scalar-only one (on
// NavState<double>, no State of its own), under names of their own. Built with -ffp-contract=fast or
// -ffast-math as well, which the loader must refuse.
#include <span>

#include "strapbench/kernels/seed.hpp"
#include "strapbench/plugin/export.hpp"

namespace {

using namespace strapbench;

constexpr KernelInfo info(const char* name) {
  return {.name = name,
          .description = "the seed, for the loader's test",
          .source = "validate/tests/plugins/good.cpp",
          .coning_order = 4,
          .sculling_order = 4,
          .samples = 1,
          .max_phi = validity::kRotationHalf};
}

struct TestLaneSeed : SeedKernel {
  static constexpr KernelInfo kInfo = info("test-lane-seed");
};

struct TestScalarSeed {
  static constexpr int kSamples = 1;
  static constexpr KernelInfo kInfo = info("test-scalar-seed");
  static void step(NavState<double>& s, std::span<const Increment<double>> in) {
    SeedKernel::step<double>(s, std::span<const Increment<double>, 1>(in.data(), 1));
  }
};

}  // namespace

STRAPBENCH_EXPORT_KERNELS(TestLaneSeed, TestScalarSeed)
