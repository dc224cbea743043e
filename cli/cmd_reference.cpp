// strapbench reference: exact reference trajectories (IMU increments and truth) of analytic motions.
#include <cstdio>
#include <string>

#include "args.hpp"
#include "commands.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/reference/catalogue.hpp"
#include "strapbench/reference/generator.hpp"
#include "strapbench/reference/output.hpp"

namespace strapbench::cli {

namespace {
constexpr const char* kHelp = R"(usage: strapbench reference list
       strapbench reference MOTION --out DIR [--rate HZ] [--duration S] [--param NAME=VALUE,...]

Writes the exact, error-free output of an ideal IMU on an analytic motion:
  DIR/imu.txt    increments per sample (the file `strapbench mechanize --imu` reads), full precision
  DIR/truth.txt  the true navigation state: the initial epoch, then one line per sample (mechanize's format;
                 `strapbench mechanize --imu DIR/imu.txt --init-file DIR/truth.txt` starts from its first line)
  DIR/meta.json  motion, parameters, rate, duration, quadrature, Earth model, tool version

  --rate HZ            sample rate, 1 to 1e6 Hz (default 1000)
  --duration S         seconds (default: the motion's own, see `reference list`)
  --param LIST         motion parameters with units, e.g. alpha=1deg,omega=2Hz (deg, rad, Hz, rad/s, deg/s,
                       rpm, m, km, m/s, km/h, kn, g, m/s2, s, min, ...; a bare number is SI)
)";

int list() {
  for (const auto& m : reference::motions()) {
    std::printf("%s  (default duration %g s)\n  %s\n", m.name.c_str(), m.default_duration, m.physics.c_str());
    for (const auto& p : m.params)
      std::printf("    %-12s %-14s %s\n", p.name.c_str(), reference::format_param(p, p.default_si).c_str(),
                  p.doc.c_str());
  }
  return 0;
}
}  // namespace

int cmd_reference(int argc, char** argv, int first) {
  Args args(argc, argv, first, {"help"});
  if (args.flag("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const auto& pos = args.positional();
  if (pos.size() != 1)
    throw io::InputError("give one motion name or `list` (see strapbench reference --help)");
  if (pos[0] == "list") {
    args.finish();
    return list();
  }
  const std::string out = args.require("out");
  const auto rate = args.get("rate");
  const auto duration = args.get("duration");
  const std::string params = args.get_or("param", "");
  args.finish();

  reference::ParamValues resolved;
  const auto trajectory = reference::make_motion(pos[0], params, &resolved);
  const reference::MotionInfo& motion = *reference::find_motion(pos[0]);
  reference::GenerateOptions opt;
  opt.rate = rate ? io::parse_finite(*rate, "--rate") : 1000.0;
  opt.duration = duration ? io::parse_finite(*duration, "--duration") : motion.default_duration;
  reference::sample_count(opt.rate, opt.duration);  // range checks before any work

  const reference::ReferenceData data = reference::generate(*trajectory, opt);
  reference::write_reference(out, motion, resolved, opt, data);
  std::fprintf(
      stderr, "strapbench reference: %s, %zu samples at %g Hz (Gauss-Legendre %d x %d per sample) -> %s\n",
      motion.name.c_str(), data.imu.size(), opt.rate, data.rule.nodes, data.rule.subintervals, out.c_str());
  return 0;
}

}  // namespace strapbench::cli
