// The verdicts of compare(): what fails, what is only reported, and the baseline file's errors.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <tuple>

#include <unistd.h>

#include <gtest/gtest.h>

#include "strapbench/gates/baseline.hpp"
#include "strapbench/gates/compare.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/json.hpp"

namespace strapbench::gates {
namespace {

namespace fs = std::filesystem;

Baseline base_of(std::vector<Row> rows) {
  return {"accuracy", "test", std::move(rows)};
}

TEST(GateCompare, GrowthBeyondRelativeAndFloorFailsAndWithinPasses) {
  const Baseline b = base_of({{"seed", "c@100Hz", "att_max_rad", 1e-8, 1e-14}});
  const std::vector<std::string> cat = {"seed"};
  // 1e-8 · (1 + 1e-9) + 1e-14 = 1.000001001e-8: just below passes, just above fails.
  EXPECT_EQ(compare(b, {{"seed", "c@100Hz", "att_max_rad", 1.0000010e-8, 1e-14}}, cat, cat, 1e-9).exit_code(),
            0);
  const Outcome o = compare(b, {{"seed", "c@100Hz", "att_max_rad", 1.0000011e-8, 1e-14}}, cat, cat, 1e-9);
  EXPECT_EQ(o.exit_code(), 1);
  ASSERT_EQ(o.moved.size(), 1u);
  EXPECT_EQ(o.moved[0].change, Change::regression);
  EXPECT_NEAR(o.moved[0].ratio, 1.0000011, 1e-12);
}

TEST(GateCompare, AtTheFloorAChangeOfManyTimesItsValueIsRounding) {
  // An error at the rounding floor (1e-16 against a floor of 1e-14) may grow 50× without failing.
  const Baseline b = base_of({{"quat4", "c@400Hz", "coning_drift_radps", 1e-16, 1e-14}});
  const std::vector<std::string> cat = {"quat4"};
  EXPECT_EQ(
      compare(b, {{"quat4", "c@400Hz", "coning_drift_radps", 5e-15, 1e-14}}, cat, cat, 1e-9).exit_code(), 0);
  EXPECT_EQ(
      compare(b, {{"quat4", "c@400Hz", "coning_drift_radps", 2e-14, 1e-14}}, cat, cat, 1e-9).exit_code(), 1);
}

TEST(GateCompare, NonFiniteNowFailsAndImprovementIsReportedNotFailed) {
  const Baseline b = base_of({{"seed", "a", "m", 1.0, 0}, {"seed", "b", "m", 1.0, 0}});
  const std::vector<std::string> cat = {"seed"};
  const Outcome o =
      compare(b, {{"seed", "a", "m", std::nan(""), 0}, {"seed", "b", "m", 0.5, 0}}, cat, cat, 1e-9);
  EXPECT_EQ(o.exit_code(), 1);
  EXPECT_EQ(o.count(Change::regression), 1);
  EXPECT_EQ(o.count(Change::improvement), 1);
  const Outcome better = compare(b, {{"seed", "a", "m", 0.5, 0}, {"seed", "b", "m", 1.0, 0}}, cat, cat, 1e-9);
  EXPECT_EQ(better.exit_code(), 0);
  EXPECT_EQ(better.count(Change::improvement), 1);
}

TEST(GateCompare, DivergedInTheBaselineAndNowIsNoChangeFiniteNowIsAnImprovement) {
  const double nan = std::nan("");
  const Baseline b = base_of({{"dcm4-exp2", "hd@100Hz", "att_max_rad", nan, 1e-13}});
  const std::vector<std::string> cat = {"dcm4-exp2"};
  const Outcome same = compare(b, {{"dcm4-exp2", "hd@100Hz", "att_max_rad", nan, 1e-13}}, cat, cat, 1e-9);
  EXPECT_EQ(same.exit_code(), 0);
  EXPECT_TRUE(same.moved.empty());
  const Outcome fixed = compare(b, {{"dcm4-exp2", "hd@100Hz", "att_max_rad", 0.1, 1e-13}}, cat, cat, 1e-9);
  EXPECT_EQ(fixed.exit_code(), 0);
  EXPECT_EQ(fixed.count(Change::improvement), 1);
}

TEST(GateCompare, KernelGoneFailsKernelNewIsReportedSubsetIsNotGone) {
  const Baseline b =
      base_of({{"seed", "a", "m", 1.0, 0}, {"old", "a", "m", 1.0, 0}, {"quat4", "a", "m", 1.0, 0}});
  const std::vector<Row> now = {{"seed", "a", "m", 1.0, 0}, {"mine", "a", "m", 2.0, 0}};
  // "old" left the catalogue: fails. "quat4" is in the catalogue but was not run: not gone.
  const Outcome o = compare(b, now, {"seed", "mine"}, {"seed", "quat4", "mine"}, 1e-9);
  EXPECT_EQ(o.exit_code(), 1);
  ASSERT_EQ(o.gone_kernels, std::vector<std::string>{"old"});
  ASSERT_EQ(o.new_kernels, std::vector<std::string>{"mine"});
  EXPECT_EQ(o.compared, 1);
  const Baseline kept = base_of({{"seed", "a", "m", 1.0, 0}, {"quat4", "a", "m", 1.0, 0}});
  EXPECT_EQ(compare(kept, now, {"seed", "mine"}, {"seed", "quat4", "mine"}, 1e-9).exit_code(), 0);
}

TEST(GateCompare, AMetricThatVanishedFailsANewOneIsReported) {
  const Baseline b = base_of({{"seed", "a", "m1", 1.0, 0}, {"seed", "a", "m2", 1.0, 0}});
  const std::vector<std::string> cat = {"seed"};
  const Outcome o = compare(b, {{"seed", "a", "m1", 1.0, 0}, {"seed", "a", "m3", 1.0, 0}}, cat, cat, 1e-9);
  EXPECT_EQ(o.exit_code(), 1);
  EXPECT_EQ(o.count(Change::row_gone), 1);
  EXPECT_EQ(o.count(Change::row_new), 1);
}

class GateBaselineFile : public ::testing::Test {
 protected:
  fs::path dir = fs::temp_directory_path() / ("strapbench-gates-" + std::to_string(::getpid()));
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) {
    const fs::path p = dir / name;
    std::ofstream(p) << text;
    return p.string();
  }
  static std::string error_of(const std::string& path, const std::string& gate) {
    try {
      read_baseline(path, gate);
    } catch (const io::InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(GateBaselineFile, RoundTripIsExactToTheBit) {
  const double awkward = 0.1 + 0.2, tiny = std::numeric_limits<double>::denorm_min() * 3;
  const Baseline b = {
      "work",
      "made \"by\" me",
      {{"k", "i", "m", awkward, tiny}, {"k", "i", "n", 1e300, 0}, {"k", "i", "o", std::nan(""), 1}}};
  const std::string path = (dir / "b.json").string();
  write_baseline(path, b);
  const Baseline r = read_baseline(path, "work");
  ASSERT_EQ(r.rows.size(), 3u);
  EXPECT_TRUE(std::isnan(r.rows[2].value)) << "null: not finite";
  EXPECT_EQ(r.made_by, b.made_by);
  EXPECT_EQ(r.rows[0].value, awkward);
  EXPECT_EQ(r.rows[0].floor, tiny);
  EXPECT_EQ(r.rows[1].value, 1e300);
  EXPECT_FALSE(fs::exists(path + ".tmp"));
  std::ifstream f(path);
  const std::string text((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"value\": null, \"value_null_reason\": \"non-finite (nan)\", \"floor\": 1}"),
            std::string::npos)
      << text;
}

TEST_F(GateBaselineFile, TheCommittedBaselinesRewrittenReadBackAsTheSameDoubles) {
  // Written with %.17g, read, written again (shortest round-trip text) and read: every bit the same.
  for (const std::string gate : {"accuracy", "work"}) {
    const Baseline b = read_baseline(std::string(STRAPBENCH_BASELINES_DIR) + "/" + gate + ".json", gate);
    ASSERT_GT(b.rows.size(), 10u);
    const std::string path = (dir / (gate + ".json")).string();
    write_baseline(path, b);
    const Baseline r = read_baseline(path, gate);
    ASSERT_EQ(r.rows.size(), b.rows.size());
    for (std::size_t i = 0; i < r.rows.size(); ++i) {
      const Row &x = b.rows[i], &y = r.rows[i];
      EXPECT_EQ(std::tie(x.kernel, x.item, x.metric), std::tie(y.kernel, y.item, y.metric));
      EXPECT_TRUE(std::isnan(x.value) ? std::isnan(y.value) : x.value == y.value) << gate << " row " << i;
      EXPECT_EQ(x.floor, y.floor) << gate << " row " << i;
    }
  }
}

TEST_F(GateBaselineFile, ErrorsNameTheFileTheLineAndTheField) {
  const std::string head =
      "{\"format\": \"strapbench-gate-baseline/1\", \"gate\": \"accuracy\", \"rows\": [\n";
  const std::string bad_json = write("bad.json", head + "{\"kernel\": \"seed\",,}\n]}");
  const std::string e1 = error_of(bad_json, "accuracy");
  EXPECT_NE(e1.find("bad.json:2:"), std::string::npos) << e1;
  const std::string wrong_gate = write("gate.json", head + "]}");
  EXPECT_NE(error_of(wrong_gate, "work").find("gate: must be \"work\""), std::string::npos);
  const std::string no_value = write(
      "value.json", head + "{\"kernel\": \"seed\", \"item\": \"a\", \"metric\": \"m\", \"floor\": 0}]}");
  EXPECT_NE(error_of(no_value, "accuracy").find("rows[0].value: missing or not a number"), std::string::npos);
  const std::string negative = write(
      "neg.json",
      head + "{\"kernel\": \"seed\", \"item\": \"a\", \"metric\": \"m\", \"value\": -1, \"floor\": 0}]}");
  EXPECT_NE(error_of(negative, "accuracy").find("rows[0].value: must be finite and >= 0"), std::string::npos);
  const std::string row =
      "{\"kernel\": \"seed\", \"item\": \"a\", \"metric\": \"m\", \"value\": 1, \"floor\": 0}";
  const std::string twice = write("twice.json", head + row + ",\n" + row + "]}");
  EXPECT_NE(error_of(twice, "accuracy").find("rows[1]: a second row for seed a m"), std::string::npos);
  const std::string format =
      write("format.json", "{\"format\": \"other\", \"gate\": \"accuracy\", \"rows\": []}");
  EXPECT_NE(error_of(format, "accuracy").find("format: must be"), std::string::npos);
  EXPECT_NE(error_of((dir / "missing.json").string(), "accuracy").find("cannot open"), std::string::npos);
}

TEST(GateOutcome, JsonCarriesStatusCountsAndRows) {
  const Baseline b = base_of({{"seed", "a", "m", 1.0, 0}});
  const Outcome o = compare(b, {{"seed", "a", "m", 2.0, 0}}, {"seed"}, {"seed"}, 1e-9);
  const io::Json j = io::Json::parse(outcome_json("accuracy", o));
  EXPECT_EQ(j["status"], "fail") << j;
  EXPECT_EQ(j["regressions"], 1) << j;
  EXPECT_EQ(j["moved"][0]["ratio"].get<double>(), 2.0) << j;
  EXPECT_EQ(j["moved"][0]["now"]["value"].get<double>(), 2.0) << j;
}

TEST(GateOutcome, ADivergedRowIsNullWithItsReasonAndTheJsonParses) {
  const Baseline b = base_of({{"seed", "a", "m", 1.0, 0}});
  const Outcome o = compare(b, {{"seed", "a", "m", std::nan(""), 0}}, {"seed"}, {"seed"}, 1e-9);
  const io::Json j = io::Json::parse(outcome_json("accuracy", o));
  const io::Json& m = j["moved"][0];
  EXPECT_TRUE(m["now"]["value"].is_null()) << j;
  EXPECT_EQ(m["now"]["value_null_reason"], "non-finite (nan)") << j;
  EXPECT_TRUE(m["ratio"].is_null()) << j;
  EXPECT_EQ(m["ratio_null_reason"], "non-finite (nan)") << j;
}

}  // namespace
}  // namespace strapbench::gates
