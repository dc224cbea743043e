// KF-GINS' 11-column navigation files through the commands: reference writes truth.nav, mechanize and
// propagate read it (detected by its column count) and write it (--format kf-gins), compare takes either
// layout; the numbers are those of strapbench's own 10 columns, bit for bit, and the week rolls over.
#include <bit>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_fixture.hpp"
#include "strapbench/io/gps_time.hpp"
#include "strapbench/io/nav_file.hpp"

namespace {

using strapbench::cli_test::Cli;
using strapbench::cli_test::Result;
namespace io = strapbench::io;
namespace fs = strapbench::cli_test::fs;

void expect_same_bits(const std::vector<io::NavRecord>& a, const std::vector<io::NavRecord>& b,
                      const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  const auto* x = reinterpret_cast<const double*>(a.data());
  const auto* y = reinterpret_cast<const double*>(b.data());
  for (std::size_t i = 0; i < a.size() * io::kNavColumns; ++i)
    ASSERT_EQ(std::bit_cast<std::uint64_t>(x[i]), std::bit_cast<std::uint64_t>(y[i]))
        << what << ": record " << i / io::kNavColumns << ", column " << i % io::kNavColumns;
}

/// The first line of `text` that is not a comment.
std::string first_data_line(const std::string& text) {
  for (std::size_t at = 0, end; (end = text.find('\n', at)) != std::string::npos; at = end + 1)
    if (text[at] != '#')
      return text.substr(at, end - at);
  return "";
}

class KfGins : public Cli {
 protected:
  void SetUp() override {
    Cli::SetUp();
    const std::string ref = "reference coning --rate 100 --duration 2 --out ";
    ASSERT_EQ(run(ref + path("t")).code, 0);
    const Result k = run(ref + path("k") + " --format kf-gins --gps-start 2200,0");
    ASSERT_EQ(k.code, 0) << k.err;
  }
};

TEST_F(KfGins, ReferenceMechanizeAndCompareGiveTheTenColumnRunsBits) {
  // reference: imu.txt as before, truth.nav in 11 columns with week 2200, the start in meta.json.
  EXPECT_EQ(slurp(path("k/imu.txt")), slurp(path("t/imu.txt")));
  EXPECT_FALSE(fs::exists(path("k/truth.txt")));
  EXPECT_EQ(first_data_line(slurp(path("k/truth.nav"))).rfind("2200 0 ", 0), 0u);
  const std::string meta = slurp(path("k/meta.json"));
  EXPECT_NE(meta.find("\"truth\": \"truth.nav\""), std::string::npos) << meta;
  EXPECT_NE(meta.find("\"gps_start\": {\"week\": 2200, \"sow\": 0}"), std::string::npos) << meta;
  expect_same_bits(io::read_nav_file(path("k/truth.nav")), io::read_nav_file(path("t/truth.txt")), "truth");

  // mechanize from truth.nav (its week the start), written as 11 columns: the 10-column run's numbers.
  const Result a = run("mechanize --imu " + path("t/imu.txt") + " --init-file " + path("t/truth.txt") +
                       " --out " + path("nav.txt"));
  ASSERT_EQ(a.code, 0) << a.err;
  const Result b = run("mechanize --imu " + path("k/imu.txt") + " --init-file " + path("k/truth.nav") +
                       " --format kf-gins --out " + path("nav.nav"));
  ASSERT_EQ(b.code, 0) << b.err;
  expect_same_bits(io::read_nav_file(path("nav.nav")), io::read_nav_file(path("nav.txt")), "navigation");
  const Result out = run("mechanize --imu " + path("k/imu.txt") + " --init-file " + path("k/truth.nav") +
                         " --format kf-gins");
  ASSERT_EQ(out.code, 0) << out.err;
  EXPECT_EQ(out.out, slurp(path("nav.nav")));  // standard output: the same text

  // compare: either layout on either side, the same table.
  const Result c10 = run("compare " + path("nav.txt") + " " + path("t/truth.txt"));
  ASSERT_EQ(c10.code, 0) << c10.err;
  for (const std::string& pair :
       {path("nav.nav") + " " + path("k/truth.nav"), path("nav.txt") + " " + path("k/truth.nav"),
        path("nav.nav") + " " + path("t/truth.txt")}) {
    const Result c = run("compare " + pair);
    ASSERT_EQ(c.code, 0) << pair << ": " << c.err;
    EXPECT_EQ(c.out, c10.out) << pair;
  }
  EXPECT_NE(c10.out.find("201 epochs compared (201 at a truth epoch's time"), std::string::npos) << c10.out;
}

TEST_F(KfGins, PropagateReadsAndWritesElevenColumns) {
  // Three vehicles at the truth's first epoch, as an 11-column file.
  const io::NavRecord r0 = io::read_first_nav_record(path("t/truth.txt"));
  write("init.nav",
        io::format_nav({r0, r0, r0}, io::FileFormat::kf_gins, io::GpsClock(io::GpsTime{2200, 0})));
  const std::string base = "propagate --init-file " + path("init.nav") + " --imu " + path("k/imu.txt");
  const Result f = run(base + " --format kf-gins");
  ASSERT_EQ(f.code, 0) << f.err;
  EXPECT_EQ(first_data_line(f.out).rfind("2200 2 ", 0), 0u) << f.out;
  const auto finals = io::read_nav_file(write("finals.nav", f.out));
  ASSERT_EQ(finals.size(), 3u);
  const Result m = run("mechanize --imu " + path("t/imu.txt") + " --init-file " + path("t/truth.txt"));
  ASSERT_EQ(m.code, 0) << m.err;
  const auto track = io::read_nav_file(write("track.txt", m.out));
  for (const auto& r : finals)
    expect_same_bits({r}, {track.back()}, "final state");
  // Tracks: each vehicle's file is mechanize's 11-column output, byte for byte.
  fs::create_directories(path("tracks"));
  ASSERT_EQ(run(base + " --format kf-gins --out " + path("tracks")).code, 0);
  const Result mk =
      run("mechanize --imu " + path("k/imu.txt") + " --init-file " + path("init.nav") + " --format kf-gins");
  ASSERT_EQ(mk.code, 0) << mk.err;
  EXPECT_EQ(slurp(path("tracks/vehicle_2.nav")), mk.out);
  // Without --format the output is strapbench's 10 columns.
  const Result plain = run(base);
  ASSERT_EQ(plain.code, 0) << plain.err;
  expect_same_bits(io::read_nav_file(write("plain.txt", plain.out)), finals, "10-column finals");
  EXPECT_EQ(io::nav_format_of(path("plain.txt")), io::FileFormat::text);
}

TEST_F(KfGins, TheWeekRollsOverAndTheStartIsTheUsersChoice) {
  // The start one second before week 2200 ends: t = 1 s is week 2201's first second.
  ASSERT_EQ(run("reference coning --rate 100 --duration 2 --out " + path("r") +
                " --format kf-gins --gps-start 2200,604799")
                .code,
            0);
  const std::string truth = slurp(path("r/truth.nav"));
  EXPECT_EQ(first_data_line(truth).rfind("2200 604799 ", 0), 0u) << first_data_line(truth);
  EXPECT_NE(truth.find("\n2200 604799.99 "), std::string::npos);
  EXPECT_NE(truth.find("\n2201 0 "), std::string::npos);
  EXPECT_NE(truth.find("\n2201 1 "), std::string::npos);
  // The IMU's times count from t = 0: mechanize needs the same start, and names the clash without it.
  const std::string run_args = "mechanize --imu " + path("r/imu.txt") + " --init-file " + path("r/truth.nav");
  const Result clash = run(run_args);
  EXPECT_EQ(clash.code, 2);
  EXPECT_NE(clash.err.find("imu.txt:2: field 1 (time): 0.010000 does not increase (previous 604799.000000"),
            std::string::npos)
      << clash.err;
  const Result m = run(run_args + " --gps-start 2200,604799 --format kf-gins --out " + path("nav.nav"));
  ASSERT_EQ(m.code, 0) << m.err;
  const Result c = run("compare " + path("nav.nav") + " " + path("r/truth.nav") + " --gps-start 2200,604799");
  ASSERT_EQ(c.code, 0) << c.err;
  EXPECT_NE(c.out.find("201 epochs compared (201 at a truth epoch's time"), std::string::npos) << c.out;
  const Result ref =
      run("compare " + path("nav.nav") + " " + path("t/truth.txt") + " --gps-start 2200,604799");
  ASSERT_EQ(ref.code, 0) << ref.err;
  EXPECT_NE(ref.out.find("201 epochs compared"), std::string::npos) << ref.out;
}

TEST_F(KfGins, BadFilesAndFormatsAreNamedErrors) {
  const auto expect_error = [&](const std::string& args, const std::string& message) {
    const Result r = run(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  };
  const std::string imu = " --imu " + path("t/imu.txt");
  write("nine.txt", "# header\n0 45 7 100 0 0 0 0 0\n");
  expect_error("mechanize" + imu + " --init-file " + path("nine.txt"),
               "nine.txt:2: expected 10 columns (strapbench: time, lat, lon, h, v_N, v_E, v_D, roll, pitch, "
               "yaw) or 11 (KF-GINS: GPS week, seconds of week, then the same nine), got 9");
  expect_error("mechanize" + imu + " --init-file " + path("t/truth.txt") + " --init-format kf-gins",
               "truth.txt:2: expected 11 columns, got 10");
  expect_error(
      "mechanize" + imu + " --init-file " + path("t/truth.txt") + " --format npy --out " + path("x.txt"),
      "must end in .npy");
  expect_error(
      "mechanize" + imu + " --init-file " + path("t/truth.txt") + " --format kf-gins --out " + path("x.npy"),
      "ends in .npy");
  expect_error("mechanize" + imu + " --init 0,45,7,100,0,0,0,0,0,0 --init-format text",
               "--init-format: only with --init-file");
  expect_error("propagate --init 0,45,7,100,0,0,0,0,0,0" + imu + " --format npy", "--format npy:");
  expect_error("reference coning --out " + path("g") + " --gps-start 2200,0", "only with --format kf-gins");
  expect_error("reference coning --out " + path("g") + " --format kf-gins --gps-start 2200,604800",
               "--gps-start: the seconds of week must lie in [0, 604800)");
  EXPECT_FALSE(fs::exists(path("g")));
  write("back.nav",
        "2200 0 45 7 100 0 0 0 0 0 0\n2201 1 45 7 100 0 0 0 0 0 0\n2200 2 45 7 100 0 0 0 0 0 0\n");
  expect_error("compare " + path("back.nav") + " " + path("k/truth.nav"),
               "back.nav:3: field 1 (week): 2200 decreases (line 2 has week 2201)");
  expect_error("compare " + path("t/truth.txt") + " " + path("k/truth.nav") + " --truth-format text",
               "truth.nav:2: expected 10 columns, got 11");
  expect_error("compare " + path("k/truth.nav") + " " + path("k/truth.nav") + " --nav-format csv",
               "--nav-format: 'csv' is none of auto, text, npy, kf-gins");
}

}  // namespace
