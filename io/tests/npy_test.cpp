// The .npy reader: the layout it writes (io/README.md), and a named error for each way a file can be wrong,
// with the same value checks as text, at "file: row R: field".
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scratch_dir.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/npy.hpp"

namespace strapbench::io::test {
namespace {

using Npy = ScratchDir;

/// A .npy file by hand: version 1.0, `dict` padded to 64 bytes, then `values` as little-endian doubles.
std::string npy_bytes(const std::string& dict, const std::vector<double>& values) {
  std::string d = dict;
  while ((10 + d.size() + 1) % 64 != 0)
    d += ' ';
  d += '\n';
  std::string s = std::string("\x93NUMPY\x01\x00", 8);
  s += char(d.size() & 0xff), s += char(d.size() >> 8);
  s += d;
  s.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(double));
  return s;
}

std::vector<double> resting(std::size_t rows) {
  std::vector<double> v;
  for (std::size_t k = 1; k <= rows; ++k)
    v.insert(v.end(), {0.01 * double(k), 0, 0, 0, 0, 0, -0.098});
  return v;
}

std::string dict(const std::string& shape, const std::string& descr = "<f8", const char* order = "False") {
  return "{'descr': '" + descr + "', 'fortran_order': " + order + ", 'shape': " + shape + ", }";
}

TEST_F(Npy, HeaderIsVersionOneAlignedTo64Bytes) {
  const std::string h = npy_header(600000, 7);
  EXPECT_EQ(h.size() % 64, 0u);
  EXPECT_EQ(h.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  EXPECT_EQ(std::size_t((unsigned char)h[8]) | std::size_t((unsigned char)h[9]) << 8, h.size() - 10);
  EXPECT_EQ(h.find("{'descr': '<f8', 'fortran_order': False, 'shape': (600000, 7), }"), 10u);
  EXPECT_EQ(h.back(), '\n');
  // A hand-made file of that layout reads.
  const auto p = write("ok.npy", npy_bytes(dict("(3, 7)"), resting(3)));
  const auto r = read_imu_file(p, {0.0});
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[2].t, 0.03);
  EXPECT_EQ(r[2].dvel.z, -0.098);
}

TEST_F(Npy, EachMalformedFileIsANamedError) {
  const std::string good = npy_bytes(dict("(3, 7)"), resting(3));
  struct Case {
    const char* name;
    std::string bytes;
    std::string message;  // after "path: "
  };
  std::string magic = good;
  magic[1] = 'X';
  const std::string truncated = good.substr(0, good.size() - 9);
  const Case cases[] = {
      {"magic", magic, "not a .npy file (no \\x93NUMPY magic at its start)"},
      {"text", "0.01 0 0 0 0 0 0\n", "not a .npy file (no \\x93NUMPY magic at its start)"},
      {"float32", npy_bytes(dict("(3, 7)", "<f4"), resting(3)),
       "dtype '<f4' is not '<f8' (little-endian float64; numpy: a.astype('<f8'))"},
      {"big-endian", npy_bytes(dict("(3, 7)", ">f8"), resting(3)),
       "dtype '>f8' is not '<f8' (little-endian float64; numpy: a.astype('<f8'))"},
      {"fortran", npy_bytes(dict("(3, 7)", "<f8", "True"), resting(3)),
       "fortran_order is True: C order (row by row) is required (numpy: np.ascontiguousarray(a))"},
      {"columns", npy_bytes(dict("(3, 6)"), resting(3)), "expected 7 columns, got 6"},
      {"one dimension", npy_bytes(dict("(21,)"), resting(3)), "shape has 1 dimension(s), not 2 (rows, 7)"},
      {"truncated", truncated, "truncated: the shape (3, 7) needs 168 bytes of data, the file has 159"},
      {"trailing", good + "xx", "2 bytes after the data its shape (3, 7) announces"},
      {"version", std::string("\x93NUMPY\x04\x00", 8) + good.substr(8),
       ".npy format version 4 is not 1, 2 or 3"},
      {"no shape", npy_bytes("{'descr': '<f8', 'fortran_order': False, }", resting(3)),
       "not a .npy header: 'descr', 'fortran_order' and 'shape' are required"},
      {"empty", npy_bytes(dict("(0, 7)"), {}), "no data rows"},
  };
  for (const Case& c : cases) {
    const auto p = write("bad.npy", c.bytes);
    EXPECT_EQ(error_of([&] { read_imu_file(p, {0.0}); }), p + ": " + c.message) << c.name;
  }
  const auto nav = write("nav.npy", good);
  EXPECT_EQ(error_of([&] { read_nav_file(nav); }), nav + ": expected 10 columns, got 7");
  EXPECT_NE(error_of([&] { read_imu_file(path("missing.npy"), {0.0}); }).find("missing.npy: cannot open"),
            std::string::npos);
}

TEST_F(Npy, ValuesMeetTheTextChecksNamingRowAndField) {
  auto with = [&](std::size_t row, std::size_t col, double x) {
    std::vector<double> v = resting(12);
    v[row * 7 + col] = x;
    return write("v.npy", npy_bytes(dict("(12, 7)"), v));
  };
  const auto nan = with(4, 4, NAN);
  EXPECT_EQ(error_of([&] { read_imu_file(nan, {0.0}); }),
            nan + ": row 5: field 5 (dvel_x): 'nan' is not finite");
  const auto inf = with(0, 6, -INFINITY);
  EXPECT_EQ(error_of([&] { read_imu_file(inf, {0.0}); }),
            inf + ": row 1: field 7 (dvel_z): '-inf' is not finite");
  const auto back = with(2, 0, 0.02);
  EXPECT_EQ(error_of([&] { read_imu_file(back, {0.0}); }),
            back + ": row 3: field 1 (time): 0.020000 does not increase (previous 0.020000)");
  EXPECT_NE(error_of([&] { read_imu_file(with(0, 0, 0.01), {5.0}); })
                .find("row 1: field 1 (time): 0.010000 does "
                      "not increase (previous 5.000000, the "
                      "initial state's time; a file whose first record lies at t0 needs --first-sample "
                      "history)"),
            std::string::npos);
  const auto gap = with(11, 0, 0.5);
  EXPECT_NE(
      error_of([&] { read_imu_file(gap, {0.0}); }).find(gap + ": row 12: field 1 (time): gap of 0.39 s"),
      std::string::npos);
  ImuReadOptions plausible{.t0 = 0.0, .plausible = true, .max_rate_rad_s = 10.0, .max_accel_mps2 = 2000.0};
  const auto fast = with(6, 1, 4.0);
  EXPECT_NE(error_of([&] {
              read_imu_file(fast, plausible);
            }).find(fast + ": row 7: fields 2-4 (dtheta): |dtheta| = 4 rad"),
            std::string::npos);
  const auto rate = with(6, 1, 0.2);
  EXPECT_NE(
      error_of([&] { read_imu_file(rate, plausible); }).find("row 7: fields 2-4 (dtheta): 1145.92 deg/s"),
      std::string::npos);
  // Navigation: finite, |lat| <= 90.
  std::vector<double> nav(20, 0.0);
  nav[10] = 1.0, nav[11] = 95.0;
  const auto lat = write("lat.npy", npy_bytes(dict("(2, 10)"), nav));
  EXPECT_EQ(error_of([&] { read_nav_file(lat); }), lat + ": row 2: field 2 (lat): outside [-90, 90] deg");
  EXPECT_EQ(read_first_nav_record(lat).lat_deg, 0.0);  // the first row alone is read
  nav[11] = 0.0, nav[19] = NAN;
  const auto yaw = write("yaw.npy", npy_bytes(dict("(2, 10)"), nav));
  EXPECT_EQ(error_of([&] { read_nav_file(yaw); }), yaw + ": row 2: field 10 (yaw): 'nan' is not finite");
}

TEST_F(Npy, NothingIsLeftWhenAWriteFails) {
  const std::string bad = path("no_such_dir/imu.npy");
  EXPECT_NE(error_of([&] {
              write_imu_file(bad, {{0.01, {0, 0, 0}, {0, 0, 0}}});
            }).find("cannot write"),
            std::string::npos);
  EXPECT_FALSE(fs::exists(bad + ".tmp"));
}

}  // namespace
}  // namespace strapbench::io::test
