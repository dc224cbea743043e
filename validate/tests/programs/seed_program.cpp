// A navigation program as a user would hand it to `--program` (validate/program_kernel.hpp): it reads the
// IMU text file and the initial state strapbench writes, runs the seed kernel on them as `strapbench
// mechanize` does, and writes one navigation line per update, each number the shortest text that reads back
// bit for bit. Usage: seed_program IMU INIT OUT.
#include <cstdio>
#include <exception>
#include <vector>

#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/kernels/seed.hpp"
#include "strapbench/run/mechanize.hpp"

int main(int argc, char** argv) {
  using namespace strapbench;
  if (argc != 4) {
    std::fprintf(stderr, "usage: seed_program IMU INIT OUT\n");
    return 2;
  }
  try {
    const io::NavRecord init = io::read_first_nav_record(argv[2]);
    const std::vector<io::ImuRecord> imu = io::read_imu_file(argv[1], {.t0 = init.t});
    const std::vector<Increment<double>> samples = io::to_increments(imu, init.t);
    NavState<double> s = io::to_state(init);
    std::vector<io::NavRecord> out;
    mechanize<SeedKernel>(s, samples, [&](std::size_t last, const NavState<double>& st) {
      out.push_back(io::to_record(imu[last].t, st));
    });
    io::write_nav_file(argv[3], out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seed_program: %s\n", e.what());
    return 1;
  }
  return 0;
}
