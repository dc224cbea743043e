// strapbench report --out DIR [--quick | --full] [--kernels a,b,…] [--no-plots] [--bench-json FILE]: the
// accuracy study.
// The options read into a validate::ReportJob (report_job.hpp: the matrix, its analysis and DIR's files, as
// the Python module's report() runs it). Progress on stderr.
#include <cstdio>
#include <string>
#include <vector>

#include "build_paths.hpp"
#include "commands.hpp"
#include "options.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/validate/plugin.hpp"
#include "strapbench/validate/program_kernel.hpp"
#include "strapbench/validate/report_job.hpp"

namespace strapbench::cli {

namespace {

constexpr const char* kUsage =
    "strapbench report --out DIR [--quick | --full] [--kernels NAME,...] [--no-plots]\n"
    "                         [--bench-json FILE]";
constexpr const char* kDescription =
    "Every catalogue kernel (and every --plugin's and --program's) x motion cases x rates against exact "
    "references; writes DIR/report.md,\n"
    "DIR/results.json (deterministic), DIR/runs.csv, orders.csv, closed_forms.csv, sculling_forms.csv,\n"
    "DIR/cost.json (timings) and DIR/plot_*.png (validate/plot_report.py with /usr/bin/python3 and "
    "matplotlib).";

/// report's command line.
struct ReportOptions {
  std::string out;
  bool quick = false, full = false, no_plots = false;
  std::string kernels;
  std::string bench_json;
  GravityOption gravity;
  PluginOption plugins;

  void add(CLI::App& app) {
    app.add_option("--out", out, "the report's directory")->type_name("DIR")->required();
    app.add_flag("--quick", quick, "a small matrix (seconds); default: about 1.5 min on 2 cores");
    app.add_flag("--full", full, "the whole matrix: about 8 min");
    app.add_option("--kernels", kernels,
                   "only these kernels (and the seed, which the report compares against)")
        ->type_name("NAME,...");
    app.add_flag("--no-plots", no_plots, "no DIR/plot_*.png");
    app.add_option(
           "--bench-json", bench_json,
           "also each kernel's scalar and batched ns per vehicle-step from the JSON of strapbench_bench "
           "--benchmark_format=json (or --benchmark_out=FILE), beside the in-process ones")
        ->type_name("FILE");
    gravity.add(app);
    plugins.add(app, true);
  }
};

void progress(const std::string& line) {
  std::fprintf(stderr, "report: %s\n", line.c_str());
  std::fflush(stderr);
}

}  // namespace

int cmd_report(int argc, char** argv, int first) {
  auto app = make_app(kUsage);
  app->description(kDescription);
  ReportOptions opts;
  opts.add(*app);
  if (!parse(*app, argc, argv, first))
    return print_help(*app);
  opts.gravity.apply();
  validate::load_plugins(opts.plugins.files);
  validate::load_programs(opts.plugins.programs, opts.plugins.program_timeout, opts.plugins.program_samples);
  if (opts.quick && opts.full)
    throw io::InputError("--quick and --full: give one of them, not both");
  validate::ReportJob job;
  job.out = opts.out;
  job.preset = opts.quick ? "quick" : opts.full ? "full" : "default";
  job.kernels = split_list(opts.kernels);
  job.plots = !opts.no_plots;
  job.bench_json = opts.bench_json;
  job.command = "strapbench";
  for (int i = 1; i < argc; ++i)
    job.command += " " + std::string(argv[i]);
  // A non-default gravity model changes every reference and kernel alike: said where the build is said.
  const std::string& gravity = opts.gravity.name;
  job.build = std::string("g++ ") + __VERSION__ + ", " + STRAPBENCH_BUILD_TYPE +
              (gravity == "wgs84" ? "" : ", gravity model " + gravity);
  job.plot_script = STRAPBENCH_PLOT_SCRIPT;
  job.python3 = STRAPBENCH_SYSTEM_PYTHON3;
  progress(validate::run_report_job(job, progress));
  return 0;
}

}  // namespace strapbench::cli
