// Philox4x32-7 and -10 against Random123's published known-answer vectors; the keying's independence of pack
// and lane; the float logarithm, sin/cos and Box–Muller against long double; the normals' moments against
// their sampling distributions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "strapbench/sensors/normal.hpp"

namespace strapbench::sensors {
namespace {

struct Kat {
  std::array<std::uint32_t, 4> ctr;
  std::array<std::uint32_t, 2> key;
  std::array<std::uint32_t, 4> out;
};
// Random123 1.x, tests/kat_vectors: the three philox4x32 10 lines, then the three philox4x32 7 lines.
constexpr Kat kKats10[] = {
    {{0, 0, 0, 0}, {0, 0}, {0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}},
    {{0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff},
     {0xffffffff, 0xffffffff},
     {0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}},
    {{0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344},
     {0xa4093822, 0x299f31d0},
     {0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}},
};
constexpr Kat kKats7[] = {
    {{0, 0, 0, 0}, {0, 0}, {0x5f6fb709, 0x0d893f64, 0x4f121f81, 0x4f730a48}},
    {{0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff},
     {0xffffffff, 0xffffffff},
     {0x5207ddc2, 0x45165e59, 0x4d8ee751, 0x8c52f662}},
    {{0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344},
     {0xa4093822, 0x299f31d0},
     {0x4dfccaba, 0x190a87f0, 0xc47362ba, 0xb6b5242a}},
};

template <int R>
void expect_scalar_kats(const Kat (&kats)[3]) {
  for (const Kat& k : kats) {
    const PhiloxBlock<std::uint64_t> c{k.ctr[0], k.ctr[1], k.ctr[2], k.ctr[3]};
    const auto r = philox4x32<R>(c, k.key[0], k.key[1]);
    for (int i = 0; i < 4; ++i)
      EXPECT_EQ(r[i], k.out[i]) << R << " rounds, word " << i;
  }
}
template <int R>
void expect_batch_kats(const Kat (&kats)[3]) {
  using U = IntLanesOf<Batch>;
  for (const Kat& k : kats) {
    const PhiloxBlock<U> c{U(std::uint64_t(k.ctr[0])), U(std::uint64_t(k.ctr[1])), U(std::uint64_t(k.ctr[2])),
                           U(std::uint64_t(k.ctr[3]))};
    const auto r = philox4x32<R>(c, k.key[0], k.key[1]);
    for (int i = 0; i < 4; ++i) {
      alignas(64) std::uint64_t v[kLanes<Batch>];
      r[i].store_aligned(v);
      for (std::size_t l = 0; l < kLanes<Batch>; ++l)
        EXPECT_EQ(v[l], k.out[i]) << R << " rounds, word " << i << " lane " << l;
    }
  }
}

TEST(Philox, ScalarMatchesRandom123KnownAnswers) {
  expect_scalar_kats<10>(kKats10);
  expect_scalar_kats<7>(kKats7);
  static_assert(kPhiloxRounds == 7, "the draws' round count is the one checked here");
}

TEST(Philox, EveryBatchLaneMatchesRandom123KnownAnswers) {
  expect_batch_kats<10>(kKats10);
  expect_batch_kats<7>(kKats7);
}

// VehicleKey's draws (the first round split between the pack and the scalar unit) are philox4x32-7 of the
// counter (sample, stream, vehicle low, vehicle high) word for word: scalar and in every batch lane, for
// packs with a vehicle high word and one across 2^32.
TEST(Philox, VehicleKeyBlocksArePhiloxOfTheirCounter) {
  using U = IntLanesOf<Batch>;
  for (std::uint64_t seed : {0ull, 0xffffffffffffffffull, 0x0123456789abcdefull})
    for (std::uint64_t first : {0ull, 13ull, (1ull << 32) - 3, (5ull << 32) + 77, 0xfffffffffffffff0ull})
      for (std::uint32_t sample : {0u, 1u, 12345u, 0xfffffffeu, 0xffffffffu})
        for (std::uint32_t stream : {0u, 1u, 3u, 8u}) {
          const VehicleKey<U> key(seed, vehicle_lanes<Batch>(first));
          const auto b = key.block(sample, stream), bl = key.block_low_words(sample, stream);
          for (std::size_t l = 0; l < kLanes<Batch>; ++l) {
            const std::uint64_t v = first + l;
            const auto want = philox4x32<kPhiloxRounds, std::uint64_t>(
                {sample, stream, v & 0xffffffffu, v >> 32}, std::uint32_t(seed), std::uint32_t(seed >> 32));
            const auto scalar = VehicleKey<std::uint64_t>(seed, v).block(sample, stream);
            for (std::size_t i = 0; i < 4; ++i) {
              alignas(64) std::uint64_t w[kLanes<Batch>], wl[kLanes<Batch>];
              b[i].store_aligned(w);
              bl[i].store_aligned(wl);
              EXPECT_EQ(w[l], want[i]) << "vehicle " << v << " sample " << sample << " word " << i;
              EXPECT_EQ(wl[l] & 0xffffffffu, want[i]) << "vehicle " << v << " word " << i << " (low words)";
              EXPECT_EQ(scalar[i], want[i]) << "vehicle " << v << " word " << i << " (scalar)";
            }
          }
        }
}

// Vehicle i's normals are a function of (seed, sample, stream, i) only: the same in any lane of any pack.
TEST(Philox, VehicleDrawIsTheSameInAnyLaneOrPack) {
  constexpr std::uint64_t seed = 0x0123456789abcdefull;
  for (std::uint64_t first : {0ull, 3ull, 8ull, 1000003ull, (1ull << 33) + 5}) {
    const auto zb = normals4<Batch>(seed, 77, 1, vehicle_lanes<Batch>(first));
    for (std::size_t l = 0; l < kLanes<Batch>; ++l) {
      const auto zs = normals4<double>(seed, 77, 1, first + l);
      for (int i = 0; i < 4; ++i)
        EXPECT_EQ(std::bit_cast<std::uint64_t>(lane_get(zb[i], l)), std::bit_cast<std::uint64_t>(zs[i]))
            << "vehicle " << first + l << " word " << i;
    }
  }
  // and different vehicles, samples, streams and seeds give different numbers
  const auto a = normals4<double>(seed, 77, 1, 5);
  EXPECT_NE(a[0], normals4<double>(seed, 77, 1, 6)[0]);
  EXPECT_NE(a[0], normals4<double>(seed, 78, 1, 5)[0]);
  EXPECT_NE(a[0], normals4<double>(seed, 77, 2, 5)[0]);
  EXPECT_NE(a[0], normals4<double>(seed + 1, 77, 1, 5)[0]);
  EXPECT_NE(a[0], normals4<double>(seed, 77, 1, 5 + (1ull << 32))[0]);
}

/// The size of one float ulp at |x| (x normal).
double float_ulp(long double x) {
  const float f = float(std::abs(x));
  return double(std::nextafter(f, 1e30f)) - double(f);
}

TEST(LogUnitFloat, WithinTwoUlpOfLongDouble) {
  std::vector<float> us;
  for (std::uint64_t w = 0; w < (1ull << 32); w += 104729ull * 7)  // ~5900 words over the whole range
    us.push_back(std::fma(float(std::int32_t(w >> 1)), 0x1p-31f, 0x1p-32f));
  for (float u : {0x1p-32f, 0.5f, 0.707106769f, 0.707106829f, 1.0f - 0x1p-24f, 1.0f})
    us.push_back(u);
  double worst = 0.0;
  for (float u : us) {
    const long double exact = std::log(static_cast<long double>(u));
    const float got = log_unit_float(u);
    const double err = exact == 0.0L ? double(got != 0.0f) : double(std::abs(got - exact)) / float_ulp(exact);
    worst = std::max(worst, err);
    EXPECT_EQ(detail::float_to_bits(got),
              detail::float_to_bits(log_unit_float(xsimd::batch<float>(u)).get(0)));
  }
  std::printf("[ measured ] log_unit_float: worst %.3f float ulp over %zu arguments (bound 2)\n", worst,
              us.size());
  EXPECT_LE(worst, 2.0);
}

// Each normal against Box–Muller in long double on the same float u and angle r: √(−2 ln u)·cos/sin(qπ/2 +
// r). The float transform's log, sqrt, sin/cos and quadrant logic together within 4 float ulp of |z|.
TEST(BoxMullerFloat, WithinFourUlpOfLongDoubleOnTheSameInputs) {
  constexpr long double kHalfPi = 1.570796326794896619231321691639751442L;
  double worst = 0.0;
  std::size_t n = 0;
  for (std::uint64_t k = 0; k < 20000; ++k) {
    const auto block = philox4x32<7, std::uint64_t>({k, 3, 5, 0}, 11, 13);
    const std::uint32_t w1 = std::uint32_t(block[0]), w2 = std::uint32_t(block[1]);
    const auto z = box_muller_float<float>(w1, w2);
    const float u = std::fma(float(std::int32_t(w1 >> 1)), 0x1p-31f, 0x1p-32f);
    const float r = std::fma(float(w2 & 0x3FFFFFu) + 0.5f, 0x1p-22f * 1.57079637f, -0.785398185f);
    const long double theta = (w2 >> 30) * kHalfPi + r;
    const long double radius = std::sqrt(-2.0L * std::log(static_cast<long double>(u)));
    const long double exact[2] = {radius * std::cos(theta), radius * std::sin(theta)};
    for (int i = 0; i < 2; ++i, ++n) {
      const double err = double(std::abs(z[i] - exact[i])) / float_ulp(exact[i]);
      worst = std::max(worst, err);
      EXPECT_LE(err, 4.0) << "w1 " << w1 << " w2 " << w2 << " component " << i;
    }
  }
  std::printf("[ measured ] box_muller_float: worst %.3f float ulp over %zu normals (bound 4)\n", worst, n);
}

// Moments of 2^20 normals against their sampling distributions: mean (σ/√n), variance (√(2/n)), skewness
// (√(6/n)), excess kurtosis (√(24/n)); bounds at 5 of those standard errors. Fixed seed: deterministic.
TEST(Normals, MomentsWithinFiveStandardErrors) {
  constexpr std::size_t n_vehicles = 1 << 12, n_samples = 64;
  double s1 = 0, s2 = 0, s3 = 0, s4 = 0;
  std::size_t n = 0;
  for (std::uint32_t k = 0; k < n_samples; ++k)
    for (std::uint64_t v = 0; v < n_vehicles; v += kLanes<Batch>) {
      const auto z = normals4<Batch>(42, k, 0, vehicle_lanes<Batch>(v));
      for (const Batch& b : z)
        for (std::size_t l = 0; l < kLanes<Batch>; ++l) {
          const double x = lane_get(b, l), x2 = x * x;
          s1 += x, s2 += x2, s3 += x2 * x, s4 += x2 * x2, ++n;
        }
    }
  const double dn = double(n), mean = s1 / dn, var = s2 / dn - mean * mean;
  const double skew = s3 / dn / std::pow(var, 1.5), kurt = s4 / dn / (var * var) - 3.0;
  std::printf(
      "[ measured ] n = %zu: mean %.2e (5se %.2e), var-1 %.2e (%.2e), skew %.2e (%.2e), kurt %.2e (%.2e)\n",
      n, mean, 5 / std::sqrt(dn), var - 1, 5 * std::sqrt(2 / dn), skew, 5 * std::sqrt(6 / dn), kurt,
      5 * std::sqrt(24 / dn));
  EXPECT_LT(std::abs(mean), 5.0 / std::sqrt(dn));
  EXPECT_LT(std::abs(var - 1.0), 5.0 * std::sqrt(2.0 / dn));
  EXPECT_LT(std::abs(skew), 5.0 * std::sqrt(6.0 / dn));
  EXPECT_LT(std::abs(kurt), 5.0 * std::sqrt(24.0 / dn));
}

// The tail: P(|z| > 3) = 0.0026998 for a standard normal; the count is binomial (5σ bound).
TEST(Normals, ThreeSigmaTailFrequencyIsTheNormalOne) {
  std::size_t n = 0, beyond = 0;
  for (std::uint32_t k = 0; k < 1 << 16; ++k) {
    const auto z = normals4<double>(7, k, 3, 11);
    for (double x : z)
      beyond += std::abs(x) > 3.0, ++n;
  }
  const double p = 0.0026997960632601866, expect = p * double(n), sd = std::sqrt(double(n) * p * (1 - p));
  std::printf("[ measured ] |z| > 3: %zu of %zu, expected %.1f +- %.1f\n", beyond, n, expect, sd);
  EXPECT_LT(std::abs(double(beyond) - expect), 5.0 * sd);
}

}  // namespace
}  // namespace strapbench::sensors
