// strapbench mechanize: one catalogue kernel, scalar path, over an IMU file from an initial state.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "args.hpp"
#include "commands.hpp"
#include "memory.hpp"
#include "pole.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/large_buffer.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/record_checks.hpp"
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
  --init-file FILE  initial state from the first line of a navigation file (e.g. a reference truth file):
                    text, .npy or kf-gins, told apart by the extension and the column count (10 or 11)
  --init-format F   read --init-file as F: auto (default), text, npy or kf-gins (a file that is not F is
                    an error naming its line)
  --kernel NAME     catalogue kernel (default: seed; `strapbench kernels` lists them)
  --out FILE        output navigation file (default: standard output), written only when complete; a
                    FILE.npy is written as NumPy's rows x 10 float64
  --format F        the output's format: text (10 columns, the default), npy (FILE.npy only; the default
                    for it) or kf-gins (11 columns: GPS week, seconds of week, then the same nine, as
                    KF-GINS writes its navigation results; the times through --gps-start)
  --max-gap X       reject intervals longer than X times the median interval (default 5)
  --max-rate-dps W  reject samples whose |dtheta|/dt exceeds W deg/s (default 10000: above the catalogue's
                    fastest reference, 3000 deg/s; a spinning projectile's gyro may need more). |dtheta| >= pi
                    in one sample is always rejected (aliasing)
  --max-accel A     reject samples whose |dvel|/dt exceeds A m/s^2 (default 2000, about 200 g)
  --max-height H    initial heights up to H m (default 100000; the floor is -12000 m)
  --first-sample C  what the first record is: `interval` (default: the increments over (t0, t_1], the
                    record's time after the initial state's, as strapbench's references and PSINS write
                    them) or `history` (the record lies at t0 and is the previous sample of the first
                    update: its dtheta, dvel seed the one-plus-previous coning and sculling terms, as
                    KF-GINS-style files are written)
  --max-memory GB   refuse an input whose estimated memory exceeds this (default: MemAvailable)
)" STRAPBENCH_GPS_START_HELP STRAPBENCH_GRAVITY_HELP R"(
A warning (once, with the count and the first time) when updates rotate by more than the kernel's max|phi|
(`strapbench kernels`): its algorithms no longer hold to their declared orders there.

A kernel that keeps NED (every kernel but seed-wander) is refused a start within its pole distance
(`strapbench kernels`, column pole[m]; exit 2) and stops with exit 1 when its track comes within it, naming
the epoch; nothing is written.

Exit codes: 0 done; 1 the navigation went non-finite or came too close to the pole for the kernel (the first
epoch named, nothing written); 2 bad input.

Output: one line per navigation epoch, the initial one first: time [s] (kf-gins: GPS week, seconds of
week [s]), lat, lon [deg], h [m], v_N, v_E, v_D [m/s], roll, pitch, yaw [deg], each the shortest text that
reads back bit for bit.
)";

