// The accuracy matrix end to end at --quick sizes: the closed-form coning drifts (α²Ω(Ωh)⁴/60 for
// one-plus-previous, ρ_N α²Ω(ΩT)^{2N} for N-sample forms, α²Ω(Ωh)²/12 uncompensated) within 5% wherever
// they should hold; the sculling drifts against theirs (theory.hpp) on the default sculling case and on one
// where the gravity reaction alone drives it (A = 0: B = −γθ0); the declared orders recovered by the fit;
// sculling orders and the rotation-term finding;
// every run the matrix claims present and finite; the Pareto front and the recommendation on synthetic data;
// a diverged run unbounded, never best, and listed in the report.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "kernel_index.hpp"
#include "strapbench/validate/analysis.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/matrix.hpp"
#include "strapbench/validate/report_files.hpp"

namespace strapbench::validate {
namespace {

using test::kernel_index;

MatrixSpec small_spec() {
  MatrixSpec s = matrix_spec("quick");
  std::vector<MotionCase> keep;
  for (const MotionCase& c : s.cases)
    if (c.id == "coning-0.02rad-2Hz" || c.id == "coning-3e-3rad-10Hz" || c.id == "sculling" ||
        c.id == "flight")
      keep.push_back(c);
  // Sculling by the gravity reaction alone: f_y = −γ sin θ, B = −γθ0; a closed form that left out the lean
  // (B = A) would predict no drift at all, one with B = A − 1.1 γθ0 a 10% larger one.
  keep.push_back({"sculling-lean", "sculling", "theta=2deg,accel=0m/s2", "sculling by gravity alone", 3.0, 0,
                  true, false, true});
  s.cases = keep;
  s.rates = {100, 200, 400, 800};
  s.nav_rates = {100, 200};
  s.kernels = {"seed", "seed-coning-none", "seed-sculling-none", "seed-rotation-exact", "quat2", "quat3"};
  return s;
}

class Matrix : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    results_ = new MatrixResults(run_matrix(small_spec()));
    analysis_ = new Analysis(analyse(*results_));
  }
  static void TearDownTestSuite() {
    delete analysis_;
    delete results_;
  }
  static MatrixResults* results_;
  static Analysis* analysis_;
};
MatrixResults* Matrix::results_ = nullptr;
Analysis* Matrix::analysis_ = nullptr;

TEST_F(Matrix, ConingDriftsMatchTheirClosedForms) {
  std::map<std::string, int> checked;
  for (const ClosedFormRow& r : analysis_->closed_forms) {
    if (r.limit != TheoryLimit::none)
      continue;
    const std::string k(kernel_table()[r.kernel].info->name);
    std::printf("  %-18s %-20s %5.0f Hz  WT=%.3f  %-22s ratio %.4f %s\n", k.c_str(),
                results_->spec.cases[r.case_index].id.c_str(), r.imu_rate, r.omega_T, r.form.c_str(), r.ratio,
                r.note.c_str());
    if (r.note.rfind("Earth-rate", 0) == 0)
      continue;  // explained apart (analysis.cpp); not the closed form's claim
    EXPECT_NEAR(r.ratio, 1.0, kClosedFormTolerance) << k << " at " << r.imu_rate << " Hz";
    ++checked[k];
  }
  // Each form is checked: the one-plus-previous, none and 2-sample at two rates at least, the 3-sample where
  // its window (α ≤ 3e-3, ΩT ≤ 0.8, above the floor) holds in this sweep (400 Hz).
  for (const char* k : {"seed", "seed-coning-none", "quat2"})
    EXPECT_GE(checked[k], 2) << k;
  EXPECT_GE(checked["quat3"], 1);
  EXPECT_EQ(analysis_->unexplained, 0);
}

