// lane/trig.hpp and lane/atan2.hpp: the kernels' own sin_cos, atan2 and the series quaternion coefficients,
// against long-double libm, and their lanes against the scalar instantiation bit for bit.
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "strapbench/lane/atan2.hpp"
#include "strapbench/lane/trig.hpp"

namespace strapbench {
namespace {

/// |got − ref| in units of the last place of ref rounded to double.
double ulps(double got, long double ref) {
  const double r = std::abs(static_cast<double>(ref));
  const double ulp = r == 0.0 ? std::numeric_limits<double>::denorm_min()
                              : std::nextafter(r, std::numeric_limits<double>::infinity()) - r;
  return static_cast<double>(std::abs(static_cast<long double>(got) - ref) / ulp);
}

/// The same double to the bit, or both NaN (a NaN's sign and payload are not specified by the operations
/// that make it, and differ between scalar and vector instructions on AVX2).
bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) ||
         (std::isnan(a) && std::isnan(b));
}

TEST(SinCos, WithinTwoUlpsUpToAMillionRadians) {
  // Measured: 0.74 ulp on [−π/4, π/4] (no reduction), 1.51 ulp at most beyond (the reduced argument's own
  // rounding, half an ulp, comes on top of the polynomial's). The bounds are the file comment's promise.
  std::mt19937_64 rng(7);
  for (double range : {M_PI / 4, 2 * M_PI, 20 * M_PI, 1e3, 1e6}) {
    std::uniform_real_distribution<double> u(-range, range);
    double worst_s = 0.0, worst_c = 0.0;
    for (int i = 0; i < 200000; ++i) {
      const double x = u(rng);
      const auto [s, c] = sin_cos(x);
      worst_s = std::max(worst_s, ulps(s, std::sin(static_cast<long double>(x))));
      worst_c = std::max(worst_c, ulps(c, std::cos(static_cast<long double>(x))));
    }
    std::printf("[ measured ] sin_cos on |x| <= %g: sin %.3f ulp, cos %.3f ulp\n", range, worst_s, worst_c);
    EXPECT_LE(worst_s, range <= M_PI / 4 ? 1.0 : 2.0) << range;
    EXPECT_LE(worst_c, range <= M_PI / 4 ? 1.0 : 2.0) << range;
  }
}

TEST(SinCos, AccurateNextToMultiplesOfHalfPi) {
  // Where the result is tiny, only the three-part π/2 keeps its relative accuracy.
  double worst = 0.0;
  for (int k = 1; k < 20000; ++k) {
    const double x0 = k * M_PI_2;
    for (double x : {x0, std::nextafter(x0, 0.0), std::nextafter(x0, 1e9)}) {
      const auto [s, c] = sin_cos(x);
      worst = std::max({worst, ulps(s, std::sin(static_cast<long double>(x))),
                        ulps(c, std::cos(static_cast<long double>(x)))});
    }
  }
  std::printf("[ measured ] sin_cos next to k pi/2: %.3f ulp\n", worst);
  EXPECT_LE(worst, 1.0);
}

TEST(SinCos, ExactValuesAndNonFiniteInput) {
  EXPECT_EQ(sin_cos(0.0).first, 0.0);
  EXPECT_EQ(sin_cos(0.0).second, 1.0);
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    EXPECT_TRUE(std::isnan(sin_cos(bad).first)) << bad;
    EXPECT_TRUE(std::isnan(sin_cos(bad).second)) << bad;
  }
}

// Lane isolation in its strongest form: every lane of a pack, whatever its neighbours (NaN, ±Inf, huge), is
// the scalar function of its own value, bit for bit.
TEST(SinCos, EveryLaneIsTheScalarResultBitForBit) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double pool[] = {0.0,  -0.0, 1e-300, 0.3,  0.785398, 1.0, 1.6,  3.0, -2.5,  10.0,
                         60.0, 1e3,  1e7,    1e15, 1e300,    inf, -inf, nan, 5e-324};
  constexpr std::size_t n = sizeof(pool) / sizeof(pool[0]);
  for (std::size_t shift = 0; shift < n; ++shift) {
    alignas(64) double in[kLanes<Batch>];
    for (std::size_t i = 0; i < kLanes<Batch>; ++i)
      in[i] = pool[(shift + 3 * i) % n];
    const auto [s, c] = sin_cos(Batch::load_aligned(in));
    for (std::size_t i = 0; i < kLanes<Batch>; ++i) {
      const auto [s1, c1] = sin_cos(in[i]);
      EXPECT_TRUE(same_bits(lane_get(s, i), s1)) << in[i] << " shift " << shift;
      EXPECT_TRUE(same_bits(lane_get(c, i), c1)) << in[i] << " shift " << shift;
    }
  }
}

