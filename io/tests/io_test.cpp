#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scratch_dir.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/text_table.hpp"

namespace strapbench::io {
namespace {

namespace fs = std::filesystem;
using IoTest = test::ScratchDir;  // a scratch directory per test, write(), error_of()

TEST_F(IoTest, ReadsImuWithCommentsCommasAndBlankLines) {
  const auto p = write("imu.txt", "# header\n0.01 1e-3 0 0 0 0 -0.098\n\n0.02,1e-3,0,0,0,0,-0.098  # c\n");
  const auto r = read_imu_file(p, {0.0});
  ASSERT_EQ(r.size(), 2u);
  EXPECT_EQ(r[1].t, 0.02);
  EXPECT_EQ(r[1].dvel.z, -0.098);
  const auto inc = to_increments(r, 0.0);
  EXPECT_DOUBLE_EQ(inc[0].dt, 0.01);
  EXPECT_DOUBLE_EQ(inc[1].dt, 0.01);
}

TEST_F(IoTest, ImuRoundTripIsBitExact) {
  std::vector<ImuRecord> recs = {{0.1, {1.0 / 3, -2e-300, 0.0}, {M_PI, -1e10, 5e-324}},
                                 {0.2, {-0.0, 1e-17, 7.0}, {1, 2, 3}}};
  const auto p = write("rt.txt", format_imu(recs));
  const auto back = read_imu_file(p, {0.0});
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].dtheta.x, recs[0].dtheta.x);
  EXPECT_EQ(back[0].dvel.z, recs[0].dvel.z);
  EXPECT_EQ(back[0].dvel.x, recs[0].dvel.x);
}

TEST_F(IoTest, ErrorsNameFileLineAndField) {
  const auto cols = write("cols.txt", "0.01 0 0 0 0 0 0\n0.02 0 0 0 0 0\n");
  EXPECT_EQ(error_of([&] { read_imu_file(cols, {0.0}); }), cols + ":2: expected 7 columns, got 6");
  const auto word = write("word.txt", "0.01 0 0 abc 0 0 0\n");
  EXPECT_EQ(error_of([&] { read_imu_file(word, {0.0}); }),
            word + ":1: field 4 (dtheta_z): 'abc' is not a number");
  const auto nan = write("nan.txt", "0.01 0 0 0 nan 0 0\n");
  EXPECT_EQ(error_of([&] { read_imu_file(nan, {0.0}); }), nan + ":1: field 5 (dvel_x): 'nan' is not finite");
  const auto inf = write("inf.txt", "0.01 0 0 0 0 -inf 0\n");
  EXPECT_EQ(error_of([&] { read_imu_file(inf, {0.0}); }), inf + ":1: field 6 (dvel_y): '-inf' is not finite");
  const auto back = write("back.txt", "0.01 0 0 0 0 0 0\n0.02 0 0 0 0 0 0\n0.02 0 0 0 0 0 0\n");
  EXPECT_NE(error_of([&] {
              read_imu_file(back, {0.0});
            }).find(back + ":3: field 1 (time): 0.020000 does not increase"),
            std::string::npos);
  const auto early = write("early.txt", "0.01 0 0 0 0 0 0\n");
  EXPECT_NE(error_of([&] { read_imu_file(early, {5.0}); }).find("initial state's time"), std::string::npos);
  std::string gap_text;
  for (int k = 1; k <= 10; ++k)
    gap_text += std::to_string(k * 0.01) + " 0 0 0 0 0 0\n";
  gap_text += "0.5 0 0 0 0 0 0\n";
  const auto gap = write("gap.txt", gap_text);
  EXPECT_NE(error_of([&] { read_imu_file(gap, {0.0}); }).find(gap + ":11: field 1 (time): gap of 0.4 s"),
            std::string::npos);
  EXPECT_NE(error_of([&] {
              read_imu_file((dir_ / "missing.txt").string(), {0.0});
            }).find("missing.txt: cannot open"),
            std::string::npos);
  const auto empty = write("empty.txt", "# nothing\n\n");
  EXPECT_EQ(error_of([&] { read_imu_file(empty, {0.0}); }), empty + ": no data rows");
  const auto huge = write("huge.txt", "0.01 1e999 0 0 0 0 0\n");
  EXPECT_EQ(error_of([&] { read_imu_file(huge, {0.0}); }),
            huge + ":1: field 2 (dtheta_x): '1e999' is out of range");
}

TEST_F(IoTest, NavRecordParsingAndRoundTrip) {
  const NavRecord r = parse_nav_record("10, 45.5, -122.25, 100, 1, 2, 3, 10, -5, 270", "--init");
  EXPECT_EQ(r.lon_deg, -122.25);
  EXPECT_EQ(error_of([] { parse_nav_record("1,2,3", "--init"); }), "--init: expected 10 values, got 3");
  EXPECT_EQ(error_of([] { parse_nav_record("0,95,0,0,0,0,0,0,0,0", "--init"); }),
            "--init: latitude 95.000000 deg outside [-90, 90]");
  EXPECT_EQ(error_of([] { parse_nav_record("0,x,0,0,0,0,0,0,0,0", "--init"); }),
            "--init: value 2: 'x' is not a number");
  const NavRecord back = to_record(r.t, to_state(r));
  EXPECT_NEAR(back.lat_deg, 45.5, 1e-13);
  EXPECT_NEAR(back.roll_deg, 10.0, 1e-12);
  EXPECT_NEAR(back.yaw_deg, -90.0, 1e-12);  // 270° comes back wrapped to (−180, 180]
  const auto p = write("nav.txt", format_nav({r, back}));
  const auto recs = read_nav_file(p);
  ASSERT_EQ(recs.size(), 2u);
  EXPECT_EQ(recs[0].v_D, 3.0);
}

