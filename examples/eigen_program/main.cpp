// The Eigen seed (../eigen_seed/eigen_seed.hpp) as a standalone navigation program, the way a team hands an
// existing program to `strapbench report --program` (examples/README.md): it reads the IMU text file and
// the initial state that strapbench writes, mechanizes, and writes one navigation line per update. It
// includes nothing of strapbench: the file formats are all it shares with it.
//
//   eigen_program IMU INIT OUT
//     IMU   one sample a line: t [s], dθ_x dθ_y dθ_z [rad], dv_x dv_y dv_z [m/s] ('#' starts a comment)
//     INIT  one navigation line: t [s], lat lon [deg], h [m], v_N v_E v_D [m/s], roll pitch yaw [deg]
//     OUT   the same 10 columns per update, each number the shortest text that reads back to the same double
#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "../eigen_seed/eigen_seed.hpp"

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

/// The numbers of each data line of a text file (commas count as spaces, '#' starts a comment).
std::vector<std::vector<double>> read_rows(const char* path) {
  std::ifstream in(path);
  if (!in)
    throw std::runtime_error(std::string(path) + ": cannot open");
  std::vector<std::vector<double>> rows;
  for (std::string line; std::getline(in, line);) {
    line = line.substr(0, line.find('#'));
    for (char& c : line)
      if (c == ',')
        c = ' ';
    std::istringstream words(line);
    std::vector<double> row;
    for (std::string w; words >> w;) {
      double x = 0;
      const auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), x);
      if (ec != std::errc() || end != w.data() + w.size())
        throw std::runtime_error(std::string(path) + ": not a number: " + w);
      row.push_back(x);
    }
    if (!row.empty())
      rows.push_back(row);
  }
  return rows;
}

/// Body to NED from roll, pitch, yaw (z-y-x).
Eigen::Quaterniond from_euler(double roll, double pitch, double yaw) {
  return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX());
}

/// Roll, pitch, yaw [rad] of a body-to-NED rotation.
Eigen::Vector3d to_euler(const Eigen::Quaterniond& q) {
  const Eigen::Matrix3d C = q.toRotationMatrix();
  return {std::atan2(C(2, 1), C(2, 2)), std::asin(std::clamp(-C(2, 0), -1.0, 1.0)),
          std::atan2(C(1, 0), C(0, 0))};
}

void put(std::string& line, double x) {
  char buf[32];
  line.append(buf, std::to_chars(buf, buf + sizeof buf, x).ptr);
  line += ' ';
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) {
    std::fprintf(stderr, "usage: eigen_program IMU INIT OUT\n");
    return 2;
  }
  try {
    const std::vector<std::vector<double>> imu = read_rows(argv[1]), init = read_rows(argv[2]);
    if (init.empty() || init[0].size() != 10)
      throw std::runtime_error(std::string(argv[2]) + ": expected a line of 10 numbers");
    const std::vector<double>& r = init[0];
    eigen_seed::EigenSeedState s =
        eigen_seed::eigen_seed_initial(from_euler(r[7] * kDeg, r[8] * kDeg, r[9] * kDeg), {r[4], r[5], r[6]},
                                       r[1] * kDeg, r[2] * kDeg, r[3]);
    std::string out = "# t lat lon h vN vE vD roll pitch yaw\n";
    double t_prev = r[0];
    for (const std::vector<double>& m : imu) {
      if (m.size() != 7)
        throw std::runtime_error(std::string(argv[1]) + ": expected 7 numbers a line");
      eigen_seed::eigen_seed_step(s, {m[1], m[2], m[3]}, {m[4], m[5], m[6]}, m[0] - t_prev);
      t_prev = m[0];
      const Eigen::Vector3d e = to_euler(s.q_bn) / kDeg;
      std::string line;
      for (double x :
           {m[0], s.lat / kDeg, s.lon / kDeg, s.h, s.v_n.x(), s.v_n.y(), s.v_n.z(), e.x(), e.y(), e.z()})
        put(line, x);
      line.back() = '\n';
      out += line;
    }
    std::ofstream(argv[3]) << out;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "eigen_program: %s\n", e.what());
    return 1;
  }
  return 0;
}
