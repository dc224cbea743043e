// sin_cos: sine and cosine of one angle, one source for T = double and T = xsimd::batch<double>, each lane's
// value its own arithmetic. It replaces std::sin/std::cos and xsimd::sincos in every kernel because:
//   - xsimd's sincos picks its argument reduction for the whole pack (tests like "all lanes ≤ π/4"), so
//     one lane's value decides the code path, and the rounding, of its neighbours; here each lane's
//     arithmetic is its own, so a NaN neighbour cannot move a bit of an ordinary lane;
//   - the scalar and batch paths round identically, so a batch lane equals the scalar result bit for bit.
//
// Method (Cody & Waite, "Software Manual for the Elementary Functions", 1980, ch. 8): n = nearest integer
// to x·2/π, r = x − n·π/2 with π/2 in three parts applied by fused multiply-adds, then the minimax
// polynomials of fdlibm's __kernel_sin / __kernel_cos on [−π/4, π/4] (Sun Microsystems, 1993; their
// coefficients, |error| < 2^−58 relative; evaluated by Estrin's scheme), and the quadrant n mod 4 chosen by
// selects.
// Error ≤ 1 ulp on [−π/4, π/4] and ≤ 2 ulp for |x| ≤ 1e6 (kernels/tests/trig_test.cpp: 0.74 and 1.51 seen);
// beyond, the reduction loses bits, and for |x| ≳ 1e16 the result is meaningless (possibly NaN). NaN and
// ±Inf give NaN.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <utility>

#include "strapbench/lane/lane.hpp"