/// One warning for the updates whose rotation |ϕ| ≈ |ΣΔθ| over their samples exceeds the kernel's bound.
void warn_beyond_validity(const std::vector<io::ImuRecord>& records,
                          const std::vector<Increment<double>>& samples, const KernelInfo& info,
                          std::size_t used, std::size_t skipped) {
  const std::size_t n = std::size_t(info.samples);
  std::size_t count = 0, first = 0;
  double largest = 0.0;
  for (std::size_t k = 0; k + n <= used; k += n) {
    Vec3<double> phi = Vec3<double>::zero();
    for (std::size_t j = k; j < k + n; ++j)
      phi = phi + samples[j].dtheta;
    const double x = std::sqrt(norm2(phi));
    if (x > info.max_phi) {
      if (count++ == 0)
        first = k + n - 1;
      largest = std::max(largest, x);
    }
  }
  if (count)
    std::fprintf(
        stderr,
        "strapbench mechanize: warning: %zu of %zu update(s) rotate by more than %s's max|phi| = %g "
        "rad (its algorithms' validity, `strapbench kernels`), the first at t = %.17g s, the largest "
        "%.3g rad; the result is computed, its declared error orders do not hold there\n",
        count, used / n, std::string(info.name).c_str(), info.max_phi, records[first + skipped].t, largest);
}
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
  const std::string first_sample = args.get_or("first-sample", "interval");
  const auto init_format = io::parse_read_format(args.get_or("init-format", "auto"), "--init-format");
  const io::FileFormat out_format = nav_output_format(args, out, "--out");
  io::GpsClock clock = gps_clock_option(args);
  apply_gravity_option(args);
  const MemoryLimit limit = MemoryLimit::from(args.get("max-memory"));
  args.finish();
  if (!(max_rate_dps > 0) || !(max_accel > 0) || !(bounds.max_h > bounds.min_h))
    throw io::InputError("--max-rate-dps, --max-accel: must be positive; --max-height: above -12000");
  if (init_text.has_value() == init_file.has_value())
    throw io::InputError("give exactly one of --init, --init-file");
  if (first_sample != "interval" && first_sample != "history")
    throw io::InputError("--first-sample: must be interval or history, not '" + first_sample + "'");
  const bool history = first_sample == "history";
  io::check_max_gap(max_gap, "--max-gap");
  const KernelInfo& info = io::require_kernel(kernel, "--kernel");

  if (init_text && init_format)
    throw io::InputError("--init-format: only with --init-file");
  const io::NavRecord init = init_text ? io::parse_nav_record(*init_text, "--init")
                                       : io::read_first_nav_record(*init_file, clock, init_format);
  io::check_plausible(init, init_text ? "--init" : *init_file + ":1", bounds);
  check_start_off_pole(init, info, init_text ? "--init" : *init_file + ":1");
  if (out_format == io::FileFormat::kf_gins)  // later epochs only go forward from it
    clock.to_gps(init.t, "--format kf-gins: the initial state");
  io::ImuReadOptions read;
  read.t0 = init.t;
  read.max_gap = max_gap;
  read.plausible = true;
  read.max_rate_rad_s = max_rate_dps * M_PI / 180.0;
  read.max_accel_mps2 = max_accel;
  read.first_is_history = history;
  // Memory before reading: per sample its record, increment, output record and output text (~250 B),
  // and the file's bytes.
  {
    std::error_code ec;
    const double bytes = double(std::filesystem::file_size(imu_path, ec));
    const double lines = double(count_lines(imu_path));
    const double per_sample = double(sizeof(io::ImuRecord) + sizeof(Increment<double>)) +
                              (double(sizeof(io::NavRecord)) + 250.0) / info.samples;
    require_memory("--imu " + imu_path, (ec ? 0.0 : bytes) + lines * per_sample,
                   std::to_string(std::size_t(lines)) + " samples, " + std::to_string(int(per_sample)) +
                       " B each, and the file",
                   limit, "split the file");
  }
  const auto records = io::read_imu_file(imu_path, read);
  io::ImuWithHistory in;
  if (history)
    in = io::split_history(records, init.t, imu_path);
  else
    in.samples = io::to_increments(records, init.t);
  const auto& samples = in.samples;
  const std::size_t skipped = history ? 1 : 0;  // records before samples[0]

  std::vector<io::NavRecord> epochs;
  io::reserve_large(epochs, samples.size() / std::size_t(find_kernel_info(kernel)->samples) + 1);
  epochs.push_back(init);
  std::size_t used = 0;
  with_kernel(kernel, [&]<class K>() {
    NavState<double> s = io::to_state(init);
    if (history) {
      s.dtheta_prev = in.previous.dtheta;
      s.dvel_prev = in.previous.dvel;
      s.dt_prev = in.previous.dt;
    }
    used = mechanize<K>(s, samples, [&](std::size_t last, const NavState<double>& st) {
      epochs.push_back(io::to_record(records[last + skipped].t, st));
    });
  });
  warn_beyond_validity(records, samples, info, used, skipped);
  if (used < samples.size())
    std::fprintf(stderr,
                 "strapbench mechanize: note: the last %zu sample(s) of %s do not fill a %s update; unused\n",
                 samples.size() - used, imu_path.c_str(), kernel.c_str());
  if (const std::string why = pole_track_problem(epochs, info, imu_path); !why.empty()) {
    std::fprintf(stderr, "strapbench mechanize: error: %s\n", why.c_str());
    return 1;
  }
  // Checked inputs can still take a kernel where its arithmetic overflows: say where, write nothing.
  if (const std::string why = io::nonfinite_track_problem(epochs, info.samples, imu_path); !why.empty()) {
    std::fprintf(stderr, "strapbench mechanize: error: %s\n", why.c_str());
    return 1;
  }
  if (out)
    io::write_nav_file(*out, epochs, out_format, clock);
  else
    std::fputs(io::format_nav(epochs, out_format, clock).c_str(), stdout);
  return 0;
}

}  // namespace strapbench::cli
