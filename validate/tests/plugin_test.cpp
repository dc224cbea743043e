// The plugin loader (validate/plugin.hpp) and the ABI route: a plugin's kernels appear in kernel_table()
// beside the catalogue and score the built-in seed's numbers bit for bit, scalar and on the batch engine;
// every broken rule of plugin/abi.h is refused with an error naming the file and the rule.
#include <gtest/gtest.h>

#include <xmmintrin.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "metrics_support.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/plugin.hpp"
#include "strapbench/validate/reference_set.hpp"

namespace strapbench::validate {
namespace {

using testing::expect_same_metrics;

/// The kernel named `name` (kernel_table.hpp; throws, failing the test, when there is none).
const KernelEntry& entry(const std::string& name) {
  return loaded_kernel(name);
}

/// The good plugin, loaded once per process (the table is the process's: the tests share it when run in one).
void load_good() {
  static const bool once = (load_plugin(STRAPBENCH_TEST_PLUGIN_GOOD), true);
  (void)once;
}

/// The message of the InputError that loading `path` throws ("" when it loads).
std::string refusal(const std::string& path) {
  try {
    load_plugin(path);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Plugin, BothKindsJoinTheTableAfterTheCatalogue) {
  load_good();
  const std::size_t catalogue = std::size_t(Catalogue::size);
  ASSERT_EQ(kernel_table().size(), catalogue + 2);
  for (std::size_t k = 0; k < catalogue; ++k)
    EXPECT_EQ(kernel_table()[k].kind, KernelKind::catalogue);
  const KernelEntry& lane = kernel_table()[catalogue];
  const KernelEntry& scalar = kernel_table()[catalogue + 1];
  EXPECT_EQ(lane.info->name, "test-lane-seed");
  EXPECT_EQ(lane.kind, KernelKind::plugin);
  EXPECT_EQ(lane.origin, STRAPBENCH_TEST_PLUGIN_GOOD);
  EXPECT_EQ(scalar.info->name, "test-scalar-seed");
  EXPECT_EQ(scalar.kind, KernelKind::plugin_scalar);
  EXPECT_EQ(lane.info->coning_order, 4);
  EXPECT_EQ(lane.info->samples, 1);
  // What each kind gets: the lane-generic one the census and the batch engine, the scalar one neither.
  const KernelEntry& seed = entry("seed");
  EXPECT_TRUE(lane.has_census);
  EXPECT_EQ(lane.census.flops, seed.census.flops);
  EXPECT_EQ(lane.census.transcendentals, seed.census.transcendentals);
  EXPECT_TRUE(bool(lane.nav_lanes) && bool(lane.time_batch_ns));
  EXPECT_FALSE(scalar.has_census);
  EXPECT_FALSE(bool(scalar.nav_lanes) || bool(scalar.time_batch_ns));
  EXPECT_FALSE(bool(lane.algorithm) || bool(scalar.algorithm));
}

TEST(Plugin, BothKindsScoreTheSeedsNumbersBitForBit) {
  load_good();
  ReferenceSet refs;
  const Reference& coning = refs.get("coning", "alpha=1deg,omega=2Hz", 200.0, 2.0);
  const Reference& flight = refs.get("flight", "", 400.0, 3.0, 90.0);
  const KernelEntry& seed = entry("seed");
  for (const char* name : {"test-lane-seed", "test-scalar-seed"})
    for (const Reference* ref : {&coning, &flight})
      expect_same_metrics(seed.nav(*ref, 20), entry(name).nav(*ref, 20), std::string(name));
  // The plugin's own batch engine: references of different lengths, more than one pack.
  std::vector<const Reference*> lanes;
  for (int i = 0; i < 9; ++i)
    lanes.push_back(
        &refs.get("coning", "alpha=" + std::to_string(1 + i) + "deg,omega=2Hz", 200.0, i % 2 ? 2.0 : 1.0));
  const std::vector<NavMetrics> batched = entry("test-lane-seed").nav_lanes(lanes, 10);
  ASSERT_EQ(batched.size(), lanes.size());
  for (std::size_t i = 0; i < lanes.size(); ++i)
    expect_same_metrics(seed.nav(*lanes[i], 10), batched[i], "lane " + std::to_string(i));
  EXPECT_GT(entry("test-lane-seed").time_batch_ns(flight, 1), 0.0);
  EXPECT_GT(entry("test-scalar-seed").time_scalar_ns(flight, 1), 0.0);
}

TEST(Plugin, ANameTakenTwiceNamesBothSources) {
  load_good();
  const std::string m = refusal(STRAPBENCH_TEST_PLUGIN_GOOD);
  EXPECT_NE(m.find("kernel 'test-lane-seed' of plugin " STRAPBENCH_TEST_PLUGIN_GOOD), std::string::npos) << m;
  EXPECT_NE(m.find("taken by 'test-lane-seed' of plugin " STRAPBENCH_TEST_PLUGIN_GOOD), std::string::npos)
      << m;
}

struct Refusal {
  const char* path;
  const char* says;
};

TEST(Plugin, EachBrokenRuleIsRefusedNamingTheFile) {
  load_good();  // first: the refused copies of it would otherwise pass as new names
  const std::string text = ::testing::TempDir() + "/not-a-plugin.so";
  std::ofstream(text) << "not a shared library\n";
  const std::vector<Refusal> cases = {
      {STRAPBENCH_TEST_PLUGIN_CONTRACT, "contraction on"},
      {STRAPBENCH_TEST_PLUGIN_FAST_MATH, "-ffast-math"},
      {STRAPBENCH_TEST_PLUGIN_NO_TABLE, "no symbol strapbench_plugin_v1"},
      {STRAPBENCH_TEST_PLUGIN_BAD_ABI, "ABI version 99, this strapbench reads version 1"},
      {STRAPBENCH_TEST_PLUGIN_BAD_LANES, "built for 3 doubles per SIMD batch"},
      {STRAPBENCH_TEST_PLUGIN_BAD_STATE, "a state of 35"},
      {STRAPBENCH_TEST_PLUGIN_BAD_NAME, "kernel 0 has no name"},
      {STRAPBENCH_TEST_PLUGIN_BAD_RUN, "kernel 'bad-table': no run function"},
      {STRAPBENCH_TEST_PLUGIN_BAD_COUNT, "lists no kernel"},
      {"/nonexistent/plugin.so", "not a loadable shared library"},
  };
  const std::size_t before = kernel_table().size();
  for (const Refusal& c : cases) {
    const std::string m = refusal(c.path);
    EXPECT_NE(m.find(std::string("--plugin ") + c.path + ": "), std::string::npos) << m;
    EXPECT_NE(m.find(c.says), std::string::npos) << c.path << ": " << m;
  }
  const std::string m = refusal(text);
  EXPECT_NE(m.find("--plugin " + text + ": not a loadable shared library"), std::string::npos) << m;
  EXPECT_EQ(kernel_table().size(), before) << "a refused plugin added kernels";
  EXPECT_EQ(_mm_getcsr() & 0x8040u, 0u) << "flush-to-zero left on after a refused -ffast-math plugin";
}

}  // namespace
}  // namespace strapbench::validate
