// The matrix's batch path: every catalogue kernel over several references at once, one per lane of the batch
// engine (nav_metrics_lanes), gives each reference's scalar nav_metrics bit for bit — with different motion
// parameters and run lengths in one pack, and more references than lanes of one pack.
#include <gtest/gtest.h>

#include <vector>

#include "metrics_support.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/reference_set.hpp"

namespace strapbench::validate {
namespace {

using testing::expect_same_metrics;

TEST(Lanes, EveryKernelOnLanesGivesTheScalarMetricsBitForBit) {
  ReferenceSet refs;
  // Nine coning parameter sets at one rate (more than the 8 lanes of an AVX-512 pack), 1 or 2 s long.
  const char* params[] = {"alpha=1deg,omega=2Hz",     "alpha=0.02rad,omega=2Hz", "alpha=3e-3rad,omega=10Hz",
                          "alpha=3e-4rad,omega=20Hz", "alpha=5deg,omega=1Hz",    "alpha=2deg,omega=3Hz",
                          "alpha=0.1rad,omega=1Hz",   "alpha=1e-3rad,omega=5Hz", "alpha=10deg,omega=0.5Hz"};
  std::vector<const Reference*> lanes;
  for (int i = 0; i < 9; ++i)
    lanes.push_back(&refs.get("coning", params[i], 200.0, i % 2 ? 2.0 : 1.0));
  for (const KernelEntry& e : kernel_table()) {
    const std::vector<NavMetrics> batched = e.nav_lanes(lanes, 10);
    ASSERT_EQ(batched.size(), lanes.size());
    for (std::size_t i = 0; i < lanes.size(); ++i) {
      const NavMetrics scalar = e.nav(*lanes[i], 10);
      expect_same_metrics(scalar, batched[i], std::string(e.info->name) + " on " + params[i]);
    }
  }
}

}  // namespace
}  // namespace strapbench::validate
