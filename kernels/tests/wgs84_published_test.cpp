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

TEST(Wgs84Published, KernelsSeriesRadiiAndReciprocalsMatchThe50DigitValues) {
  // local_earth's radii come from the binomial series for 1/w (no square root), and its 1/(R_M + h) and
  // 1/((R_N + h) cos φ) from one shared division: both held to the same 50-digit values as the closed form
  // (the reciprocals to 8 ulp: the printed radii carry 1e-9 m, 1.6e-16 relative, and cos φ one rounding).
  struct Row {
    double lat_deg, R_N, R_M;
  };
  for (const Row& r :
       {Row{0.0, 6378137.0, 6335439.32729282}, Row{15.0, 6379567.582029024, 6339703.299043838},
        Row{30.0, 6383480.917690109, 6351377.103715514}, Row{45.0, 6388838.290121148, 6367381.815619549},
        Row{60.0, 6394209.173847894, 6383453.857229077}, Row{75.0, 6398149.532267078, 6395262.322806857},
        Row{90.0, 6399593.625758493, 6399593.625758493}}) {
    const double lat = r.lat_deg * kDeg;
    const LocalEarth<double> e = local_earth(lat, 0.0, Vec3<double>::zero());
    char name[64];
    std::snprintf(name, sizeof name, "series R_N(%g) [m]", r.lat_deg);
    expect_published(name, e.radii.R_N, r.R_N, 2e-8);
    std::snprintf(name, sizeof name, "series R_M(%g) [m]", r.lat_deg);
    expect_published(name, e.radii.R_M, r.R_M, 2e-8);
    EXPECT_NEAR(e.inv_b * r.R_M, 1.0, 8 * 1.1e-16) << r.lat_deg;
    if (r.lat_deg < 90.0) {  // cos 90° is 6e-17 in double: 1/((R_N + h) cos φ) is then ~2.6e9, meaningless
      EXPECT_NEAR(e.inv_ac * r.R_N * std::cos(lat), 1.0, 8 * 1.1e-16) << r.lat_deg;
    }
  }
  // The series itself against (1 − e² s²)^{−1/2} in long double over the whole range of sin φ.
  double worst = 0.0;
  for (int i = 0; i <= 1000; ++i) {
    const double s = -1.0 + 2.0 * i / 1000.0;
    const long double exact = 1.0L / std::sqrt(1.0L - (long double)wgs84::kE2 * s * s);
    worst = std::max(worst, double(std::abs(wgs84::inv_w_from_sin(s) - exact) / exact));
  }
  std::printf("  series 1/w: worst relative error %.2e over sin(lat) in [-1, 1]\n", worst);
  EXPECT_LT(worst, 2.3e-16);
}

TEST(Wgs84Published, EarthRateInNedIsOmegaCosAndMinusOmegaSin) {
  // ω_ie^n = (ω cos φ, 0, −ω sin φ) with TR8350.2's ω; at 45° both components are ω/√2.
  const double s = std::sin(45 * kDeg), c = std::cos(45 * kDeg);
  const Vec3<double> w = wgs84::w_ie_n(s, c);
  expect_published("w_ie_n.N(45) [rad/s]", w.x, 7292115.0e-11 * M_SQRT1_2, 1e-20);
  EXPECT_EQ(w.y, 0.0);
  expect_published("w_ie_n.D(45) [rad/s]", w.z, -7292115.0e-11 * M_SQRT1_2, 1e-20);
}

TEST(Wgs84Published, NormalGravityOnTheEllipsoidMatchesTable34) {
  // TR8350.2 Table 3.4: γ_e = 9.7803253359 m/s², γ_p = 9.8321849378 m/s² (printed to 1e-10 m/s²).
  expect_published("gamma_e [m/s2]", wgs84::gravity_from_sin(0.0, 0.0), 9.7803253359, 1e-10);
  // The model takes the table's k = 0.00193185265241 (printed to 1e-14): γ_e (1 + k)/√(1 − e²) =
  // 9.832184937859, one unit of γ_p's last printed digit (the table rounds γ_p and k separately; computed
  // from the defining constants γ_p is 9.83218493786, e.g. Boule's WGS84 prints 9.8321849379). So the
  // poles are held to one unit, the equator to half of one.
  expect_published("gamma_p [m/s2]", wgs84::gravity_from_sin(1.0, 0.0), 9.8321849378, 2e-10);
  expect_published("gamma_-p [m/s2]", wgs84::gravity_from_sin(-1.0, 0.0), 9.8321849378, 2e-10);
}

