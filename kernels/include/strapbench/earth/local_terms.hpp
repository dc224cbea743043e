// The Earth quantities a strapdown step needs at one point (lat, h, v_n): radii, ω_ie^n, ω_en^n, γ, and the
// reciprocals 1/(R_M + h) and 1/((R_N + h) cos φ) that ω_en^n and the position updates divide by.
// Gathered once per point so that each kernel pays for exactly one sincos of latitude and one division per
// point it uses.
#pragma once

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/lane/trig.hpp"

namespace strapbench {

template <class T>
struct LocalEarth {
  T sin_lat, cos_lat;
  wgs84::Radii<T> radii;
  T inv_b;         ///< 1 / (R_M + h) [1/m]
  T inv_ac;        ///< 1 / ((R_N + h) cos φ) [1/m]; infinite on the poles
  Vec3<T> w_ie_n;  ///< Earth rate in n [rad/s]
  Vec3<T> w_en_n;  ///< transport rate [rad/s]
  T gravity;       ///< γ, down-positive [m/s²]

  Vec3<T> w_in_n() const { return w_ie_n + w_en_n; }
};

/// The radii from the series for 1/w (wgs84::inv_w_from_sin: no square root or division), then one
/// division for the three quotients of ω_en^n = (v_E/(R_N+h), −v_N/(R_M+h), −v_E tan φ/(R_N+h)) (NOTES.md,
/// "Earth rates") and the position updates' reciprocals: with a = R_N + h, b = R_M + h and
/// d = 1 / (a b cos φ), 1/b = d a cos φ, 1/(a cos φ) = d b, 1/a = d b cos φ and tan φ / a = d b sin φ, each
/// within a few ulp of the quotient it replaces. Singular at the poles through 1/cos φ, as the notes'
/// ω_en^n is.
template <class T>
inline LocalEarth<T> local_earth(const T& lat, const T& h, const Vec3<T>& v_n) {
  const auto [s, c] = sin_cos(lat);
  const wgs84::Radii<T> r = wgs84::radii_from_inv_w(wgs84::inv_w_from_sin(s));
  const T a = r.R_N + h, b = r.R_M + h;
  const T d = T(1.0) / (a * b * c);
  const T inv_b = d * a * c, inv_ac = d * b;
  return {s,
          c,
          r,
          inv_b,
          inv_ac,
          wgs84::w_ie_n(s, c),
          wgs84::w_en_n_from_reciprocals(v_n, s, c, inv_b, inv_ac),
          wgs84::gravity_from_sin(s, h)};
}

}  // namespace strapbench
