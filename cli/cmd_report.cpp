// strapbench report --out DIR [--quick | --full] [--kernels a,b,…] [--no-plots] [--bench-json FILE]: the
// accuracy study.
// Runs the matrix (validate/matrix.hpp), analyses it (validate/analysis.hpp) and writes DIR/results.json,
// DIR/runs.csv, DIR/orders.csv, DIR/closed_forms.csv, DIR/sculling_forms.csv, DIR/cost.json, the plots
// (validate/plot_report.py, when /usr/bin/python3 has matplotlib) and DIR/report.md last. Progress on stderr.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "build_paths.hpp"
#include "commands.hpp"
#include "options.hpp"
#include "strapbench/batch/soa.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/validate/analysis.hpp"
#include "strapbench/validate/grade_tables.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/matrix.hpp"
#include "strapbench/validate/plugin.hpp"
#include "strapbench/validate/polar_table.hpp"
#include "strapbench/validate/program_kernel.hpp"
#include "strapbench/validate/reference_set.hpp"
#include "strapbench/validate/report_files.hpp"

namespace strapbench::cli {

namespace {

namespace fs = std::filesystem;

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

std::string shell_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s)
    o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

void progress(const std::string& line) {
  std::fprintf(stderr, "report: %s\n", line.c_str());
  std::fflush(stderr);
}

/// The matrix of --quick/--full/default, with --kernels (and the seed, first, which the report compares
/// against).
validate::MatrixSpec report_spec(const ReportOptions& opts) {
  validate::MatrixSpec spec = validate::matrix_spec(opts.quick ? "quick" : opts.full ? "full" : "default");
  for (const std::string& k : split_list(opts.kernels)) {
    if (!validate::find_kernel(k))
      throw io::InputError("--kernels: unknown kernel '" + k + "' (see strapbench kernels)");
    spec.kernels.push_back(k);
  }
  if (!spec.kernels.empty() &&
      std::find(spec.kernels.begin(), spec.kernels.end(), "seed") == spec.kernels.end())
    spec.kernels.insert(spec.kernels.begin(), "seed");
  return spec;
}

/// Timings: each kernel over one reference (flight, 400 Hz, 10 s), best of three, scalar and on the batch
/// engine; not part of results.json.
void time_kernels(const validate::MatrixResults& m, bool quick, validate::Timing& timing) {
  progress("timing each kernel (scalar and batched, best of 3)");
  timing.machine = validate::cpu_model();
  timing.how = std::string("1 thread, best of 3 over the flight reference at 400 Hz, ") +
               (quick ? "2 s" : "10 s") + "; batched: the batch engine, vehicle-major, " +
               std::to_string(validate::kBatchTimingPacks * batch::kPack) + " vehicles (" +
               std::to_string(validate::kBatchTimingPacks) + " packs of " + std::to_string(batch::kPack) +
               " lanes)";
  timing.matrix_seconds = m.total_seconds;
  timing.reference_seconds = m.reference_seconds;
  validate::ReferenceSet refs;
  const validate::Reference& ref = refs.get("flight", "", 400.0, quick ? 2.0 : 10.0, 90.0);
  const auto& table = validate::kernel_table();
  timing.scalar_ns_per_update.assign(table.size(), 0.0);
  timing.batch_ns_per_update.assign(table.size(), 0.0);
  for (int k : m.kernels) {
    timing.scalar_ns_per_update[k] = table[k].time_scalar_ns(ref, 3);
    if (table[k].time_batch_ns)  // none for a scalar-only plugin
      timing.batch_ns_per_update[k] = table[k].time_batch_ns(ref, 3);
  }
}

void write_tables(const fs::path& out, const validate::MatrixResults& m, const validate::Analysis& a,
                  const std::string& build, const validate::Timing& timing) {
  io::write_file_atomic((out / "results.json").string(), validate::results_json(m, a, build));
  io::write_file_atomic((out / "runs.csv").string(), validate::runs_csv(m));
  io::write_file_atomic((out / "orders.csv").string(), validate::orders_csv(m, a));
  io::write_file_atomic((out / "closed_forms.csv").string(), validate::closed_forms_csv(m, a));
  io::write_file_atomic((out / "sculling_forms.csv").string(), validate::sculling_forms_csv(m, a));
  io::write_file_atomic((out / "cost.json").string(), validate::cost_json(m, timing));
}

bool is_plot(const fs::directory_entry& e) {
  return e.path().extension() == ".png" && e.path().filename().string().rfind("plot_", 0) == 0;
}

/// The plots from results.json (validate/plot_report.py) into ctx.plots, or why there are none into
/// ctx.plot_note; an earlier run's plots removed first.
void make_plots(const ReportOptions& opts, const fs::path& out, validate::ReportContext& ctx) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out))  // plots of an earlier run would be mistaken for these
    if (is_plot(e))
      fs::remove(e.path(), ec);
  if (opts.no_plots) {
    ctx.plot_note = "--no-plots given";
    return;
  }
  if (std::string(STRAPBENCH_PLOT_SCRIPT).empty() || !fs::exists(STRAPBENCH_PLOT_SCRIPT)) {
    ctx.plot_note = "validate/plot_report.py not found";
    return;
  }
  progress("plotting (validate/plot_report.py)");
  const std::string cmd = shell_quote(STRAPBENCH_SYSTEM_PYTHON3) + " " + shell_quote(STRAPBENCH_PLOT_SCRIPT) +
                          " " + shell_quote((out / "results.json").string()) + " --out " +
                          shell_quote(opts.out);
  const int rc = std::system(cmd.c_str());
  const int code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  if (code == 0) {
    for (const auto& e : fs::directory_iterator(out))
      if (is_plot(e))
        ctx.plots.push_back(e.path().filename().string());
    std::sort(ctx.plots.begin(), ctx.plots.end());
  } else if (code == 3) {
    ctx.plot_note = "matplotlib is not installed for " + std::string(STRAPBENCH_SYSTEM_PYTHON3) +
                    " (apt-get install python3-matplotlib; scripts/setup.sh does it)";
  } else {
    ctx.plot_note = "validate/plot_report.py failed (exit " + std::to_string(code) + ")";
  }
  if (ctx.plots.empty())
    progress("no plots: " + ctx.plot_note);
}

