// The fast text reader gives the messages the line-by-line reader gave (io_test's cases, and these
// malformed lines): the expected strings are what the reader before the fast path printed for them.
#include <string>

#include <gtest/gtest.h>

#include "scratch_dir.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"

namespace strapbench::io::test {
namespace {

using TextErrors = ScratchDir;

struct Case {
  const char* text;
  const char* message;  // after "path:"
};

TEST_F(TextErrors, MalformedLinesGiveTheNamedErrorsOfTheStrictReader) {
  const Case cases[] = {
      {"0.01 0 0 0 0 0\n", "1: expected 7 columns, got 6"},
      {"0.01 0 0 0 0 0 0 0\n", "1: expected 7 columns, got 8"},
      {"0.01,0,0,0,0,0,0,9\n", "1: expected 7 columns, got 8"},
      {"0.01 0 abc 0 0\n", "1: expected 7 columns, got 5"},  // the count is checked before the fields
      {"0.01 0 1e400 0 0 0 0\n", "1: field 3 (dtheta_y): '1e400' is out of range"},
      {"0.01 0 0 0 0 0 -1e400\n", "1: field 7 (dvel_z): '-1e400' is out of range"},
      {"0.01 0 0 nan 0 0 0\n", "1: field 4 (dtheta_z): 'nan' is not finite"},
      {"0.01 0 0 0 0 infinity 0\n", "1: field 6 (dvel_y): 'infinity' is not finite"},
      {"1.0abc 0 0 0 0 0 0\n", "1: field 1 (time): '1.0abc' is not a number"},
      {"0.01 0 0 0 0 0 0x10\n", "1: field 7 (dvel_z): '0x10' is not a number"},
      {"0.01 0 0 0 0 0 +1\n", "1: field 7 (dvel_z): '+1' is not a number"},
      {"0.01 0 0 0 0 0 1e\n", "1: field 7 (dvel_z): '1e' is not a number"},
      {"0.01 0 0 0 0 0 1e-400\n", "1: field 7 (dvel_z): '1e-400' is out of range"},
      {"0.01 0 0 0 0 0 1e400abc\n", "1: field 7 (dvel_z): '1e400abc' is out of range"},
      {"0.01 0 0 0 0 0 0\n0.01 0 0 0 0 0 0\n",
       "2: field 1 (time): 0.010000 does not increase (previous 0.010000)"},
      {"# h\n\n0.02 0 0 0 0 0 0\n0.01 0 0 0 0 0 0\n",
       "4: field 1 (time): 0.010000 does not increase (previous 0.020000)"},
      {"0.01 0 0 0 0 0 0\n0.02 0 0 0 0 0 0 # c\n0.03 0 0 0 0 x 0\n",
       "3: field 6 (dvel_y): 'x' is not a number"},
      {"0.01 0 0 0 0 0 0\r\n0.02 0 0 0 0 0\r\n", "2: expected 7 columns, got 6"},
  };
  for (const Case& c : cases) {
    const auto p = write("imu.txt", c.text);
    EXPECT_EQ(error_of([&] { read_imu_file(p, {0.0}); }), p + ":" + c.message) << c.text;
    // In memory, the same message with the name given.
    EXPECT_EQ(error_of([&] { parse_imu_text(c.text, "mem", {0.0}); }), std::string("mem:") + c.message);
  }
  // No trailing newline, CRLF, tabs, commas and comments are data as before.
  const auto r =
      parse_imu_text("0.01\t0,0 0 0 0 0\r\n# c\n0.02 0 0 0 0 0 1e-3 # t\n0.03 1 2 3 4 5 6", "m", {0.0});
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[1].dvel.z, 1e-3);
  EXPECT_EQ(r[2].dvel.z, 6.0);
}

TEST_F(TextErrors, NavigationFilesKeepTheirChecks) {
  const auto p = write("nav.txt", "0 45 0 0 0 0 0 0 0 0\n1 95 0 0 0 0 0 0 0 0\n");
  EXPECT_EQ(error_of([&] { read_nav_file(p); }), p + ":2: field 2 (lat): outside [-90, 90] deg");
  // The first epoch alone: what follows it is not read.
  EXPECT_EQ(read_first_nav_record(p).lat_deg, 45.0);
  const auto q = write("nav2.txt", "# header\n\n1 2 3 4 5 6 7 8 9 10\nnot read\n");
  EXPECT_EQ(read_first_nav_record(q).yaw_deg, 10.0);
  const auto e = write("nav3.txt", "# only a header\n");
  EXPECT_EQ(error_of([&] { read_first_nav_record(e); }), e + ": no data rows");
  const auto b = write("nav4.txt", "1 2 3 4 5 6 7 8 9\n");
  EXPECT_EQ(
      error_of([&] { read_first_nav_record(b); }),
      b + ":1: expected 10 columns (strapbench: time, lat, lon, h, v_N, v_E, v_D, roll, pitch, yaw) or 11 "
          "(KF-GINS: GPS week, seconds of week, then the same nine), got 9");
}

}  // namespace
}  // namespace strapbench::io::test
