// External programs as kernels (validate/program_kernel.hpp): a program that runs the seed on strapbench's
// files scores the built-in seed's numbers to within the navigation text's own resolution, every way a
// program can fail is a finding of its run with the reason, and a bad --program is refused before anything
// runs.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "strapbench/io/error.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/program_kernel.hpp"
#include "strapbench/validate/reference_set.hpp"

namespace strapbench::validate {
namespace {

/// The kernel named `name` (kernel_table.hpp; throws, failing the test, when there is none).
const KernelEntry& entry(const std::string& name) {
  return loaded_kernel(name);
}

ProgramSpec seed_program() {
  return parse_program("seed-program=" STRAPBENCH_TEST_SEED_PROGRAM " {imu} {init} {out}");
}

ProgramSpec misbehaving(const std::string& mode) {
  return parse_program(mode + "=/bin/sh " STRAPBENCH_TEST_MISBEHAVE " " + mode + " {imu} {out}");
}

/// |a − b| <= tol, or both the same non-finite value.
void expect_near(const ErrorStats& a, const ErrorStats& b, double tol, const std::string& what) {
  EXPECT_NEAR(a.max, b.max, tol) << what;
  EXPECT_NEAR(a.rms, b.rms, tol) << what;
  EXPECT_NEAR(a.final, b.final, tol) << what;
}

// The program gets the very record the built-in seed's initial state is made from and the IMU times and
// increments as the reference holds them (shortest round-trip text), so it steps through the same doubles;
// its output goes through the navigation record (lat, lon and Euler angles in degrees), whose rounding is
// all that may differ: about half an ulp of a latitude in degrees (4e-10 m) in position and 1e-16 rad in
// attitude. An epoch off by one or a different step would differ by far more (the attitude errors here are
// 1e-11 rad and up).
TEST(Program, TheSeedAsAProgramScoresTheBuiltInSeedsNumbers) {
  ReferenceSet refs;
  const ProgramSpec p = seed_program();
  const KernelEntry& seed = entry("seed");
  for (const Reference* ref :
       {&refs.get("coning", "alpha=1deg,omega=2Hz", 200.0, 2.0), &refs.get("flight", "", 400.0, 3.0, 90.0)}) {
    const std::string where = ref->motion + " at " + std::to_string(ref->rate) + " Hz";
    const ProgramRun run = run_program(p, *ref, 20);
    const NavMetrics built_in = seed.nav(*ref, 20);
    ASSERT_TRUE(run.completed) << run.nav.problem;
    EXPECT_TRUE(run.nav.finite) << run.nav.problem;
    EXPECT_EQ(run.nav.problem, "");
    EXPECT_EQ(run.nav.updates, built_in.updates) << where;
    EXPECT_GT(built_in.att_rad.max, 1e-12) << where << ": a reference without errors tells nothing";
    expect_near(run.nav.att_rad, built_in.att_rad, 1e-15, "att " + where);
    expect_near(run.nav.heading_rad, built_in.heading_rad, 1e-15, "heading " + where);
    expect_near(run.nav.vel_mps, built_in.vel_mps, 1e-12, "vel " + where);
    expect_near(run.nav.horiz_m, built_in.horiz_m, 2e-9, "horiz " + where);
    expect_near(run.nav.vert_m, built_in.vert_m, 1e-9, "vert " + where);
    ASSERT_EQ(run.nav.series.size(), built_in.series.size()) << where;
    for (std::size_t k = 0; k < run.nav.series.size(); ++k)
      EXPECT_EQ(run.nav.series[k].t, built_in.series[k].t) << where << " series " << k;
    EXPECT_GT(run.cpu_seconds, 0.0);
  }
}

/// A failed run's kept directory ("…; files kept in DIR)"): checked to hold the inputs and stderr, removed.
void remove_kept_files(const std::string& problem) {
  const std::string kept = "coning_alpha_1deg_omega_2Hz_100Hz; files kept in ";
  const std::size_t at = problem.find(kept);
  ASSERT_NE(at, std::string::npos) << problem;
  const std::string dir = problem.substr(at + kept.size(), problem.size() - at - kept.size() - 1);
  EXPECT_TRUE(std::filesystem::exists(dir + "/imu.txt") && std::filesystem::exists(dir + "/stderr.txt"))
      << dir;
  std::filesystem::remove_all(dir);
}

struct Failure {
  const char* mode;
  const char* says;
  double at;  ///< the run's first non-finite epoch [s]: the first the output does not stand for
};

TEST(Program, EveryFailureIsAFindingWithItsReason) {
  ReferenceSet refs;
  const Reference& ref = refs.get("coning", "alpha=1deg,omega=2Hz", 100.0, 1.0);
  // The same script writing every epoch scores finite: what fails below is each mode, not the route.
  const ProgramRun good = run_program(misbehaving("good"), ref, 0);
  EXPECT_TRUE(good.nav.finite) << good.nav.problem;
  EXPECT_EQ(good.nav.updates, 100);
  // Every second sample's epoch: a program of 2 samples per update (--program-samples every2=2).
  ProgramSpec two = misbehaving("every2");
  two.samples = 2;
  const ProgramRun every2 = run_program(two, ref, 0);
  EXPECT_TRUE(every2.nav.finite) << every2.nav.problem;
  EXPECT_EQ(every2.nav.updates, 50);
  const std::vector<Failure> cases = {
      {"exit1", "exit status 1; its stderr ends: \"misbehave: giving up\"", 0.0},
      {"sleep", "timed out after 0.5 s (killed)", 0.0},
      {"garbage", "unreadable output: {out}:1: ", 0.0},
      {"nan", "unreadable output: {out}:3: ", 0.03},  // lines 1 and 2 are scored, as a diverging kernel's
      {"skip", "skipped the epoch at t = 0.04 s: its record 4 (t = 0.05 s) comes next", 0.04},
      {"repeat", "its record 5 (t = 0.04 s) repeats the epoch before", 0.05},
      {"short", "wrote 5 of 100 epochs: none at t = 0.06 s and after", 0.06},
      {"silent", "wrote no {out}", 0.0},
  };
  // The placeholders replaced inside their words, told back on stderr.
  const ProgramRun args = run_program(
      parse_program("args=/bin/sh " STRAPBENCH_TEST_MISBEHAVE " args {imu} {out} rate={rate} {case}.log"),
      ref, 0);
  EXPECT_NE(args.nav.problem.find(
                "exit status 3; its stderr ends: \"rate=100 coning_alpha_1deg_omega_2Hz_100Hz.log\""),
            std::string::npos)
      << args.nav.problem;
  remove_kept_files(args.nav.problem);
  for (const Failure& c : cases) {
    ProgramSpec p = misbehaving(c.mode);
    p.timeout_s = 0.5;
    const ProgramRun r = run_program(p, ref, 0);
    EXPECT_FALSE(r.nav.finite) << c.mode;
    EXPECT_NEAR(r.nav.nonfinite_t, c.at, 1e-12) << c.mode;
    EXPECT_TRUE(std::isinf(r.nav.att_rad.max) && std::isinf(r.nav.horiz_m.final)) << c.mode;
    EXPECT_NE(r.nav.problem.find(c.says), std::string::npos) << c.mode << ": " << r.nav.problem;
    remove_kept_files(r.nav.problem);
  }
}

TEST(Program, RunsAtOnceDoNotShareTheirFiles) {
  ReferenceSet refs;
  const Reference& a = refs.get("coning", "alpha=1deg,omega=2Hz", 100.0, 1.0);
  const Reference& b = refs.get("coning", "alpha=3deg,omega=2Hz", 100.0, 1.0);
  const ProgramSpec p = seed_program();
  std::vector<NavMetrics> got(8);
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < got.size(); ++i)
    threads.emplace_back([&, i] { got[i] = run_program(p, i % 2 ? b : a, 0).nav; });
  for (auto& t : threads)
    t.join();
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].problem, "") << i;
    EXPECT_EQ(got[i].att_rad.max, got[i % 2].att_rad.max) << i;
  }
  EXPECT_NE(got[0].att_rad.max, got[1].att_rad.max);
}