// Found by fuzz/ (fuzz_init, fuzz_nav_npy): an attitude angle of 5e307 deg passed check_plausible, and
// sin_cos (exact to 2 ulp up to 1e6 rad, meaningless from about 1e16 rad) made the initial attitude NaN.
TEST_F(IoTest, PlausibleStateBoundsTheAttitudeAngles) {
  NavRecord r = parse_nav_record("0,30.5,114.2,20,1,2,0,0.1,5e307,0", "--init");
  EXPECT_EQ(error_of([&] { check_plausible(r, "--init"); }),
            "--init: pitch = 5e+307 deg outside [-360, 360] deg");
  r.pitch_deg = -360.0, r.roll_deg = 360.0, r.yaw_deg = 359.5;  // one turn either way is an attitude
  EXPECT_NO_THROW(check_plausible(r, "--init"));
  r.yaw_deg = -360.5;
  EXPECT_EQ(error_of([&] { check_plausible(r, "x.txt:1"); }),
            "x.txt:1: yaw = -360.5 deg outside [-360, 360] deg");
  r.yaw_deg = 0, r.roll_deg = 1e17;
  EXPECT_EQ(error_of([&] { check_plausible(r, "--init"); }),
            "--init: roll = 1e+17 deg outside [-360, 360] deg");
}

// The in-memory readers (the fuzz targets' entry points) are the file readers' own code: the same records
// and the same messages, with the name given standing for the path.
TEST_F(IoTest, InMemoryReadersAgreeWithTheFileReaders) {
  const std::string nav = "# t lat lon h vN vE vD r p y\n0 1 2 3 4 5 6 7 8 9\n\n0.5 1 2 3 4 5 6 7 8 9\n";
  const auto p = write("nav.txt", nav);
  const auto from_file = read_nav_file(p);
  const auto in_memory = parse_nav_text(nav, p);
  ASSERT_EQ(in_memory.size(), 2u);
  EXPECT_EQ(in_memory[1].t, from_file[1].t);
  EXPECT_EQ(parse_first_nav_record(nav, p).t, read_first_nav_record(p).t);
  const std::string bad = "0 1 2 3 4 5 6 7 8 9\n0.5 1 2 3 x 5 6 7 8 9\n";
  const auto q = write("bad.txt", bad);
  EXPECT_EQ(error_of([&] { parse_nav_text(bad, q); }), error_of([&] { read_nav_file(q); }));
  EXPECT_EQ(parse_first_nav_record(bad, q).h, 3.0);  // the first record only: line 2 is not read

  const std::vector<NavRecord> recs = {{0, 1, 2, 3, 4, 5, 6, 7, 8, 9}, {1, -91, 2, 3, 4, 5, 6, 7, 8, 9}};
  const auto n = path("nav.npy");
  write_nav_file(n, recs);
  std::ifstream in(n, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(error_of([&] { parse_nav_npy(bytes, n); }), error_of([&] { read_nav_file(n); }));
  EXPECT_EQ(parse_nav_npy(bytes, n, 1).front().lat_deg, read_first_nav_record(n).lat_deg);
  EXPECT_EQ(error_of([&] { parse_nav_npy(bytes.substr(0, bytes.size() - 1), n, 1); }),
            n + ": truncated: the shape (2, 10) needs 160 bytes of data, the file has 159");

  const std::vector<ImuRecord> imu = {{0.01, {1e-4, 0, 0}, {0, 0, -0.1}}, {0.02, {0, 2e-4, 0}, {0, 0, -0.1}}};
  const auto m = path("imu.npy");
  write_imu_file(m, imu);
  std::ifstream in_imu(m, std::ios::binary);
  const std::string imu_bytes((std::istreambuf_iterator<char>(in_imu)), std::istreambuf_iterator<char>());
  const ImuReadOptions opt{.t0 = 0.0};
  EXPECT_EQ(parse_imu_npy(imu_bytes, m, opt)[1].dtheta.y, 2e-4);
  const ImuReadOptions later{.t0 = 0.015};
  EXPECT_EQ(error_of([&] { parse_imu_npy(imu_bytes, m, later); }),
            error_of([&] { read_imu_file(m, later); }));
}

TEST_F(IoTest, AtomicWriteLeavesNothingOnFailure) {
  const std::string p = (dir_ / "out.txt").string();
  write_file_atomic(p, "hello\n");
  std::ifstream in(p);
  std::string s;
  std::getline(in, s);
  EXPECT_EQ(s, "hello");
  const std::string bad = (dir_ / "no_such_dir" / "out.txt").string();
  EXPECT_NE(error_of([&] { write_file_atomic(bad, "x"); }).find("cannot write"), std::string::npos);
  EXPECT_FALSE(fs::exists(bad + ".tmp"));
}

}  // namespace
}  // namespace strapbench::io
