// strapbench mechanize: one catalogue kernel, scalar path, over an IMU file from an initial state.
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/large_buffer.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/run/mechanize.hpp"

namespace strapbench::cli {

namespace {
constexpr const char* kHelp =
    R"(usage: strapbench mechanize --imu FILE (--init STATE | --init-file FILE) [options]

  --imu FILE        IMU increments: time [s], dtheta_xyz [rad], dvel_xyz [m/s] per line (body FRD); a
                    FILE.npy is NumPy's binary format, rows x 7 float64 (io/README.md)
  --init STATE      initial state "t,lat,lon,h,vN,vE,vD,roll,pitch,yaw" [s, deg, deg, m, m/s, deg]
  --init-file FILE  initial state from the first line of a navigation file (e.g. a reference truth file,
                    text or .npy)
  --kernel NAME     catalogue kernel (default: seed; `strapbench kernels` lists them)
  --out FILE        output navigation file (default: standard output), written only when complete; a
                    FILE.npy is written as NumPy's rows x 10 float64
  --max-gap X       reject intervals longer than X times the median interval (default 5)
  --max-rate-dps W  reject samples whose |dtheta|/dt exceeds W deg/s (default 10000: above the catalogue's
                    fastest reference, 3000 deg/s; a spinning projectile's gyro may need more). |dtheta| >= pi
                    in one sample is always rejected (aliasing)
  --max-accel A     reject samples whose |dvel|/dt exceeds A m/s^2 (default 2000, about 200 g)
  --max-height H    initial heights up to H m (default 100000; the floor is -12000 m)

Exit codes: 0 done; 1 the navigation went non-finite (the first epoch named, nothing written); 2 bad input.

Output: one line per navigation epoch, the initial one first: time [s], lat, lon [deg], h [m],
v_N, v_E, v_D [m/s], roll, pitch, yaw [deg], each the shortest text that reads back bit for bit.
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
  const double max_rate_dps = io::parse_finite(args.get_or("max-rate-dps", "10000"), "--max-rate-dps");
  const double max_accel = io::parse_finite(args.get_or("max-accel", "2000"), "--max-accel");
  io::StateBounds bounds;
  bounds.max_h = io::parse_finite(args.get_or("max-height", "100000"), "--max-height");
  args.finish();
  if (!(max_rate_dps > 0) || !(max_accel > 0) || !(bounds.max_h > bounds.min_h))
    throw io::InputError("--max-rate-dps, --max-accel: must be positive; --max-height: above -12000");
  if (init_text.has_value() == init_file.has_value())
    throw io::InputError("give exactly one of --init, --init-file");
  if (!(max_gap > 1.0))
    throw io::InputError("--max-gap: must be greater than 1");
  if (!find_kernel_info(kernel))
    throw io::InputError("--kernel: unknown kernel '" + kernel + "' (see `strapbench kernels`)");

  const io::NavRecord init =
      init_text ? io::parse_nav_record(*init_text, "--init") : io::read_first_nav_record(*init_file);
  io::check_plausible(init, init_text ? "--init" : *init_file + ":1", bounds);
  io::ImuReadOptions read;
  read.t0 = init.t;
  read.max_gap = max_gap;
  read.plausible = true;
  read.max_rate_rad_s = max_rate_dps * M_PI / 180.0;
  read.max_accel_mps2 = max_accel;
  const auto records = io::read_imu_file(imu_path, read);
  const auto samples = io::to_increments(records, init.t);

  std::vector<io::NavRecord> epochs;
  io::reserve_large(epochs, samples.size() / std::size_t(find_kernel_info(kernel)->samples) + 1);
  epochs.push_back(init);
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
  // Checked inputs can still take a kernel where its arithmetic overflows: say where, write nothing.
  for (std::size_t k = 0; k < epochs.size(); ++k) {
    const io::NavRecord& e = epochs[k];
    const double fields[] = {e.lat_deg, e.lon_deg,  e.h,         e.v_N,    e.v_E,
                             e.v_D,     e.roll_deg, e.pitch_deg, e.yaw_deg};
    const char* names[] = {"lat", "lon", "h", "vN", "vE", "vD", "roll", "pitch", "yaw"};
    for (int f = 0; f < 9; ++f)
      if (!std::isfinite(fields[f])) {
        std::fprintf(stderr,
                     "strapbench mechanize: error: the navigation went non-finite at epoch %zu (t = %.17g s, "
                     "after IMU sample %zu of %s): %s = %g; nothing written\n",
                     k, e.t, k * std::size_t(find_kernel_info(kernel)->samples), imu_path.c_str(), names[f],
                     fields[f]);
        return 1;
      }
  }
  if (out)
    io::write_nav_file(*out, epochs);
  else
    std::fputs(io::format_nav(epochs).c_str(), stdout);
  return 0;
}

}  // namespace strapbench::cli
