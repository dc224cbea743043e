// The Earth quantities a strapdown step needs at one point (lat, h, v_n): radii, ω_ie^n, ω_en^n, γ.
// Gathered once per point so that each kernel pays for exactly one sincos of latitude per point it uses.
#pragma once

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/lane/trig.hpp"

namespace strapbench {

template <class T>
struct LocalEarth {
  T sin_lat, cos_lat;
  wgs84::Radii<T> radii;
  Vec3<T> w_ie_n;  ///< Earth rate in n [rad/s]
  Vec3<T> w_en_n;  ///< transport rate [rad/s]
  T gravity;       ///< γ, down-positive [m/s²]

  Vec3<T> w_in_n() const { return w_ie_n + w_en_n; }
};

template <class T>
inline LocalEarth<T> local_earth(const T& lat, const T& h, const Vec3<T>& v_n) {
  const auto [s, c] = sin_cos(lat);
  const auto r = wgs84::radii_from_sin(s);
  return {s, c, r, wgs84::w_ie_n(s, c), wgs84::w_en_n(v_n, s, c, h, r), wgs84::gravity_from_sin(s, h)};
}

}  // namespace strapbench
