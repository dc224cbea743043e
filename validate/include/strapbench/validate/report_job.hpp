// The accuracy study as one job, the same for `strapbench report` (cli/cmd_report.cpp) and the Python
// module's report(): the matrix (matrix.hpp) over the kernel table, its analysis (analysis.hpp), and the
// files of DIR — results.json, runs.csv, orders.csv, closed_forms.csv, sculling_forms.csv, cost.json,
// polar.csv, the plots (validate/plot_report.py, when the Python named has matplotlib) and report.md last.
#pragma once

#include <functional>
#include <string>
#include <vector>

namespace strapbench::validate {

struct ReportJob {
  std::string out;                   ///< the report's directory (created)
  std::string preset = "default";    ///< "quick", "default" or "full" (matrix_spec)
  std::vector<std::string> kernels;  ///< only these (and the seed, which the report compares against)
  bool plots = true;
  std::string bench_json;   ///< strapbench_bench's JSON: its timings beside the in-process ones; or empty
  std::string command;      ///< how the report was asked for, written into report.md
  std::string build;        ///< the compiler and build type, written into report.md and results.json
  std::string plot_script;  ///< validate/plot_report.py; empty: no plots, said in report.md
  std::string python3;      ///< the Python that runs it (Debian's /usr/bin/python3)
  std::string kernels_flag = "--kernels";  ///< the name of `kernels` in messages (the module's: kernels=)
  std::string out_flag = "--out";
};

/// Runs the job; io::InputError (naming the option) before anything runs or is written for a bad kernel
/// name, --out that is not a directory, or a bench JSON that does not read. `progress` gets one line per
/// stage. Returns the summary line `strapbench report` ends with.
std::string run_report_job(const ReportJob& job, const std::function<void(const std::string&)>& progress);

}  // namespace strapbench::validate
