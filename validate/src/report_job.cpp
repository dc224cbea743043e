// The accuracy study as one job (report_job.hpp).
#include "strapbench/validate/report_job.hpp"

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include "strapbench/batch/soa.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/validate/analysis.hpp"
#include "strapbench/validate/bench_json.hpp"
#include "strapbench/validate/grade_tables.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/matrix.hpp"
#include "strapbench/validate/polar_table.hpp"
#include "strapbench/validate/reference_set.hpp"
#include "strapbench/validate/report_files.hpp"

namespace strapbench::validate {

namespace {

namespace fs = std::filesystem;
using Progress = std::function<void(const std::string&)>;

std::string shell_quote(const std::string& s) {
  std::string o = "'";
  for (char c : s)
    o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

/// The matrix of the preset, with the job's kernels (and the seed, first, which the report compares
/// against).
MatrixSpec report_spec(const ReportJob& job) {
  MatrixSpec spec = matrix_spec(job.preset);
  for (const std::string& k : job.kernels) {
    if (!find_kernel(k))
      throw io::InputError(job.kernels_flag + ": unknown kernel '" + k + "' (see strapbench kernels)");
    spec.kernels.push_back(k);
  }
  if (!spec.kernels.empty() &&
      std::find(spec.kernels.begin(), spec.kernels.end(), "seed") == spec.kernels.end())
    spec.kernels.insert(spec.kernels.begin(), "seed");
  return spec;
}

/// Timings: each kernel over one reference (flight, 400 Hz, 10 s), best of three, scalar and on the batch
/// engine; not part of results.json.
void time_kernels(const MatrixResults& m, bool quick, Timing& timing, const Progress& progress) {
  progress("timing each kernel (scalar and batched, best of 3)");
  timing.machine = cpu_model();
  timing.how = std::string("1 thread, best of 3 over the flight reference at 400 Hz, ") +
               (quick ? "2 s" : "10 s") + "; batched: the batch engine, vehicle-major, " +
               std::to_string(kBatchTimingPacks * batch::kPack) + " vehicles (" +
               std::to_string(kBatchTimingPacks) + " packs of " + std::to_string(batch::kPack) + " lanes)";
  timing.matrix_seconds = m.total_seconds;
  timing.reference_seconds = m.reference_seconds;
  ReferenceSet refs;
  const Reference& ref = refs.get("flight", "", 400.0, quick ? 2.0 : 10.0, 90.0);
  const auto& table = kernel_table();
  timing.scalar_ns_per_update.assign(table.size(), 0.0);
  timing.batch_ns_per_update.assign(table.size(), 0.0);
  for (int k : m.kernels) {
    timing.scalar_ns_per_update[k] = table[k].time_scalar_ns(ref, 3);
    if (table[k].time_batch_ns)  // none for a scalar-only plugin
      timing.batch_ns_per_update[k] = table[k].time_batch_ns(ref, 3);
  }
}

void write_tables(const fs::path& out, const MatrixResults& m, const Analysis& a, const std::string& build,
                  const Timing& timing) {
  io::write_file_atomic((out / "results.json").string(), results_json(m, a, build));
  io::write_file_atomic((out / "runs.csv").string(), runs_csv(m));
  io::write_file_atomic((out / "orders.csv").string(), orders_csv(m, a));
  io::write_file_atomic((out / "closed_forms.csv").string(), closed_forms_csv(m, a));
  io::write_file_atomic((out / "sculling_forms.csv").string(), sculling_forms_csv(m, a));
  io::write_file_atomic((out / "cost.json").string(), cost_json(m, timing));
}

bool is_plot(const fs::directory_entry& e) {
  return e.path().extension() == ".png" && e.path().filename().string().rfind("plot_", 0) == 0;
}

/// The plots from results.json (validate/plot_report.py) into ctx.plots, or why there are none into
/// ctx.plot_note; an earlier run's plots removed first.
void make_plots(const ReportJob& job, const fs::path& out, ReportContext& ctx, const Progress& progress) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out))  // plots of an earlier run would be mistaken for these
    if (is_plot(e))
      fs::remove(e.path(), ec);
  if (!job.plots) {
    ctx.plot_note = "--no-plots given";
    return;
  }
  if (job.plot_script.empty() || !fs::exists(job.plot_script)) {
    ctx.plot_note = "validate/plot_report.py not found";
    return;
  }
  progress("plotting (validate/plot_report.py)");
  const std::string cmd = shell_quote(job.python3) + " " + shell_quote(job.plot_script) + " " +
                          shell_quote((out / "results.json").string()) + " --out " + shell_quote(job.out);
  const int rc = std::system(cmd.c_str());
  const int code = WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
  if (code == 0) {
    for (const auto& e : fs::directory_iterator(out))
      if (is_plot(e))
        ctx.plots.push_back(e.path().filename().string());
    std::sort(ctx.plots.begin(), ctx.plots.end());
  } else if (code == 3) {
    ctx.plot_note = "matplotlib is not installed for " + job.python3 +
                    " (apt-get install python3-matplotlib; scripts/setup.sh does it)";
  } else {
    ctx.plot_note = "validate/plot_report.py failed (exit " + std::to_string(code) + ")";
  }
  if (ctx.plots.empty())
    progress("no plots: " + ctx.plot_note);
}

