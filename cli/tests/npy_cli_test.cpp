// The commands on .npy files: `reference --format npy` writes the same numbers as text, `mechanize` from
// them gives the same navigation bit for bit, and a malformed .npy stops with its named error, exit 2.
#include <bit>
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "cli_fixture.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"

namespace {

using strapbench::cli_test::Cli;
using strapbench::cli_test::Result;
namespace fs = strapbench::cli_test::fs;
namespace io = strapbench::io;

template <class R>
void expect_same_bits(const std::vector<R>& a, const std::vector<R>& b, const char* what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  const auto* x = reinterpret_cast<const double*>(a.data());
  const auto* y = reinterpret_cast<const double*>(b.data());
  for (std::size_t i = 0; i < a.size() * sizeof(R) / sizeof(double); ++i)
    ASSERT_EQ(std::bit_cast<std::uint64_t>(x[i]), std::bit_cast<std::uint64_t>(y[i]))
        << what << " value " << i;
}

TEST_F(Cli, NpyRunsGiveTheBitsOfTextRuns) {
  const std::string ref = "reference flight --rate 200 --duration 3 ";
  ASSERT_EQ(run(ref + "--out " + path("t")).code, 0);
  const Result r = run(ref + "--format npy --out " + path("n"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(path("n/imu.npy")) && fs::exists(path("n/truth.npy")) &&
              !fs::exists(path("n/imu.txt")));
  EXPECT_NE(slurp(path("n/meta.json")).find("\"imu\": \"imu.npy\", \"truth\": \"truth.npy\""),
            std::string::npos);
  expect_same_bits(io::read_imu_file(path("n/imu.npy"), {0.0}), io::read_imu_file(path("t/imu.txt"), {0.0}),
                   "imu");
  expect_same_bits(io::read_nav_file(path("n/truth.npy")), io::read_nav_file(path("t/truth.txt")), "truth");

  const std::string mech = "mechanize --kernel quat2 ";
  ASSERT_EQ(run(mech + "--imu " + path("t/imu.txt") + " --init-file " + path("t/truth.txt") + " --out " +
                path("nav.txt"))
                .code,
            0);
  const Result m = run(mech + "--imu " + path("n/imu.npy") + " --init-file " + path("n/truth.npy") +
                       " --out " + path("nav.npy"));
  ASSERT_EQ(m.code, 0) << m.err;
  expect_same_bits(io::read_nav_file(path("nav.npy")), io::read_nav_file(path("nav.txt")), "navigation");
  EXPECT_EQ(run("reference flight --format csv --out " + path("x")).code, 2);
}

TEST_F(Cli, MalformedNpyStopsWithItsNamedError) {
  ASSERT_EQ(run("reference stationary --rate 100 --duration 1 --format npy --out " + path("n")).code, 0);
  std::string bytes = slurp(path("n/imu.npy"));
  write("short.npy", bytes.substr(0, bytes.size() - 8));
  const Result r = run("mechanize --imu " + path("short.npy") + " --init-file " + path("n/truth.npy") +
                       " --out " + path("o.npy"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(
      r.err.find("short.npy: truncated: the shape (100, 7) needs 5600 bytes of data, the file has 5592"),
      std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(path("o.npy")));
  EXPECT_FALSE(fs::exists(path("o.npy.tmp")));
}

}  // namespace
