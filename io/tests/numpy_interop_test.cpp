// numpy reads what strapbench writes and strapbench reads what numpy.save writes, bit for bit
// (/usr/bin/python3 with numpy, which scripts/setup.sh installs; skipped without it).
#include <sys/wait.h>

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "scratch_dir.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"

namespace strapbench::io::test {
namespace {

class Numpy : public ScratchDir {
 protected:
  void SetUp() override {
    ScratchDir::SetUp();
    if (std::string(STRAPBENCH_PYTHON3).empty() || run_python("-c 'import numpy'") != 0)
      GTEST_SKIP() << "no /usr/bin/python3 with numpy (scripts/setup.sh installs python3-numpy)";
  }
  static int run_python(const std::string& args) {
    const int status =
        std::system((std::string(STRAPBENCH_PYTHON3) + " " + args + " >/dev/null 2>&1").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  static std::string script() { return std::string(" ") + STRAPBENCH_NUMPY_SCRIPT + " "; }
  /// The 64-bit patterns of `n` doubles, one row of `cols` per line.
  std::string write_bits(const std::string& name, const double* v, std::size_t n, std::size_t cols) {
    std::string s;
    for (std::size_t i = 0; i < n; ++i)
      s += std::to_string(std::bit_cast<std::uint64_t>(v[i])) + ((i + 1) % cols ? " " : "\n");
    return write(name, s);
  }
};

TEST_F(Numpy, LoadGivesTheValuesStrapbenchWrote) {
  std::vector<ImuRecord> imu;
  for (int k = 1; k <= 500; ++k)
    imu.push_back({k * 1e-3, {1e-6 * k, -0.0, 5e-324}, {0.1, 1.0 / 3.0, -9.80665e-3 * k}});
  write_imu_file(path("imu.npy"), imu);
  const std::string bits = write_bits("imu_bits.txt", &imu[0].t, imu.size() * kImuColumns, kImuColumns);
  EXPECT_EQ(run_python(script() + "load " + path("imu.npy") + " " + bits), 0);
  std::vector<NavRecord> nav(3, NavRecord{1.5, 45.25, -122.5, 100.0, 1e-300, 2.0, -3.0, 0.1, 0.2, 359.9});
  nav[2].t = 0.30000000000000004;
  write_nav_file(path("nav.npy"), nav);
  const std::string nav_bits = write_bits("nav_bits.txt", &nav[0].t, nav.size() * kNavColumns, kNavColumns);
  EXPECT_EQ(run_python(script() + "load " + path("nav.npy") + " " + nav_bits), 0);
}

TEST_F(Numpy, StrapbenchReadsWhatNumpySaved) {
  ASSERT_EQ(run_python(script() + "save " + dir_.string()), 0);
  const auto imu = read_imu_file(path("imu.npy"), {0.0});
  ASSERT_EQ(imu.size(), 1000u);
  std::ifstream in(path("imu_bits.txt"));
  const auto* v = reinterpret_cast<const double*>(imu.data());
  for (std::size_t i = 0; i < imu.size() * kImuColumns; ++i) {
    std::uint64_t want = 0;
    ASSERT_TRUE(in >> want);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(v[i]), want) << "value " << i;
  }
  EXPECT_EQ(error_of([&] { read_imu_file(path("fortran.npy"), {0.0}); }),
            path("fortran.npy") +
                ": fortran_order is True: C order (row by row) is required (numpy: np.ascontiguousarray(a))");
}

}  // namespace
}  // namespace strapbench::io::test
