// The operation census (census/include/strapbench/census/counting.hpp): Counted counts each operation once,
// every catalogue kernel's census is the same whatever the input (the kernels are branch-free, so one step
// counts every step), the counted instantiation computes what T = double computes, and no kernel calls libm's
// sin or cos (which GCC cannot vectorize).
#include <array>
#include <cmath>
#include <span>
#include <string>

#include <gtest/gtest.h>

#include "strapbench/census/counting.hpp"
#include "strapbench/convert/attitude.hpp"
#include "strapbench/kernels/catalogue.hpp"

namespace {

using namespace strapbench;
using bench::count_step;
using bench::Counted;
using bench::g_ops;
using bench::OpCounts;
constexpr double kDeg = M_PI / 180.0;

TEST(Counted, CountsEachOperationOnceAndComputesLikeDouble) {
  const Counted a = 1.5, b = -2.25;
  g_ops = {};
  const Counted r = mul_add(a + b, a - b, a * b / sqrt(a));
  EXPECT_EQ(g_ops.add, 2);
  EXPECT_EQ(g_ops.mul, 1);
  EXPECT_EQ(g_ops.div, 1);
  EXPECT_EQ(g_ops.sqrt, 1);
  EXPECT_EQ(g_ops.fma, 1);
  EXPECT_EQ(g_ops.flops(), 7);  // a fused multiply-add is two
  EXPECT_EQ(r.v, std::fma(a.v + b.v, a.v - b.v, a.v * b.v / std::sqrt(a.v)));

  g_ops = {};
  const auto [s, c] = sin_cos(Counted(0.3));
  EXPECT_EQ(g_ops.sincos, 1);
  EXPECT_EQ(g_ops.sin + g_ops.cos, 0);  // the kernels' own polynomial, counted op by op
  EXPECT_GT(g_ops.mul + g_ops.fma, 10);
  EXPECT_NEAR(s.v, std::sin(0.3), 2e-16);
  EXPECT_NEAR(c.v, std::cos(0.3), 2e-16);
}

// Three inputs far apart: a moving vehicle at mid-latitude, one at rest with zero rotation in the south,
// and a fast-turning one near the pole.
struct Input {
  NavState<double> state;
  Increment<double> inc;
};
std::array<Input, 3> inputs() {
  const double dt = 0.01;
  return {{
      {NavState<double>::initial(quat_from_euler(Euler<double>{0.1, -0.2, 1.0}),
                                 Vec3<double>{30.0, -5.0, 0.2}, 35.0 * kDeg, 0.4, 300.0),
       {Vec3<double>{0.02, -0.01, 0.03}, Vec3<double>{0.5, 0.1, -9.8} * dt, dt}},
      {NavState<double>::initial(Quat<double>::identity(), Vec3<double>::zero(), -70.0 * kDeg, 3.0, 0.0),
       {Vec3<double>::zero(), Vec3<double>{0.0, 0.0, -9.8} * dt, dt}},
      {NavState<double>::initial(quat_from_euler(Euler<double>{2.0, 0.5, -2.5}),
                                 Vec3<double>{250.0, 100.0, -3.0}, 89.9 * kDeg, -2.0, 9000.0),
       {Vec3<double>{0.6, 0.5, -0.4}, Vec3<double>{3.0, -2.0, -9.0} * dt, dt}},
  }};
}
template <class K>
std::array<Increment<double>, K::kSamples> samples(const Increment<double>& m) {
  std::array<Increment<double>, K::kSamples> in;
  in.fill(m);
  return in;
}

TEST(Census, EveryKernelCountsTheSameOnAnyInput) {
  for_each_kernel([&]<class K>() {
    const auto in = inputs();
    const OpCounts first = count_step<K>(in[0].state, samples<K>(in[0].inc)).ops;
    EXPECT_GT(first.flops(), 100) << K::kInfo.name;
    for (std::size_t i = 1; i < in.size(); ++i)
      EXPECT_EQ(count_step<K>(in[i].state, samples<K>(in[i].inc)).ops, first)
          << K::kInfo.name << ", input " << i << ": "
          << count_step<K>(in[i].state, samples<K>(in[i].inc)).ops.summary() << " vs " << first.summary();
  });
}

TEST(Census, TheCountedStepComputesWhatTheDoubleStepComputes) {
  for_each_kernel([&]<class K>() {
    for (const Input& x : inputs()) {
      const auto in = samples<K>(x.inc);
      NavState<double> d = x.state;
      K::template step<double>(d, std::span<const Increment<double>, K::kSamples>(in));
      NavState<double> c = count_step<K>(x.state, in).after;
      // Rounding apart (GCC may fuse a multiply-add in the double instantiation that Counted keeps as two,
      // and double takes sin_cos's unreduced path for small angles): the same numbers.
      std::vector<double> dv, cv;
      d.for_each_field([&](double& v) { dv.push_back(v); });
      c.for_each_field([&](double& v) { cv.push_back(v); });
      ASSERT_EQ(dv.size(), cv.size());
      for (std::size_t j = 0; j < dv.size(); ++j)
        EXPECT_NEAR(cv[j], dv[j], 1e-12 * std::max(1.0, std::abs(dv[j]))) << K::kInfo.name << ", field " << j;
    }
  });
}

TEST(Census, NoKernelCallsLibmSinOrCos) {
  for_each_kernel([&]<class K>() {
    const auto in = inputs();
    const OpCounts ops = count_step<K>(in[0].state, samples<K>(in[0].inc)).ops;
    EXPECT_EQ(ops.sin + ops.cos + ops.other_math, 0) << K::kInfo.name << ": " << ops.summary();
    // At least the latitude's; seed-wander takes sin φ and its Earth terms from q_ne and calls none.
    if (K::kInfo.name != "seed-wander") {
      EXPECT_GE(ops.sincos, 1) << K::kInfo.name;
    } else {
      EXPECT_EQ(ops.sincos, 0) << K::kInfo.name;
    }
  });
}

}  // namespace
