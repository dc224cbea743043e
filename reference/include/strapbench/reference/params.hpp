// Motion parameters with units: "alpha=1deg,omega=2Hz" on the command line, SI inside.
#pragma once

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace strapbench::reference {

/// What a parameter measures; fixes the units it accepts. A bare number is SI (rad, rad/s, m, m/s, m/s², s).
enum class Quantity {
  kNumber,        ///< dimensionless
  kAngle,         ///< rad, deg, mrad
  kAngularRate,   ///< rad/s, deg/s, Hz (= 2π rad/s), rpm — frequencies are stored as rad/s
  kLength,        ///< m, km, cm, mm
  kSpeed,         ///< m/s, km/h, kn
  kAcceleration,  ///< m/s2 (m/s^2), g (9.80665 m/s²)
  kTime,          ///< s, ms, min, h
};

struct ParamSpec {
  std::string name;
  Quantity quantity;
  double default_si;
  std::string unit;  ///< unit shown by `reference list` (also accepted on input)
  std::string doc;
  double min_si, max_si;  ///< accepted range, inclusive
};

class ParamValues {
 public:
  /// Throws std::logic_error for a name that was never declared (a programming error, not a user's).
  double get(std::string_view name) const;
  void set(const std::string& name, double si) { values_[name] = si; }
  const std::map<std::string, double, std::less<>>& all() const { return values_; }

 private:
  std::map<std::string, double, std::less<>> values_;
};

/// Parses "value[unit]" for a quantity; throws io::InputError naming `what` on a bad number or unit.
double parse_quantity(std::string_view text, Quantity q, const std::string& what);

/// "1 deg", "2 Hz": `si` in the spec's display unit.
std::string format_param(const ParamSpec& spec, double si);

/// Defaults overridden by "name=value,name=value" (empty: defaults). Unknown names, bad values and values
/// out of range throw io::InputError.
ParamValues resolve_params(const std::vector<ParamSpec>& specs, std::string_view list,
                           const std::string& motion);

}  // namespace strapbench::reference
