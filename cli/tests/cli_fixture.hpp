// The fixture of the CLI tests: a scratch directory per test, and the strapbench executable run with its
// standard output, standard error and exit code captured.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace strapbench::cli_test {

namespace fs = std::filesystem;

struct Result {
  int code;
  std::string out, err;
};

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("strapbench_cli_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(path(name)) << text;
    return path(name);
  }
  static std::string slurp(const std::string& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  Result run(const std::string& args) {
    const std::string out = path("stdout"), err = path("stderr");
    const std::string cmd = std::string(STRAPBENCH_EXE) + " " + args + " >" + out + " 2>" + err;
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
  }
  // A resting IMU at 45°, 100 Hz, n samples from t0 = 0.
  std::string resting_imu(int n, const std::string& name = "imu.txt") {
    const double dt = 0.01, g = 9.806, we = 7.292115e-5;
    std::ostringstream s;
    s.precision(17);
    for (int k = 1; k <= n; ++k)
      s << k * dt << " " << we * std::cos(M_PI / 4) * dt << " 0 " << -we * std::sin(M_PI / 4) * dt << " 0 0 "
        << -g * dt << "\n";
    return write(name, s.str());
  }
  fs::path dir_;
  const std::string init_ = "--init 0,45,10,100,0,0,0,0,0,0";
};

}  // namespace strapbench::cli_test