std::string summary(const fs::path& out, const MatrixResults& m, const Analysis& a,
                    const ReportContext& ctx) {
  return "wrote " + (out / "report.md").string() +
         ", results.json, runs.csv, orders.csv, closed_forms.csv, sculling_forms.csv, cost.json, polar.csv" +
         (ctx.plots.empty() ? std::string() : ", " + std::to_string(ctx.plots.size()) + " plots") + " in " +
         std::to_string(int(m.total_seconds + 0.5)) +
         " s; unexplained mismatches: " + std::to_string(a.unexplained) +
         "; non-finite runs (diverged kernels, listed in report.md): " +
         std::to_string(
             std::count_if(m.runs.begin(), m.runs.end(), [](const RunResult& r) { return !r.nav.finite; }));
}

}  // namespace

std::string run_report_job(const ReportJob& job, const Progress& progress) {
  const std::string& dir = job.out;
  if (dir.empty())
    throw io::InputError(job.out_flag + ": empty directory name");
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw io::InputError(job.out_flag + " " + dir + ": exists and is not a directory");
  const MatrixSpec spec = report_spec(job);
  // Read before anything runs or is written: a bad file fails with nothing in DIR.
  Timing timing;
  if (!job.bench_json.empty()) {
    timing.bench = read_bench_json(job.bench_json);
    timing.have_bench_json = true;
  }
  fs::create_directories(dir, ec);
  if (ec)
    throw io::InputError(job.out_flag + " " + dir + ": cannot create the directory: " + ec.message());

  progress("matrix '" + spec.preset + "': " + std::to_string(spec.cases.size()) + " motion cases");
  const MatrixResults m = run_matrix(spec, progress);
  progress("analysing");
  const Analysis a = analyse(m);
  time_kernels(m, job.preset == "quick", timing, progress);
  const fs::path out(dir);
  write_tables(out, m, a, job.build, timing);
  ReportContext ctx{job.command, job.build, timing, {}, ""};
  make_plots(job, out, ctx, progress);
  // The sensor-grade tables (issue 15), a section of their own after the report's.
  progress("sensor-grade tables (error-state model per grade on cruise, drive, flight)");
  const std::string grades = grade_tables_markdown(m);
  // The polar section (issue 20): its own runs, on the polar references, with the matrix's kernels.
  const PolarResults polar = run_polar(m.kernels, job.preset == "quick", progress);
  io::write_file_atomic((out / "polar.csv").string(), polar_csv(polar));
  io::write_file_atomic((out / "report.md").string(),
                        report_markdown(m, a, ctx) + grades + polar_markdown(polar));
  return summary(out, m, a, ctx);
}

}  // namespace strapbench::validate
