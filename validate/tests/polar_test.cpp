// The report's polar section (issue 20) on a few kernels, --quick lengths: the wander-azimuth kernel flies
// through the pole with errors like a mid-latitude cruise of the same length, the NED kernels fail at the
// crossing or (fiter) go non-finite within the mechanize bound, and round the pole the NED attitude error
// is the singularity's, not the motion's.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "kernel_index.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/polar_table.hpp"

namespace strapbench::validate {
namespace {

using test::kernel_index;

const PolarRun& run(const PolarResults& r, const std::string& kernel, const std::string& id) {
  for (const PolarRun& x : r.runs)
    if (x.kernel == kernel_index(kernel) && x.case_id == id)
      return x;
  ADD_FAILURE() << kernel << " " << id;
  return r.runs.front();
}

TEST(Polar, TheWanderKernelCrossesThePoleAsACruiseAndTheNedKernelsDoNot) {
  const PolarResults r =
      run_polar({kernel_index("seed"), kernel_index("seed-wander"), kernel_index("fiter8")}, true, nullptr);
  const PolarRun &w = run(r, "seed-wander", "transpolar"), &wc = run(r, "seed-wander", "cruise-45");
  std::printf(
      "[ measured ] seed-wander: transpolar %.2e m, %.2e m/s, %.2e rad; cruise-45 %.2e m, %.2e m/s, %.2e "
      "rad\n",
      w.pos_max_m, w.vel_max_mps, w.att_max_rad, wc.pos_max_m, wc.vel_max_mps, wc.att_max_rad);
  ASSERT_TRUE(w.finite);
  // Errors of the same size as the mid-latitude cruise (measured: below it in each).
  EXPECT_LT(w.pos_max_m, 3 * wc.pos_max_m);
  EXPECT_LT(w.vel_max_mps, 3 * wc.vel_max_mps);
  EXPECT_LT(w.att_max_rad, 3 * wc.att_max_rad);

  // The seed is at its mid-latitude accuracy 100 m before the pole and loses it at the crossing.
  const PolarRun &s = run(r, "seed", "transpolar"), &sc = run(r, "seed", "cruise-45");
  std::printf("[ measured ] seed: 100 m before the pole %.2e m, transpolar %.2e m, cruise-45 %.2e m\n",
              s.pos_before_pole_m, s.pos_max_m, sc.pos_max_m);
  EXPECT_LT(s.pos_before_pole_m, sc.pos_max_m);
  EXPECT_GT(s.pos_max_m, 1e6 * s.pos_before_pole_m);
  // fiter8 (1/cos φ in its position iteration) goes non-finite inside the 1000 m that mechanize enforces.
  const PolarRun& f = run(r, "fiter8", "transpolar");
  EXPECT_FALSE(f.finite);
  EXPECT_LT(f.nonfinite_distance_m, KernelInfo::kNedPoleDistance);
  EXPECT_GT(f.nonfinite_distance_m, 0.0);

  // Round the pole at 10 m: the NED attitude error is the singularity's (the wander kernel, same motion,
  // has none); at 1 km the seed is still within a few times the wander kernel's position error.
  const PolarRun &s10 = run(r, "seed", "pole-circle-10m"), &w10 = run(r, "seed-wander", "pole-circle-10m");
  std::printf("[ measured ] pole-circle 10 m: attitude seed %.2e rad, seed-wander %.2e rad\n",
              s10.att_max_rad, w10.att_max_rad);
  EXPECT_GT(s10.att_max_rad, 1e4 * w10.att_max_rad);
  EXPECT_LT(run(r, "seed", "pole-circle-1000m").pos_max_m,
            3 * run(r, "seed-wander", "pole-circle-1000m").pos_max_m);
  // At rest on the pole every kernel is at rounding in position.
  EXPECT_LT(run(r, "seed-wander", "pole-rest").pos_max_m, 1e-9);
  EXPECT_LT(run(r, "seed-wander", "pole-rest").att_max_rad, 1e-15);

  const std::string md = polar_markdown(r);
  EXPECT_NE(md.find("| seed-wander | yes |"), std::string::npos);
  EXPECT_NE(md.find("| seed | no |"), std::string::npos);
  EXPECT_EQ(md.find("nan"), std::string::npos);
}

}  // namespace
}  // namespace strapbench::validate
