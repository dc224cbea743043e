// External programs as kernels (--program NAME=COMMAND): per reference, the IMU samples and the initial
// state are written to a private temporary directory in strapbench's own text formats (the IMU file
// `strapbench reference` writes, an initial-state navigation file as `mechanize --init-file` reads), COMMAND
// runs without a shell with its placeholders replaced, and the navigation file it writes is read back and
// scored epoch by epoch against the reference's truth, as a catalogue kernel's run is. A run that fails
// (exit status, timeout, no or unreadable output, epochs skipped, repeated or out of order) is a finding of
// that run: its NavMetrics are not finite and say why (NavMetrics::problem), never an exception.
#pragma once

#include <string>
#include <vector>

#include "strapbench/validate/nav_metrics.hpp"
#include "strapbench/validate/reference_set.hpp"

namespace strapbench::validate {

/// One external program.
struct ProgramSpec {
  std::string name;               ///< its kernel name in the report and the gate
  std::string command;            ///< as given, for messages and results.json
  std::vector<std::string> argv;  ///< COMMAND split on whitespace; argv[0] resolved to a path
  int samples = 1;                ///< IMU samples per navigation update the program makes
  double timeout_s = 60;          ///< per run; the program's process group is killed past it
};

/// The placeholders a COMMAND may hold, each replaced inside its word: {imu} the IMU file (7 columns: t,
/// dθ, dv), {init} the initial state (one navigation record), {out} the navigation file to write (one line
/// per update, 10 columns; a first line at the initial epoch is allowed), {rate} the IMU rate [Hz], {case}
/// the reference's name (motion, parameters, rate: letters, digits, '-', '_', '.').
inline constexpr const char* kProgramPlaceholders = "{imu} {init} {out} {rate} {case}";

/// Parses "NAME=COMMAND" and checks it before anything runs; io::InputError (naming `option`) for an empty
/// name or command, a placeholder not in kProgramPlaceholders, an unclosed '{', a command that is not an
/// executable file (by its path, or searched in PATH).
ProgramSpec parse_program(const std::string& text, const std::string& option = "--program");

/// The result of one run of a program over a reference.
struct ProgramRun {
  NavMetrics nav;          ///< !nav.finite and nav.problem set when the run failed
  double cpu_seconds = 0;  ///< the child's user + system CPU time (wait4), its startup included
  bool completed = false;  ///< exited with status 0 in time
};

/// Runs `p` once over `ref` (series_points as nav_metrics_of_run's).
ProgramRun run_program(const ProgramSpec& p, const Reference& ref, int series_points);

/// Adds `p` to kernel_table() as a KernelKind::program kernel (io::InputError when its name is taken).
void load_program(const ProgramSpec& p);

/// parse_program and load_program for each "NAME=COMMAND", in order, every one with `timeout_s`, and the
/// samples per update of those named in `samples` ("NAME=N", --program-samples; 1 for the others). All are
/// checked before the first is loaded.
void load_programs(const std::vector<std::string>& texts, double timeout_s,
                   const std::vector<std::string>& samples = {});

}  // namespace strapbench::validate
