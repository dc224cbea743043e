// strapbench mechanize: one catalogue kernel, scalar path, over an IMU file from an initial state.
#include <cstdio>
#include <string>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/run/mechanize.hpp"

namespace strapbench::cli {

namespace {
constexpr const char* kHelp =
    R"(usage: strapbench mechanize --imu FILE (--init STATE | --init-file FILE) [options]

  --imu FILE        IMU increments: time [s], dtheta_xyz [rad], dvel_xyz [m/s] per line (body FRD)
  --init STATE      initial state "t,lat,lon,h,vN,vE,vD,roll,pitch,yaw" [s, deg, deg, m, m/s, deg]
  --init-file FILE  initial state from the first line of a navigation file (e.g. a reference truth file)
  --kernel NAME     catalogue kernel (default: seed; `strapbench kernels` lists them)
  --out FILE        output navigation file (default: standard output), written only when complete
  --max-gap X       reject intervals longer than X times the median interval (default 5)

Output: one line per navigation epoch, the initial one first: time [s], lat, lon [deg], h [m],
v_N, v_E, v_D [m/s], roll, pitch, yaw [deg], at full precision.
)";
}  // namespace

int cmd_mechanize(int argc, char** argv, int first) {
  Args args(argc, argv, first, {"help"});
  if (args.flag("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const std::string kernel = args.get_or("kernel", "seed");
  const std::string imu_path = args.require("imu");
  const auto init_text = args.get("init");
  const auto init_file = args.get("init-file");
  const auto out = args.get("out");
  const double max_gap = io::parse_finite(args.get_or("max-gap", "5"), "--max-gap");
  args.finish();
  if (init_text.has_value() == init_file.has_value())
    throw io::InputError("give exactly one of --init, --init-file");
  if (!(max_gap > 1.0))
    throw io::InputError("--max-gap: must be greater than 1");
  if (!find_kernel_info(kernel))
    throw io::InputError("--kernel: unknown kernel '" + kernel + "' (see `strapbench kernels`)");

  const io::NavRecord init =
      init_text ? io::parse_nav_record(*init_text, "--init") : io::read_nav_file(*init_file).front();
  const auto records = io::read_imu_file(imu_path, {init.t, max_gap});
  const auto samples = io::to_increments(records, init.t);

  std::vector<io::NavRecord> epochs{init};
  std::size_t used = 0;
  with_kernel(kernel, [&]<class K>() {
    NavState<double> s = io::to_state(init);
    used = mechanize<K>(s, samples, [&](std::size_t last, const NavState<double>& st) {
      epochs.push_back(io::to_record(records[last].t, st));
    });
  });
  if (used < samples.size())
    std::fprintf(stderr,
                 "strapbench mechanize: note: the last %zu sample(s) of %s do not fill a %s update; unused\n",
                 samples.size() - used, imu_path.c_str(), kernel.c_str());
  const std::string text = io::format_nav(epochs);
  if (out)
    io::write_file_atomic(*out, text);
  else
    std::fputs(text.c_str(), stdout);
  return 0;
}

}  // namespace strapbench::cli