TEST_F(Matrix, ScullingDriftsMatchTheirClosedForms) {
  std::map<std::pair<std::string, std::string>, int> checked;
  for (const ScullingFormRow& r : analysis_->sculling_forms) {
    const std::string k(kernel_table()[r.kernel].info->name);
    const std::string c = results_->spec.cases[r.case_index].id;
    std::printf("  %-20s %-14s %5.0f Hz  WT=%.3f  %-46s ratio %.4f  next %+.4f %s\n", k.c_str(), c.c_str(),
                r.imu_rate, r.omega_T, r.form.c_str(), r.ratio, r.next_rel, to_string(r.limit).c_str());
    if (r.limit != TheoryLimit::none)
      continue;
    EXPECT_NEAR(r.ratio, 1.0, kClosedFormTolerance) << k << " on " << c << " at " << r.imu_rate << " Hz";
    // Where the series' next term is below 0.5%, the leading term alone within 1%: a coefficient off by more
    // (1/60, the lean's γθ0, 1/12) fails here even where it would pass 5%.
    if (std::abs(r.next_rel) < 0.005) {
      EXPECT_NEAR(r.ratio, 1.0, 0.01) << k << " on " << c << " at " << r.imu_rate << " Hz";
    }
    ++checked[{k, c}];
  }
  // Every form on both cases, at two rates at least: one-plus-previous with the closed-form rotation term,
  // no sculling term, and the first-order rotation term's residual (N = 1, 2, 3).
  for (const char* k : {"seed", "seed-sculling-none", "seed-rotation-exact", "quat2", "quat3"})
    for (const char* c : {"sculling", "sculling-lean"})
      EXPECT_GE((checked[{k, c}]), 2) << k << " on " << c;
  EXPECT_EQ(analysis_->unexplained, 0);
}

TEST_F(Matrix, FittedOrdersMatchTheDeclaredOnes) {
  auto fitted = [&](const std::string& kernel, const std::string& case_id, const std::string& metric) {
    for (const OrderRow& r : analysis_->orders)
      if (r.kernel == kernel_index(kernel) && results_->spec.cases[r.case_index].id == case_id &&
          to_string(r.metric) == metric) {
        EXPECT_TRUE(r.fit.ok) << kernel << " " << case_id;
        return r;
      }
    ADD_FAILURE() << kernel << " " << case_id << " " << metric;
    return OrderRow{};
  };
  for (const char* k : {"seed", "seed-coning-none", "quat2"}) {
    const OrderRow r = fitted(k, "coning-0.02rad-2Hz", "coning_drift");
    EXPECT_NEAR(r.fit.order, r.declared, kOrderTolerance) << k;
    EXPECT_FALSE(r.flagged) << k;
  }
  // Sculling: the closed-form rotation term gives the declared 4; the classical ½Δθ×Δv leaves a second-order
  // term that dominates, and the report says so.
  const OrderRow exact = fitted("seed-rotation-exact", "sculling", "dv_drift");
  EXPECT_NEAR(exact.fit.order, 4.0, kOrderTolerance);
  const OrderRow seed = fitted("seed", "sculling", "dv_drift");
  EXPECT_NEAR(seed.fit.order, 2.0, kOrderTolerance);
  EXPECT_TRUE(seed.flagged);
  EXPECT_NE(seed.note.find("rotation term"), std::string::npos) << seed.note;
}

TEST_F(Matrix, EveryClaimedRunIsPresentAndFinite) {
  const MatrixSpec& s = results_->spec;
  std::set<std::tuple<int, int, double>> have;
  for (const RunResult& r : results_->runs) {
    have.insert({r.kernel, r.case_index, r.imu_rate});
    const NavMetrics& n = r.nav;
    for (double x :
         {n.att_rad.max, n.att_rad.rms, n.att_rad.final, n.heading_rad.max, n.vel_mps.max, n.vel_mps.rms,
          n.horiz_m.max, n.vert_m.max, n.att_drift_deg_h, n.vel_drift_mps_h, r.flops_per_second,
          r.algorithm.coning_drift_radps, r.algorithm.dv_drift_mps2, r.algorithm.att_update_drift_radps})
      EXPECT_TRUE(std::isfinite(x));
    EXPECT_TRUE(n.finite);
    EXPECT_GT(n.updates, 0);
    EXPECT_GT(r.flops_per_second, 0);
  }
  for (int k : results_->kernels)
    for (std::size_t c = 0; c < s.cases.size(); ++c) {
      for (double rate : s.rates)
        EXPECT_TRUE(have.count({k, int(c), rate})) << k << " " << c << " " << rate;
      for (double nav : s.nav_rates)
        EXPECT_TRUE(have.count({k, int(c), nav * kernel_table()[k].info->samples}))
            << k << " " << c << " " << nav;
    }
  EXPECT_EQ(results_->kernels.size(), 6u);
}

