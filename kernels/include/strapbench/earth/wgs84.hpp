// The WGS84 Earth model shared by the kernels and the reference generator: constants, radii of curvature,
// normal gravity, Earth rate and transport rate in the NED navigation frame. Every function is a template
// over the lane type T and uses only +, −, ×, ÷, sqrt, sin, cos through ADL, so it also runs on
// automatic-differentiation scalars (the reference generator differentiates trajectories through it).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "strapbench/earth/gravity_model.hpp"
#include "strapbench/lane/vec3.hpp"

namespace strapbench::wgs84 {

inline constexpr double kA = 6378137.0;            ///< semi-major axis [m] (NIMA TR8350.2)
inline constexpr double kF = 1.0 / 298.257223563;  ///< flattening
inline constexpr double kE2 = kF * (2.0 - kF);     ///< first eccentricity squared
inline constexpr double kB = kA * (1.0 - kF);      ///< semi-minor axis [m]
inline constexpr double kOmegaE = 7.292115e-5;     ///< Earth rotation rate ω_e [rad/s]
inline constexpr double kGM = 3.986004418e14;      ///< gravitational constant [m³/s²]

// WGS84 normal gravity (NIMA TR8350.2, 3rd ed., 2000, §4; NGA.STND.0036):
//   on the ellipsoid, Somigliana's closed form (TR8350.2 eq. 4-1)
//     γ_0(φ) = γ_e (1 + k sin²φ) / √(1 − e² sin²φ),
//   above it, the standard's second-order expansion in h (eq. 4-3)
//     γ(φ, h) = γ_0 [1 − (2/a)(1 + f + m − 2f sin²φ) h + (3/a²) h²],   m = ω² a² b / GM.
// γ_0 is evaluated as its Taylor series in s = sin²φ, γ_e Σ_{n≤6} c_n sⁿ, with c_n = α_n + k α_{n−1} and
// α_n = C(2n, n) (e²/4)ⁿ (the binomial series of (1 − e² s)^{−1/2}): the first dropped term, c_7 γ ≈ 1.6e-15
// m/s², is below rounding, and the series needs no square root or division. γ_e and k are TR8350.2's
// Table 3.4 values (γ_p = γ_e (1 + k)/√(1 − e²) = 9.8321849378 m/s² to its printed digits). The expansion
// in h is the standard's own model; its first dropped (third-order) term is ≈ 4 γ h³/a³, 1.2e-6 m/s² at
// 20 km. (Before issue 21 this was a GRS80 series, 1.4e-6 m/s² off WGS84 at the equator.)
inline constexpr double kGammaE = 9.7803253359;           ///< normal gravity at the equator [m/s²]
inline constexpr double kSomiglianaK = 0.00193185265241;  ///< k = b γ_p / (a γ_e) − 1
inline constexpr double kM = kOmegaE * kOmegaE * kA * kA * kB / kGM;  ///< m = ω² a² b / GM

namespace detail {
/// c_n of the series above.
constexpr double somigliana_coefficient(int n) {
  double alpha_prev = 1.0, alpha = 1.0;  // α_{n−1}, α_n
  for (int i = 1; i <= n; ++i) {
    alpha_prev = alpha;
    alpha = alpha * (2.0 * i - 1.0) / (2.0 * i) * kE2;
  }
  return n == 0 ? 1.0 : alpha + kSomiglianaK * alpha_prev;
}
}  // namespace detail
inline constexpr double kGamma1 = detail::somigliana_coefficient(1);  ///< ≈ 5.27904264e-3
inline constexpr double kGamma2 = detail::somigliana_coefficient(2);  ///< ≈ 2.32717991e-5
inline constexpr double kGamma3 = detail::somigliana_coefficient(3);  ///< ≈ 1.26217912e-7
inline constexpr double kGamma4 = detail::somigliana_coefficient(4);  ///< ≈ 7.30276067e-10
inline constexpr double kGamma5 = detail::somigliana_coefficient(5);  ///< ≈ 4.36955958e-12
inline constexpr double kGamma6 = detail::somigliana_coefficient(6);  ///< ≈ 2.66955003e-14
inline constexpr double kGammaH1 = -2.0 * (1.0 + kF + kM) / kA;       ///< [1/m]
inline constexpr double kGammaH2 = 4.0 * kF / kA;                     ///< [1/m], times sin²φ
inline constexpr double kGammaH3 = 3.0 / (kA * kA);                   ///< [1/m²]

/// Meridian radius R_M and prime-vertical radius R_N [m] from sin φ.
template <class T>
struct Radii {
  T R_M, R_N;
};
/// w² = 1 − e² sin²φ, the denominator of both radii: R_N = a / w, R_M = a (1 − e²) / w³.
template <class T>
inline T w2_from_sin(const T& sin_lat) {
  return mul_add(T(-kE2) * sin_lat, sin_lat, T(1.0));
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

/// 1/w = (1 − e² sin²φ)^{−1/2} as its binomial series in s = sin²φ, Σ_{n≤7} α_n (e² s)ⁿ with
/// α_n = C(2n, n)/4ⁿ: the first dropped term, α_8 e¹⁶ ≈ 7.9e-19, lies below double rounding, so the series
/// gives 1/w to rounding with seven fused multiply-adds and no square root or division (the kernels' form;
/// radii_from_sin above keeps the closed form for the reference generator's long double and jets).
inline constexpr std::array<double, 8> kInvWSeries = [] {
  std::array<double, 8> c{};
  double alpha = 1.0;  // α_n (e²)ⁿ
  for (int n = 0; n < 8; ++n) {
    c[std::size_t(n)] = alpha;
    alpha = alpha * (2.0 * n + 1.0) / (2.0 * n + 2.0) * kE2;
  }
  return c;
}();
template <class T>
inline T inv_w_from_sin(const T& sin_lat) {
  const T s2 = sin_lat * sin_lat;
  T p = T(kInvWSeries[7]);
  STRAPBENCH_UNROLL(7)
  for (int n = 6; n >= 0; --n)
    p = mul_add(p, s2, T(kInvWSeries[std::size_t(n)]));
  return p;
}
/// The radii from 1/w (R_N = a/w, R_M = R_N (1 − e²)/w²), the same expressions radii_from_sin uses.
template <class T>
inline Radii<T> radii_from_inv_w(const T& inv_w) {
  const T R_N = T(kA) * inv_w;
  return {R_N * T(1.0 - kE2) * (inv_w * inv_w), R_N};
}

template <class T>
inline Radii<T> radii(const T& lat) {
  using std::sin;
  return radii_from_sin(T(sin(lat)));
}

/// WGS84 normal (plumb-bob) gravity magnitude γ [m/s²] from sin φ and h [m] (TR8350.2 eq. 4-1 × eq. 4-3,
/// above); the n-frame vector is (0, 0, γ). The deflection of the normal gravity vector off the ellipsoid
/// normal (≲ 1e-9 g per metre of height) is neglected, as in the notes.
template <class T>
inline T gravity_wgs84_from_sin(const T& sin_lat, const T& h) {
  const T s2 = sin_lat * sin_lat;
  // Horner's rule, fused (the build does not contract).
  const T series = mul_add(
      s2,
      mul_add(s2, mul_add(s2, mul_add(s2, mul_add(s2, T(kGamma6), T(kGamma5)), T(kGamma4)), T(kGamma3)),
              T(kGamma2)),
      T(kGamma1));
  const T gamma_0 = mul_add(T(kGammaE), s2 * series, T(kGammaE));
  return mul_add(gamma_0, h * mul_add(T(kGammaH3), h, mul_add(T(kGammaH2), s2, T(kGammaH1))), gamma_0);
}

/// The GRS80 series cut after sin⁴φ (GravityModel::grs80_series): the cut leaves out Moritz's 1.262e-7
/// sin⁶φ term, 1.2e-6 m/s² at the poles, and GRS80's γ_e is 1.4e-6 m/s² above WGS84's.
template <class T>
inline T gravity_grs80_series_from_sin(const T& sin_lat, const T& h) {
  const T s2 = sin_lat * sin_lat;
  const T gamma_0 =
      mul_add(T(9.7803267715), s2 * mul_add(T(0.0000232718), s2, T(0.0052790414)), T(9.7803267715));
  return mul_add(h, mul_add(T(7.211e-13), h, mul_add(T(4.3977311e-9), s2, T(-3.0876910891e-6))), gamma_0);
}

/// KF-GINS's normal gravity (GravityModel::kf_gins, gravity_model.hpp): Moritz's series to sin⁸φ, whose
/// relative error against Somigliana's closed form with GRS80's constants is ~1e-10, and KF-GINS's height
/// terms.
template <class T>
inline T gravity_kf_gins_from_sin(const T& sin_lat, const T& h) {
  const T s2 = sin_lat * sin_lat;
  const T series = mul_add(s2, mul_add(s2, mul_add(s2, T(0.0000000007), T(0.0000001262)), T(0.0000232718)),
                           T(0.0052790414));
  const T gamma_0 = mul_add(T(9.7803267715), s2 * series, T(9.7803267715));
  return mul_add(h, mul_add(T(0.72e-12), h, mul_add(T(4.3e-9), s2, T(-3.0877e-6))), gamma_0);
}

/// Somigliana × (1 − 2h/a) (GravityModel::somigliana_free_air): it leaves out the standard's (f + m − 2f
/// sin²φ) part of the gradient and the h² term: 9.9e-6 m/s² at 1 km and 45°, 1.4e-4 m/s² at 10 km on the
/// equator.
template <class T>
inline T gravity_somigliana_free_air_from_sin(const T& sin_lat, const T& h) {
  const T gamma_0 = gravity_wgs84_from_sin(sin_lat, T(0.0));
  return mul_add(gamma_0, h * T(-2.0 / kA), gamma_0);
}

/// Normal gravity γ [m/s²] of the run's model (gravity_model.hpp); WGS84's (above) by default. The other
/// models are inline but marked unlikely, so that the default's code stays on the hot path; an out-of-line
/// call there would make the compiler save every live SIMD register around it.
template <class T>
inline T gravity_from_sin(const T& sin_lat, const T& h) {
  const GravityModel model = gravity_model();
  if (model == GravityModel::wgs84) [[likely]]
    return gravity_wgs84_from_sin(sin_lat, h);
  if (model == GravityModel::kf_gins)
    return gravity_kf_gins_from_sin(sin_lat, h);
  return model == GravityModel::grs80_series ? gravity_grs80_series_from_sin(sin_lat, h)
                                             : gravity_somigliana_free_air_from_sin(sin_lat, h);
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
/// The same from those reciprocals: inv_b = 1/b = d a cos φ and inv_ac = 1/(a cos φ) = d b.
template <class T>
inline Vec3<T> w_en_n_from_reciprocals(const Vec3<T>& v_n, const T& sin_lat, const T& cos_lat, const T& inv_b,
                                       const T& inv_ac) {
  return {v_n.y * (inv_ac * cos_lat), -v_n.x * inv_b, -v_n.y * (inv_ac * sin_lat)};
}
template <class T>
inline Vec3<T> w_en_n(const Vec3<T>& v_n, const T& sin_lat, const T& cos_lat, const T& h, const Radii<T>& r) {
  const T a = r.R_N + h, b = r.R_M + h;
  const T d = T(1.0) / (a * b * cos_lat);
  return w_en_n_from_reciprocals(v_n, sin_lat, cos_lat, d * a * cos_lat, d * b);
}

}  // namespace strapbench::wgs84
