// The Earth model against published numbers, not against itself. Every expected value is a literal:
// - "TR8350.2": NIMA TR8350.2, 3rd ed. (2000), Tables 3.1 (defining), 3.3 (derived geometric) and 3.4
//   (derived physical constants); the same values are in NGA.STND.0036. Tolerances are half a unit of the
//   table's last printed digit (plus the double rounding of the value itself).
// - "50-digit": radii of curvature at intermediate latitudes, evaluated in 50-digit decimal arithmetic from
//   TR8350.2's a and 1/f (R_N = a/√(1 − e² sin²φ), R_M = a(1 − e²)/(1 − e² sin²φ)^{3/2}) and printed to
//   1e-9 m; the tests allow 1e-8 m (≈ 10 ulp of R, for the double evaluation).
// The project's constants and functions are only ever the measured side.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "strapbench/earth/local_terms.hpp"
#include "test_support.hpp"

namespace strapbench {
namespace {

using test::kDeg;

// Half a unit in the last printed digit, plus a few ulp of the value (for values with 16+ digits printed).
double half_unit(double last_digit, double value) {
  return 0.5 * last_digit + 4e-16 * std::abs(value);
}

void expect_published(const char* what, double measured, double published, double last_digit) {
  const double tol = half_unit(last_digit, published);
  std::printf("  %-28s measured %.17g published %.17g |diff| %.2e tol %.2e (%.2g of tol)\n", what, measured,
              published, std::abs(measured - published), tol, std::abs(measured - published) / tol);
  EXPECT_NEAR(measured, published, tol) << what;
}

TEST(Wgs84Published, DefiningConstantsAreTheStandardsOwn) {
  // TR8350.2 Table 3.1: a = 6378137.0 m, 1/f = 298.257223563, ω = 7292115.0e-11 rad/s,
  // GM = 3986004.418e8 m³/s².
  expect_published("a [m]", wgs84::kA, 6378137.0, 0.1);
  expect_published("1/f", 1.0 / wgs84::kF, 298.257223563, 1e-9);
  expect_published("omega_e [rad/s]", wgs84::kOmegaE, 7292115.0e-11, 0.1e-11);
  expect_published("GM [m3/s2]", wgs84::kGM, 3986004.418e8, 0.001e8);
}

TEST(Wgs84Published, DerivedGeometricConstantsMatchTable33) {
  // TR8350.2 Table 3.3.
  expect_published("b [m]", wgs84::kB, 6356752.3142, 1e-4);
  expect_published("e^2", wgs84::kE2, 6.69437999014e-3, 1e-14);
  expect_published("f", wgs84::kF, 3.35281066474748072e-3, 1e-20);  // 1/298.257223563, 18 digits
  expect_published("e'^2 = e^2/(1-e^2)", wgs84::kE2 / (1.0 - wgs84::kE2), 6.73949674228e-3, 1e-14);
  expect_published("c = a^2/b [m]", wgs84::kA * wgs84::kA / wgs84::kB, 6399593.6258, 1e-4);
}

TEST(Wgs84Published, RadiiOfCurvatureAtTheEquatorThePoleAndBetween) {
  // The equator's meridian radius and the polar radius of curvature are TR8350.2's (Table 3.3: M_0 =
  // 6335439.327 m, c = 6399593.6258 m; R_N at the equator is a).
  const auto eq = wgs84::radii(0.0);
  expect_published("R_M(0) [m]", eq.R_M, 6335439.327, 1e-3);
  expect_published("R_N(0) [m]", eq.R_N, 6378137.0, 1e-6);
  const auto pole = wgs84::radii_from_sin(1.0);
  expect_published("R_M(90) [m]", pole.R_M, 6399593.6258, 1e-4);
  expect_published("R_N(90) [m]", pole.R_N, 6399593.6258, 1e-4);
  // 50-digit values (see the header); sin φ from libm is within 1 ulp, which moves R by < 1e-10 m.
  struct Row {
    double lat_deg, R_N, R_M;
  };
  for (const Row& r :
       {Row{15.0, 6379567.582029024, 6339703.299043838}, Row{30.0, 6383480.917690109, 6351377.103715514},
        Row{45.0, 6388838.290121148, 6367381.815619549}, Row{60.0, 6394209.173847894, 6383453.857229077},
        Row{75.0, 6398149.532267078, 6395262.322806857}}) {
    const auto m = wgs84::radii(r.lat_deg * kDeg);
    char name[64];
    std::snprintf(name, sizeof name, "R_N(%g) [m]", r.lat_deg);
    expect_published(name, m.R_N, r.R_N, 2e-8);
    std::snprintf(name, sizeof name, "R_M(%g) [m]", r.lat_deg);
    expect_published(name, m.R_M, r.R_M, 2e-8);
  }
}

TEST(Wgs84Published, EarthRateInNedIsOmegaCosAndMinusOmegaSin) {
  // ω_ie^n = (ω cos φ, 0, −ω sin φ) with TR8350.2's ω; at 45° both components are ω/√2.
  const double s = std::sin(45 * kDeg), c = std::cos(45 * kDeg);
  const Vec3<double> w = wgs84::w_ie_n(s, c);
  expect_published("w_ie_n.N(45) [rad/s]", w.x, 7292115.0e-11 * M_SQRT1_2, 1e-20);
  EXPECT_EQ(w.y, 0.0);
  expect_published("w_ie_n.D(45) [rad/s]", w.z, -7292115.0e-11 * M_SQRT1_2, 1e-20);
}

}  // namespace
}  // namespace strapbench
