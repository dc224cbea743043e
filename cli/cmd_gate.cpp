// strapbench gate accuracy|work|speed: the regression gates of ci/ (ci/README.md).
//   accuracy: a fixed subset of the validation matrix against ci/baselines/accuracy.json;
//   work:     census and Valgrind instruction counts per vehicle-step against ci/baselines/work.json;
//   speed:    two strapbench_bench binaries interleaved, a Mann–Whitney U test (ci/gates/speed_gate.py).
// Exit codes: 0 pass, 1 regression, 2 could not run (bad baseline, unknown kernel, missing tool).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "build_paths.hpp"
#include "commands.hpp"
#include "options.hpp"
#include "strapbench/gates/accuracy.hpp"
#include "strapbench/gates/compare.hpp"
#include "strapbench/gates/run.hpp"
#include "strapbench/gates/work.hpp"
#include "strapbench/io/error.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/plugin.hpp"
#include "strapbench/validate/program_kernel.hpp"

namespace strapbench::cli {

namespace {

namespace fs = std::filesystem;

constexpr const char* kAccuracyUsage =
    "strapbench gate accuracy [--baseline FILE] [--update] [--json FILE] [--kernels A,B] [--plugin FILE.so]\n"
    "                            [--program NAME=COMMAND]";
constexpr const char* kWorkUsage =
    "strapbench gate work [--probe FILE] [--baseline FILE] [--update] [--json FILE] [--kernels A,B]\n"
    "                            [--census-only] [--valgrind FILE] [--jobs N]";
constexpr const char* kSpeedUsage =
    "strapbench gate speed --baseline-bench FILE --candidate-bench FILE [options: --help]";
constexpr const char* kAbout =
    "  accuracy: every catalogue kernel on 9 motion cases at 100 to 800 Hz against the committed errors\n"
    "            (default ci/baselines/accuracy.json); fails when an error grew beyond 1e-9 relative plus\n"
    "            its rounding floor. With --plugin or --program: those kernels against --baseline, their "
    "own.\n"
    "  work:     operation census and cachegrind instructions per vehicle-step, scalar and batched (default\n"
    "            ci/baselines/work.json, probe build at x86-64-v3: Valgrind cannot decode AVX-512); fails on "
    "a\n"
    "            growth above 1%.\n"
    "  speed:    Google Benchmark timings of two binaries, interleaved; Mann-Whitney U test and a minimum\n"
    "            effect; report-only unless --blocking.\n"
    "  --update writes the baseline (with --kernels: only those kernels' rows are replaced).\n"
    "  exit 0 pass, 1 regression (or a kernel or metric gone), 2 could not run.\n";

/// `strapbench gate` without a gate, or with --help: the three gates' usage.
std::string overview() {
  return std::string("usage: ") + kAccuracyUsage + "\n       " + kWorkUsage + "\n       " + kSpeedUsage +
         "\n" + kAbout;
}

/// The options of the accuracy and work gates.
struct GateOptions {
  std::string baseline;
  std::string json;
  bool update = false;
  std::string kernels;
  PluginOption plugins;

