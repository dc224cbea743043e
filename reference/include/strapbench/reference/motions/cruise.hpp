// cruise: straight and level flight at constant height and ground speed along a fixed course (rhumb line).
#pragma once

#include "strapbench/reference/motions/common.hpp"

namespace strapbench::reference::motion {

/// φ(t) = φ0 + k t with k = v_N0/(R_M0 + h); λ(t) = λ0 + v_E0/(R_N0 + h) ∫ sec φ dt
///      = λ0 + v_E0/((R_N0 + h) k) [atanh sin φ − atanh sin φ0]   (the Mercator integral; t sec φ0 if k = 0),
/// the difference formed as atanh(2 cos φ̄ sin(kt/2) / (1 − sin φ sin φ0)), free of cancellation for small k
/// t. The body is level with yaw = course. Due east or west the velocity is exactly constant; otherwise v_N
/// and v_E drift with the radii R_M(φ), R_N(φ) against their start values, by ≈ 1e-3 and 3e-4 relative per
/// 0.1 rad of latitude (the meridian arc has no closed-form inverse).
struct Cruise {
  static constexpr const char* kName = "cruise";
  static constexpr const char* kPhysics =
      "straight and level at constant height and ground speed on a rhumb "
      "line: the body turns only with the Earth and the transport rate";
  static constexpr double kDefaultDuration = 3600.0;
  static std::vector<ParamSpec> params() {
    return {lat_spec(45.0),
            lon_spec(0.0),
            height_spec(10000.0),
            {"speed", Quantity::kSpeed, 250.0, "m/s", "ground speed", 0.0, 3000.0},
            angle_spec("course", 45.0, "course over ground, also the heading", -360, 360)};
  }
  explicit Cruise(const ParamValues& p)
      : lat0(p.get("lat")), lon0(p.get("lon")), h0(p.get("h")), course(p.get("course")) {
    const Real speed = p.get("speed");
    const auto [s, c] = sin_cos(Real(lat0));
    const auto r = wgs84::radii_from_sin(s);
    auto [sc, cc] = sin_cos(Real(course));
    due_east_west = std::abs(static_cast<double>(cc)) < 1e-12;  // cos(90°) rounds to 6e-17, not 0
    if (due_east_west)
      cc = 0;
    k_lat = speed * cc / (r.R_M + h0);
    k_lon = speed * sc / (r.R_N + h0);
    if (due_east_west)
      k_lon /= c;
  }

  template <class S>
  Pose<S> pose(const S& t) const {
    const S dlat = k_lat * t;
    const S lat = lat0 + dlat;
    S lon;
    if (due_east_west) {
      lon = lon0 + k_lon * t;
    } else {
      const Real s0 = sin(Real(lat0));
      const S x = S(2) * cos(S(lat0) + S(0.5) * dlat) * sin(S(0.5) * dlat) / (S(1) - sin(lat) * s0);
      lon = lon0 + (k_lon / k_lat) * atanh(x);
    }
    return {lat, lon, S(h0), quat_rpy(S(0), S(0), S(course))};
  }
  Spectrum spectrum() const { return {}; }

  double lat0, lon0, h0, course;
  Real k_lat, k_lon;
  bool due_east_west;
};

}  // namespace strapbench::reference::motion