TEST(Program, JoinsTheTableAsAProgramKernel) {
  load_program(seed_program());
  const KernelEntry& e = entry("seed-program");
  EXPECT_EQ(e.kind, KernelKind::program);
  EXPECT_STREQ(kind_name(e.kind), "program");
  EXPECT_FALSE(e.has_census || e.nav_lanes || e.time_batch_ns || e.algorithm);
  EXPECT_EQ(e.info->coning_order, -1);
  ReferenceSet refs;
  const Reference& ref = refs.get("coning", "alpha=1deg,omega=2Hz", 100.0, 1.0);
  EXPECT_TRUE(e.nav(ref, 0).finite);
  EXPECT_GT(e.time_scalar_ns(ref, 2), 0.0);
}

/// The message of the InputError that parsing and loading `text` throws ("" when it loads).
std::string refusal(const std::string& text) {
  try {
    load_program(parse_program(text));
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(Program, ABadProgramIsRefusedBeforeItRuns) {
  EXPECT_NE(refusal("=/bin/true").find("--program =/bin/true: empty NAME"), std::string::npos);
  EXPECT_NE(refusal("mine=").find("--program mine=: empty COMMAND"), std::string::npos);
  EXPECT_NE(refusal("mine=  ").find("empty COMMAND"), std::string::npos);
  EXPECT_NE(refusal("mine").find("give NAME=COMMAND"), std::string::npos);
  EXPECT_NE(refusal("mine=/bin/true {imu} --x={foo}").find("unknown placeholder {foo}"), std::string::npos);
  EXPECT_NE(refusal("mine=/bin/true {imu").find("'{' without '}'"), std::string::npos);
  EXPECT_NE(
      refusal("mine=no-such-program-here {imu}").find("command not found in PATH: no-such-program-here"),
      std::string::npos);
  EXPECT_NE(refusal("mine=/nonexistent/prog").find("/nonexistent/prog is not an executable file"),
            std::string::npos);
  EXPECT_NE(refusal("mine=" STRAPBENCH_TEST_MISBEHAVE_NOT_EXECUTABLE).find("is not an executable file"),
            std::string::npos);
  EXPECT_NE(refusal("seed=/bin/true").find("the name is taken by 'seed' of the catalogue"),
            std::string::npos);
  const std::string mine = "mine=/bin/sh " STRAPBENCH_TEST_MISBEHAVE " good {imu} {out}";
  auto samples_refusal = [&](const std::string& samples) {
    try {
      load_programs({mine}, 10.0, {samples});
    } catch (const io::InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::size_t before = kernel_table().size();
  EXPECT_NE(samples_refusal("other=2").find("--program-samples other=2: no --program named 'other'"),
            std::string::npos);
  EXPECT_NE(samples_refusal("mine=0").find("N must be a whole number from 1 to 1024"), std::string::npos);
  EXPECT_NE(samples_refusal("mine=2x").find("N must be a whole number"), std::string::npos);
  EXPECT_NE(samples_refusal("mine").find("give NAME=N"), std::string::npos);
  EXPECT_EQ(kernel_table().size(), before) << "a refused --program-samples loaded a program";
  // A placeholder inside a word is replaced there; a command found in PATH is accepted.
  EXPECT_EQ(parse_program("mine=true --in={imu}").argv.back(), "--in={imu}");
}

}  // namespace
}  // namespace strapbench::validate
