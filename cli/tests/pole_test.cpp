// Issue 20, at the pole: mechanize stops a kernel that keeps NED where its equations are singular, with the
// epoch and distance named and nothing written; the pole-safe kernel flies the same transpolar reference.
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_fixture.hpp"

namespace {

using strapbench::cli_test::Cli;
using strapbench::cli_test::Result;
namespace fs = strapbench::cli_test::fs;

bool has(const std::string& s, const std::string& text) {
  return s.find(text) != std::string::npos;
}

std::vector<double> last_line(const std::string& text) {
  std::istringstream in(text.substr(text.rfind('\n', text.size() - 2) + 1));
  std::vector<double> v;
  for (double x; in >> x;)
    v.push_back(x);
  return v;
}

// 40 s of transpolar at 100 Hz, over the north pole at t = 20 s (5 km before it to 5 km after).
TEST_F(Cli, MechanizeStopsANedKernelNearThePoleAndTheWanderKernelFliesOverIt) {
  ASSERT_EQ(run("reference transpolar --rate 100 --duration 40 --param t_pole=20s --out " + path("ref")).code,
            0);
  const std::string imu = path("ref/imu.txt"), truth = path("ref/truth.txt");
  const Result r =
      run("mechanize --imu " + imu + " --init-file " + truth + " --kernel seed --out " + path("nav"));
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_TRUE(has(r.err, "seed keeps its attitude and velocity in NED, singular at the pole: at epoch 16"))
      << r.err;  // 250 m/s, 1000 m before the pole: t = 16 s
  EXPECT_TRUE(has(r.err, "within the kernel's bound of 1000 m")) << r.err;
  EXPECT_TRUE(has(r.err, "nothing written")) << r.err;
  EXPECT_FALSE(fs::exists(path("nav")));
  // quat2-qne carries a pole-safe position but NED attitude and velocity: stopped too.
  EXPECT_EQ(run("mechanize --imu " + imu + " --init-file " + truth + " --kernel quat2-qne").code, 1);

  const Result w =
      run("mechanize --imu " + imu + " --init-file " + truth + " --kernel seed-wander --out " + path("nav"));
  ASSERT_EQ(w.code, 0) << w.err;
  const std::vector<double> est = last_line(slurp(path("nav"))), tru = last_line(slurp(truth));
  ASSERT_EQ(est.size(), 10u);
  ASSERT_EQ(tru.size(), 10u);
  EXPECT_EQ(est[0], 40.0);
  // 5 km past the pole on the far meridian (lon 180°): within a millimetre (1e-8 deg of latitude).
  EXPECT_NEAR(est[1], tru[1], 1e-8);
  EXPECT_LT(tru[1], 89.96);
  EXPECT_NEAR(std::remainder(est[2] - tru[2], 360.0), 0.0, 1e-6);
  EXPECT_NEAR(std::abs(tru[2]), 180.0, 1e-9);
}

TEST_F(Cli, MechanizeAndPropagateRefuseANedKernelStartingAtThePole) {
  ASSERT_EQ(run("reference pole-rest --rate 100 --duration 2 --out " + path("ref")).code, 0);
  const std::string imu = path("ref/imu.txt"), truth = path("ref/truth.txt");
  const Result r = run("mechanize --imu " + imu + " --init-file " + truth + " --kernel quat4");
  EXPECT_EQ(r.code, 2) << r.err;
  // (R_N + h) cos φ with φ = π/2 rounded to double: cos gives 6.1e-17.
  EXPECT_TRUE(
      has(r.err, truth + ":1: 3.919e-10 m from the pole axis (lat 90 deg), within quat4's bound of 1000 m"))
      << r.err;
  EXPECT_TRUE(r.out.empty());
  const Result w = run("mechanize --imu " + imu + " --init-file " + truth + " --kernel seed-wander");
  EXPECT_EQ(w.code, 0) << w.err;
  EXPECT_FALSE(has(w.out, "nan"));

  // propagate: --init for every vehicle, and a per-vehicle --init-file whose second line is 500 m from it.
  const Result p = run("propagate --imu " + imu + " --init 0,90,0,0,0,0,0,0,0,0 --n 4 --kernel seed");
  EXPECT_EQ(p.code, 2) << p.err;
  EXPECT_TRUE(
      has(p.err, "--init: 3.919e-10 m from the pole axis (lat 90 deg), within seed's bound of 1000 m"))
      << p.err;
  const std::string inits = write("inits.txt", "0 89 0 0 0 0 0 0 0 0\n0 89.9955 0 0 0 0 0 0 0 0\n");
  const Result q = run("propagate --imu " + imu + " --init-file " + inits + " --kernel seed");
  EXPECT_EQ(q.code, 2) << q.err;
  // R_N at the pole a²/b = 6399593.6 m times cos(89.9955°) = 7.854e-5: 502.6 m.
  EXPECT_TRUE(has(q.err, "vehicle 1: 502.6 m from the pole axis")) << q.err;
  EXPECT_EQ(run("propagate --imu " + imu + " --init-file " + inits + " --kernel seed-wander").code, 0);
}

TEST_F(Cli, KernelsSaysWhichKernelsArePoleSafe) {
  const Result r = run("kernels");
  ASSERT_EQ(r.code, 0);
  std::istringstream in(r.out);
  int safe = 0, bounded = 0;
  for (std::string line; std::getline(in, line);) {
    std::istringstream f(line);
    std::string name, n, coning, sculling, phi, pole;
    if (!(f >> name >> n >> coning >> sculling >> phi >> pole) || name == "name")
      continue;
    if (pole == "safe") {
      EXPECT_EQ(name, "seed-wander");
      ++safe;
    } else if (pole == "1000") {
      ++bounded;
    }
  }
  EXPECT_EQ(safe, 1);
  EXPECT_GE(bounded, 33);
}

}  // namespace