TEST(Analysis, ParetoFrontAndRecommendationOnSyntheticRuns) {
  MatrixResults m;
  m.spec.cases = {{"c", "stationary", "", "", 1.0}};
  m.spec.rates = {100};
  // (cost, att error, vel error): 0 and 2 are on the attitude front, 1 is beaten by 0 in both.
  const double runs[][3] = {{1.0, 1e-5, 1e-3}, {2.0, 2e-5, 1e-2}, {3.0, 1e-7, 1e-5}, {4.0, 1e-7, 1e-6}};
  for (const auto& x : runs) {
    RunResult r;
    r.kernel = 0;
    r.imu_rate = r.nav_rate = 100;
    r.flops_per_second = x[0];
    r.nav.att_rad.max = x[1];
    r.nav.vel_mps.max = x[2];
    m.runs.push_back(r);
  }
  const Analysis a = analyse(m);
  EXPECT_EQ(a.pareto_att[0], (std::vector<int>{0, 2}));
  EXPECT_EQ(a.pareto_vel[0], (std::vector<int>{0, 2, 3}));
  ASSERT_EQ(a.recommendations.size(), 3u);
  EXPECT_EQ(a.recommendations[0].run, 0);   // 1e-4 rad, 1e-2 m/s: the cheapest
  EXPECT_EQ(a.recommendations[1].run, 2);   // 1e-6 rad, 1e-4 m/s
  EXPECT_EQ(a.recommendations[2].run, -1);  // 1e-8 rad: none
}

TEST(NavAccumulator, ADivergedRunIsUnboundedFromItsFirstNonFiniteEpoch) {
  NavAccumulator acc(3, 0);
  const double nan = std::nan("");
  acc.add(1.0, {1e-3, 1e-3, 1e-2, 1.0, 1.0});
  acc.add(2.0, {nan, 1e-3, nan, nan, nan});  // std::max(1e-3, NaN) is 1e-3: the maxima alone hide it
  acc.add(3.0, {2e-3, 2e-3, 2e-2, 2.0, 2.0});
  const NavMetrics n = acc.finish(3.0);
  EXPECT_FALSE(n.finite);
  EXPECT_EQ(n.nonfinite_t, 2.0);
  for (double x :
       {n.att_rad.max, n.att_rad.rms, n.vel_mps.max, n.horiz_m.final, n.vert_m.max, n.att_drift_deg_h})
    EXPECT_EQ(x, std::numeric_limits<double>::infinity());
}

TEST(Analysis, ADivergedRunIsNeitherBestNorRecommendedAndTheReportListsIt) {
  MatrixResults m;
  m.spec.preset = "synthetic";
  m.spec.cases = {{"c", "stationary", "", "", 1.0}};
  m.spec.rates = {100};
  m.spec.nav_rates = {100};
  const int seed = kernel_index("seed"), quat4 = kernel_index("quat4");
  m.kernels = {seed, quat4};
  for (int k : {seed, quat4}) {
    NavAccumulator acc(2, 0);
    acc.add(0.5, {1e-6, 1e-6, 1e-5, 1e-4, 1e-4});
    acc.add(0.75, {k == quat4 ? std::nan("") : 1e-6, 1e-6, 1e-5, 1e-4, 1e-4});  // quat4 diverges at 0.75 s
    RunResult r;
    r.kernel = k;
    r.imu_rate = r.nav_rate = 100;
    r.imu_view = r.nav_view = true;
    r.flops_per_second = k == quat4 ? 1.0 : 2.0;  // the diverged run is the cheaper
    r.nav = acc.finish(1.0);
    m.runs.push_back(r);
  }
  const Analysis a = analyse(m);
  for (const Recommendation& rec : a.recommendations)
    EXPECT_NE(rec.run, 1) << rec.need;
  ASSERT_FALSE(a.recommendations.empty());
  EXPECT_EQ(a.recommendations[0].run, 0);
  const std::string md = report_markdown(m, a, ReportContext{"strapbench report", "test", {}, {}, "none"});
  const auto section = md.find("## Runs that went non-finite");
  ASSERT_NE(section, std::string::npos);
  EXPECT_NE(md.find("| quat4 | c | 100 | 0.75 |", section), std::string::npos) << md.substr(section, 600);
  EXPECT_EQ(md.find("| seed | c | 100 |", section), std::string::npos);
  // The headline's best attitude is the seed's finite run, not the diverged one.
  EXPECT_NE(md.find("(seed)"), std::string::npos);
}

}  // namespace
}  // namespace strapbench::validate
