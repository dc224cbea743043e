// strapbench compare NAV TRUTH: any navigation file against any truth file (validate/compare.hpp).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/validate/compare.hpp"

#ifndef STRAPBENCH_COMPARE_PLOT_SCRIPT
#define STRAPBENCH_COMPARE_PLOT_SCRIPT "validate/plot_compare.py"
#endif

namespace strapbench::cli {

namespace {
constexpr const char* kHelp =
    R"(usage: strapbench compare NAV TRUTH [--out DIR] [--no-plot] [--gps-start W,S]

The errors of the navigation file NAV (e.g. `strapbench mechanize --out`, or another INS's output in the
same columns) against the truth file TRUTH (e.g. a reference's truth.txt), estimate minus truth, per epoch:
position north, east, down [m] on the truth's local radii, velocity N/E/D [m/s], the angle of the rotation
between the attitudes [rad] and the roll/pitch/heading differences [deg]; their max |e|, RMS and final
value as a table on standard output.

Times: a NAV epoch at a TRUTH epoch's time (to 1e-9 s) is compared with it; otherwise with TRUTH
interpolated between its neighbours (linear in position and velocity, slerp in attitude). NAV epochs outside
TRUTH's time span are counted and left out.

Either file may be strapbench's text (10 columns, time first), .npy, or KF-GINS' 11 columns (GPS week,
seconds of week first: a KF-GINS .nav result or ground truth), told apart by the extension and the column
count; both files' GPS times map to one time scale (--gps-start).

  --out DIR   also DIR/compare.json (the summary and every epoch's errors) and DIR/plot_compare.png
              (validate/plot_compare.py with /usr/bin/python3 and matplotlib)
  --no-plot   with --out: the JSON only
  --nav-format F, --truth-format F
              read NAV, TRUTH as F: auto (default), text, npy or kf-gins
)" STRAPBENCH_GPS_START_HELP R"(
Exit codes: 0 done; 2 bad input (a file, line and field named).
)";
}  // namespace

int cmd_compare(int argc, char** argv, int first) {
  Args args(argc, argv, first, {"help", "no-plot"});
  if (args.flag("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const auto out = args.get("out");
  const bool no_plot = args.flag("no-plot");
  const auto nav_format = io::parse_read_format(args.get_or("nav-format", "auto"), "--nav-format");
  const auto truth_format = io::parse_read_format(args.get_or("truth-format", "auto"), "--truth-format");
  io::GpsClock clock = gps_clock_option(args);
  args.finish();
  const auto& pos = args.positional();
  if (pos.size() != 2)
    throw io::InputError("give two files: NAV TRUTH (see strapbench compare --help)");
  // One clock for both: unset, the first kf-gins file's first week is both files' start.
  const auto nav = io::read_nav_file(pos[0], clock, nav_format);
  const auto truth = io::read_nav_file(pos[1], clock, truth_format);
  const validate::Comparison c = validate::compare(nav, truth, pos[0], pos[1]);
  std::fputs(validate::format_table(c).c_str(), stdout);
  if (!out)
    return 0;
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(*out, ec);
  if (ec || !fs::is_directory(*out))
    throw io::InputError("--out: cannot create directory '" + *out + "'");
  const std::string json = (fs::path(*out) / "compare.json").string();
  io::write_file_atomic(json, validate::format_json(c, pos[0], pos[1]));
  if (!no_plot) {
    const std::string cmd =
        std::string(STRAPBENCH_SYSTEM_PYTHON3) + " " + STRAPBENCH_COMPARE_PLOT_SCRIPT + " '" + json + "' >&2";
    if (std::system(cmd.c_str()) != 0)
      std::fprintf(stderr, "strapbench compare: note: no plot (see the message above); %s is written\n",
                   json.c_str());
  }
  return 0;
}

}  // namespace strapbench::cli
