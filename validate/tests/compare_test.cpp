// strapbench compare against what its errors must be: zero for a file against itself, the offset put in
// for a shifted copy, zero again for truth of a motion linear in time matched at times between its epochs.
#include <cmath>

#include <gtest/gtest.h>

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/validate/compare.hpp"

namespace strapbench::validate {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// A motion linear in time: latitude, longitude, height, and yaw at constant rates; constant velocity.
io::NavRecord linear(double t) {
  return {t,    30.0 + 1e-4 * t, 179.9995 + 2e-4 * t, 100.0 + 3.0 * t, 11.0, 19.0, -3.0, 2.0,
          -1.0, 10.0 + 0.5 * t};
}
std::vector<io::NavRecord> track(double t0, double t1, double dt) {
  std::vector<io::NavRecord> r;
  for (double t = t0; t <= t1 + 1e-12; t += dt)
    r.push_back(linear(t));
  return r;
}

TEST(Compare, AFileAgainstItselfIsZeroEverywhere) {
  const auto truth = track(0, 10, 0.5);
  const Comparison c = compare(truth, truth, "a", "a");
  EXPECT_EQ(c.exact, truth.size());
  EXPECT_EQ(c.interpolated + c.outside, 0u);
  // Differences of equal numbers are exactly zero; the rotation angle comes from q* ⊗ q, whose vector
  // part is rounding (2e-17 here), not exactly zero.
  for (int i = 0; i < kCompareFields; ++i)
    EXPECT_LE(c.summary.max_abs[std::size_t(i)], i == 6 ? 1e-15 : 0.0) << kCompareNames[std::size_t(i)];
}

TEST(Compare, AShiftedCopyGivesTheOffsetPutIn) {
  const auto truth = track(0, 10, 1.0);
  auto nav = truth;
  for (auto& r : nav)
    r.lat_deg += 1e-5, r.h += 10.0, r.v_E -= 0.25, r.yaw_deg += 0.5, r.lon_deg -= 2e-5;
  const Comparison c = compare(nav, truth, "nav", "truth");
  for (const EpochError& e : c.epochs) {
    const io::NavRecord t = linear(e.t);
    const auto radii = wgs84::radii(t.lat_deg * kDeg);
    EXPECT_NEAR(e.north_m, 1e-5 * kDeg * (radii.R_M + t.h), 1e-7);
    // Across the date line (179.9995° + 2e-4°/s passes 180° at 2.5 s): still −2e-5°, not 360°.
    EXPECT_NEAR(e.east_m, -2e-5 * kDeg * (radii.R_N + t.h) * std::cos(t.lat_deg * kDeg), 1e-7);
    EXPECT_NEAR(e.down_m, -10.0, 1e-9);
    EXPECT_NEAR(e.v_E, -0.25, 1e-14);
    EXPECT_EQ(e.v_N, 0.0);
    EXPECT_NEAR(e.heading_deg, 0.5, 1e-12);
    // A change of yaw alone is a rotation about down by that angle, whatever roll and pitch are.
    EXPECT_NEAR(e.att_rad, 0.5 * kDeg, 1e-13);
  }
  EXPECT_NEAR(c.summary.final[2], -10.0, 1e-9);
  EXPECT_NEAR(c.summary.rms[4], 0.25, 1e-14);  // v_E: the RMS of a constant −0.25
}

TEST(Compare, TruthOfALinearMotionInterpolatesExactlyBetweenItsEpochs) {
  const auto truth = track(0, 10, 1.0);
  std::vector<io::NavRecord> nav = track(0.25, 9.75, 0.5);  // between truth epochs, and at some (.75 + .25)
  nav.push_back(linear(10.5));                              // beyond the truth's span: counted, left out
  const Comparison c = compare(nav, truth, "nav", "truth");
  EXPECT_EQ(c.outside, 1u);
  EXPECT_EQ(c.interpolated, nav.size() - 1);
  EXPECT_EQ(c.exact, 0u);
  EXPECT_LT(c.summary.max_abs[0], 1e-6);  // lat linear to rounding of ~30° in degrees: 3.6e-15° ≈ 4e-10 m
  EXPECT_LT(c.summary.max_abs[1], 1e-6);
  EXPECT_LT(c.summary.max_abs[2], 1e-9);
  // Yaw at a constant rate about the down axis, roll and pitch fixed: slerp follows it exactly.
  EXPECT_LT(c.summary.max_abs[6], 1e-12);
  EXPECT_LT(c.summary.max_abs[9], 1e-10);
}

TEST(Compare, NoOverlapOrTimeNotIncreasingIsANamedError) {
  const auto truth = track(0, 10, 1.0);
  try {
    compare(track(20, 30, 1.0), truth, "late.nav", "truth.txt");
    ADD_FAILURE() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("late.nav: no epoch lies within the time span of truth.txt"),
              std::string::npos)
        << e.what();
  }
  auto bad = truth;
  bad[3].t = bad[2].t;
  try {
    compare(bad, truth, "bad.nav", "truth.txt");
    ADD_FAILURE() << "no error";
  } catch (const io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.nav:4: field 1 (time)"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace strapbench::validate
