// Text and .npy both give back every bit: the shortest text of awkward doubles (subnormals, 0.1, 1e308,
// the largest double, negative zero, values that need all 17 digits) reads back to the same double.
#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scratch_dir.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/number_text.hpp"

namespace strapbench::io::test {
namespace {

using RoundTrip = ScratchDir;

const std::vector<double> kAwkward = {0.1,
                                      0.3,
                                      1.0 / 3.0,
                                      0.30000000000000004,  // the last needs 17 digits
                                      1e308,
                                      DBL_MAX,
                                      -DBL_MAX,
                                      DBL_MIN,
                                      5e-324,
                                      -4.9406564584124654e-324,
                                      2.2250738585072009e-308,  // subnormals
                                      -0.0,
                                      0.0,
                                      1e-300,
                                      123456789012345678.0,
                                      9007199254740993.0,
                                      M_PI,
                                      -M_E,
                                      1e22,
                                      1e23,
                                      5e-5,
                                      100.0,
                                      0.1 + 0.2,
                                      2.0 / 3.0,
                                      std::nextafter(1.0, 2.0),
                                      std::nextafter(1.0, 0.0)};

std::uint64_t bits(double x) {
  return std::bit_cast<std::uint64_t>(x);
}

TEST_F(RoundTrip, ShortestTextReadsBackBitForBit) {
  for (const double x : kAwkward) {
    char buf[kMaxDoubleChars + 1];
    char* end = format_shortest(buf, x);
    ASSERT_LE(end - buf, std::ptrdiff_t(kMaxDoubleChars - 8));
    const std::string text(buf, end);
    double back = 1.0;
    std::from_chars(text.data(), text.data() + text.size(), back);
    EXPECT_EQ(bits(back), bits(x)) << text;
  }
  // Shortest, not 17 digits: what the files now hold.
  char buf[kMaxDoubleChars];
  EXPECT_EQ(std::string(buf, format_shortest(buf, 0.1)), "0.1");
  EXPECT_EQ(std::string(buf, format_shortest(buf, -0.0)), "-0");
  EXPECT_EQ(std::string(buf, format_shortest(buf, 1e308)), "1e+308");
  EXPECT_EQ(std::string(buf, format_shortest(buf, 0.30000000000000004)), "0.30000000000000004");
  EXPECT_EQ(std::string(buf, format_shortest(buf, 5e-324)), "5e-324");
}

/// Records whose every field walks through kAwkward, with increasing times.
std::vector<ImuRecord> awkward_imu() {
  std::vector<ImuRecord> out;
  for (std::size_t k = 0; k < kAwkward.size(); ++k) {
    auto f = [&](std::size_t j) { return kAwkward[(k + j) % kAwkward.size()] * 1e-310; };  // plausible sizes
    out.push_back(
        {0.01 * double(k + 1), {f(0), -f(1), f(2)}, {f(3), f(4), kAwkward[(k + 5) % kAwkward.size()]}});
  }
  return out;
}

void expect_same_bits(const double* a, const double* b, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i)
    ASSERT_EQ(bits(a[i]), bits(b[i])) << "value " << i << ": " << a[i] << " vs " << b[i];
}

TEST_F(RoundTrip, ImuTextAndNpyGiveBackEveryBit) {
  std::vector<ImuRecord> recs = awkward_imu();
  for (auto& r : recs)  // the awkward values themselves, in the unchecked columns
    r.dvel.x = r.dvel.z;
  for (const char* name : {"imu.txt", "imu.npy"}) {
    write_imu_file(path(name), recs);
    const auto back = read_imu_file(path(name), {0.0});
    ASSERT_EQ(back.size(), recs.size()) << name;
    expect_same_bits(reinterpret_cast<const double*>(back.data()),
                     reinterpret_cast<const double*>(recs.data()), recs.size() * kImuColumns);
  }
  // The text file is the in-memory text, and carries no 17-digit tails.
  EXPECT_EQ(slurp(path("imu.txt")), format_imu(recs));
  EXPECT_NE(slurp(path("imu.txt")).find("\n0.01 "), std::string::npos);
}

TEST_F(RoundTrip, NavigationTextAndNpyGiveBackEveryBit) {
  std::vector<NavRecord> recs;
  for (std::size_t k = 0; k < kAwkward.size(); ++k) {
    NavRecord r;
    double* f = reinterpret_cast<double*>(&r);
    for (std::size_t c = 0; c < kNavColumns; ++c)
      f[c] = kAwkward[(k + c) % kAwkward.size()];
    r.lat_deg = std::fmod(r.lat_deg, 90.0);
    recs.push_back(r);
  }
  for (const char* name : {"nav.txt", "nav.npy"}) {
    write_nav_file(path(name), recs);
    const auto back = read_nav_file(path(name));
    ASSERT_EQ(back.size(), recs.size()) << name;
    expect_same_bits(reinterpret_cast<const double*>(back.data()),
                     reinterpret_cast<const double*>(recs.data()), recs.size() * kNavColumns);
    const NavRecord first = read_first_nav_record(path(name));
    expect_same_bits(reinterpret_cast<const double*>(&first), reinterpret_cast<const double*>(&recs[0]),
                     kNavColumns);
  }
  EXPECT_EQ(slurp(path("nav.txt")), format_nav(recs));
}

TEST_F(RoundTrip, LargeFilesSpanManyWriteChunks) {
  // More rows than one write chunk (about 1 MiB of text) holds, so chunk joins are crossed.
  std::vector<ImuRecord> recs;
  for (int k = 1; k <= 30000; ++k)
    recs.push_back({k * 1e-3, {1e-6 * std::sin(k), 2e-6, -3e-6 / k}, {1e-3, -2e-3 * std::cos(k), -9.8e-3}});
  write_imu_file(path("big.txt"), recs);
  const auto back = read_imu_file(path("big.txt"), {0.0});
  ASSERT_EQ(back.size(), recs.size());
  expect_same_bits(reinterpret_cast<const double*>(back.data()), reinterpret_cast<const double*>(recs.data()),
                   recs.size() * kImuColumns);
  EXPECT_EQ(slurp(path("big.txt")), format_imu(recs));
}

}  // namespace
}  // namespace strapbench::io::test
