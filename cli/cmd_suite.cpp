// strapbench suite: the main job's headline numbers, from the reference trajectories through every catalogue
// kernel (scalar path) to errors against truth.
//   1. the seed kernel at rest on the rotating Earth for one hour, at three latitudes: what rounding leaves;
//   2. every kernel over the coning, sculling and flight references: the largest errors over each run.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/reference/catalogue.hpp"
#include "strapbench/reference/generator.hpp"
#include "strapbench/validate/errors.hpp"

namespace strapbench::cli {

namespace {

struct Reference {
  std::vector<Increment<double>> samples;
  std::vector<io::NavRecord> truth;
};

Reference make_reference(const std::string& motion, const std::string& params, double rate, double duration) {
  const auto tr = reference::make_motion(motion, params, nullptr);
  auto data = reference::generate(*tr, {.rate = rate, .duration = duration});
  return {io::to_increments(data.imu, data.truth.front().t), std::move(data.truth)};
}

void at_rest() {
  std::printf("1. seed kernel at rest, exact increments (reference `stationary`), 1 h at 100 Hz\n");
  std::printf("%8s %13s %13s %13s %13s\n", "lat[deg]", "horiz_err[m]", "vert_err[m]", "vel_err[m/s]",
              "att_err[rad]");
  for (const char* lat : {"0", "45", "80"}) {
    const Reference ref =
        make_reference("stationary", std::string("lat=") + lat + "deg,h=100m,roll=1deg,pitch=-2deg,yaw=60deg",
                       100.0, 3600.0);
    const validate::NavErrors e = validate::max_errors<SeedKernel>(ref.samples, ref.truth);
    std::printf("%8s %13.3e %13.3e %13.3e %13.3e\n", lat, e.horiz_m, e.vert_m, e.vel_mps, e.att_rad);
  }
}

void catalogue_accuracy(double rate) {
  struct Case {
    const char* motion;
    const char* params;
    double duration;
  };
  const Case cases[] = {{"coning", "", 60.0}, {"sculling", "", 60.0}, {"flight", "", 600.0}};
  std::vector<Reference> refs;
  for (const Case& c : cases)
    refs.push_back(make_reference(c.motion, c.params, rate, c.duration));

  std::printf(
      "\n2. every catalogue kernel at %g Hz: largest errors over each run (att [rad], vel [m/s], pos [m])\n",
      rate);
  std::printf("%-26s %2s |%27s |%27s |%27s\n", "", "", "coning 60 s (1 deg, 2 Hz)",
              "sculling 60 s (1 deg, 5 Hz)", "flight 600 s");
  std::printf("%-26s %2s |", "kernel", "N");
  for (int i = 0; i < 3; ++i)
    std::printf(" %8s %8s %8s |", "att", "vel", "pos");
  std::printf("\n");
  for_each_kernel([&]<class K>() {
    std::printf("%-26.*s %2d |", int(K::kInfo.name.size()), K::kInfo.name.data(), K::kSamples);
    for (const Reference& r : refs) {
      const validate::NavErrors e = validate::max_errors<K>(r.samples, r.truth);
      std::printf(" %8.1e %8.1e %8.1e |", e.att_rad, e.vel_mps, std::hypot(e.horiz_m, e.vert_m));
    }
    std::printf("\n");
  });
}

}  // namespace

int cmd_suite(int argc, char** argv, int first) {
  Args args(argc, argv, first);
  const double rate = io::parse_finite(args.get_or("rate", "100"), "--rate");
  args.finish();
  if (!(rate >= 10.0 && rate <= 10000.0))
    throw io::InputError("--rate: must be within 10 to 10000 Hz");
  at_rest();
  catalogue_accuracy(rate);
  return 0;
}

}  // namespace strapbench::cli
