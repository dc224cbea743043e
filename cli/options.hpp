// The command lines of the subcommands, with CLI11: each option declared once (its type, default, check and
// help), the groups several commands share, and the one way a command line is parsed and refused.
#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "strapbench/io/file_format.hpp"
#include "strapbench/io/gps_time.hpp"
#include "strapbench/io/imu_file.hpp"
#include "strapbench/io/nav_file.hpp"

namespace strapbench::cli {

/// A subcommand's command line: `usage` is its usage after "usage: " (the first line of --help, e.g.
/// "strapbench kernels [--names]"); `footer`, the text after the options (outputs, exit codes).
std::unique_ptr<CLI::App> make_app(const std::string& usage, const std::string& footer = "");

/// Parses argv[first..argc) into `app`. Returns false when --help (or -h) was given: the caller prints
/// help_text(app) and exits 0. An unknown option, a single-dash long option, a stray word, a repeated
/// option, a missing required option or a value its check refuses throws io::InputError naming it.
bool parse(CLI::App& app, int argc, char** argv, int first);

/// The generated help of `app`: its usage line first, then its options by group, then its footer.
std::string help_text(const CLI::App& app);
/// Prints help_text(app) on standard output; returns 0, --help's exit code.
int print_help(const CLI::App& app);

// --- Checks (CLI11 validators); each message follows the option's name, as "--name: message" ---

/// A finite number, read as io::parse_finite reads it.
CLI::Validator finite_number();
/// A finite number above `low`; `message` when not (e.g. "must be positive").
CLI::Validator number_above(double low, const std::string& message);
/// A whole number in decimal digits from `low` to `high`.
CLI::Validator whole_number(std::uint64_t low,
                            std::uint64_t high = std::numeric_limits<std::uint64_t>::max());
/// A check by one of io's parsers, `reader(text, what)`, which throws io::InputError "`what`: …".
CLI::Validator io_check(const std::string& what, void (*reader)(const std::string&, const std::string&));
/// One of `names` (an enumeration such as --first-sample's).
CLI::Validator one_of(const std::vector<std::string>& names);

// --- Options ---

/// A double option bound to `to` (its default shown), checked as finite_number().
CLI::Option* add_number(CLI::App& app, const std::string& name, double& to, const std::string& help);
/// The same without a default: `to` is set only when the option is given.
CLI::Option* add_number(CLI::App& app, const std::string& name, std::optional<double>& to,
                        const std::string& help);
/// A text option without a default: `to` is set only when the option is given.
CLI::Option* add_text(CLI::App& app, const std::string& name, std::optional<std::string>& to,
                      const std::string& help);
/// A reader's format option (auto, text, npy, kf-gins) bound to `format`, default auto.
CLI::Option* add_read_format(CLI::App& app, const std::string& name, std::string& format,
                             const std::string& help);
/// --kernel NAME: a catalogue kernel (default seed).
/// --kernel NAME, checked against the catalogue when parsed; `with_plugins`: the command loads --plugin
/// first and checks the name itself afterwards (loaded_kernel).
CLI::Option* add_kernel(CLI::App& app, std::string& kernel, bool with_plugins = false);
/// --threads T: OpenMP threads, at least `low`; `help` says what the default means.
CLI::Option* add_threads(CLI::App& app, int& threads, int low, const std::string& help);
/// --max-memory GB: the run's memory limit (default: MemAvailable).
CLI::Option* add_max_memory(CLI::App& app, std::optional<double>& gb, const std::string& what);

/// "a,b,,c" → {"a", "b", "c"}: the comma lists of --kernels and the like (empty items dropped).
std::vector<std::string> split_list(const std::string& s);

// --- Groups of options that several commands take ---

/// The IMU input of mechanize and propagate: --imu FILE and how its records are read and checked.
struct ImuOptions {
  std::optional<std::string> imu;  ///< --imu FILE
  double max_gap = 5;              ///< × the median interval
  double max_rate_dps = 10000;     ///< |dθ|/dt bound [deg/s]
  double max_accel = 2000;         ///< |dv|/dt bound [m/s²]
  std::string first_sample = "interval";

  /// `imu_role`: what --imu is for the command, after its format.
  void add(CLI::App& app, const std::string& imu_role);
  bool history() const { return first_sample == "history"; }
  /// The reader's options (t0 left to the caller).
  io::ImuReadOptions read_options() const;
};

/// The initial state of mechanize and propagate: --init STATE or --init-file FILE [--init-format F].
struct InitOptions {
  std::optional<std::string> init;       ///< --init STATE
  std::optional<std::string> init_file;  ///< --init-file FILE
  std::string init_format = "auto";
  io::StateBounds bounds;  ///< --max-height, where the command takes it

  /// `init_role`, `file_role`: what the state and the file are for the command.
  void add(CLI::App& app, const std::string& init_role, const std::string& file_role);
  /// --max-height H (mechanize).
  void add_max_height(CLI::App& app);
  /// InputError unless exactly one of --init, --init-file is given, and --init-format only with the file.
  void check() const;
  /// --init-format as a reader's format (nullopt: auto).
  std::optional<io::FileFormat> read_format() const;
};

/// The navigation output's --format (text, npy, kf-gins), by default from the output path.
struct NavFormatOption {
  std::optional<std::string> format;

  void add(CLI::App& app, const std::string& help);
  /// The format of the output at `path` (standard output when nullopt: text); a format against its path is
  /// an InputError naming `what` (io::check_format_path). `npy_ok`: whether the command writes .npy at all.
  io::FileFormat resolve(const std::optional<std::string>& path, const std::string& what,
                         bool npy_ok = true) const;
};

/// --gravity NAME: the process's normal-gravity model (earth/gravity_model.hpp), for every command that
/// computes.
struct GravityOption {
  std::string name = "wgs84";

  void add(CLI::App& app);
  /// Sets the model for the process.
  void apply() const;
};

/// --plugin FILE, repeatable: kernels from shared libraries beside the catalogue (validate/plugin.hpp;
/// kernels/README.md, "Testing your own mechanization").
/// --program NAME=COMMAND, repeatable, and --program-timeout: external programs as kernels
/// (validate/program_kernel.hpp).
struct PluginOption {
  std::vector<std::string> files;
  std::vector<std::string> programs;
  std::vector<std::string> program_samples;  ///< NAME=N, --program-samples
  double program_timeout = 60.0;

  bool any() const { return !files.empty() || !programs.empty(); }

  /// --plugin, and with `programs` also --program, --program-samples, --program-timeout (the commands
  /// that score whole references: report, gate accuracy).
  void add(CLI::App& app, bool programs);
};

/// --gps-start W,S: the GPS week and seconds of week of t = 0, for kf-gins navigation files.
struct GpsStartOption {
  std::optional<std::string> text;

  /// The default of the commands that read navigation files.
  static constexpr const char* kFromFirstFile =
      "the first kf-gins file read sets W to its first week and S = 0, so that t is the seconds of that "
      "week; "
      "0,0 when none is read";
  /// `default_help`: what the command takes when it is not given.
  void add(CLI::App& app, const std::string& default_help = kFromFirstFile);
  io::GpsTime time() const;
  /// The command's GPS clock: --gps-start, or unset (the first kf-gins file sets it).
  io::GpsClock clock() const;
};

}  // namespace strapbench::cli
