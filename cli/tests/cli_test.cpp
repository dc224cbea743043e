// The strapbench executable end to end: successful runs, and every bad-input case with its message,
// exit code and no output file left behind.
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "cli_fixture.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/kernels/seed.hpp"
#include "strapbench/run/mechanize.hpp"

namespace {

using strapbench::cli_test::Cli;
using strapbench::cli_test::Result;
namespace fs = strapbench::cli_test::fs;

TEST_F(Cli, MechanizeWritesOneLinePerEpochMatchingTheLibrary) {
  const auto imu = resting_imu(50);
  const Result r = run("mechanize --imu " + imu + " " + init_ + " --out " + path("nav.txt"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto nav = strapbench::io::read_nav_file(path("nav.txt"));
  ASSERT_EQ(nav.size(), 51u);  // the initial epoch, then one per sample
  EXPECT_EQ(nav.front().t, 0.0);
  EXPECT_DOUBLE_EQ(nav.back().t, 0.5);
  EXPECT_NEAR(nav.back().lat_deg, 45.0, 1e-6);
  // Same numbers as the library's scalar driver.
  const auto recs = strapbench::io::read_imu_file(imu, {0.0});
  const auto inc = strapbench::io::to_increments(recs, 0.0);
  auto s = strapbench::io::to_state(strapbench::io::parse_nav_record("0,45,10,100,0,0,0,0,0,0", "x"));
  strapbench::mechanize<strapbench::SeedKernel>(s, inc, [](std::size_t, const auto&) {});
  const auto expect = strapbench::io::to_record(0.5, s);
  EXPECT_EQ(nav.back().lat_deg, expect.lat_deg);
  EXPECT_EQ(nav.back().v_D, expect.v_D);
  // Standard output when no --out, and --init-file takes the first line of a navigation file.
  const Result r2 = run("mechanize --kernel seed --imu " + imu + " --init-file " + path("nav.txt"));
  ASSERT_EQ(r2.code, 0) << r2.err;
  EXPECT_NE(r2.out.find("0.5 "), std::string::npos);
}

struct BadCase {
  const char* name;
  const char* imu;   // file content, or nullptr for a missing file
  const char* args;  // extra arguments
  const char* message;
};

TEST_F(Cli, BadInputStopsWithFileLineAndNonZeroExit) {
  const BadCase cases[] = {
      {"missing file", nullptr, "", "imu.txt: cannot open: No such file or directory"},
      {"column count", "0.01 0 0 0 0 0 0\n0.02 0 0 0 0 0\n", "", "imu.txt:2: expected 7 columns, got 6"},
      {"not a number", "0.01 0 0 0 0 0 0\n0.02 0 0 0 0 x 0\n", "",
       "imu.txt:2: field 6 (dvel_y): 'x' is not a number"},
      {"NaN", "0.01 0 NaN 0 0 0 0\n", "", "imu.txt:1: field 3 (dtheta_y): 'NaN' is not finite"},
      {"Inf", "0.01 0 0 0 0 0 inf\n", "", "imu.txt:1: field 7 (dvel_z): 'inf' is not finite"},
      {"time backwards", "0.01 0 0 0 0 0 0\n0.005 0 0 0 0 0 0\n", "",
       "imu.txt:2: field 1 (time): 0.005000 does not increase"},
      {"gap", "0.01 0 0 0 0 0 0\n0.02 0 0 0 0 0 0\n0.03 0 0 0 0 0 0\n0.04 0 0 0 0 0 0\n0.90 0 0 0 0 0 0\n",
       "", "imu.txt:5: field 1 (time): gap of 0.86 s"},
      {"unknown kernel", "0.01 0 0 0 0 0 0\n", "--kernel nope", "--kernel: unknown kernel 'nope'"},
      {"bad init", "0.01 0 0 0 0 0 0\n", "--init 0,45,0", "--init: expected 10 values, got 3"},
      {"unknown option", "0.01 0 0 0 0 0 0\n", "--frobnicate 3", "unknown option --frobnicate"},
  };
  for (const BadCase& c : cases) {
    fs::remove(path("imu.txt"));
    if (c.imu)
      write("imu.txt", c.imu);
    const std::string init = std::string(c.args).find("--init") == 0 ? "" : init_;
    const Result r =
        run("mechanize --imu " + path("imu.txt") + " " + init + " " + c.args + " --out " + path("o.txt"));
    EXPECT_EQ(r.code, 2) << c.name;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
    EXPECT_FALSE(fs::exists(path("o.txt"))) << c.name << ": output written despite the error";
    EXPECT_TRUE(r.out.empty()) << c.name;
  }
}

TEST_F(Cli, KernelsListsTheCatalogueAndReportChecksItsOptions) {
  const Result k = run("kernels --names");
  ASSERT_EQ(k.code, 0);
  EXPECT_EQ(k.out.rfind("seed\n", 0), 0u);
  // Each bad option of `report` is named, exits 2, and leaves no report behind.
  const struct {
    std::string args, message;
  } bad[] = {{"report", "missing option --out"},
             {"report --out " + path("r") + " --quick --full", "--quick and --full"},
             {"report --out " + path("r") + " --kernels seed,nosuch", "unknown kernel 'nosuch'"},
             {"report --out " + path("r") + " --rate 5", "unknown option --rate"},
             {"report --out " + path("r") + " --bench-json " + path("none.json"),
              "--bench-json " + path("none.json") + ": cannot open the file"},
             {"report --out " + path("r") + " --bench-json " + path("bad.json"),
              path("bad.json") + ":1:17: not JSON: syntax error while parsing value - unexpected '}'"},
             {"report --out " + path("r") + " --bench-json " + path("unknown.json"),
              path("unknown.json") + ": benchmarks[0].name: unknown kernel 'nosuch'"}};
  write("bad.json", "{\"benchmarks\": [}");
  write("unknown.json", "{\"benchmarks\": [{\"name\": \"scalar/nosuch/N:64/real_time\", \"ns/vstep\": 5}]}");
  for (const auto& c : bad) {
    const Result d = run(c.args);
    EXPECT_EQ(d.code, 2) << c.args;
    EXPECT_NE(d.err.find(c.message), std::string::npos) << c.args << ": " << d.err;
    EXPECT_FALSE(fs::exists(path("r") + "/results.json")) << c.args;
    EXPECT_FALSE(fs::exists(path("r"))) << c.args << ": the directory made despite the error";
  }
  std::FILE* f = std::fopen(path("file").c_str(), "w");
  ASSERT_NE(f, nullptr);
  std::fclose(f);
  const Result nd = run("report --quick --out " + path("file"));
  EXPECT_EQ(nd.code, 2);
  EXPECT_NE(nd.err.find("is not a directory"), std::string::npos) << nd.err;
  const Result u = run("nosuchcommand");
  EXPECT_EQ(u.code, 2);
  EXPECT_NE(u.err.find("unknown command"), std::string::npos);
}

// Issue 19's table: inputs a real log or a typo produces get a named error, or a named non-finite epoch.
TEST_F(Cli, EdgesGiveNamedErrorsNotSilentNaN) {
  struct Case {
    const char* name;
    const char* imu;
    std::string args, message;
  };
  const Case cases[] = {
      {"overflowing dtheta", "0.01 1e308 0 0 0 0 -0.098\n", init_,
       "imu.txt:1: fields 2-4 (dtheta): |dtheta| = 1e+308 rad in one sample, not below pi"},
      {"17000 deg/s", "0.01 0 0 0 0 0 -0.098\n0.02 3 0 0 0 0 -0.098\n", init_,
       "imu.txt:2: fields 2-4 (dtheta): 17188.7 deg/s (|dtheta| = 3 rad over 0.01 s) exceeds the bound of "
       "10000 deg/s (--max-rate-dps widens it)"},
      {"1000 g", "0.01 0 0 0 98 0 0\n", init_, "imu.txt:1: fields 5-7 (dvel): 9800 m/s2"},
      {"7000 km underground", "0.01 0 0 0 0 0 -0.098\n", "--init 0,45,10,-7000000,0,0,0,0,0,0",
       "--init: h = -7e+06 m outside [-12000, 100000] m"},
      {"faster than escape", "0.01 0 0 0 0 0 -0.098\n", "--init 0,45,10,100,20000,0,0,0,0,0",
       "--init: speed |v| = 20000 m/s above 12000 m/s"},
  };
  for (const Case& c : cases) {
    write("imu.txt", c.imu);
    const Result r = run("mechanize --imu " + path("imu.txt") + " " + c.args + " --out " + path("o.txt"));
    EXPECT_EQ(r.code, 2) << c.name;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.name << ": " << r.err;
    EXPECT_FALSE(fs::exists(path("o.txt"))) << c.name;
  }
  // Widened bounds let a spinning projectile's 17 000 deg/s through.
  write("imu.txt", "0.01 0 0 0 0 0 -0.098\n0.02 3 0 0 0 0 -0.098\n");
  EXPECT_EQ(run("mechanize --imu " + path("imu.txt") + " " + init_ + " --max-rate-dps 20000").code, 0);

  // A kernel that diverges on valid input: the 4-sample DCM with a 2nd-order exponential on 3000 deg/s at
  // 100 Hz (0.52 rad per sample, 2.1 rad per update). Exit 1, the first non-finite epoch named, no file.
  ASSERT_EQ(run("reference high-dynamics --rate 100 --duration 2 --out " + path("hd")).code, 0);
  const Result d = run("mechanize --imu " + path("hd") + "/imu.txt --init-file " + path("hd") +
                       "/truth.txt --kernel dcm4-exp2 --out " + path("o.txt"));
  EXPECT_EQ(d.code, 1) << d.err;
  EXPECT_NE(d.err.find("the navigation went non-finite at epoch "), std::string::npos) << d.err;
  EXPECT_FALSE(fs::exists(path("o.txt")));
  // The same input through the seed stays finite.
  EXPECT_EQ(run("mechanize --imu " + path("hd") + "/imu.txt --init-file " + path("hd") + "/truth.txt --out " +
                path("o.txt"))
                .code,
            0);

  // propagate: memory estimated before anything is allocated; --threads 0 is the OpenMP default.
  resting_imu(10);
  const Result big = run("propagate " + init_ + " --n 100000000000 --imu " + path("imu.txt"));
  EXPECT_EQ(big.code, 2);
  EXPECT_NE(big.err.find("--n 100000000000: the run needs about"), std::string::npos) << big.err;
  // A shared stream's block is one pack (batch/increment_block.hpp): 5·10^4 vehicles need ~35 MB of states
  // and no per-vehicle block; 10^6 need ~0.7 GB, and no --block helps.
  EXPECT_EQ(run("propagate " + init_ + " --n 50000 --imu " + path("imu.txt") + " --max-memory 0.1").code, 0);
  const Result capped =
      run("propagate " + init_ + " --n 1000000 --imu " + path("imu.txt") + " --max-memory 0.1");
  EXPECT_EQ(capped.code, 2);
  EXPECT_NE(capped.err.find("of --max-memory; no --block fits: fewer vehicles per run"), std::string::npos)
      << capped.err;
  EXPECT_EQ(run("propagate " + init_ + " --n 10 --imu " + path("imu.txt") + " --threads 0").code, 0);
  const Result deep = run("propagate --init 0,45,10,-7000000,0,0,0,0,0,0 --n 2 --imu " + path("imu.txt"));
  EXPECT_EQ(deep.code, 2);
  EXPECT_NE(deep.err.find("--init: h = -7e+06 m outside"), std::string::npos) << deep.err;
}

}  // namespace
