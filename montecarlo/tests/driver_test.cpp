// The Monte Carlo driver: vehicle i's result is a function of (seed, i) only, and equals the scalar path
// (sensors::corrupt_records, the file `reference --imu-errors` writes, through the scalar kernel) bit for
// bit.
#include <gtest/gtest.h>

#include <span>
#include <vector>

#include "strapbench/io/nav_file.hpp"
#include "strapbench/kernels/multi_sample.hpp"
#include "strapbench/kernels/seed.hpp"
#include "strapbench/montecarlo/driver.hpp"
#include "strapbench/reference/catalogue.hpp"
#include "strapbench/reference/generator.hpp"
#include "strapbench/run/mechanize.hpp"
#include "strapbench/sensors/corrupt_records.hpp"
#include "strapbench/sensors/grades.hpp"

namespace strapbench::montecarlo {
namespace {

struct Data {
  reference::ReferenceData ref;
  std::vector<Increment<double>> exact;
  NavState<double> init;
};
Data make(const char* motion, double duration) {
  reference::ParamValues p;
  const auto tr = reference::make_motion(motion, "", &p);
  reference::GenerateOptions opt;
  opt.rate = 100.0;
  opt.duration = duration;
  Data d{reference::generate(*tr, opt), {}, {}};
  d.exact = io::to_increments(d.ref.imu, 0.0);
  d.init = io::to_state(d.ref.truth[0]);
  return d;
}

bool same(const NavState<double>& a, const NavState<double>& b) {
  NavState<double> x = a, y = b;
  std::vector<double> u, v;
  x.for_each_field([&](double& f) { u.push_back(f); });
  y.for_each_field([&](double& f) { v.push_back(f); });
  for (std::size_t i = 0; i < u.size(); ++i)
    if (std::bit_cast<std::uint64_t>(u[i]) != std::bit_cast<std::uint64_t>(v[i]))
      return false;
  return true;
}

template <class K>
void check_against_scalar(const char* motion) {
  const Data d = make(motion, 20.0);
  const auto& spec = sensors::find_imu_grade("tactical")->spec;
  MonteCarloBatch<K> a(37, d.init, spec, 0.01, 2024, 1);
  // in two blocks, the second split unevenly: blocks must not matter
  const std::size_t n = d.exact.size() / (4 * K::kSamples) * (4 * K::kSamples),
                    half = n / 4 / K::kSamples * K::kSamples;
  a.advance(std::span<const Increment<double>>(d.exact.data(), half), 0);
  a.advance(std::span<const Increment<double>>(d.exact.data() + half, n - half), std::uint32_t(half));
  MonteCarloBatch<K> b(20, d.init, spec, 0.01, 2024, 2);
  b.advance(std::span<const Increment<double>>(d.exact.data(), n), 0);
  // A one-sample kernel can start a block at an odd sample, whose noise the driver draws unpaired (its own
  // block and half of the pair's shared one, sensors::NoiseChunk) instead of by pairs: the same bits either
  // way.
  if constexpr (K::kSamples == 1) {
    MonteCarloBatch<K> odd(20, d.init, spec, 0.01, 2024, 1);
    for (const auto& [from, to] : {std::pair<std::size_t, std::size_t>{0, 3}, {3, 10}, {10, n}})
      odd.advance(std::span<const Increment<double>>(d.exact.data() + from, to - from), std::uint32_t(from));
    for (std::size_t i : {0u, 7u, 8u, 19u})
      EXPECT_TRUE(same(b.state(i), odd.state(i))) << motion << " vehicle " << i << ": odd block starts";
  }
  // one rank's share: vehicles 13..35 of the run (a start that is no whole pack)
  MonteCarloBatch<K> c(23, d.init, spec, 0.01, 2024, 1, 13);
  c.advance(std::span<const Increment<double>>(d.exact.data(), n), 0);
  for (std::size_t i : {13u, 16u, 20u, 21u, 35u})
    EXPECT_TRUE(same(a.state(i), c.state(i - 13))) << motion << " vehicle " << i << ": in a batch of 13..35";
  for (std::size_t i : {0u, 5u, 7u, 8u, 19u}) {
    EXPECT_TRUE(same(a.state(i), b.state(i)))
        << motion << " vehicle " << i << ": N = 37 vs 20, blocks, threads";
    // the scalar path
    const auto bad = sensors::corrupt_records(d.ref.imu, 0.0, 0.01, spec, 2024, i);
    std::vector<Increment<double>> incs = io::to_increments(bad, 0.0);
    incs.resize(n);
    for (std::size_t k = 0; k < n; ++k)
      incs[k].dt = d.exact[k].dt;  // the time tags' own intervals, as the batch uses them
    NavState<double> s = d.init;
    mechanize<K>(s, incs, [](std::size_t, const NavState<double>&) {});
    EXPECT_TRUE(same(s, a.state(i))) << motion << " vehicle " << i << ": scalar path";
  }
  // and vehicles differ
  EXPECT_NE(a.state(0).lat, a.state(1).lat);
}

TEST(MonteCarloBatch, VehicleDependsOnSeedAndIndexOnlyAndEqualsTheScalarPath) {  // and not on the offset
  check_against_scalar<SeedKernel>("drive");
  check_against_scalar<Quat4>("flight");
}

}  // namespace
}  // namespace strapbench::montecarlo