TEST(HalfSincCosSeries, MatchesTheClosedFormUpToAFullTurn) {
  // Worst absolute errors up to half a turn (every realistic update) and up to a full turn, where the
  // alternating terms reach cosh(π) ≈ 11.6 and their rounding adds up: measured 1.1e-16 / 2.3e-16 (sinc,
  // cos) to π and 1.3e-16 / 8.2e-16 to 2π (Estrin; Horner: 6.7e-16 to 2π).
  double worst[2][2] = {{0, 0}, {0, 0}};
  for (int i = 0; i <= 100000; ++i) {
    const double x = 2 * M_PI * i / 100000.0;
    const long double xl = x;
    const auto [s, c] = half_sinc_cos_series(x * x);
    const int half = x <= M_PI ? 0 : 1;
    worst[half][0] = std::max(worst[half][0], double(std::abs(s - (x == 0 ? 0.5L : std::sin(xl / 2) / xl))));
    worst[half][1] = std::max(worst[half][1], double(std::abs(c - std::cos(xl / 2))));
  }
  std::printf("[ measured ] half_sinc_cos_series to pi: %.3g (sinc), %.3g (cos); to 2pi: %.3g, %.3g\n",
              worst[0][0], worst[0][1], worst[1][0], worst[1][1]);
  EXPECT_LT(worst[0][0], 2e-16);  // about an ulp of the values (sinc <= 0.5, |cos| <= 1)
  EXPECT_LT(worst[0][1], 3e-16);
  EXPECT_LT(worst[1][0], 2e-16);
  EXPECT_LT(worst[1][1], 1e-15);  // 4.5 ulp of 1: the file comment's "a few ulps"
  EXPECT_EQ(half_sinc_cos_series(0.0).first, 0.5);
  EXPECT_EQ(half_sinc_cos_series(0.0).second, 1.0);
}

TEST(HalfSincCosSeriesSmall, AsAccurateAsTheFullSeriesUpToOneRadian) {
  // Eight terms each: the first dropped terms are < 7.3e-19 at 1 rad, so what remains is the rounding of
  // the evaluation, the same as the full series' there (measured 8.1e-17 sinc, 1.7e-16 cos, ~1.5 ulp,
  // for both). Beyond its domain the truncation shows, as its comment says (4.8e-14 at 2 rad).
  double small[2] = {0, 0}, full[2] = {0, 0};
  for (int i = 0; i <= 100000; ++i) {
    const double x = i / 100000.0;
    const long double xl = x;
    const long double sinc = x == 0 ? 0.5L : std::sin(xl / 2) / xl, cos = std::cos(xl / 2);
    const auto [s, c] = half_sinc_cos_series_small(x * x);
    const auto [sf, cf] = half_sinc_cos_series(x * x);
    small[0] = std::max(small[0], double(std::abs(s - sinc)));
    small[1] = std::max(small[1], double(std::abs(c - cos)));
    full[0] = std::max(full[0], double(std::abs(sf - sinc)));
    full[1] = std::max(full[1], double(std::abs(cf - cos)));
  }
  std::printf(
      "[ measured ] to 1 rad, half_sinc_cos_series_small: %.3g (sinc), %.3g (cos); full: %.3g, %.3g\n",
      small[0], small[1], full[0], full[1]);
  EXPECT_LE(small[0], full[0]);
  EXPECT_LE(small[1], full[1]);
  EXPECT_LT(small[0], 1e-16);  // 1.8 ulp of sinc (in [0.48, 0.5])
  EXPECT_LT(small[1], 2e-16);  // 1.8 ulp of cos (in [0.88, 1])
  const double err2 = double(std::abs(half_sinc_cos_series_small(4.0).second - std::cos(1.0L)));
  EXPECT_GT(err2, 1e-14);  // the truncation is real beyond 1 rad: the domain is not a formality
  EXPECT_LT(err2, 1e-13);
  EXPECT_EQ(half_sinc_cos_series_small(0.0).first, 0.5);
  EXPECT_EQ(half_sinc_cos_series_small(0.0).second, 1.0);
}