// Somigliana's closed form (TR8350.2 eq. 4-1) with the standard's printed γ_e, k and e², and its second-order
// height expansion (eq. 4-3) with a, 1/f, ω and GM of Table 3.1: written here from the standard's literals,
// in the closed form the model does not use (a square root, not a series).
double somigliana_tr8350(double lat, double h) {
  const double a = 6378137.0, f = 1.0 / 298.257223563, w = 7292115.0e-11, GM = 3986004.418e8;
  const double gamma_e = 9.7803253359, k = 0.00193185265241, e2 = 6.69437999014e-3;
  const double b = a * (1.0 - f), m = w * w * a * a * b / GM;
  const double s2 = std::sin(lat) * std::sin(lat);
  const double gamma_0 = gamma_e * (1.0 + k * s2) / std::sqrt(1.0 - e2 * s2);
  return gamma_0 * (1.0 - 2.0 / a * (1.0 + f + m - 2.0 * f * s2) * h + 3.0 * h * h / (a * a));
}

TEST(Wgs84Published, NormalGravityAtLatitudesAndHeightsIsSomiglianaWithTheSecondOrderHeightTerm) {
  // The series' own truncation is c_7 γ ≈ 1.6e-15 m/s²; e² printed to 12 digits moves the closed form by
  // ≤ 2e-16 relative; double rounding of ≈ 20 operations, a few ulp of γ (1.8e-15 m/s²) on each side: bound
  // 2e-14 m/s² (≈ 10 ulp). A coefficient
  // changed in its 5th significant digit moves γ by ≥ 1e-13 m/s² where tested (c_5 at the pole, the
  // smallest that matters: 4.4e-12 · 1e-4 · 9.8 = 4e-15, is below rounding and not a test target).
  const double bound = 2e-14;
  double worst = 0.0;
  for (double lat_deg : {0.0, 10.0, 30.0, 45.0, 60.0, 80.0, 89.0, 90.0, -45.0})
    for (double h : {0.0, 100.0, 1000.0, 5000.0, 10000.0, 20000.0, -400.0}) {
      const double lat = lat_deg * kDeg;
      const double e = std::abs(wgs84::gravity(lat, h) - somigliana_tr8350(lat, h));
      worst = std::max(worst, e);
      EXPECT_LT(e, bound) << lat_deg << " deg, " << h << " m";
    }
  std::printf("  worst |gravity - Somigliana(4-1) x height(4-3)| = %.2e m/s2, bound %.0e (%.2f of it)\n",
              worst, bound, worst / bound);
  // 50-digit values of the same closed form (TR8350.2's γ_e, k, a, 1/f, ω, GM; e² from a and 1/f), printed
  // to 1e-14 m/s²; they pin the closed form above as well as the model.
  struct Row {
    double lat_deg, h, gamma;
  };
  for (const Row& r : {Row{45.0, 0.0, 9.80619776937324}, Row{45.0, 1000.0, 9.80311294355269},
                       Row{45.0, 20000.0, 9.74477605364796}, Row{0.0, 20000.0, 9.71886002384563},
                       Row{90.0, 5000.0, 9.81678612024960}, Row{30.0, 10000.0, 9.76245326860965}}) {
    char name[64];
    std::snprintf(name, sizeof name, "gamma(%g deg, %g m)", r.lat_deg, r.h);
    expect_published(name, wgs84::gravity(r.lat_deg * kDeg, r.h), r.gamma, 2e-14);
  }
}

TEST(Wgs84Published, FreeAirGradientIsTheStandardsSecondOrderTerm) {
  // ∂γ/∂h at h = 0 is −(2γ_0/a)(1 + f + m − 2f sin²φ): −3.0877e-6 s⁻² at the equator, −3.0855e-6 at 45°
  // (the textbook free-air gradient, ≈ −0.3086 mGal/m), and the curvature ∂²γ/∂h² = 6γ_0/a², from the
  // exact polynomial in h by central differences (exact to rounding for a quadratic).
  for (double lat_deg : {0.0, 45.0, 90.0}) {
    const double lat = lat_deg * kDeg, d = 1000.0;
    const double gp = wgs84::gravity(lat, d), g0 = wgs84::gravity(lat, 0.0), gm = wgs84::gravity(lat, -d);
    const double grad = (gp - gm) / (2 * d), curv = (gp - 2 * g0 + gm) / (d * d);
    const double f = 1.0 / 298.257223563, m = 0.00344978650684, a = 6378137.0;  // m: TR8350.2 Table 3.4
    const double s2 = std::sin(lat) * std::sin(lat);
    const double grad_expected = -2.0 * g0 / a * (1.0 + f + m - 2.0 * f * s2),
                 curv_expected = 6.0 * g0 / (a * a);
    std::printf("  %4.0f deg: dgamma/dh %.10e (expected %.10e), d2gamma/dh2 %.6e (expected %.6e)\n", lat_deg,
                grad, grad_expected, curv, curv_expected);
    EXPECT_NEAR(grad, grad_expected, 1e-15) << lat_deg;                 // 1e-15 s⁻²: ≈ 3e-10 relative
    EXPECT_NEAR(curv, curv_expected, 2e-3 * curv_expected) << lat_deg;  // 1e-14 m/s² of rounding / 1e6 m²
  }
}

}  // namespace
}  // namespace strapbench
