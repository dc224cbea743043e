// A small, strict command-line reader: `--name value` and `--flag`; anything not asked for is an error.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace strapbench::cli {

/// The usage lines of --gravity, for every command that computes.
#define STRAPBENCH_GRAVITY_HELP                                                                       \
  "  --gravity NAME    normal-gravity model of the run, for the kernels and the reference generator " \
  "alike:\n"                                                                                          \
  "                    wgs84 (default: NIMA TR8350.2 eq. 4-1 x 4-3), grs80-series (Moritz 1980, as "  \
  "KF-GINS),\n"                                                                                       \
  "                    somigliana-free-air (Somigliana x (1 - 2h/a), as pyins)\n"

/// "a,b,,c" → {"a", "b", "c"}: the comma lists of --kernels and the like (empty items dropped).
std::vector<std::string> split_list(const std::string& s);

class Args;
/// Reads --gravity and sets the process's normal-gravity model (earth/gravity_model.hpp; wgs84 when absent);
/// an unknown name is an InputError listing the known ones. Returns the model's name.
std::string apply_gravity_option(Args& args);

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
