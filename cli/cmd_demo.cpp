// strapbench demo: the main job's headline numbers. Today: the seed kernel at rest on the rotating Earth,
// fed exact increments for one hour at 100 Hz, at three latitudes; its position, velocity and attitude
// errors.
#include <cmath>
#include <cstdio>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "strapbench/convert/attitude.hpp"
#include "strapbench/earth/local_terms.hpp"
#include "strapbench/kernels/seed.hpp"
#include "strapbench/run/mechanize.hpp"

namespace strapbench::cli {

int cmd_demo(int argc, char** argv, int first) {
  Args args(argc, argv, first);
  args.finish();
  constexpr double kDeg = M_PI / 180.0, dt = 0.01, h = 100.0;
  constexpr int kSteps = 360000;
  std::printf("seed kernel, IMU at rest, exact increments, 1 h at 100 Hz\n");
  std::printf("%8s %14s %14s %14s %14s\n", "lat[deg]", "horiz_err[m]", "vert_err[m]", "vel_err[m/s]",
              "att_err[rad]");
  for (double lat_deg : {0.0, 45.0, 80.0}) {
    const double lat = lat_deg * kDeg;
    const Quat<double> q_bn = quat_from_euler(Euler<double>{1 * kDeg, -2 * kDeg, 60 * kDeg});
    // At rest the body turns with the Earth, C_nb ω_ie^n, and feels −g_l^n (NOTES.md §2).
    const LocalEarth<double> e = local_earth(lat, h, Vec3<double>::zero());
    const Increment<double> in{rotate(conj(q_bn), e.w_ie_n * dt),
                               rotate(conj(q_bn), Vec3<double>{0.0, 0.0, -e.gravity} * dt), dt};
    const std::vector<Increment<double>> samples(kSteps, in);
    NavState<double> s = NavState<double>::initial(q_bn, Vec3<double>::zero(), lat, 0.0, h);
    mechanize<SeedKernel>(s, samples, [](std::size_t, const NavState<double>&) {});
    const double north = (s.lat - lat) * (e.radii.R_M + h), east = s.lon * (e.radii.R_N + h) * std::cos(lat);
    const Quat<double> d = conj(q_bn) * s.q_bn;
    std::printf("%8.1f %14.3e %14.3e %14.3e %14.3e\n", lat_deg, std::hypot(north, east), std::abs(s.h - h),
                std::sqrt(norm2(s.v_n)), 2.0 * std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z));
  }
  return 0;
}

}  // namespace strapbench::cli