namespace strapbench {

namespace trig_detail {
inline constexpr double k2OverPi = 0.6366197723675814;
inline constexpr double kRoundToInteger = 6755399441055744.0;  // 1.5·2^52
// π/2 = kPio2Hi + kPio2Mid + kPio2Lo to about 2^−163 (each the double nearest to what remains).
inline constexpr double kPio2Hi = 1.5707963267948966;       // 0x1.921fb54442d18p+0
inline constexpr double kPio2Mid = 6.123233995736766e-17;   // 0x1.1a62633145c07p-54
inline constexpr double kPio2Lo = -1.4973849048591698e-33;  // -0x1.f1976b7ed8fbcp-110
// fdlibm k_sin.c: sin r ≈ r + r³ (S1 + z S2 + … + z⁵ S6), z = r².
inline constexpr double kS1 = -1.66666666666666324348e-01, kS2 = 8.33333333332248946124e-03,
                        kS3 = -1.98412698298579493134e-04, kS4 = 2.75573137070700676789e-06,
                        kS5 = -2.50507602534068634195e-08, kS6 = 1.58969099521155010221e-10;
// fdlibm k_cos.c: cos r ≈ 1 − z/2 + z² (C1 + z C2 + … + z⁵ C6).
inline constexpr double kC1 = 4.16666666666666019037e-02, kC2 = -1.38888888888741095749e-03,
                        kC3 = 2.48015872894767294178e-05, kC4 = -2.75573143513906633035e-07,
                        kC5 = 2.08757232129817482790e-09, kC6 = -1.13596475577881948265e-11;
}  // namespace trig_detail

/// Σ c_k u^k by Estrin's scheme: pairs c_{2i} + c_{2i+1} u, then pairs of pairs with u², u⁴, … Same work as
/// Horner's rule give or take a few products, but log₂ L fused steps deep instead of L, and a strapdown step
/// is latency-bound (Knuth, TAOCP vol. 2, §4.6.4), so the shallower tree shortens the step.
template <class T, std::size_t L>
inline T estrin(const std::array<double, L>& c, const T& u) {
  std::array<T, (L + 1) / 2> p;
  STRAPBENCH_UNROLL(16)
  for (std::size_t i = 0; i < p.size(); ++i)
    p[i] = 2 * i + 1 < L ? mul_add(T(c[2 * i + 1]), u, T(c[2 * i])) : T(c[2 * i]);
  T x = u * u;
  std::size_t n = p.size();
  STRAPBENCH_UNROLL(8)
  while (n > 1) {
    STRAPBENCH_UNROLL(16)
    for (std::size_t i = 0; i < n / 2; ++i)
      p[i] = mul_add(p[2 * i + 1], x, p[2 * i]);
    if (n % 2 == 1)
      p[n / 2] = p[n - 1];
    n = (n + 1) / 2;
    x = x * x;
  }
  return p[0];
}

/// sin r and cos r on [−π/4, π/4] (the fdlibm polynomials, by Estrin's scheme).
template <class T>
inline std::pair<T, T> sin_cos_kernel(const T& r) {
  using namespace trig_detail;
  const T z = r * r;
  const T ps = estrin(std::array<double, 6>{kS1, kS2, kS3, kS4, kS5, kS6}, z);
  const T s = mul_add(r * z, ps, r);
  // cos: 1 − z/2 rounds badly near r = π/4; w + ((1 − w) − z/2) recovers that rounding (as fdlibm does).
  const T pc = estrin(std::array<double, 6>{kC1, kC2, kC3, kC4, kC5, kC6}, z);
  const T hz = T(0.5) * z;
  const T w = T(1.0) - hz;
  return {s, w + mul_add(z * z, pc, (T(1.0) - w) - hz)};
}

/// {sin x, cos x} for any lane type with mul_add, bit_set, comparisons and select (double, Batch, bench's
/// counting type), always through the argument reduction: no branch at all.
template <class T>
inline std::pair<T, T> sin_cos_reduced(const T& x) {
  using namespace trig_detail;
  // t = x·2/π + 1.5·2^52 rounds x·2/π to the nearest integer n and leaves n (two's complement) in t's last
  // mantissa bits, so n mod 4 is two bit tests: no floor, no integer conversion (exact for |n| < 2^51).
  const T t = mul_add(x, T(k2OverPi), T(kRoundToInteger));
  const T n = t - T(kRoundToInteger);
  // Fused multiply-adds spelled out (mul_add), not left to contraction, so that every instantiation rounds
  // alike and the reduction keeps the bits of n·π/2 that a separate product would round away.
  const T r = mul_add(-n, T(kPio2Lo), mul_add(-n, T(kPio2Mid), mul_add(-n, T(kPio2Hi), x)));
  const auto [s, c] = sin_cos_kernel(r);
  // Quadrant q = n mod 4: sin x = (s, c, −s, −c)[q], cos x = (c, −s, −c, s)[q].
  const auto odd = bit_set(t, 0), sin_negative = bit_set(t, 1);
  const auto cos_negative = odd != sin_negative;  // q = 1 or 2
  const T sin_abs = select(odd, c, s), cos_abs = select(odd, s, c);
  return {select(sin_negative, -sin_abs, sin_abs), select(cos_negative, -cos_abs, cos_abs)};
}

/// The same bits, sooner when every lane is small. Where all lanes have |x| ≤ 0.78 (< π/4 by a margin that
/// keeps n = 0 through the rounding of x·2/π to an integer), the reduction returns r = x and q = 0 exactly
/// (t = 1.5·2^52 exactly, −0·π/2 + x = x), so skipping it changes nothing but the time: the branch depends on
/// the neighbours, no lane's value does (trig_test checks mixed packs against single values bit for bit).
/// Every update's ϕ/2 and ζ/2 take it.
template <class T>
inline std::pair<T, T> sin_cos_lanes(const T& x) {
  using std::abs;
  if (all_lanes(abs(x) <= T(0.78)))
    return sin_cos_kernel(x);
  return sin_cos_reduced(x);
}

/// {sin x, cos x}. See the file comment for the method, its error and its domain. Other scalar types bring
/// their own sin_cos, found by argument-dependent lookup (reference/'s jets do).
inline std::pair<double, double> sin_cos(double x) {
  return sin_cos_lanes(x);
}
template <class A>
inline std::pair<xsimd::batch<double, A>, xsimd::batch<double, A>> sin_cos(const xsimd::batch<double, A>& x) {
  return sin_cos_lanes(x);
}
/// Not converted to double in silence: a long double angle wants a long double sin_cos.
std::pair<long double, long double> sin_cos(long double x) = delete;

/// Below this squared angle [rad²] the series replace the closed forms. At x² = 1e-4 the first dropped
/// term of every series below is < 1e-19 relative, well under one ulp, and the closed forms are still
/// accurate there, so the switch is seamless to rounding.
inline constexpr double kSmallAngleSq = 1e-4;

/// sin(x/2)/x and cos(x/2) from x² — the coefficients of the quaternion of a rotation vector of norm x.
/// Exact (to rounding) at x = 0, never NaN. Taylor: 1/2 − x²/48 + x⁴/3840 − x⁶/645120.
template <class T>
inline std::pair<T, T> half_sinc_cos(const T& x2) {
  using std::sqrt;
  const auto small = x2 < T(kSmallAngleSq);
  const T x = sqrt(select(small, T(1.0), x2));
  const auto [s, c] = sin_cos(T(0.5) * x);
  const T series_s = T(0.5) + x2 * (T(-1.0 / 48.0) + x2 * (T(1.0 / 3840.0) + x2 * T(-1.0 / 645120.0)));
  const T series_c = T(1.0) + x2 * (T(-1.0 / 8.0) + x2 * (T(1.0 / 384.0) + x2 * T(-1.0 / 46080.0)));
  return {select(small, series_s, s / x), select(small, series_c, c)};
}

/// sin(x)/x and (1 − cos x)/x² from x² — the Rodrigues coefficients of exp([ϕ×]).
/// (1 − cos x) is formed as 2 sin²(x/2) to avoid cancellation. Exact at x = 0, never NaN.
template <class T>
inline std::pair<T, T> sinc_cosc(const T& x2) {
  using std::sqrt;
  const auto small = x2 < T(kSmallAngleSq);
  const T x2_safe = select(small, T(1.0), x2);
  const T x = sqrt(x2_safe);
  const auto [sh, ch] = sin_cos(T(0.5) * x);
  const T sinc = T(2.0) * sh * ch / x;
  const T cosc = T(2.0) * sh * sh / x2_safe;
  const T series_a = T(1.0) + x2 * (T(-1.0 / 6.0) + x2 * (T(1.0 / 120.0) + x2 * T(-1.0 / 5040.0)));
  const T series_b = T(0.5) + x2 * (T(-1.0 / 24.0) + x2 * (T(1.0 / 720.0) + x2 * T(-1.0 / 40320.0)));
  return {select(small, series_a, sinc), select(small, series_b, cosc)};
}

/// 1/(2k+1)! for k = 0..15 and 1/(2k)! for k = 0..16, each the double nearest to it (formed in long double):
/// the Taylor coefficients of sin y / y and cos y in −y².
template <int kFirst, std::size_t L>
inline constexpr std::array<double, L> kInverseFactorialsEveryOther = [] {
  std::array<double, L> f{};
  long double v = 1.0L;  // 1/k!
  for (int k = 0; k <= kFirst + 2 * (int(L) - 1); ++k) {
    if (k > 0)
      v /= static_cast<long double>(k);
    if (k >= kFirst && (k - kFirst) % 2 == 0)
      f[std::size_t((k - kFirst) / 2)] = static_cast<double>(v);
  }
  return f;
}();

/// sin(x/2)/x and cos(x/2) from x², by their Taylor series alone: sin y / y = Σ (−y²)^k / (2k+1)!,
/// cos y = Σ (−y²)^k / (2k)!, y = x/2, kSin and kCos terms (Estrin's scheme). No square root, division or
/// sin_cos, and smooth through x = 0. The first dropped terms are y^(2 kSin) / (2 kSin + 1)! and
/// y^(2 kCos) / (2 kCos)!; the two instances below are the ones the kernels use.
template <std::size_t kSin, std::size_t kCos, class T>
inline std::pair<T, T> half_sinc_cos_taylor(const T& x2) {
  const T u = T(-0.25) * x2;  // −y²
  return {T(0.5) * estrin(kInverseFactorialsEveryOther<1, kSin>, u),
          estrin(kInverseFactorialsEveryOther<0, kCos>, u)};
}

/// The series to k = 15 and 16: within a few ulps for |x| ≤ 2π, where the first dropped term is below
/// 3e-20; beyond, the truncation error grows (5e-12 at 4π). Meant for one update's body rotation vector ϕ,
/// which no IMU turns through a full circle; half_sinc_cos serves any angle.
template <class T>
inline std::pair<T, T> half_sinc_cos_series(const T& x2) {
  return half_sinc_cos_taylor<16, 17>(x2);
}

/// The series to k = 7 (eight terms each, three Estrin levels instead of five): exact to rounding for
/// |x| ≤ 1 rad, where the first dropped terms are below 5e-20 and 7.3e-19; 4.8e-14 at 2 rad. Meant for the
/// navigation frame's rotation over one update, ζ = ω_in^n Δt: Earth rate plus transport rate, which stays
/// below 0.01 rad even for a 1 s update at orbital speed at 80° latitude (it grows as tan φ only at the
/// poles, where the latitude kernels are singular anyway).
template <class T>
inline std::pair<T, T> half_sinc_cos_series_small(const T& x2) {
  return half_sinc_cos_taylor<8, 8>(x2);
}

}  // namespace strapbench
