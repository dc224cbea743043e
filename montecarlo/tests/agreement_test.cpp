// The acceptance of issue 15: over 10 minutes of cruise and of drive with the tactical grade, the Monte
// Carlo's sample σ of horizontal position, velocity and attitude agree with the error-state model's √P
// within the family-wise 99% χ² interval for that N, at every output second (montecarlo/run.hpp states it).
#include <gtest/gtest.h>

#include <cstdio>

#include "strapbench/lane/lane.hpp"  // STRAPBENCH_ASAN
#include "strapbench/montecarlo/run.hpp"

namespace strapbench::montecarlo {
namespace {

TEST(Chi2Quantile, MatchesPublishedTables) {
  // NIST/SEMATECH e-Handbook 1.3.6.7.4 (upper and lower critical values of χ², ν = 100). Wilson–Hilferty
  // is off by 0.024 (1.7e-4 relative) in the 0.5% tails at ν = 100 (and less for larger ν): bound 0.03.
  EXPECT_NEAR(chi2_quantile(0.995, 100.0), 140.169, 0.03);
  EXPECT_NEAR(chi2_quantile(0.005, 100.0), 67.328, 0.03);
  EXPECT_NEAR(chi2_quantile(0.95, 100.0), 124.342, 0.01);
  EXPECT_NEAR(chi2_quantile(0.05, 100.0), 77.929, 0.01);
}

class Agreement : public ::testing::TestWithParam<const char*> {};

TEST_P(Agreement, TacticalGradeSigmaMatchesSqrtPForTenMinutes) {
  Options opt;
  opt.motion = GetParam();
  opt.duration = 600.0;
  opt.rate = 100.0;
  opt.grade = sensors::load_imu_grade("tactical");
  // Under AddressSanitizer (a tenth of the speed) fewer vehicles: the interval widens with them, as stated.
#if defined(STRAPBENCH_ASAN)  // strapbench/lane/lane.hpp
  opt.n = 256;
#else
  opt.n = 2048;
#endif
  opt.seed = 15;
  opt.threads = 1;
  opt.every = 10.0;
  opt.progress = false;
  const Result r = run(opt);
  double lo = 1e9, hi = 0;
  for (std::size_t i = 1; i < r.t.size(); ++i)
    for (int c : kChecked) {
      const double q = r.sigma_mc[i][c] / r.sigma_p[i][c];
      lo = std::min(lo, q), hi = std::max(hi, q);
    }
  const std::size_t last = r.t.size() - 1;
  std::printf(
      "[ measured ] %s, N = %zu, 600 s: sigma_MC/sqrt(P) from %.4f to %.4f over %zu checks, bound [%.4f, "
      "%.4f]; at 600 s: dr_N %.1f/%.1f m, dv_E %.3f/%.3f m/s, phi_D %.2e/%.2e rad\n",
      opt.motion.c_str(), opt.n, lo, hi, r.checks, r.ratio_lo, r.ratio_hi, r.sigma_mc[last][0],
      r.sigma_p[last][0], r.sigma_mc[last][4], r.sigma_p[last][4], r.sigma_mc[last][8], r.sigma_p[last][8]);
  EXPECT_EQ(r.outside, 0u) << "first at t = " << r.first_outside_t << " s, " << r.first_outside_component;
  // σ grows from zero: the test is not a comparison of two zeros
  EXPECT_GT(r.sigma_p[last][0], 10.0);
  EXPECT_GT(r.sigma_p[last][8], 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Motions, Agreement, ::testing::Values("cruise", "drive"),
                         [](const auto& p) { return std::string(p.param); });

}  // namespace
}  // namespace strapbench::montecarlo
