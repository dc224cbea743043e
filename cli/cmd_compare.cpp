// strapbench compare NAV TRUTH: any navigation file against any truth file (validate/compare.hpp).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.hpp"
#include "options.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/nav_file.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/validate/compare.hpp"

#ifndef STRAPBENCH_COMPARE_PLOT_SCRIPT
#define STRAPBENCH_COMPARE_PLOT_SCRIPT "validate/plot_compare.py"
#endif

namespace strapbench::cli {

namespace {
constexpr const char* kDescription =
    R"(The errors of the navigation file NAV (e.g. `strapbench mechanize --out`, or another INS's output in the
same columns) against the truth file TRUTH (e.g. a reference's truth.txt), estimate minus truth, per epoch:
position north, east, down [m] on the truth's local radii, velocity N/E/D [m/s], the angle of the rotation
between the attitudes [rad] and the roll/pitch/heading differences [deg]; their max |e|, RMS and final
value as a table on standard output.

Times: a NAV epoch at a TRUTH epoch's time (to 1e-9 s) is compared with it; otherwise with TRUTH
interpolated between its neighbours (linear in position and velocity, slerp in attitude). NAV epochs outside
TRUTH's time span are counted and left out.

Either file may be strapbench's text (10 columns, time first), .npy, or KF-GINS' 11 columns (GPS week,
seconds of week first: a KF-GINS .nav result or ground truth), told apart by the extension and the column
count; both files' GPS times map to one time scale (--gps-start).)";

/// compare's command line.
struct CompareOptions {
  std::optional<std::string> nav, truth;
  std::optional<std::string> out;
  bool no_plot = false;
  std::string nav_format = "auto", truth_format = "auto";
  GpsStartOption gps_start;

  void add(CLI::App& app) {
    add_text(app, "NAV", nav, "the navigation file")->group("files");
    add_text(app, "TRUTH", truth, "the truth file")->group("files");
    add_text(app, "--out", out,
             "also DIR/compare.json (the summary and every epoch's errors) and DIR/plot_compare.png "
             "(validate/plot_compare.py with /usr/bin/python3 and matplotlib)")
        ->type_name("DIR");
    app.add_flag("--no-plot", no_plot, "with --out: the JSON only");
    add_read_format(app, "--nav-format", nav_format, "read NAV as F: auto, text, npy or kf-gins");
    add_read_format(app, "--truth-format", truth_format, "read TRUTH as F: auto, text, npy or kf-gins");
    gps_start.add(app);
  }
};
}  // namespace

int cmd_compare(int argc, char** argv, int first) {
  auto app = make_app("strapbench compare NAV TRUTH [--out DIR] [--no-plot] [--gps-start W,S]",
                      "Exit codes: 0 done; 2 bad input (a file, line and field named).\n");
  app->description(kDescription);
  CompareOptions opts;
  opts.add(*app);
  if (!parse(*app, argc, argv, first))
    return print_help(*app);
  const auto& out = opts.out;
  const bool no_plot = opts.no_plot;
  const auto nav_format = io::parse_read_format(opts.nav_format, "--nav-format");
  const auto truth_format = io::parse_read_format(opts.truth_format, "--truth-format");
  io::GpsClock clock = opts.gps_start.clock();
  if (!opts.nav || !opts.truth)
    throw io::InputError("give two files: NAV TRUTH (see strapbench compare --help)");
  const std::vector<std::string> pos = {*opts.nav, *opts.truth};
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
