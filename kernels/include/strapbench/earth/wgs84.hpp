// The WGS84 Earth model shared by the kernels and the reference generator: constants, radii of curvature,
// normal gravity, Earth rate and transport rate in the NED navigation frame. Every function is a template
// over the lane type T and uses only +, −, ×, ÷, sqrt, sin, cos through ADL, so it also runs on
// automatic-differentiation scalars (the reference generator differentiates trajectories through it).
#pragma once

#include <cmath>

#include "strapbench/lane/vec3.hpp"

namespace strapbench::wgs84 {

inline constexpr double kA = 6378137.0;            ///< semi-major axis [m] (NIMA TR8350.2)
inline constexpr double kF = 1.0 / 298.257223563;  ///< flattening
inline constexpr double kE2 = kF * (2.0 - kF);     ///< first eccentricity squared
inline constexpr double kB = kA * (1.0 - kF);      ///< semi-minor axis [m]
inline constexpr double kOmegaE = 7.292115e-5;     ///< Earth rotation rate ω_e [rad/s]
inline constexpr double kGM = 3.986004418e14;      ///< gravitational constant [m³/s²]

// Normal gravity series (Torge, Geodesy, 1989; coefficients as used by KF-GINS and many open GNSS/INS codes):
//   γ(φ, h) = γ_a (1 + c1 sin²φ + c2 sin⁴φ) + h (c3 sin²φ + c4) + c5 h²
// γ_a is GRS80's equatorial gravity; WGS84's closed Somigliana form differs from it by ≈ 1.4e-6 m/s², far
// below what any kernel comparison here can see, since kernels and references share this one model. The h
// terms are the free-air gradient with its latitude and second-order corrections; valid for |h| ≲ 20 km.
inline constexpr double kGammaA = 9.7803267715;
inline constexpr double kG1 = 0.0052790414;
inline constexpr double kG2 = 0.0000232718;
inline constexpr double kG3 = 0.0000000043977311;
inline constexpr double kG4 = -0.0000030876910891;
inline constexpr double kG5 = 0.0000000000007211;

/// Meridian radius R_M and prime-vertical radius R_N [m] from sin φ.
template <class T>
struct Radii {
  T R_M, R_N;
};
/// w² = 1 − e² sin²φ, the denominator of both radii: R_N = a / w, R_M = a (1 − e²) / w³.
template <class T>
inline T w2_from_sin(const T& sin_lat) {
  return T(1.0) - T(kE2) * sin_lat * sin_lat;
}
template <class T>
inline Radii<T> radii_from_sin(const T& sin_lat) {
  using std::sqrt;
  // One division: R_N = a / w and R_M = R_N (1 − e²) / w² share 1 / w (a SIMD divide costs ~8 FMAs).
  const T w2 = w2_from_sin(sin_lat);
  const T inv_w = T(1.0) / sqrt(w2);
  const T R_N = T(kA) * inv_w;
  return {R_N * T(1.0 - kE2) * (inv_w * inv_w), R_N};
}
template <class T>
inline Radii<T> radii(const T& lat) {
  using std::sin;
  return radii_from_sin(T(sin(lat)));
}

/// Normal (plumb-bob) gravity magnitude γ [m/s²] from sin φ and h [m]; the n-frame vector is (0, 0, γ).
/// The deflection of the normal gravity vector off the ellipsoid normal (≲ 1e-9 g per metre of height) is
/// neglected, as in the notes.
template <class T>
inline T gravity_from_sin(const T& sin_lat, const T& h) {
  const T s2 = sin_lat * sin_lat;
  return T(kGammaA) * (T(1.0) + s2 * (T(kG1) + s2 * T(kG2))) + h * (T(kG3) * s2 + T(kG4)) + T(kG5) * h * h;
}
template <class T>
inline T gravity(const T& lat, const T& h) {
  using std::sin;
  return gravity_from_sin(T(sin(lat)), h);
}

/// ω_ie^n = (ω_e cos φ, 0, −ω_e sin φ)  (NOTES.md, "Earth rates").
template <class T>
inline Vec3<T> w_ie_n(const T& sin_lat, const T& cos_lat) {
  return {T(kOmegaE) * cos_lat, T(0.0), T(-kOmegaE) * sin_lat};
}

/// ω_en^n = (v_E/(R_N+h), −v_N/(R_M+h), −v_E tan φ/(R_N+h))  (NOTES.md, "Earth rates").
/// The three quotients share one division (a SIMD divide costs several FMAs): with a = R_N + h,
/// b = R_M + h and d = 1 / (a b cos φ), 1/a = d b cos φ, 1/b = d a cos φ and tan φ / a = d b sin φ.
/// Singular at the poles through tan φ, as the notes' formula is.
template <class T>
inline Vec3<T> w_en_n(const Vec3<T>& v_n, const T& sin_lat, const T& cos_lat, const T& h, const Radii<T>& r) {
  const T a = r.R_N + h, b = r.R_M + h;
  const T d = T(1.0) / (a * b * cos_lat);
  const T db = d * b;
  return {v_n.y * (db * cos_lat), -v_n.x * (d * a * cos_lat), -v_n.y * (db * sin_lat)};
}

}  // namespace strapbench::wgs84
