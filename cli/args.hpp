// A small, strict command-line reader: `--name value` and `--flag`; anything not asked for is an error.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "strapbench/io/file_format.hpp"
#include "strapbench/io/gps_time.hpp"

namespace strapbench::cli {

/// The usage lines of --gravity, for every command that computes.
#define STRAPBENCH_GRAVITY_HELP                                                                       \
  "  --gravity NAME    normal-gravity model of the run, for the kernels and the reference generator " \
  "alike:\n"                                                                                          \
  "                    wgs84 (default: NIMA TR8350.2 eq. 4-1 x 4-3), grs80-series (Moritz 1980, as "  \
  "KF-GINS),\n"                                                                                       \
  "                    somigliana-free-air (Somigliana x (1 - 2h/a), as pyins)\n"

/// The usage lines of --gps-start, for every command that reads or writes navigation files.
#define STRAPBENCH_GPS_START_HELP                                                                         \
  "  --gps-start W,S   the GPS week and seconds of week of t = 0, for kf-gins navigation files (11 "      \
  "columns:\n"                                                                                            \
  "                    week, seconds of week, lat, lon, h, vN, vE, vD, roll, pitch, yaw; t = (week - W) " \
  "x\n"                                                                                                   \
  "                    604800 + sow - S). Default: the first kf-gins file read sets W to its first "      \
  "week and\n"                                                                                            \
  "                    S = 0, so that t is the seconds of that week; 0,0 when none is read\n"

/// "a,b,,c" → {"a", "b", "c"}: the comma lists of --kernels and the like (empty items dropped).
std::vector<std::string> split_list(const std::string& s);

class Args;
/// Reads --gravity and sets the process's normal-gravity model (earth/gravity_model.hpp; wgs84 when absent);
/// an unknown name is an InputError listing the known ones. Returns the model's name.
std::string apply_gravity_option(Args& args);

/// The command's GPS clock (io/gps_time.hpp): --gps-start W,S, or unset (the first kf-gins file sets it).
io::GpsClock gps_clock_option(Args& args);

/// The output format of a navigation file: --format (text, npy, kf-gins), or by `path`'s extension (npy or
/// text; standard output when `path` is empty: text); a format against its path is an InputError naming
/// `what` (io::check_format_path). `npy_ok`: whether the command writes .npy at all.
io::FileFormat nav_output_format(Args& args, const std::optional<std::string>& path, const std::string& what,
                                 bool npy_ok = true);

class Args {
 public:
  /// `flags` lists the options that take no value.
  Args(int argc, char** argv, int first, const std::vector<std::string>& flags = {});
  std::optional<std::string> get(const std::string& name);
  std::string get_or(const std::string& name, const std::string& fallback);
  std::string require(const std::string& name);
  bool flag(const std::string& name);
  const std::vector<std::string>& positional() const { return positional_; }
  /// Throws io::InputError for every option that was given but never asked for.
  void finish() const;

 private:
  std::map<std::string, std::string> values_;
  std::map<std::string, bool> used_;
  std::vector<std::string> positional_;
};

}  // namespace strapbench::cli