TEST(HalfSincCosSeries, BatchLanesAreTheScalarResultBitForBit) {
  alignas(64) double in[kLanes<Batch>];
  for (std::size_t i = 0; i < kLanes<Batch>; ++i)
    in[i] = 0.37 * double(i * i);
  in[1] = std::numeric_limits<double>::quiet_NaN();
  const auto [s, c] = half_sinc_cos_series(Batch::load_aligned(in));
  const auto [ss, cs] = half_sinc_cos_series_small(Batch::load_aligned(in));
  for (std::size_t i = 0; i < kLanes<Batch>; ++i) {
    const auto [s1, c1] = half_sinc_cos_series(in[i]);
    EXPECT_TRUE(same_bits(lane_get(s, i), s1)) << i;
    EXPECT_TRUE(same_bits(lane_get(c, i), c1)) << i;
    const auto [ss1, cs1] = half_sinc_cos_series_small(in[i]);
    EXPECT_TRUE(same_bits(lane_get(ss, i), ss1)) << i;
    EXPECT_TRUE(same_bits(lane_get(cs, i), cs1)) << i;
  }
}

TEST(Atan2, WithinTwoUlpsOfLongDoubleInEveryQuadrant) {
  // Points on circles of radii 1e-300..1e300 (the ratio is all that matters, the scale tests the ratio's
  // division), and near the axes and diagonals, where the octant and quadrant corrections act.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), logr(-300.0, 300.0);
  double worst = 0.0;
  for (int i = 0; i < 400000; ++i) {
    const double a = angle(rng), r = std::pow(10.0, logr(rng));
    const double y = r * std::sin(a), x = r * std::cos(a);
    worst = std::max(
        worst, ulps(atan2_lanes(y, x), std::atan2(static_cast<long double>(y), static_cast<long double>(x))));
  }
  for (double eps : {1e-300, 1e-17, 1e-9, 1e-3}) {
    for (auto [y, x] : {std::pair{eps, 1.0},
                        {1.0, eps},
                        {-eps, -1.0},
                        {1.0 + eps, 1.0},
                        {1.0, -1.0 - eps},
                        {-0.4375 - eps, 1.0},
                        {0.6875 + eps, -1.0}})
      worst = std::max(worst, ulps(atan2_lanes(y, x),
                                   std::atan2(static_cast<long double>(y), static_cast<long double>(x))));
  }
  std::printf("[ measured ] atan2_lanes: %.3f ulp at most\n", worst);
  EXPECT_LE(worst, 2.0);
}

TEST(Atan2, ExactValuesAndNonFiniteInput) {
  EXPECT_EQ(atan2_lanes(0.0, 0.0), 0.0);
  EXPECT_EQ(atan2_lanes(0.0, 1.0), 0.0);
  EXPECT_EQ(atan2_lanes(1.0, 0.0), M_PI_2);
  EXPECT_EQ(atan2_lanes(-1.0, 0.0), -M_PI_2);
  EXPECT_EQ(atan2_lanes(0.0, -1.0), M_PI);
  EXPECT_EQ(atan2_lanes(1.0, 1.0), M_PI_4);
  EXPECT_EQ(atan2_lanes(-2.0, -2.0), -3 * M_PI_4);
  EXPECT_TRUE(std::isnan(atan2_lanes(std::nan(""), 1.0)));
  EXPECT_TRUE(std::isnan(atan2_lanes(1.0, std::nan(""))));
}

TEST(Atan2, EveryLaneIsTheScalarResultBitForBitWhateverItsNeighbours) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int trial = 0; trial < 2000; ++trial) {
    alignas(64) double y[kLanes<Batch>], x[kLanes<Batch>];
    for (std::size_t i = 0; i < kLanes<Batch>; ++i) {
      y[i] = u(rng);
      x[i] = u(rng);
    }
    if (trial % 3 == 0)
      y[trial % kLanes<Batch>] = std::numeric_limits<double>::quiet_NaN();  // a poisoned neighbour
    if (trial % 5 == 0)
      x[(trial + 1) % kLanes<Batch>] = 0.0;
    const Batch a = atan2_lanes(Batch::load_aligned(y), Batch::load_aligned(x));
    for (std::size_t i = 0; i < kLanes<Batch>; ++i)
      EXPECT_TRUE(same_bits(lane_get(a, i), atan2_lanes(y[i], x[i]))) << trial << " lane " << i;
  }
}

}  // namespace
}  // namespace strapbench
