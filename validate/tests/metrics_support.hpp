// Bit-for-bit comparison of two runs' metrics, for the tests that check one route against another (the
// batch engine's lanes, a plugin's ABI) rather than against the truth.
#pragma once

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "strapbench/validate/nav_metrics.hpp"

namespace strapbench::validate::testing {

inline bool same(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

inline void expect_same(const ErrorStats& a, const ErrorStats& b, const char* what,
                        const std::string& where) {
  EXPECT_TRUE(same(a.max, b.max) && same(a.rms, b.rms) && same(a.final, b.final)) << what << " " << where;
}

/// Every statistic, drift and series point of `b` equals `a`'s bit for bit.
inline void expect_same_metrics(const NavMetrics& a, const NavMetrics& b, const std::string& where) {
  expect_same(a.att_rad, b.att_rad, "att", where);
  expect_same(a.heading_rad, b.heading_rad, "heading", where);
  expect_same(a.vel_mps, b.vel_mps, "vel", where);
  expect_same(a.horiz_m, b.horiz_m, "horiz", where);
  expect_same(a.vert_m, b.vert_m, "vert", where);
  EXPECT_TRUE(same(a.att_drift_deg_h, b.att_drift_deg_h) && same(a.vel_drift_mps_h, b.vel_drift_mps_h) &&
              same(a.heading_drift_deg_h, b.heading_drift_deg_h) &&
              same(a.horiz_drift_m_h, b.horiz_drift_m_h))
      << where;
  EXPECT_EQ(a.updates, b.updates) << where;
  EXPECT_GT(b.updates, 0) << where;
  EXPECT_EQ(a.finite, b.finite) << where;
  ASSERT_EQ(a.series.size(), b.series.size()) << where;
  for (std::size_t k = 0; k < b.series.size(); ++k)
    EXPECT_TRUE(same(a.series[k].t, b.series[k].t) && same(a.series[k].att_rad, b.series[k].att_rad) &&
                same(a.series[k].vel_mps, b.series[k].vel_mps) && same(a.series[k].pos_m, b.series[k].pos_m))
        << where << " series " << k;
}

}  // namespace strapbench::validate::testing
