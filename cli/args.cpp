#include "args.hpp"

#include <algorithm>
#include <sstream>

#include "strapbench/earth/gravity_model.hpp"
#include "strapbench/io/error.hpp"

namespace strapbench::cli {

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty())
      out.push_back(item);
  return out;
}

Args::Args(int argc, char** argv, int first, const std::vector<std::string>& flags) {
  for (int i = first; i < argc; ++i) {
    std::string a = argv[i];
    if (a.rfind("--", 0) != 0) {
      positional_.push_back(a);
      continue;
    }
    std::string name = a.substr(2), value;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name.resize(eq);
    } else if (std::find(flags.begin(), flags.end(), name) != flags.end()) {
      value = "1";
    } else {
      if (i + 1 >= argc)
        throw io::InputError("option --" + name + " needs a value");
      value = argv[++i];
    }
    if (values_.count(name))
      throw io::InputError("option --" + name + " given twice");
    values_[name] = value;
    used_[name] = false;
  }
}

std::optional<std::string> Args::get(const std::string& name) {
  const auto it = values_.find(name);
  if (it == values_.end())
    return std::nullopt;
  used_[name] = true;
  return it->second;
}

std::string Args::get_or(const std::string& name, const std::string& fallback) {
  return get(name).value_or(fallback);
}

std::string Args::require(const std::string& name) {
  auto v = get(name);
  if (!v)
    throw io::InputError("missing option --" + name);
  return *v;
}

bool Args::flag(const std::string& name) {
  return get(name).has_value();
}

std::string apply_gravity_option(Args& args) {
  const std::string name = args.get_or("gravity", "wgs84");
  const auto model = wgs84::find_gravity_model(name);
  if (!model) {
    std::string known;
    for (const auto& m : wgs84::kGravityModels)
      known += (known.empty() ? "" : ", ") + std::string(m.name);
    throw io::InputError("--gravity: unknown model '" + name + "' (known: " + known + ")");
  }
  wgs84::set_gravity_model(*model);
  return name;
}

io::GpsClock gps_clock_option(Args& args) {
  const auto text = args.get("gps-start");
  return text ? io::GpsClock(io::parse_gps_time(*text, "--gps-start")) : io::GpsClock();
}

io::FileFormat nav_output_format(Args& args, const std::optional<std::string>& path, const std::string& what,
                                 bool npy_ok) {
  const auto text = args.get("format");
  const io::FileFormat f = text   ? io::parse_file_format(*text, "--format")
                           : path ? io::format_of(*path)
                                  : io::FileFormat::text;
  if (f == io::FileFormat::npy && !npy_ok)
    throw io::InputError("--format npy: " + what + " is text (text or kf-gins)");
  if (path)
    io::check_format_path(f, *path, what);
  else if (f == io::FileFormat::npy)
    throw io::InputError("--format npy: binary, not for standard output (give --out FILE.npy)");
  return f;
}

void Args::finish() const {
  for (const auto& [name, used] : used_)
    if (!used)
      throw io::InputError("unknown option --" + name);
}

}  // namespace strapbench::cli
