// End to end (validation): reference files written, read back through io's readers and run through the
// `seed` kernel stay close to the truth (the kernel's own error, loose), and the `strapbench` executable does
// the same from the command line, with clear errors on bad input. This test may call the kernels: it checks
// the file path, not the reference's independence.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "strapbench/convert/attitude.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/kernels/seed.hpp"
#include "strapbench/reference/catalogue.hpp"
#include "strapbench/reference/output.hpp"
#include "strapbench/run/mechanize.hpp"

namespace strapbench::reference {
namespace {

constexpr double kDeg = M_PI / 180;

struct Errors {
  double pos = 0, vel = 0, att = 0;  // [m], [m/s], [rad]
};
Errors compare(const io::NavRecord& a, const io::NavRecord& b) {
  const auto r = wgs84::radii(b.lat_deg * kDeg);
  const double dn = (a.lat_deg - b.lat_deg) * kDeg * (r.R_M + b.h);
  const double de = (a.lon_deg - b.lon_deg) * kDeg * (r.R_N + b.h) * std::cos(b.lat_deg * kDeg);
  const Quat<double> qa =
      quat_from_euler(Euler<double>{a.roll_deg * kDeg, a.pitch_deg * kDeg, a.yaw_deg * kDeg});
  const Quat<double> qb =
      quat_from_euler(Euler<double>{b.roll_deg * kDeg, b.pitch_deg * kDeg, b.yaw_deg * kDeg});
  const Quat<double> d = conj(qa) * qb;
  return {std::sqrt(dn * dn + de * de + (a.h - b.h) * (a.h - b.h)),
          std::sqrt((a.v_N - b.v_N) * (a.v_N - b.v_N) + (a.v_E - b.v_E) * (a.v_E - b.v_E) +
                    (a.v_D - b.v_D) * (a.v_D - b.v_D)),
          2 * std::atan2(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), std::abs(d.w))};
}

std::string temp_dir(const std::string& name) {
  return (std::filesystem::path(::testing::TempDir()) / ("strapbench_reference_" + name)).string();
}

TEST(ReferenceMechanize, SeedKernelReadsReferenceFilesAndStaysCloseToTruth) {
  struct Case {
    const char* motion;
    double rate, duration, tol_pos, tol_vel, tol_att;
  };
  // cruise: the seed evaluates ζ = ω_in^n Δt at t_{k−1} (NOTES.md §4), an error of ½ (dω_in/dt) Δt per unit
  // time: ≈ 1e-8 rad after 600 s at 100 Hz here (5e-9 after 300 s), halving with each doubling of the rate
  // (first order).
  for (const Case c :
       {Case{"stationary", 100, 300, 1e-6, 1e-8, 1e-12}, Case{"cruise", 100, 300, 1e-2, 3e-5, 3e-8}}) {
    ParamValues params;
    const auto tr = make_motion(c.motion, "", &params);
    GenerateOptions opt;
    opt.rate = c.rate;
    opt.duration = c.duration;
    const std::string dir = temp_dir(c.motion);
    write_reference(dir, *find_motion(c.motion), params, opt, generate(*tr, opt));

    const auto truth = io::read_nav_file(dir + "/truth.txt");
    const auto records = io::read_imu_file(dir + "/imu.txt", {truth.front().t});
    ASSERT_EQ(truth.size(), records.size() + 1);
    NavState<double> s = io::to_state(truth.front());
    Errors worst;
    mechanize<SeedKernel>(
        s, io::to_increments(records, truth.front().t), [&](std::size_t last, const auto& st) {
          const io::NavRecord out = io::to_record(records[last].t, st);
          ASSERT_EQ(out.t, truth[last + 1].t);
          const Errors e = compare(out, truth[last + 1]);
          worst = {std::max(worst.pos, e.pos), std::max(worst.vel, e.vel), std::max(worst.att, e.att)};
        });
    std::printf(
        "[ measured ] seed on %s, %g Hz, %g s: position %.1e m, velocity %.1e m/s, attitude %.1e rad\n",
        c.motion, c.rate, c.duration, worst.pos, worst.vel, worst.att);
    EXPECT_LT(worst.pos, c.tol_pos) << c.motion;
    EXPECT_LT(worst.vel, c.tol_vel) << c.motion;
    EXPECT_LT(worst.att, c.tol_att) << c.motion;
    std::filesystem::remove_all(dir);
  }
}

int run(const std::string& args) {
  const int status =
      std::system((std::string(STRAPBENCH_EXE) + " " + args + " 2>/dev/null >/dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ReferenceMechanize, CommandLineReferenceThenMechanizeWorksAsIs) {
  const std::string dir = temp_dir("cli");
  ASSERT_EQ(run("reference list"), 0);
  ASSERT_EQ(
      run("reference flight --rate 200 --duration 3 --param speed=150m/s,roll_rate=90deg/s --out " + dir), 0);
  ASSERT_TRUE(std::filesystem::exists(dir + "/meta.json"));
  ASSERT_EQ(
      run("mechanize --imu " + dir + "/imu.txt --init-file " + dir + "/truth.txt --out " + dir + "/nav.txt"),
      0);
  const auto truth = io::read_nav_file(dir + "/truth.txt");
  const auto nav = io::read_nav_file(dir + "/nav.txt");
  ASSERT_EQ(truth.size(), 601u);
  ASSERT_EQ(nav.size(), truth.size());  // a 1-sample kernel: one output line per truth line
  for (std::size_t i = 0; i < nav.size(); ++i) {
    ASSERT_EQ(nav[i].t, truth[i].t);
    const Errors e = compare(nav[i], truth[i]);
    EXPECT_LT(e.pos, 1e-2);
    EXPECT_LT(e.vel, 1e-3);
    EXPECT_LT(e.att, 1e-5);
  }
  // Clear errors, exit 2, nothing written.
  const std::string bad = temp_dir("bad");
  EXPECT_EQ(run("reference nosuch --out " + bad), 2);
  EXPECT_EQ(run("reference coning --param beta=1deg --out " + bad), 2);
  EXPECT_EQ(run("reference coning --param alpha=1parsec --out " + bad), 2);
  EXPECT_EQ(run("reference coning --rate 0 --out " + bad), 2);
  EXPECT_EQ(run("reference coning --duration -1 --out " + bad), 2);
  EXPECT_EQ(run("reference coning --rate 100 --duration 1"), 2);  // no --out
  EXPECT_FALSE(std::filesystem::exists(bad));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace strapbench::reference
