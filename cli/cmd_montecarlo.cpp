// strapbench montecarlo: N vehicles with their own IMU errors on one reference motion, on the batch
// engine's layout; their error statistics beside the error-state model's P (montecarlo/run.hpp).
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "agree.hpp"
#include "build_paths.hpp"
#include "commands.hpp"
#include "memory.hpp"
#include "options.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/json.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/montecarlo/run.hpp"
#include "strapbench/parallel/world.hpp"

namespace strapbench::cli {

namespace {
constexpr const char* kUsage = "strapbench montecarlo MOTION --imu-errors GRADE|FILE --out DIR [options]";
constexpr const char* kDescription =
    R"(N vehicles start on the truth of MOTION (see `strapbench reference list`), each with its own draw of the
grade's sensor errors (NOTES.md §3; vehicle i's draw is a function of --seed and i only), mechanized by one
catalogue kernel on the batch engine. Writes, in DIR:
  montecarlo.json      per output time: sample mean, sigma and covariance of the navigation errors
                       (dr_N dr_E dr_D [m], dv [m/s], phi [rad]), the error-state model's sqrt(P), the test
  statistics.txt       per output time: t, non-finite count, mean, covariance, 17 significant digits
  summary.txt          the same in a table, and the test's outcome (also on standard output)
  plot_montecarlo.png  sigma_MC against sqrt(P) per state group (montecarlo/plot_montecarlo.py)
Progress on standard error.)";
constexpr const char* kFooter =
    R"(Under an MPI launcher (`mpirun -np R strapbench montecarlo ...`, build with STRAPBENCH_MPI) the ranks share
the vehicles in whole blocks; rank 0 writes the files. The same bits as one process.

Memory is bounded by the vehicles, the samples and the output times: no per-vehicle history is kept (each
output time's statistics are reduced from the states as they are). Exit codes: 0 done (whatever the test's
outcome, in summary.txt); 1 a vehicle's navigation or a statistic went non-finite (the first output time
and field named, nothing written); 2 bad input.
)";

/// montecarlo's command line, into the run's options (their defaults are montecarlo::Options').
struct MonteCarloOptions {
  montecarlo::Options run;
  std::optional<std::string> motion, grade, out;
  bool no_plot = false;
  std::optional<double> max_memory;
  GravityOption gravity;

  void add(CLI::App& app) {
    add_text(app, "MOTION", motion, "a motion of `strapbench reference list`")->group("motion");
    add_text(app, "--imu-errors", grade,
             "consumer-mems, industrial-mems, tactical, navigation, or a parameter file")
        ->type_name("G")
        ->required();
    add_text(app, "--out", out, "the run's directory")->type_name("DIR")->required();
    app.add_option("--seed", run.seed, "0 to 2^64-1")
        ->type_name("S")
        ->transform(whole_number(0))
        ->capture_default_str();
    app.add_option("--n", run.n, "vehicles (10^6 possible: memory ~ N x 700 bytes)")
        ->type_name("N")
        ->transform(whole_number(2))
        ->capture_default_str();
    add_kernel(app, run.kernel);
    add_number(app, "--rate", run.rate, "IMU rate [Hz]")->type_name("HZ");
    add_number(app, "--duration", run.duration, "seconds")->type_name("S");
    app.add_option("--param", run.params, "the motion's parameters (as `strapbench reference`)")
        ->type_name("LIST");
    add_number(app, "--every", run.every, "output interval [s]")->type_name("S");
    add_threads(app, run.threads, 1, "OpenMP threads (per rank under mpirun)");
    app.add_option(
           "--vehicle-block", run.vehicle_block,
           "vehicles per block (multiple of 8): the statistics are summed per block, in block order, and "
           "MPI ranks own whole blocks; the result depends on V, not on the number of ranks or threads")
        ->type_name("V")
        ->transform(whole_number(8))
        ->capture_default_str();
    app.add_flag("--no-plot", no_plot, "skip the plot");
    add_max_memory(app, max_memory,
                   "a run (~700 B per vehicle, ~600 B per IMU sample (the truth), ~4 kB per output time)");
    gravity.add(app);
  }
};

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
  auto app = make_app(kUsage, kFooter);
  app->description(kDescription);
  MonteCarloOptions opts;
  opts.add(*app);
  if (!parse_agreed(*app, argc, argv, first))
    return 0;
  montecarlo::Options& opt = opts.run;
  std::string out;
  bool no_plot = false;
  namespace fs = std::filesystem;
  // Every option on every rank before any work or output; rank 0 makes the directory it alone writes.
  agree([&] {
    if (!opts.motion)
      throw io::InputError("give one motion name (see strapbench montecarlo --help)");
    opt.motion = *opts.motion;
    const std::string& grade = *opts.grade;
    out = *opts.out;
    no_plot = opts.no_plot;
    opts.gravity.apply();
    const MemoryLimit limit = MemoryLimit::from(opts.max_memory);
    opt.grade = sensors::load_imu_grade(grade, "--imu-errors");
    montecarlo::check(opt);
    const double samples = std::floor(opt.duration * opt.rate),
                 outputs = std::floor(opt.duration / opt.every) + 1;
    const double mine = std::ceil(double(opt.n) / parallel::size());
    require_memory("--n " + std::to_string(opt.n), mine * 700.0 + samples * 600.0 + outputs * 4000.0,
                   "700 B per vehicle, 600 B per IMU sample, 4 kB per output time", limit,
                   "fewer vehicles per rank (--n, or more MPI ranks)");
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
  // The statistics leave out no vehicle: one that went non-finite makes the run's result meaningless.
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    std::string what;
    for (int j = 0; j < 9 && what.empty(); ++j)
      if (!std::isfinite(r.mean[k][std::size_t(j)]) || !std::isfinite(r.cov_mc[k][std::size_t(10 * j)]))
        what = std::string(montecarlo::kComponents[j]) +
               (std::isfinite(r.mean[k][std::size_t(j)]) ? " variance" : " mean");
    if (r.nonfinite[k] == 0 && what.empty())
      continue;
    std::fprintf(stderr,
                 "strapbench montecarlo: error: the navigation went non-finite by output time t = %.17g s "
                 "(output %zu): %llu of %zu vehicle(s) non-finite%s%s; nothing written\n",
                 r.t[k], k, (unsigned long long)r.nonfinite[k], opt.n, what.empty() ? "" : ", first field ",
                 what.c_str());
    return 1;
  }
  io::Json json = {{"cpu", cpu_name()}};  // first, then the result's members in their order
  json.update(montecarlo::result_json(opt, r));
  io::write_json((fs::path(out) / "montecarlo.json").string(), json, 2);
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
