#include <cmath>

#include <gtest/gtest.h>

#include "strapbench/earth/local_terms.hpp"
#include "test_support.hpp"

namespace strapbench {
namespace {

using test::kDeg;

TEST(Wgs84, RadiiAtEquatorAndPole) {
  const auto eq = wgs84::radii(0.0);
  EXPECT_DOUBLE_EQ(eq.R_N, wgs84::kA);
  EXPECT_DOUBLE_EQ(eq.R_M, wgs84::kA * (1 - wgs84::kE2));
  const auto pole = wgs84::radii(M_PI / 2);
  // At the pole both radii equal a² / b.
  EXPECT_NEAR(pole.R_N, wgs84::kA * wgs84::kA / wgs84::kB, 1e-6);
  EXPECT_NEAR(pole.R_M, wgs84::kA * wgs84::kA / wgs84::kB, 1e-6);
}

TEST(Wgs84, NormalGravityHasTheFreeAirGradient) {
  // Free-air gradient ≈ −3.086e-6 s⁻² at mid latitude. The published values of γ (TR8350.2) are checked in
  // wgs84_published_test.cpp.
  const double grad = (wgs84::gravity(45 * kDeg, 1000.0) - wgs84::gravity(45 * kDeg, 0.0)) / 1000.0;
  EXPECT_NEAR(grad, -3.0855e-6, 2e-9);
}

TEST(Wgs84, SeedWorkedExampleGyroReadsTheNavigationFrameRate) {
  // NOTES.md §3: b aligned with NED over a sphere of radius R reads ω_N = v_E/(R+h) + ω_e cos φ,
  // ω_E = −v_N/(R+h), ω_D = −v_E tan φ/(R+h) − ω_e sin φ. On a sphere R_M = R_N = R.
  const double R = 6371000.0, h = 1234.0, lat = 37.5 * kDeg, vN = 120.0, vE = -45.0;
  const Vec3<double> v{vN, vE, 3.0};
  const wgs84::Radii<double> sphere{R, R};
  const double s = std::sin(lat), c = std::cos(lat);
  const Vec3<double> w = wgs84::w_ie_n(s, c) + wgs84::w_en_n(v, s, c, h, sphere);
  EXPECT_NEAR(w.x, vE / (R + h) + wgs84::kOmegaE * std::cos(lat), 1e-18);
  EXPECT_NEAR(w.y, -vN / (R + h), 1e-18);
  EXPECT_NEAR(w.z, -vE * std::tan(lat) / (R + h) - wgs84::kOmegaE * std::sin(lat), 1e-18);
}

TEST(Wgs84, LocalEarthIsConsistentWithItsPieces) {
  const Vec3<double> v{10.0, 20.0, -1.0};
  const auto e = local_earth(0.7, 500.0, v);
  EXPECT_DOUBLE_EQ(e.sin_lat, std::sin(0.7));
  EXPECT_DOUBLE_EQ(e.radii.R_M, wgs84::radii(0.7).R_M);
  EXPECT_DOUBLE_EQ(e.gravity, wgs84::gravity(0.7, 500.0));
  EXPECT_NEAR(e.w_en_n.y, -10.0 / (e.radii.R_M + 500.0), 1e-20);
}

}  // namespace
}  // namespace strapbench
