#include "strapbench/reference/params.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "strapbench/io/error.hpp"
#include "strapbench/io/text_table.hpp"

namespace strapbench::reference {

namespace {

struct Unit {
  std::string_view name;
  double to_si;
};

constexpr double kDeg = std::numbers::pi / 180.0;

std::vector<Unit> units_of(Quantity q) {
  switch (q) {
    case Quantity::kNumber:
      return {{"", 1.0}};
    case Quantity::kAngle:
      return {{"", 1.0}, {"rad", 1.0}, {"deg", kDeg}, {"mrad", 1e-3}};
    case Quantity::kAngularRate:
      return {{"", 1.0},
              {"rad/s", 1.0},
              {"deg/s", kDeg},
              {"Hz", 2.0 * std::numbers::pi},
              {"rpm", 2.0 * std::numbers::pi / 60.0}};
    case Quantity::kLength:
      return {{"", 1.0}, {"m", 1.0}, {"km", 1e3}, {"cm", 1e-2}, {"mm", 1e-3}};
    case Quantity::kSpeed:
      return {{"", 1.0}, {"m/s", 1.0}, {"km/h", 1.0 / 3.6}, {"kn", 1852.0 / 3600.0}};
    case Quantity::kAcceleration:
      return {{"", 1.0}, {"m/s2", 1.0}, {"m/s^2", 1.0}, {"g", 9.80665}};
    case Quantity::kTime:
      return {{"", 1.0}, {"s", 1.0}, {"ms", 1e-3}, {"min", 60.0}, {"h", 3600.0}};
  }
  return {};
}

std::string unit_list(Quantity q) {
  std::string s;
  for (const auto& u : units_of(q))
    if (!u.name.empty())
      s += (s.empty() ? "" : ", ") + std::string(u.name);
  return s.empty() ? "none (a plain number)" : s;
}

double unit_factor(Quantity q, std::string_view name) {
  for (const auto& u : units_of(q))
    if (u.name == name)
      return u.to_si;
  throw std::logic_error("unit '" + std::string(name) + "' not of its quantity");
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
    s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
    s.remove_suffix(1);
  return s;
}

}  // namespace

double ParamValues::get(std::string_view name) const {
  const auto it = values_.find(name);
  if (it == values_.end())
    throw std::logic_error("motion parameter '" + std::string(name) + "' not declared");
  return it->second;
}

double parse_quantity(std::string_view text, Quantity q, const std::string& what) {
  text = trim(text);
  // The number is the longest prefix made of number characters; the rest is the unit.
  std::size_t n = 0;
  while (n < text.size() && (std::isdigit(static_cast<unsigned char>(text[n])) || text[n] == '.' ||
                             text[n] == '-' || text[n] == '+' ||
                             ((text[n] == 'e' || text[n] == 'E') && n > 0 && n + 1 < text.size() &&
                              (std::isdigit(static_cast<unsigned char>(text[n + 1])) || text[n + 1] == '-' ||
                               text[n + 1] == '+'))))
    ++n;
  const std::string_view number = text.substr(0, n);
  const std::string_view unit = trim(text.substr(n));
  if (number.empty())
    throw io::InputError(what + ": '" + std::string(text) + "' does not start with a number");
  const double v = io::parse_finite(number, what);
  for (const auto& u : units_of(q))
    if (u.name == unit)
      return v * u.to_si;
  throw io::InputError(what + ": unknown unit '" + std::string(unit) + "' (accepted: " + unit_list(q) + ")");
}

std::string format_param(const ParamSpec& spec, double si) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", si / unit_factor(spec.quantity, spec.unit));
  return spec.unit.empty() ? std::string(buf) : std::string(buf) + spec.unit;
}

ParamValues resolve_params(const std::vector<ParamSpec>& specs, std::string_view list,
                           const std::string& motion) {
  ParamValues out;
  for (const auto& s : specs)
    out.set(s.name, s.default_si);
  std::vector<std::string> seen;
  while (!trim(list).empty()) {
    const std::size_t comma = list.find(',');
    const std::string_view item = trim(list.substr(0, comma));
    list = comma == std::string_view::npos ? std::string_view{} : list.substr(comma + 1);
    const std::size_t eq = item.find('=');
    if (eq == std::string_view::npos)
      throw io::InputError("--param: '" + std::string(item) + "' is not name=value");
    const std::string name(trim(item.substr(0, eq)));
    const ParamSpec* spec = nullptr;
    for (const auto& s : specs)
      if (s.name == name)
        spec = &s;
    if (!spec) {
      std::string names;
      for (const auto& s : specs) {
        if (!names.empty())
          names += ", ";
        names += s.name;
      }
      std::string msg = "--param: motion '";
      msg += motion;
      msg += "' has no parameter '";
      msg += name;
      msg += "' (it has: ";
      msg += names;
      msg += ")";
      throw io::InputError(msg);
    }
    for (const auto& n : seen)
      if (n == name)
        throw io::InputError("--param: '" + name + "' given twice");
    seen.push_back(name);
    const double v = parse_quantity(item.substr(eq + 1), spec->quantity, "--param " + name);
    if (!(v >= spec->min_si && v <= spec->max_si))
      throw io::InputError("--param " + name + ": " + format_param(*spec, v) + " outside [" +
                           format_param(*spec, spec->min_si) + ", " + format_param(*spec, spec->max_si) +
                           "]");
    out.set(name, v);
  }
  return out;
}

}  // namespace strapbench::reference
