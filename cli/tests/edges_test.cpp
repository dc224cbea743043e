// Issue 19, at the edges: every command that computes names the first non-finite place and writes nothing;
// propagate checks its IMU streams as mechanize does; mechanize warns past a kernel's validity; commands
// that allocate in proportion to their input refuse, before allocating, a run beyond the memory limit.
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_fixture.hpp"

namespace {

using strapbench::cli_test::Cli;
using strapbench::cli_test::Result;
namespace fs = strapbench::cli_test::fs;

bool has(const Result& r, const std::string& text) {
  return r.err.find(text) != std::string::npos;
}

// An accelerometer grade no sensor has: biases and scale factors near the largest double, quantized, so
// that the running sums of the quantizer overflow after ~28 000 samples at 1 Hz.
constexpr const char* kAbsurdGrade =
    "base = tactical\naccel_bias_ug = 1.7e308\ngravity_anomaly_ug = 1.7e308\naccel_scale_ppm = 1.7e308\n"
    "dvel_lsb_mm_s = 1\n";

TEST_F(Cli, ReferenceNamesTheFirstNonFiniteSampleAndWritesNothing) {
  write("absurd.txt", kAbsurdGrade);
  const Result r = run("reference cruise --rate 1 --duration 30000 --imu-errors " + path("absurd.txt") +
                       " --seed 1 --out " + path("ref"));
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_TRUE(has(r,
                  "vehicle 0's draw went non-finite at the corrupted IMU's sample 28334 (line 28335, "
                  "t = 28334 s): dvel_y = -inf; nothing written"))
      << r.err;
  EXPECT_FALSE(fs::exists(path("ref")));
  // Memory is estimated from --rate and --duration before anything is generated.
  const Result m = run("reference flight --rate 100 --duration 10 --max-memory 1e-4 --out " + path("ref"));
  EXPECT_EQ(m.code, 2);
  EXPECT_TRUE(has(m,
                  "--rate 100 --duration 10: the run needs about 0.000784 GB (1000 samples, 784 B each), "
                  "more than the 0.0001 GB of --max-memory"))
      << m.err;
  EXPECT_FALSE(fs::exists(path("ref")));
}

TEST_F(Cli, MonteCarloNamesTheFirstNonFiniteOutputAndWritesNothing) {
  write("absurd.txt", "base = tactical\naccel_bias_ug = 1e300\n");
  const Result r = run("montecarlo cruise --imu-errors " + path("absurd.txt") +
                       " --n 16 --duration 2 --no-plot --out " + path("mc"));
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_TRUE(has(r,
                  "the navigation went non-finite by output time t = 1 s (output 1): 16 of 16 vehicle(s) "
                  "non-finite, first field dr_N mean; nothing written"))
      << r.err;
  EXPECT_FALSE(fs::exists(path("mc/montecarlo.json")));
  EXPECT_FALSE(fs::exists(path("mc/summary.txt")));
  const Result m = run(
      "montecarlo cruise --imu-errors tactical --n 100000 --max-memory 0.01 --no-plot --out " + path("mc"));
  EXPECT_EQ(m.code, 2);
  EXPECT_TRUE(has(m, "--n 100000: the run needs about")) << m.err;
}

TEST_F(Cli, PropagateChecksItsImuAsMechanizeDoes) {
  const std::string imu = resting_imu(200);
  std::string text = slurp(imu);
  auto replace_from_line = [&](int line, const std::string& dv) {  // every line from `line` on
    std::string outp;
    std::size_t at = 0;
    for (int k = 1; at < text.size(); ++k) {
      const std::size_t end = text.find('\n', at);
      std::string l = text.substr(at, end - at);
      if (k >= line) {  // field 5 (dvel_x) replaced
        std::size_t p = 0;
        for (int f = 0; f < 4; ++f)
          p = l.find(' ', p) + 1;
        l = l.substr(0, p) + dv + l.substr(l.find(' ', p));
      }
      outp += l + "\n";
      at = end + 1;
    }
    return outp;
  };
  write("spin.txt", "0.01 0 0 0 0 0 -0.098\n0.02 0 0 0 0 0 -0.098\n0.03 1e200 0 0 0 0 -0.098\n");
  const Result spin = run("propagate " + init_ + " --n 3 --imu " + path("spin.txt"));
  EXPECT_EQ(spin.code, 2);
  EXPECT_TRUE(has(spin, "spin.txt:3: fields 2-4 (dtheta): |dtheta| = 1e+200 rad in one sample, not below pi"))
      << spin.err;
  write("push.txt", replace_from_line(3, "1e306"));
  const Result push = run("propagate " + init_ + " --n 3 --imu " + path("push.txt"));
  EXPECT_EQ(push.code, 2);
  EXPECT_TRUE(has(push, "push.txt:3: fields 5-7 (dvel): 1e+308 m/s2")) << push.err;
  EXPECT_TRUE(has(push, "(--max-accel widens it)")) << push.err;
  // Widened, the accumulated velocity overflows: exit 1, the first vehicle, epoch and field named; no
  // --out files and no --out-file.
  fs::create_directories(path("tracks"));
  const std::string wide = "propagate " + init_ + " --n 3 --imu " + path("push.txt") + " --max-accel 1.7e308";
  const Result d = run(wide + " --out " + path("tracks") + " --every 10");
  EXPECT_EQ(d.code, 1) << d.err;
  EXPECT_TRUE(has(d,
                  "3 vehicle(s) became non-finite: 0, 1, 2; the first, vehicle 0, found at the end of "
                  "epoch "))
      << d.err;
  EXPECT_TRUE(has(d, "their --out files not written")) << d.err;
  EXPECT_TRUE(fs::is_empty(path("tracks")));
  const Result f = run(wide + " --out-file " + path("all.nav"));
  EXPECT_EQ(f.code, 1) << f.err;
  EXPECT_FALSE(fs::exists(path("all.nav")));
  EXPECT_FALSE(fs::exists(path("all.nav.tmp")));
}

TEST_F(Cli, PropagateStreamsTheSameTracksToOneFileOrOnePerVehicle) {
  const std::string imu = resting_imu(200);
  fs::create_directories(path("tracks"));
  const std::string base = "propagate --init 0,45,10,100,3,4,0,1,2,30 --n 3 --imu " + imu + " --every 50";
  ASSERT_EQ(run(base + " --out " + path("tracks")).code, 0);
  ASSERT_EQ(run(base + " --out-file " + path("all.nav") + " --block 7").code, 0);
  // all.nav: the header, then per output epoch (0, 50, ..., 200) one line per vehicle.
  std::istringstream all(slurp(path("all.nav")));
  std::string line, header;
  std::getline(all, header);
  std::vector<std::string> v[3];
  for (int k = 0; std::getline(all, line); ++k)
    v[k % 3].push_back(line);
  for (int i = 0; i < 3; ++i) {
    std::istringstream one(slurp(path("tracks/vehicle_" + std::to_string(i) + ".nav")));
    std::getline(one, line);
    EXPECT_EQ(line, header);
    std::vector<std::string> want;
    while (std::getline(one, line))
      want.push_back(line);
    EXPECT_EQ(want.size(), 5u);
    EXPECT_EQ(v[i], want) << "vehicle " << i;
  }
}

TEST_F(Cli, MechanizeWarnsOncePastTheKernelsValidity) {
  // 10 samples at 100 Hz; samples 3, 4 and 8 turn by 0.5 rad (50 rad/s: below --max-rate-dps), above the
  // seed's max|phi| = 0.3 rad.
  std::string text;
  for (int k = 1; k <= 10; ++k)
    text += std::to_string(0.01 * k) + (k == 3 || k == 4 || k == 8 ? " 0.5" : " 0") + " 0 0 0 0 -0.098\n";
  write("fast.txt", text);
  const Result r = run("mechanize --imu " + path("fast.txt") + " " + init_ + " --out " + path("o.txt"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(has(r, "warning: 3 of 10 update(s) rotate by more than seed's max|phi| = 0.3 rad")) << r.err;
  EXPECT_TRUE(has(r, "the first at t = 0.029999999999999999 s, the largest 0.5 rad")) << r.err;
  EXPECT_EQ(r.err.find("warning", r.err.find("warning") + 1), std::string::npos) << "once: " << r.err;
  EXPECT_TRUE(fs::exists(path("o.txt")));
  // quat2 groups two samples per update: (3, 4) rotate by 1 rad, (7, 8) by 0.5; both past 0.3.
  const Result q = run("mechanize --imu " + path("fast.txt") + " " + init_ + " --kernel quat2");
  EXPECT_TRUE(has(q, "warning: 2 of 5 update(s) rotate by more than quat2's max|phi| = 0.3 rad")) << q.err;
  EXPECT_TRUE(has(q, "the first at t = 0.040000000000000001 s, the largest 1 rad")) << q.err;
  // A normal input: no warning.
  const Result n = run("mechanize --imu " + resting_imu(10) + " " + init_);
  EXPECT_EQ(n.code, 0);
  EXPECT_EQ(n.err.find("warning"), std::string::npos) << n.err;
  // Memory: the file's lines counted before it is parsed.
  const Result m = run("mechanize --imu " + path("fast.txt") + " " + init_ + " --max-memory 1e-9");
  EXPECT_EQ(m.code, 2);
  EXPECT_TRUE(has(m, "fast.txt: the run needs about")) << m.err;
  EXPECT_TRUE(has(m, "(10 samples, ")) << m.err;
}

}  // namespace
