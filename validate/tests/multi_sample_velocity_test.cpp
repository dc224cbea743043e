// The N-sample entries with the second-order rotation terms (quatN-rot2) against the seed and the quatN
// ablation on exact references at the same IMU rate (issue 16: at 100 Hz the quatN entries lost to the seed
// in velocity, their missing ⅙ α × (α × υ) growing as N²): velocity, position and attitude on `flight`
// (from 90 s, through the first 360°/s roll) and on `sculling`. Ratios printed. Attitude is the quatN coning,
// unchanged here (it differs only through v in ζ): printed, not asserted; it loses to the seed for N ≥ 3 on
// both motions at 100 Hz (kernels/README.md).
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "strapbench/io/imu_file.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/reference/catalogue.hpp"
#include "strapbench/reference/generator.hpp"
#include "strapbench/validate/errors.hpp"

namespace strapbench::validate {
namespace {

struct Run {
  std::vector<Increment<double>> samples;
  std::vector<io::NavRecord> truth;
};

Run make_run(const char* motion, double rate, double duration, double t0) {
  const auto m = reference::make_motion(motion, "", nullptr);
  auto ref = reference::generate(*m, {.rate = rate, .duration = duration, .t0 = t0});
  return {io::to_increments(ref.imu, ref.truth.front().t), std::move(ref.truth)};
}

NavErrors errors(const Run& r, const std::string& kernel) {
  NavErrors e;
  EXPECT_TRUE(with_kernel(kernel, [&]<class K>() { e = max_errors<K>(r.samples, r.truth); }));
  std::printf("  %-12s att %.3e rad  vel %.3e m/s  horiz %.3e m  vert %.3e m\n", kernel.c_str(), e.att_rad,
              e.vel_mps, e.horiz_m, e.vert_m);
  return e;
}

void compare(const Run& r, const char* motion) {
  const NavErrors seed = errors(r, "seed");
  for (int n = 2; n <= 5; ++n) {
    const std::string old_name = "quat" + std::to_string(n);
    const NavErrors old = errors(r, old_name), now = errors(r, old_name + "-rot2");
    std::printf("  %s N=%d: rot2/seed vel %.3f pos %.3f att %.3f; rot2/%s vel %.4f\n", motion, n,
                now.vel_mps / seed.vel_mps, (now.horiz_m + now.vert_m) / (seed.horiz_m + seed.vert_m),
                now.att_rad / seed.att_rad, old_name.c_str(), now.vel_mps / old.vel_mps);
    EXPECT_LE(now.vel_mps, seed.vel_mps) << motion << " N=" << n;
    EXPECT_LE(now.horiz_m + now.vert_m, seed.horiz_m + seed.vert_m) << motion << " N=" << n;
    EXPECT_LT(now.vel_mps, old.vel_mps) << motion << " N=" << n;
  }
}

TEST(MultiSampleVelocity, BeatsTheSeedOnFlightAt100Hz) {
  compare(make_run("flight", 100.0, 40.0, 90.0), "flight");
}

TEST(MultiSampleVelocity, BeatsTheSeedOnScullingAt100Hz) {
  compare(make_run("sculling", 100.0, 10.0, 0.0), "sculling");
}

}  // namespace
}  // namespace strapbench::validate