  void add(CLI::App& app) {
    app.add_option("--baseline", baseline, "the committed baseline")
        ->type_name("FILE")
        ->capture_default_str();
    app.add_flag("--update", update,
                 "write the baseline (with --kernels: only those kernels' rows are replaced)");
    app.add_option("--json", json, "also the outcome as JSON")->type_name("FILE");
    app.add_option("--kernels", kernels, "only these kernels")->type_name("A,B");
  }
  /// Accuracy only: --plugin, whose kernels are judged against a baseline of their own.
  void add_plugins(CLI::App& app) { plugins.add(app, true); }
};

void progress(const std::string& line) {
  std::fprintf(stderr, "%s\n", line.c_str());
}

/// Seconds since construction, for the gates' timing lines.
struct Stopwatch {
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  double seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
};

std::string made_by(const std::string& gate) {
  std::string compiler =
#if defined(__clang__)
      "Clang " __clang_version__;
#elif defined(__GNUC__)
      "GCC " __VERSION__;
#else
      "unknown compiler";
#endif
  return "strapbench gate " + gate + " --update (" STRAPBENCH_BUILD_TYPE ", " + compiler + ")";
}

int gate_accuracy(int argc, char** argv, int first) {
  auto app = make_app(kAccuracyUsage, kAbout);
  GateOptions g;
  g.baseline = "ci/baselines/accuracy.json";
  g.add(*app);
  g.add_plugins(*app);
  if (!parse(*app, argc, argv, first))
    return print_help(*app);
  // The loaded kernels go against their own baseline: the committed one holds the catalogue's rows.
  if (g.plugins.any() && app->count("--baseline") == 0)
    throw io::InputError(std::string(g.plugins.files.empty() ? "--program" : "--plugin") +
                         ": give your kernels' own baseline (--baseline FILE; --update writes it)");
  validate::load_plugins(g.plugins.files);
  validate::load_programs(g.plugins.programs, g.plugins.program_timeout, g.plugins.program_samples);
  gates::AccuracyJob job;
  job.baseline = g.baseline;
  job.update = g.update;
  job.json = g.json;
  job.kernels = split_list(g.kernels);
  job.loaded_only = g.plugins.any();  // by default the loaded kernels alone
  job.made_by = made_by("accuracy");
  return gates::run_accuracy_gate(job, progress);
}

/// strapbench_work_probe beside this executable (installed), or in ../ci/ (a build tree).
std::string default_probe() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    return "strapbench_work_probe";
  for (const fs::path& p : {self.parent_path() / "strapbench_work_probe",
                            self.parent_path().parent_path() / "ci" / "strapbench_work_probe"})
    if (fs::exists(p))
      return p.string();
  return (self.parent_path() / "strapbench_work_probe").string();
}

int gate_work(int argc, char** argv, int first) {
  auto app = make_app(kWorkUsage, kAbout);
  gates::WorkOptions opt;
  opt.probe = default_probe();
  app->add_option("--probe", opt.probe,
                  "strapbench_work_probe (default: beside this executable, or in ../ci/ of a build tree)")
      ->type_name("FILE");
  app->add_option("--valgrind", opt.valgrind, "the Valgrind to run")
      ->type_name("FILE")
      ->capture_default_str();
  app->add_flag("--census-only", opt.census_only, "no Valgrind: the census rows alone");
  app->add_option("--jobs", opt.jobs, "Valgrind runs at once")
      ->type_name("N")
      ->transform(whole_number(1, 64))
      ->capture_default_str();
  GateOptions g;
  g.baseline = "ci/baselines/work.json";
  g.add(*app);
  if (!parse(*app, argc, argv, first))
    return print_help(*app);
  const gates::ProbeInfo info = gates::probe_info(opt.probe);
  opt.kernels = gates::checked_subset(split_list(g.kernels), info.kernels);
  gates::Baseline base;
  if (!g.update) {
    base = gates::read_baseline(g.baseline, "work");
    // Instruction counts of another -march are other numbers: say so rather than list every row as gone.
    if (!opt.census_only) {
      const std::string tag = "@" + info.arch;
      const bool has = std::any_of(base.rows.begin(), base.rows.end(), [&](const gates::Row& r) {
        return r.item.size() > tag.size() && r.item.compare(r.item.size() - tag.size(), tag.size(), tag) == 0;
      });
      if (!has)
        throw io::InputError(io::where(g.baseline, 0,
                                       "rows: no instruction counts for -march=" + info.arch +
                                           " (the probe's); use a probe of the baseline's build"));
    }
  }
  const Stopwatch watch;
  std::vector<gates::Row> rows = gates::measure_work(opt, info, progress);
  std::fprintf(stderr, "gate work: %zu rows in %.1f s\n", rows.size(), watch.seconds());
  if (g.update) {
    if (!opt.census_only)
      return gates::update_baseline("work", g.baseline, rows, opt.kernels, made_by("work"));
    // The instruction rows were not measured: they stay as they are.
    return gates::update_baseline("work", g.baseline, rows, opt.kernels, made_by("work"),
                                  [](const gates::Row& r) { return r.item != "census"; });
  }
  std::vector<std::string> ran = opt.kernels.empty() ? info.kernels : opt.kernels;
  if (opt.census_only) {  // the instruction rows were not asked for: compare the census rows alone
    std::vector<gates::Row> census;
    for (const gates::Row& r : base.rows)
      if (r.item == "census")
        census.push_back(r);
    base.rows = census;
  }
  return gates::judge("work", base, rows, ran, info.kernels, gates::kWorkRelative, g.json);
}

int gate_speed(int argc, char** argv, int first) {
  const std::string script = STRAPBENCH_SPEED_GATE_SCRIPT;
  if (script.empty() || !fs::exists(script))
    throw io::InputError("gate speed: the script ci/gates/speed_gate.py is not where this build put it (" +
                         script + ")");
  std::vector<std::string> store = {STRAPBENCH_SYSTEM_PYTHON3, script};
  for (int i = first; i < argc; ++i)
    store.emplace_back(argv[i]);
  std::vector<char*> av;
  for (auto& s : store)
    av.push_back(s.data());
  av.push_back(nullptr);
  std::fflush(stdout);
  execv(av[0], av.data());
  throw io::InputError(std::string("gate speed: cannot run ") + STRAPBENCH_SYSTEM_PYTHON3 +
                       " (Debian's python3, with python3-scipy)");
}

}  // namespace

int cmd_gate(int argc, char** argv, int first) {
  if (first >= argc || std::string(argv[first]) == "--help" || std::string(argv[first]) == "-h") {
    std::fputs(overview().c_str(), first >= argc ? stderr : stdout);
    return first >= argc ? 2 : 0;
  }
  const std::string which = argv[first];
  if (which == "speed")  // its options are ci/gates/speed_gate.py's
    return gate_speed(argc, argv, first + 1);
  if (which == "accuracy")
    return gate_accuracy(argc, argv, first + 1);
  if (which == "work")
    return gate_work(argc, argv, first + 1);
  throw io::InputError("gate '" + which + "': must be accuracy, work or speed");
}

}  // namespace strapbench::cli
