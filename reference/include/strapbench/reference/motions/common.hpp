// Shared by the motions: the parameter specs they all carry, and unit constants.
#pragma once

#include <cmath>
#include <numbers>

#include "strapbench/convert/attitude.hpp"
#include "strapbench/reference/params.hpp"
#include "strapbench/reference/pose.hpp"
#include "strapbench/reference/smooth.hpp"

namespace strapbench::reference::motion {

inline constexpr double kDeg = std::numbers::pi / 180.0;
inline constexpr double kHz = 2.0 * std::numbers::pi;  ///< rad/s per Hz
inline constexpr double kG0 = 9.80665;                 ///< standard gravity [m/s²], for parameters in g
inline constexpr double kInf = 1e300;

inline ParamSpec lat_spec(double deg) {
  return {"lat", Quantity::kAngle, deg * kDeg, "deg", "latitude", -89.0 * kDeg, 89.0 * kDeg};
}
inline ParamSpec lon_spec(double deg) {
  return {"lon", Quantity::kAngle, deg * kDeg, "deg", "longitude", -180.0 * kDeg, 180.0 * kDeg};
}
/// The normal-gravity series is valid for |h| ≲ 20 km (earth/wgs84.hpp).
inline ParamSpec height_spec(double m) {
  return {"h", Quantity::kLength, m, "m", "ellipsoidal height", -1000.0, 20000.0};
}
inline ParamSpec angle_spec(const char* name, double deg, const char* doc, double lo_deg, double hi_deg) {
  return {name, Quantity::kAngle, deg * kDeg, "deg", doc, lo_deg * kDeg, hi_deg * kDeg};
}

/// Attitude from roll, pitch, yaw (ZYX) as jets.
template <class S>
inline Quat<S> quat_rpy(const S& roll, const S& pitch, const S& yaw) {
  return quat_from_euler(Euler<S>{roll, pitch, yaw});
}

}  // namespace strapbench::reference::motion
