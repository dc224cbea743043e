// strapbench montecarlo: N vehicles with their own IMU errors on one reference motion, on the batch
// engine's layout; their error statistics beside the error-state model's P (montecarlo/run.hpp).
#include <sys/wait.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "agree.hpp"
#include "args.hpp"
#include "commands.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/montecarlo/run.hpp"
#include "strapbench/parallel/world.hpp"

#ifndef STRAPBENCH_MONTECARLO_PLOT_SCRIPT
#define STRAPBENCH_MONTECARLO_PLOT_SCRIPT ""
#endif
#ifndef STRAPBENCH_SYSTEM_PYTHON3
#define STRAPBENCH_SYSTEM_PYTHON3 "/usr/bin/python3"
#endif

namespace strapbench::cli {

namespace {
constexpr const char* kHelp =
    R"(usage: strapbench montecarlo MOTION --imu-errors GRADE|FILE --out DIR [options]

N vehicles start on the truth of MOTION (see `strapbench reference list`), each with its own draw of the
grade's sensor errors (NOTES.md §3; vehicle i's draw is a function of --seed and i only), mechanized by one
catalogue kernel on the batch engine. Writes, in DIR:
  montecarlo.json      per output time: sample mean, sigma and covariance of the navigation errors
                       (dr_N dr_E dr_D [m], dv [m/s], phi [rad]), the error-state model's sqrt(P), the test
  statistics.txt       per output time: t, non-finite count, mean, covariance, 17 significant digits
  summary.txt          the same in a table, and the test's outcome (also on standard output)
  plot_montecarlo.png  sigma_MC against sqrt(P) per state group (montecarlo/plot_montecarlo.py)
Progress on standard error.

  --imu-errors G   consumer-mems, industrial-mems, tactical, navigation, or a parameter file
  --seed S         0 to 2^64-1 (default 1)
  --n N            vehicles (default 10000; 10^6 possible: memory ~ N x 700 bytes)
  --kernel NAME    catalogue kernel (default seed)
  --rate HZ        IMU rate (default 100)
  --duration S     seconds (default 600)
  --param LIST     the motion's parameters (as `strapbench reference`)
  --every S        output interval (default 1)
  --threads T      OpenMP threads (default 1; per rank under mpirun)
  --vehicle-block V  vehicles per block (multiple of 8, default 1024): the statistics are summed per block,
                   in block order, and MPI ranks own whole blocks; the result depends on V, not on the
                   number of ranks or threads
)" STRAPBENCH_GRAVITY_HELP R"(
Under an MPI launcher (`mpirun -np R strapbench montecarlo ...`, build with STRAPBENCH_MPI) the ranks share
the vehicles in whole blocks; rank 0 writes the files. The same bits as one process.
  --no-plot        skip the plot
)";

std::uint64_t whole(const std::string& text, const char* what, std::uint64_t lo) {
  std::size_t used = 0;
  unsigned long long v = 0;
  try {
    v = std::stoull(text, &used, 10);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || text[0] == '-' || v < lo)
    throw io::InputError(std::string(what) + ": '" + text +
                         "' is not a whole number >= " + std::to_string(lo));
  return v;
}

std::string cpu_name() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  return "unknown CPU";
}
}  // namespace

int cmd_montecarlo(int argc, char** argv, int first) {
  std::optional<Args> parsed;
  agree([&] { parsed.emplace(argc, argv, first, std::vector<std::string>{"help", "no-plot"}); });
  Args& args = *parsed;
  if (args.flag("help")) {
    if (parallel::root())
      std::fputs(kHelp, stdout);
    return 0;
  }
  montecarlo::Options opt;
  std::string out;
  bool no_plot = false;
  namespace fs = std::filesystem;
  // Every option on every rank before any work or output; rank 0 makes the directory it alone writes.
  agree([&] {
    const auto& pos = args.positional();
    if (pos.size() != 1)
      throw io::InputError("give one motion name (see strapbench montecarlo --help)");
    opt.motion = pos[0];
    const std::string grade = args.require("imu-errors");
    out = args.require("out");
    opt.seed = whole(args.get_or("seed", "1"), "--seed", 0);
    opt.n = whole(args.get_or("n", "10000"), "--n", 2);
    opt.kernel = args.get_or("kernel", "seed");
    opt.rate = io::parse_finite(args.get_or("rate", "100"), "--rate");
    opt.duration = io::parse_finite(args.get_or("duration", "600"), "--duration");
    opt.params = args.get_or("param", "");
    opt.every = io::parse_finite(args.get_or("every", "1"), "--every");
    opt.threads = int(whole(args.get_or("threads", "1"), "--threads", 1));
    opt.vehicle_block = whole(args.get_or("vehicle-block", "1024"), "--vehicle-block", 8);
    no_plot = args.flag("no-plot");
    apply_gravity_option(args);
    args.finish();
    opt.grade = sensors::load_imu_grade(grade, "--imu-errors");
    montecarlo::check(opt);
    if (parallel::root()) {
      std::error_code ec;
      fs::create_directories(out, ec);
      if (ec || !fs::is_directory(out))
        throw io::InputError("--out: cannot create directory '" + out + "'");
    }
  });
  opt.progress = parallel::root();

  const montecarlo::Result r = montecarlo::run(opt);
  if (!parallel::root())
    return 0;
  std::string json = montecarlo::result_json(opt, r);
  json.insert(2, "  \"cpu\": \"" + cpu_name() + "\",\n");
  io::write_file_atomic((fs::path(out) / "montecarlo.json").string(), json);
  io::write_file_atomic((fs::path(out) / "statistics.txt").string(), montecarlo::statistics_text(r));
  const std::string summary = montecarlo::summary_text(opt, r);
  io::write_file_atomic((fs::path(out) / "summary.txt").string(), summary);
  std::fputs(summary.c_str(), stdout);
  if (!no_plot) {
    const std::string script = STRAPBENCH_MONTECARLO_PLOT_SCRIPT;
    if (script.empty() || !fs::exists(script)) {
      std::fprintf(stderr, "strapbench montecarlo: no plot: montecarlo/plot_montecarlo.py not found\n");
    } else {
      const std::string cmd = std::string(STRAPBENCH_SYSTEM_PYTHON3) + " '" + script + "' '" +
                              (fs::path(out) / "montecarlo.json").string() + "' >&2";
      const int rc = std::system(cmd.c_str());
      if (!(WIFEXITED(rc) && WEXITSTATUS(rc) == 0))
        std::fprintf(stderr, "strapbench montecarlo: no plot: plot_montecarlo.py failed\n");
    }
  }
  return 0;
}

}  // namespace strapbench::cli
