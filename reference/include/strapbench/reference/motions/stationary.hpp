// stationary: an IMU at rest on the rotating Earth. Gyros read C_nb ω_ie^n, accelerometers −C_nb g_l^n.
#pragma once

#include "strapbench/reference/motions/common.hpp"

namespace strapbench::reference::motion {

struct Stationary {
  static constexpr const char* kName = "stationary";
  static constexpr const char* kPhysics =
      "at rest at any latitude and attitude: gyros read C_nb w_ie^n, "
      "accelerometers -C_nb g^n (constant)";
  static constexpr double kDefaultDuration = 600.0;
  static std::vector<ParamSpec> params() {
    return {lat_spec(45.0),
            lon_spec(0.0),
            height_spec(0.0),
            angle_spec("roll", 0.0, "roll", -180, 180),
            angle_spec("pitch", 0.0, "pitch", -89, 89),
            angle_spec("yaw", 0.0, "heading (yaw)", -360, 360)};
  }
  explicit Stationary(const ParamValues& p)
      : lat(p.get("lat")),
        lon(p.get("lon")),
        h(p.get("h")),
        roll(p.get("roll")),
        pitch(p.get("pitch")),
        yaw(p.get("yaw")) {}

  template <class S>
  Pose<S> pose(const S& /*t*/) const {
    return {S(lat), S(lon), S(h), quat_rpy(S(roll), S(pitch), S(yaw))};
  }
  Spectrum spectrum() const { return {}; }

  double lat, lon, h, roll, pitch, yaw;
};

}  // namespace strapbench::reference::motion
