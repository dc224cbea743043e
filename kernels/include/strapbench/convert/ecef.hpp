// Geodetic (lat, lon, h on WGS84) ↔ Earth-centred Earth-fixed coordinates.
#pragma once

#include <cmath>

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/lane/atan2.hpp"
#include "strapbench/lane/trig.hpp"

namespace strapbench {

template <class T>
inline Vec3<T> ecef_from_geodetic(const T& lat, const T& lon, const T& h) {
  const auto [sl, cl] = sin_cos(lat);
  const auto [so, co] = sin_cos(lon);
  const T R_N = wgs84::radii_from_sin(sl).R_N;
  return {(R_N + h) * cl * co, (R_N + h) * cl * so, (R_N * T(1.0 - wgs84::kE2) + h) * sl};
}

/// Fixed-point iteration φ ← atan2(z + e² R_N(φ) sin φ, p): the error shrinks by ≈ e² ≈ 0.0067 per pass, so
/// eight passes reach rounding for any point above ~100 km below the surface. h from the form
/// p cos φ + z sin φ − a √(1 − e² sin²φ), which stays exact at the poles (no 1 / cos φ).
/// Fixed pass count: branch-free in every lane.
template <class T>
inline void geodetic_from_ecef(const Vec3<T>& r_e, T& lat, T& lon, T& h) {
  using std::sqrt;
  const T p = sqrt(r_e.x * r_e.x + r_e.y * r_e.y);
  lon = lane_atan2(r_e.y, r_e.x);
  lat = lane_atan2(r_e.z, p * T(1.0 - wgs84::kE2));
  for (int i = 0; i < 8; ++i) {
    const T s = sin_cos(lat).first;
    const T R_N = wgs84::radii_from_sin(s).R_N;
    lat = lane_atan2(r_e.z + T(wgs84::kE2) * R_N * s, p);
  }
  const auto [s, c] = sin_cos(lat);
  h = p * c + r_e.z * s - T(wgs84::kA) * sqrt(wgs84::w2_from_sin(s));
}

}  // namespace strapbench
