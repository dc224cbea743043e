// The readers' checks on records in memory (record_checks.hpp) refuse what read_imu_file and read_nav_file
// refuse, with the same reasons after the place.
#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scratch_dir.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/record_checks.hpp"

namespace strapbench::io {
namespace {

using test::error_of;

std::vector<ImuRecord> samples() {
  std::vector<ImuRecord> r;
  for (int k = 1; k <= 10; ++k)
    r.push_back({0.01 * k, {1e-4, 0, 0}, {0, 0, -0.098}});
  return r;
}

const Place kRow = [](std::size_t i) { return "imu[" + std::to_string(i) + "]"; };

/// The reason read_imu_file gives for `r` written as a file (line k + 1 holds record k), after its place.
std::string file_reason(const std::vector<ImuRecord>& r, const ImuReadOptions& opt, std::size_t row) {
  const std::string path = (std::filesystem::temp_directory_path() /
                            ("strapbench_record_checks_" + std::to_string(::getpid()) + ".txt"))
                               .string();
  std::string text = format_imu(r).substr(format_imu({}).size());  // without the header line
  std::ofstream(path) << text;
  const std::string message = error_of([&] { read_imu_file(path, opt); });
  std::filesystem::remove(path);
  const std::string place = path + ":" + std::to_string(row + 1) + ": ";
  EXPECT_EQ(message.substr(0, place.size()), place);
  return message.substr(std::min(place.size(), message.size()));
}

TEST(RecordChecks, InMemorySamplesAreRefusedForTheFileReadersReasons) {
  ImuReadOptions opt{0.0, 5.0, true, 10.0, 100.0};
  struct Case {
    const char* what;
    void (*spoil)(std::vector<ImuRecord>&);
  };
  const Case cases[] = {
      {"time", [](std::vector<ImuRecord>& r) { r[3].t = r[2].t; }},
      {"alias", [](std::vector<ImuRecord>& r) { r[3].dtheta.x = 3.2; }},
      {"rate", [](std::vector<ImuRecord>& r) { r[3].dtheta.z = 0.2; }},  // 20 rad/s > 10
      {"accel", [](std::vector<ImuRecord>& r) { r[3].dvel.y = 2.0; }},   // 200 m/s² > 100
      {"gap",
       [](std::vector<ImuRecord>& r) {
         for (std::size_t k = 3; k < r.size(); ++k)
           r[k].t += 1.0;
       }},
  };
  for (const Case& c : cases) {
    std::vector<ImuRecord> r = samples();
    c.spoil(r);
    const std::string memory = error_of([&] { check_imu_records(r, opt, kRow); });
    ASSERT_EQ(memory.rfind("imu[3]: ", 0), 0u) << c.what << ": " << memory;
    EXPECT_EQ(memory.substr(8), file_reason(r, opt, 3)) << c.what;
  }
  check_imu_records(samples(), opt, kRow);  // and the unspoilt samples pass
}

TEST(RecordChecks, NonFiniteFieldsAreNamedAsTheTextParserNamesThem) {
  std::vector<ImuRecord> r = samples();
  r[4].dvel.z = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(error_of([&] { check_imu_records(r, {0.0}, kRow); }),
            "imu[4]: field 7 (dvel_z): 'nan' is not finite");
  NavRecord n{0, 45, 7, 100, 0, 0, 0, 0, 0, 0};
  const Place at = [](std::size_t) { return std::string("init"); };
  check_nav_records({&n, 1}, at);
  n.lat_deg = 90.5;
  EXPECT_EQ(error_of([&] { check_nav_records({&n, 1}, at); }), "init: field 2 (lat): outside [-90, 90] deg");
  n.lat_deg = 45;
  n.yaw_deg = -std::numeric_limits<double>::infinity();
  EXPECT_EQ(error_of([&] { check_nav_records({&n, 1}, at); }), "init: field 10 (yaw): '-inf' is not finite");
}

TEST(RecordChecks, KernelNamesAndGapBoundAreChecked) {
  EXPECT_EQ(require_kernel("quat4", "--kernel").samples, 4);
  EXPECT_EQ(error_of([] { require_kernel("quat9", "kernel"); }),
            "kernel: unknown kernel 'quat9' (see `strapbench kernels`)");
  EXPECT_EQ(error_of([] { check_max_gap(1.0, "max_gap"); }), "max_gap: must be greater than 1");
  check_max_gap(1.5, "max_gap");
}

}  // namespace
}  // namespace strapbench::io
