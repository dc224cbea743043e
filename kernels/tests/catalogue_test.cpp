// Every catalogue entry: metadata, declared orders against its algorithms', scalar and SIMD agreement lane
// by lane, lane isolation, and the two motions of seed_test.cpp (at rest; the worked example moving east).
#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <set>
#include <span>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "strapbench/attitude/rotvec_quat.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "test_support.hpp"

namespace strapbench {
namespace {

using test::kDeg;
constexpr std::size_t L = kLanes<Batch>;

// Not inlined: one copy of the machine code per kernel and lane type keeps this file's compile time down.
// (The bits do not depend on it: the build does not contract, so every inlined copy rounds alike.)
template <class K, class T>
[[gnu::noinline]] void step(NavState<T>& s, const std::array<Increment<T>, K::kSamples>& in) {
  K::template step<T>(s, std::span<const Increment<T>, K::kSamples>(in));
}

template <class K>
concept Composition = requires {
  typename K::attitude_type;
};

TEST(Catalogue, MetadataIsComplete) {
  std::set<std::string> names;
  int index = 0;
  for_each_kernel([&]<class K>() {
    const KernelInfo& i = K::kInfo;
    const std::string name(i.name);
    if (index++ == 0) {
      EXPECT_EQ(name, "seed");
    }
    EXPECT_TRUE(names.insert(name).second) << "duplicate " << name;
    for (char c : name)
      EXPECT_TRUE(std::islower(c) || std::isdigit(c) || c == '-') << name;
    EXPECT_FALSE(i.description.empty()) << name;
    EXPECT_FALSE(i.source.empty()) << name;
    EXPECT_EQ(i.samples, K::kSamples) << name;
    EXPECT_GE(i.coning_order, 2) << name;
    EXPECT_GE(i.sculling_order, 2) << name;
    EXPECT_EQ(find_kernel_info(name), &K::kInfo);
    // The declared orders are those of the algorithms the entry is made of (measured in coning_test,
    // sculling_test and high_order_test).
    if constexpr (Composition<K>) {
      EXPECT_EQ(i.coning_order, K::attitude_type::kConingOrder) << name;
      EXPECT_EQ(i.sculling_order, K::velocity_type::kScullingOrder) << name;
    }
  });
  EXPECT_EQ(find_kernel_info("no-such-kernel"), nullptr);
}

// kernels/validity.hpp: each family's bound is where the algorithm's first dropped term reaches 10% of its
// kept one (or its error 10% off its stated leading term), computed here from the algorithms themselves.
TEST(Catalogue, ValidityBoundsAreWhereTheLeadingErrorTermStopsDominating) {
  auto angle = [](const Quat<double>& q) { return 2.0 * std::atan2(std::abs(q.x), q.w); };
  const double x2 = validity::kQuatSeries2, x4 = validity::kQuatSeries4;
  const double r2 = (angle(rotvec::Series2::quat(Vec3<double>{x2, 0, 0})) - x2) / (x2 * x2 * x2 / 24);
  const double r4 = (angle(rotvec::Series4::quat(Vec3<double>{x4, 0, 0})) - x4) / (-std::pow(x4, 5) / 1920);
  std::printf("q(phi) series at their bounds: error / leading term %.4f (2nd order), %.4f (4th)\n", r2, r4);
  EXPECT_NEAR(std::abs(r2 - 1), 0.1, 0.002);
  EXPECT_NEAR(std::abs(r4 - 1), 0.1, 0.002);
  // Degree-20 Taylor series: the first dropped term x^21/21! reaches 2^-53 at the bound.
  EXPECT_NEAR(std::pow(validity::kTaylor20, 21) / std::tgamma(22.0) / std::ldexp(1.0, -53), 1.0, 0.05);
  // Picard iteration with n passes: the remainder bound (|ϕ|/2)^n/n! reaches 2^-53 at the bound.
  EXPECT_NEAR(std::pow(validity::kPicard14 / 2, 14) / std::tgamma(15.0) / std::ldexp(1.0, -53), 1.0, 0.05);
  EXPECT_NEAR(std::pow(validity::kPicard18 / 2, 18) / std::tgamma(19.0) / std::ldexp(1.0, -53), 1.0, 0.05);
  EXPECT_NEAR(std::pow(validity::kPicard16 / 2, 16) / std::tgamma(17.0) / std::ldexp(1.0, -53), 1.0, 0.05);
  EXPECT_EQ(FIter8::kAttitudeIter, 14);
  EXPECT_EQ(FIter10::kAttitudeIter, 16);
  EXPECT_EQ(FIter16::kAttitudeIter, 18);
  // Bortz's next term (1/12)ϕ×(ϕ×ω) against ½ϕ×ω, and ⅙Δθ×(Δθ×Δv) against ½Δθ×Δv, perpendicular vectors.
  EXPECT_NEAR((validity::kCrossProductConing / 12) / 0.5, 0.1, 1e-12);
  EXPECT_NEAR((validity::kRotationHalf / 6) / 0.5, 0.1, 1e-12);
  for_each_kernel([&]<class K>() {
    const KernelInfo& i = K::kInfo;
    EXPECT_GT(i.max_phi, 0.0) << i.name;
    EXPECT_LT(i.max_phi, std::numbers::pi) << i.name;  // below the aliasing bound every reader enforces
    // every entry but the series and Picard ones has cross-product coning
    if (i.name != "taylor4" && !i.name.starts_with("fiter")) {  // braces: EXPECT_LE is an if-else
      EXPECT_LE(i.max_phi, validity::kCrossProductConing) << i.name;
    }
  });
}

// The policies recomposed as seed give SeedKernel's numbers: the composition adds nothing of its own.
TEST(Catalogue, SeedFromThePoliciesEqualsSeed) {
  NavState<double> a = NavState<double>::initial(quat_from_euler(Euler<double>{0.1, -0.2, 2.0}),
                                                 Vec3<double>{50, -20, 1}, 40 * kDeg, 0.3, 800.0);
  NavState<double> b = a;
  for (int k = 0; k < 2000; ++k) {
    const double t = 0.01 * k;
    const std::array<Increment<double>, 1> in{
        Increment<double>{Vec3<double>{0.3 * std::sin(t), 0.2, -0.1 * std::cos(3 * t)} * 0.01,
                          Vec3<double>{1.0, 0.5 * std::sin(2 * t), -9.8} * 0.01, 0.01}};
    step<SeedKernel>(a, in);
    step<SeedComposed>(b, in);
  }
  EXPECT_EQ(a.q_bn.w, b.q_bn.w);
  EXPECT_EQ(a.q_bn.x, b.q_bn.x);
  EXPECT_EQ(a.q_bn.z, b.q_bn.z);
  EXPECT_EQ(a.v_n.x, b.v_n.x);
  EXPECT_EQ(a.v_n.z, b.v_n.z);
  EXPECT_EQ(a.lat, b.lat);
  EXPECT_EQ(a.lon, b.lon);
  EXPECT_EQ(a.h, b.h);
}

// Per-lane motion, by lane index: zero rotation, tiny rates near the series switch, fast tumbling, mild.
Increment<double> lane_increment(std::size_t lane, int k, double dt) {
  const double t = k * dt;
  switch (lane % 4) {
    case 0:
      return {Vec3<double>{0.0, 0.0, 0.0}, Vec3<double>{0.0, 0.0, -9.8 * dt}, dt};
    case 1:
      return {Vec3<double>{1e-9, -2e-9, 5e-10} * dt * double(lane), Vec3<double>{0.01, 0.0, -9.8} * dt, dt};
    case 2:
      return {Vec3<double>{3.0 * std::cos(0.7 * t), 3.0 * std::sin(0.7 * t), 1.0} * dt,
              Vec3<double>{2.0 * std::sin(t), 1.0, -9.0} * dt, dt};
    default:
      return {Vec3<double>{0.1 * std::sin(0.4 * lane * t), 0.05, -0.02 * std::cos(t)} * dt,
              Vec3<double>{0.5, -0.3 * std::cos(t), -9.81} * dt, dt};
  }
}

NavState<double> lane_initial(std::size_t lane) {
  const double lat = (-70.0 + 20.0 * double(lane)) * kDeg;
  return NavState<double>::initial(quat_from_euler(Euler<double>{0.1 * lane, -0.05 * lane, 0.3 * lane}),
                                   Vec3<double>{10.0 * lane, -5.0, 0.1}, lat, 0.2 * lane, 100.0 * lane);
}

using test::pack;

/// Every field of lane i of a batch state.
std::vector<double> lane_fields(const NavState<Batch>& s, std::size_t i) {
  std::vector<double> out;
  auto copy = s;
  copy.for_each_field([&](Batch& v) { out.push_back(lane_get(v, i)); });
  return out;
}

TEST(Catalogue, ScalarAndBatchAgreeLaneByLaneForEveryEntry) {
  for_each_kernel([]<class K>() {
    constexpr int N = K::kSamples;
    const double dt = 0.01;
    std::array<NavState<double>, L> scalar;
    for (std::size_t i = 0; i < L; ++i)
      scalar[i] = lane_initial(i);
    NavState<Batch> batch = pack(scalar);
    const int updates = 2000 / N;
    for (int k = 0; k < updates; ++k) {
      std::array<Increment<Batch>, N> in_b;
      std::array<std::array<Increment<double>, N>, L> in_s;
      for (int j = 0; j < N; ++j) {
        std::array<Increment<double>, L> lanes;
        for (std::size_t i = 0; i < L; ++i)
          lanes[i] = in_s[i][j] = lane_increment(i, k * N + j, dt);
        in_b[j] = pack(lanes);
      }
      for (std::size_t i = 0; i < L; ++i)
        step<K>(scalar[i], in_s[i]);
      step<K>(batch, in_b);
    }
    // The floating-point rule (kernels/README.md) makes every lane the scalar step's bits: all 36 state
    // fields compared exactly, after 2000 samples.
    for (std::size_t i = 0; i < L; ++i) {
      std::vector<double> expect;
      auto copy = scalar[i];
      copy.for_each_field([&](double& v) { expect.push_back(v); });
      const std::vector<double> got = lane_fields(batch, i);
      ASSERT_EQ(got.size(), expect.size());
      for (std::size_t f = 0; f < got.size(); ++f) {
        EXPECT_TRUE(std::isfinite(got[f])) << K::kInfo.name << " lane " << i << " field " << f;
        EXPECT_EQ(std::bit_cast<std::uint64_t>(got[f]), std::bit_cast<std::uint64_t>(expect[f]))
            << K::kInfo.name << " lane " << i << " field " << f << ": " << got[f] << " vs " << expect[f];
      }
    }
  });
}

TEST(Catalogue, ACorruptLaneDisturbsNoNeighbourInAnyEntry) {
  for_each_kernel([]<class K>() {
    constexpr int N = K::kSamples;
    std::array<NavState<double>, L> init;
    for (std::size_t i = 0; i < L; ++i)
      init[i] = lane_initial(i);
    NavState<Batch> clean = pack(init), dirty = pack(init);
    const double bad[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()};
    for (int k = 0; k < 200; ++k) {
      std::array<Increment<Batch>, N> in_c, in_d;
      for (int j = 0; j < N; ++j) {
        std::array<Increment<double>, L> lanes;
        for (std::size_t i = 0; i < L; ++i)
          lanes[i] = lane_increment(i, k * N + j, 0.01);
        in_c[j] = pack(lanes);
        lanes[2].dtheta.y = bad[k % 2];
        lanes[3].dt = 0.0;
        in_d[j] = pack(lanes);
      }
      step<K>(clean, in_c);
      step<K>(dirty, in_d);
    }
    for (std::size_t i = 0; i < L; ++i) {
      if (i == 2 || i == 3)
        continue;
      // Bit for bit: every lane of trig.hpp's sin_cos is its own arithmetic (no whole-pack choice of
      // argument reduction), and the step is one copy of machine code (see step above).
      const auto d = lane_fields(dirty, i), c = lane_fields(clean, i);
      for (std::size_t f = 0; f < d.size(); ++f)
        EXPECT_EQ(d[f], c[f]) << K::kInfo.name << " lane " << i << " field " << f;
    }
    EXPECT_TRUE(std::isnan(lane_get(dirty.q_bn.w, 2))) << K::kInfo.name;
  });
}

TEST(Catalogue, EveryEntryStaysPutAtRest) {
  // 10 minutes at 100 Hz on the rotating Earth, exact increments: the Earth-rate and gravity handling of
  // every entry (a sign error in any policy would walk off by metres).
  for_each_kernel([]<class K>() {
    constexpr int N = K::kSamples;
    const double lat = 50 * kDeg, lon = 0.3, h = 250.0, dt = 0.01;
    const Quat<double> q0 = quat_from_euler(Euler<double>{2 * kDeg, -3 * kDeg, 130 * kDeg});
    std::array<Increment<double>, N> in;
    in.fill(test::resting_increment(q0, lat, h, dt));
    NavState<double> s = NavState<double>::initial(q0, Vec3<double>::zero(), lat, lon, h);
    for (int k = 0; k < 60000 / N; ++k)
      step<K>(s, in);
    const auto r = wgs84::radii(lat);
    EXPECT_LT(std::abs(s.lat - lat) * (r.R_M + h), 1e-3) << K::kInfo.name;
    EXPECT_LT(std::abs(s.lon - lon) * (r.R_N + h) * std::cos(lat), 1e-3) << K::kInfo.name;
    EXPECT_LT(std::abs(s.h - h), 1e-2) << K::kInfo.name;
    EXPECT_LT(std::sqrt(norm2(s.v_n)), 1e-6) << K::kInfo.name;
    EXPECT_LT(test::attitude_error(s.q_bn, q0), 1e-8) << K::kInfo.name;
  });
}

TEST(Catalogue, EveryEntryFliesTheWorkedExampleEast) {
  // NOTES.md §3: b aligned with NED, constant v_E, constant latitude and height (see seed_test.cpp).
  for_each_kernel([]<class K>() {
    constexpr int N = K::kSamples;
    const double lat = 30 * kDeg, lon = 0.1, h = 3000.0, dt = 0.01, vE = 200.0;
    const Vec3<double> v{0.0, vE, 0.0};
    const LocalEarth<double> e = local_earth(lat, h, v);
    const Vec3<double> f = cross(2.0 * e.w_ie_n + e.w_en_n, v) - Vec3<double>{0.0, 0.0, e.gravity};
    std::array<Increment<double>, N> in;
    in.fill(Increment<double>{e.w_in_n() * dt, f * dt, dt});
    NavState<double> s = NavState<double>::initial(Quat<double>::identity(), v, lat, lon, h);
    const int updates = 60000 / N;
    for (int k = 0; k < updates; ++k)
      step<K>(s, in);
    EXPECT_LT(test::attitude_error(s.q_bn, Quat<double>::identity()), 1e-9) << K::kInfo.name;
    EXPECT_NEAR(s.v_n.y, vE, 1e-6) << K::kInfo.name;
    EXPECT_NEAR(s.v_n.x, 0.0, 1e-6) << K::kInfo.name;
    EXPECT_NEAR(s.v_n.z, 0.0, 1e-6) << K::kInfo.name;
    EXPECT_LT(std::abs(s.lat - lat) * e.radii.R_M, 1e-3) << K::kInfo.name;
    EXPECT_NEAR(s.h, h, 1e-2) << K::kInfo.name;
    const double lon_expected = lon + vE * updates * N * dt / ((e.radii.R_N + h) * std::cos(lat));
    EXPECT_LT(std::abs(s.lon - lon_expected) * e.radii.R_N * std::cos(lat), 1e-3) << K::kInfo.name;
  });
}

}  // namespace
}  // namespace strapbench
