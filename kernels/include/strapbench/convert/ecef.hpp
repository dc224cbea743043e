// Geodetic (lat, lon, h on WGS84) ↔ Earth-centred Earth-fixed coordinates.
#pragma once

#include <cmath>
#include <numbers>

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

namespace strapbench {

/// r_e(φ1, λ1, h1) − r_e(φ2, λ2, h2) without the cancellation of subtracting two 6.4e6 m vectors: every
/// difference of a function of φ or λ is written through half-sums and half-differences (s1 − s2 =
/// 2 cos φ̄ sin δ, c1 − c2 = −2 sin φ̄ sin δ; the radius R_N = a/w through w2 − w1 = e²(s1² − s2²)/(w1 + w2)),
/// so the result is exact to a few ulp of |Δr| itself (a metre-scale error is resolved to ~1e-16 m, not to
/// ulp(6.4e6 m) ≈ 1e-9 m). Exact at the poles: nothing divides by cos φ, and λ enters only through products
/// with cos φ. λ1 − λ2 is taken modulo 2π, exactly across the date line (π in two parts).
inline Vec3<double> ecef_difference(double lat1, double lon1, double h1, double lat2, double lon2,
                                    double h2) {
  const double dlat = 0.5 * (lat1 - lat2), lat_m = 0.5 * (lat1 + lat2);
  // Across ±π, lon1 − lon2 ≈ ±2π would round at ulp(2π) ≈ 9e-16 rad (6 nm on the ground) before the
  // wrap; subtracting π from each side first is exact there (Sterbenz), and π's low part is added after.
  constexpr double kPiHi = std::numbers::pi, kPiLo = 1.2246467991473532e-16;  // π − kPiHi
  const double raw = lon1 - lon2;
  const double wrapped = raw > kPiHi    ? ((lon1 - kPiHi) - kPiLo) - ((lon2 + kPiHi) + kPiLo)
                         : raw < -kPiHi ? ((lon1 + kPiHi) + kPiLo) - ((lon2 - kPiHi) - kPiLo)
                                        : raw;
  const double dlon = 0.5 * std::remainder(wrapped, 2.0 * kPiHi), lon_m = lon2 + dlon;
  const auto [s1, c1] = sin_cos(lat1);
  const auto [s2, c2] = sin_cos(lat2);
  const auto [so1, co1] = sin_cos(lon1);
  const auto [sm, cm] = sin_cos(lat_m);
  const auto [som, com] = sin_cos(lon_m);
  const double sd = sin_cos(dlat).first, sdl = sin_cos(dlon).first;
  const double ds = 2.0 * cm * sd, dc = -2.0 * sm * sd;        // s1 − s2, c1 − c2
  const double dcl = -2.0 * som * sdl, dsl = 2.0 * com * sdl;  // cos λ1 − cos λ2, sin λ1 − sin λ2
  const double w1 = std::sqrt(wgs84::w2_from_sin(s1)), w2 = std::sqrt(wgs84::w2_from_sin(s2));
  const double RN2 = wgs84::kA / w2;
  const double dRN = wgs84::kA * (wgs84::kE2 * ds * (s1 + s2) / (w1 + w2)) / (w1 * w2);  // R_N1 − R_N2
  const double dh = h1 - h2;
  const double rho2 = (RN2 + h2) * c2;                    // distance from the axis
  const double drho = (dRN + dh) * c1 + (RN2 + h2) * dc;  // ρ1 − ρ2
  return {drho * co1 + rho2 * dcl, drho * so1 + rho2 * dsl,
          ((1.0 - wgs84::kE2) * dRN + dh) * s1 + (RN2 * (1.0 - wgs84::kE2) + h2) * ds};
}

}  // namespace strapbench