void progress_done(const fs::path& out, const validate::MatrixResults& m, const validate::Analysis& a,
                   const validate::ReportContext& ctx) {
  progress(
      "wrote " + (out / "report.md").string() +
      ", results.json, runs.csv, orders.csv, closed_forms.csv, sculling_forms.csv, cost.json, polar.csv" +
      (ctx.plots.empty() ? std::string() : ", " + std::to_string(ctx.plots.size()) + " plots") + " in " +
      std::to_string(int(m.total_seconds + 0.5)) + " s; unexplained mismatches: " +
      std::to_string(a.unexplained) + "; non-finite runs (diverged kernels, listed in report.md): " +
      std::to_string(std::count_if(m.runs.begin(), m.runs.end(),
                                   [](const validate::RunResult& r) { return !r.nav.finite; })));
}

}  // namespace

int cmd_report(int argc, char** argv, int first) {
  auto app = make_app(kUsage);
  app->description(kDescription);
  ReportOptions opts;
  opts.add(*app);
  if (!parse(*app, argc, argv, first))
    return print_help(*app);
  const std::string& dir = opts.out;
  opts.gravity.apply();
  validate::load_plugins(opts.plugins.files);
  validate::load_programs(opts.plugins.programs, opts.plugins.program_timeout, opts.plugins.program_samples);
  if (opts.quick && opts.full)
    throw io::InputError("--quick and --full: give one of them, not both");
  if (dir.empty())
    throw io::InputError("--out: empty directory name");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw io::InputError("--out " + dir + ": exists and is not a directory");
  const validate::MatrixSpec spec = report_spec(opts);
  // Read before anything runs or is written: a bad file exits 2 with nothing in DIR.
  validate::Timing timing;
  if (!opts.bench_json.empty()) {
    timing.bench = validate::read_bench_json(opts.bench_json);
    timing.have_bench_json = true;
  }
  fs::create_directories(dir, ec);
  if (ec)
    throw io::InputError("--out " + dir + ": cannot create the directory: " + ec.message());

  std::string command = "strapbench";
  for (int i = 1; i < argc; ++i)
    command += " " + std::string(argv[i]);
  // A non-default gravity model changes every reference and kernel alike: said where the build is said.
  const std::string& gravity = opts.gravity.name;
  const std::string build = std::string("g++ ") + __VERSION__ + ", " + STRAPBENCH_BUILD_TYPE +
                            (gravity == "wgs84" ? "" : ", gravity model " + gravity);

  progress("matrix '" + spec.preset + "': " + std::to_string(spec.cases.size()) + " motion cases");
  const validate::MatrixResults m = validate::run_matrix(spec, progress);
  progress("analysing");
  const validate::Analysis a = validate::analyse(m);
  time_kernels(m, opts.quick, timing);
  const fs::path out(dir);
  write_tables(out, m, a, build, timing);
  validate::ReportContext ctx{command, build, timing, {}, ""};
  make_plots(opts, out, ctx);
  // The sensor-grade tables (issue 15), a section of their own after the report's.
  progress("sensor-grade tables (error-state model per grade on cruise, drive, flight)");
  const std::string grades = validate::grade_tables_markdown(m);
  // The polar section (issue 20): its own runs, on the polar references, with the matrix's kernels.
  const validate::PolarResults polar = validate::run_polar(m.kernels, opts.quick, progress);
  io::write_file_atomic((out / "polar.csv").string(), validate::polar_csv(polar));
  io::write_file_atomic((out / "report.md").string(),
                        validate::report_markdown(m, a, ctx) + grades + validate::polar_markdown(polar));
  progress_done(out, m, a, ctx);
  return 0;
}

}  // namespace strapbench::cli
