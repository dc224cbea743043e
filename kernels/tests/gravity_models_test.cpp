// The normal-gravity models of earth/gravity_model.hpp against the values their sources define: each row
// below is the model's published formula with its published literals, evaluated in 50-digit decimal
// arithmetic outside this code (Python's decimal), at the equator, the pole and 10 km. The WGS84 default
// has its own published test (wgs84_published_test.cpp).
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>
#include <xsimd/xsimd.hpp>

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/lane/lane.hpp"

namespace strapbench {
namespace {

constexpr double kDeg = M_PI / 180.0;

/// Sets a model for one scope and restores the default, so that no other test sees it.
struct ModelScope {
  explicit ModelScope(wgs84::GravityModel m) { wgs84::set_gravity_model(m); }
  ~ModelScope() { wgs84::set_gravity_model(wgs84::GravityModel::wgs84); }
};

struct Row {
  double lat_deg, h, gamma;
};

void expect_rows(const char* model, std::initializer_list<Row> rows, double bound) {
  for (const Row& r : rows) {
    const double got = wgs84::gravity(r.lat_deg * kDeg, r.h);
    std::printf("  %-20s %4.0f deg %6.0f m: %.15f (published form %.15f, diff %.1e)\n", model, r.lat_deg, r.h,
                got, r.gamma, got - r.gamma);
    EXPECT_NEAR(got, r.gamma, bound) << model << " at " << r.lat_deg << " deg, " << r.h << " m";
  }
}

TEST(GravityModels, DefaultIsWgs84AndEachNameIsFound) {
  EXPECT_EQ(wgs84::gravity_model(), wgs84::GravityModel::wgs84);
  for (const auto& m : wgs84::kGravityModels) {
    ASSERT_TRUE(wgs84::find_gravity_model(m.name).has_value()) << m.name;
    EXPECT_EQ(*wgs84::find_gravity_model(m.name), m.model);
    EXPECT_EQ(wgs84::gravity_model_info(m.model).name, m.name);
  }
  EXPECT_FALSE(wgs84::find_gravity_model("WGS84").has_value());  // names are exact
}

// The GRS80 series cut after sin⁴φ: 9.7803267715 (1 + 0.0052790414 s² + 0.0000232718 s⁴)
// + (4.3977311e-9 s² − 3.0876910891e-6) h + 7.211e-13 h². γ_e is GRS80's (Moritz 1980: 9.7803267715).
TEST(GravityModels, Grs80SeriesIsMoritzsSeriesTruncated) {
  const ModelScope scope(wgs84::GravityModel::grs80_series);
  expect_rows(
      "grs80-series",
      {Row{0.0, 0.0, 9.7803267715}, Row{90.0, 0.0, 9.832185127240838}, Row{45.0, 10000.0, 9.775416235682778},
       Row{0.0, 10000.0, 9.749521970609001}, Row{90.0, 10000.0, 9.801424303660838}},
      2e-14);
  // Moritz's full series (1.262e-7 s⁶ + 7e-10 s⁸ more) gives GRS80's γ_p = 9.8321863685 to 1e-10 relative;
  // the model is that minus the two terms: 9.83218512738 (within Moritz's rounding).
  const double pole = wgs84::gravity(90.0 * kDeg, 0.0);
  EXPECT_NEAR(pole, 9.8321863685 - 9.7803267715 * (1.262e-7 + 7e-10), 5e-10);
  // GRS80's γ_e lies 1.4356e-6 m/s² above WGS84's (9.7803253359): the models differ by that at the equator.
  EXPECT_NEAR(wgs84::gravity(0.0, 0.0) - wgs84::gravity_wgs84_from_sin(0.0, 0.0), 1.4356e-6, 1e-14);
}

// KF-GINS (src/common/earth.h, Earth::gravity): 9.7803267715 (1 + 0.0052790414 s² + 0.0000232718 s⁴ +
// 0.0000001262 s⁶ + 0.0000000007 s⁸) − (3.0877e-6 − 4.3e-9 s²) h + 0.72e-12 h². On the ellipsoid it is
// Moritz's series, which GRS80's published γ_45 = 9.806199203 and γ_p = 9.8321863685 (Moritz 1980) check
// to its 1e-10; and it lies 1.55e-7 m/s² above grs80-series at 45° (the gap issue 36 measured).
TEST(GravityModels, KfGinsIsItsFormulaAndMoritzsFullSeries) {
  const ModelScope scope(wgs84::GravityModel::kf_gins);
  expect_rows("kf-gins",
              {Row{0.0, 0.0, 9.7803267715}, Row{90.0, 0.0, 9.83218636836430513715},
               Row{45.0, 0.0, 9.806199202630822785}, Row{45.0, 1300.0, 9.802189204430822785},
               Row{45.0, 10000.0, 9.775415702630822785}, Row{0.0, 10000.0, 9.7495217715},
               Row{90.0, 10000.0, 9.80142436836430513715}},
              2e-14);
  EXPECT_NEAR(wgs84::gravity(45.0 * kDeg, 0.0), 9.806199203, 1e-9);
  EXPECT_NEAR(wgs84::gravity(90.0 * kDeg, 0.0), 9.8321863685, 1e-9);
  const double s = std::sin(45.0 * kDeg);
  EXPECT_NEAR(wgs84::gravity_kf_gins_from_sin(s, 0.0) - wgs84::gravity_grs80_series_from_sin(s, 0.0),
              1.547125e-7, 1e-12);
}

// pyins (earth.gravity): Somigliana with TR8350.2's γ_e, k, e² times (1 − 2h/a).
TEST(GravityModels, SomiglianaFreeAirIsPyinsFormula) {
  const ModelScope scope(wgs84::GravityModel::somigliana_free_air);
  expect_rows("somigliana-free-air",
              {Row{0.0, 0.0, 9.7803253359}, Row{90.0, 0.0, 9.832184937859008},
               Row{45.0, 10000.0, 9.775448358473552}, Row{0.0, 10000.0, 9.749657053497474},
               Row{90.0, 10000.0, 9.801354038686227}, Row{45.0, 1300.0, 9.802200345956276}},
              2e-14);
}

// The difference the issue met between strapbench and pyins over a flight at 1300 m: γ_0 (2h/a (f + m −
// 2f sin²φ) − 3h²/a²), 1.26e-5 m/s² at 45° and 1300 m: the two models differ by it and by nothing else.
TEST(GravityModels, WgsAndPyinsDifferByTheStandardsHeightTerms) {
  const double f = 1.0 / 298.257223563, m = 0.00344978650684, a = 6378137.0;  // TR8350.2 Tables 3.1, 3.4
  for (double lat_deg : {0.0, 45.0, 80.0})
    for (double h : {0.0, 1300.0, 10000.0}) {
      const double s = std::sin(lat_deg * kDeg), g0 = wgs84::gravity_wgs84_from_sin(s, 0.0);
      const double expected = g0 * (2 * h / a * (f + m - 2 * f * s * s) - 3 * h * h / (a * a));
      const double got =
          wgs84::gravity_somigliana_free_air_from_sin(s, h) - wgs84::gravity_wgs84_from_sin(s, h);
      EXPECT_NEAR(got, expected, 1e-13 + 1e-9 * std::abs(expected)) << lat_deg << " deg, " << h << " m";
    }
}

// Every lane computes its own model value: the batch equals the scalar lane by lane, for every model.
TEST(GravityModels, BatchEqualsScalarLaneByLane) {
  using B = xsimd::batch<double>;
  for (const auto& info : wgs84::kGravityModels) {
    const ModelScope scope(info.model);
    alignas(64) double s[B::size], h[B::size];
    for (std::size_t l = 0; l < B::size; ++l)
      s[l] = std::sin((-80.0 + 23.0 * double(l)) * kDeg), h[l] = -300.0 + 2500.0 * double(l);
    const B g = wgs84::gravity_from_sin(B::load_aligned(s), B::load_aligned(h));
    for (std::size_t l = 0; l < B::size; ++l)
      EXPECT_EQ(g.get(l), wgs84::gravity_from_sin(s[l], h[l])) << info.name << " lane " << l;
  }
}

}  // namespace
}  // namespace strapbench
