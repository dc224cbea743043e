// The reference generator across glibc's variants of its double functions. glibc picks an FMA/AVX2 or a
// plain variant of sin, cos, exp, atan, … at run time from the CPU; the generator seeds its long double jets
// with them, so its last bits depend on that choice (every machine this project runs on has FMA and AVX2,
// hence the golden hashes). GLIBC_TUNABLES forces the plain variants in a child process, and this test
// bounds the difference: ≤ 1e-15 of each quantity's scale, for every motion.
#include <algorithm>
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "cli_fixture.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"

namespace strapbench::cli_test {
namespace {

constexpr char kPlainLibm[] = "GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-FMA4";

/// Largest |a − b| / scale over a group of columns, scale = max(largest |value| in the group, floor).
struct Group {
  const char* name;
  std::vector<std::array<double, 3>> a, b;
  double floor;
  double worst_ratio() const {
    double scale = floor, worst = 0.0;
    for (const auto& r : a)
      for (double v : r)
        scale = std::max(scale, std::abs(v));
    for (std::size_t i = 0; i < a.size(); ++i)
      for (int c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(a[i][c] - b[i][c]));
    return worst / scale;
  }
};

TEST_F(Cli, ReferenceAgreesAcrossLibmVariantsWithinOneInAQuadrillion) {
  for (const char* motion : {"coning", "sculling", "spin-cone", "drive", "flight", "high-dynamics"}) {
    const std::string args = std::string("reference ") + motion + " --rate 400 --duration 20 --out ";
    ASSERT_EQ(run(args + path(std::string(motion) + "_a")).code, 0) << motion;
    const std::string cmd = std::string(kPlainLibm) + " " + STRAPBENCH_EXE + " " + args +
                            path(std::string(motion) + "_b") + " >/dev/null 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0) << motion;

    auto load = [&](const std::string& side, std::vector<io::ImuRecord>& imu,
                    std::vector<io::NavRecord>& truth) {
      const std::string dir = path(std::string(motion) + "_" + side);
      truth = io::read_nav_file(dir + "/truth.txt");
      imu = io::read_imu_file(dir + "/imu.txt", {.t0 = truth.front().t});
    };
    std::vector<io::ImuRecord> imu_a, imu_b;
    std::vector<io::NavRecord> truth_a, truth_b;
    load("a", imu_a, truth_a);
    load("b", imu_b, truth_b);
    ASSERT_EQ(imu_a.size(), imu_b.size());
    ASSERT_EQ(truth_a.size(), truth_b.size());

    // Floors in the units of the files: position and attitude against 1 deg, height against 1 m, velocity
    // against 1 m/s; the increments against their own largest value (never near zero: Earth rate, gravity).
    Group dtheta{"dtheta", {}, {}, 0.0}, dvel{"dvel", {}, {}, 0.0}, pos{"lat/lon [deg], h [m]", {}, {}, 1.0},
        vel{"v_n", {}, {}, 1.0}, att{"roll/pitch/yaw", {}, {}, 1.0};
    int bits_differ = 0, values = 0;
    auto count = [&](double x, double y) {
      ++values;
      bits_differ += x != y;
    };
    for (std::size_t i = 0; i < imu_a.size(); ++i) {
      const auto &p = imu_a[i], &q = imu_b[i];
      dtheta.a.push_back({p.dtheta.x, p.dtheta.y, p.dtheta.z});
      dtheta.b.push_back({q.dtheta.x, q.dtheta.y, q.dtheta.z});
      dvel.a.push_back({p.dvel.x, p.dvel.y, p.dvel.z});
      dvel.b.push_back({q.dvel.x, q.dvel.y, q.dvel.z});
      count(p.dtheta.x, q.dtheta.x), count(p.dtheta.y, q.dtheta.y), count(p.dtheta.z, q.dtheta.z);
      count(p.dvel.x, q.dvel.x), count(p.dvel.y, q.dvel.y), count(p.dvel.z, q.dvel.z);
      EXPECT_EQ(p.t, q.t);
    }
    for (std::size_t i = 0; i < truth_a.size(); ++i) {
      const auto &p = truth_a[i], &q = truth_b[i];
      pos.a.push_back({p.lat_deg, p.lon_deg, p.h});
      pos.b.push_back({q.lat_deg, q.lon_deg, q.h});
      vel.a.push_back({p.v_N, p.v_E, p.v_D});
      vel.b.push_back({q.v_N, q.v_E, q.v_D});
      // Angles near ±180° may wrap between the two; compare the difference modulo 360°.
      att.a.push_back({p.roll_deg, p.pitch_deg, p.yaw_deg});
      att.b.push_back({p.roll_deg + std::remainder(q.roll_deg - p.roll_deg, 360.0),
                       p.pitch_deg + std::remainder(q.pitch_deg - p.pitch_deg, 360.0),
                       p.yaw_deg + std::remainder(q.yaw_deg - p.yaw_deg, 360.0)});
      for (auto [x, y] : {std::pair{p.lat_deg, q.lat_deg},
                          {p.lon_deg, q.lon_deg},
                          {p.h, q.h},
                          {p.v_N, q.v_N},
                          {p.v_E, q.v_E},
                          {p.v_D, q.v_D},
                          {p.roll_deg, q.roll_deg},
                          {p.pitch_deg, q.pitch_deg},
                          {p.yaw_deg, q.yaw_deg}})
        count(x, y);
      EXPECT_EQ(p.t, q.t);
    }
    std::printf("[ measured ] %-13s %4d of %d values differ;", motion, bits_differ, values);
    for (const Group* g : {&dtheta, &dvel, &pos, &vel, &att}) {
      std::printf(" %s %.2g", g->name, g->worst_ratio());
      EXPECT_LE(g->worst_ratio(), 1e-15) << motion << ": " << g->name;
    }
    std::printf("\n");
  }
}

}  // namespace
}  // namespace strapbench::cli_test
