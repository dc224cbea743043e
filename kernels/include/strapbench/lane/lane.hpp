// Lane-generic primitives: the few operations that plain `double` and `xsimd::batch<double>` spell
// differently, plus branch-free small-angle series. Every kernel is written against these, so one source
// serves the scalar path (T = double) and the SIMD path (T = xsimd::batch<double>).
//
// Rule: nothing in kernels/ branches on a lane value. Where a formula has a removable singularity
// (sin x / x at x = 0), both branches are computed and `select` picks per lane, with the argument of the
// unused branch made harmless so that no lane ever produces NaN or traps.
#pragma once

#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

#include <xsimd/xsimd.hpp>

/// Inline everything a hot loop calls (GCC's inliner otherwise leaves xsimd's sincos and the kernels'
/// helpers as calls that pass every lane value through the stack). Dropped under AddressSanitizer, where a
/// fully inlined, instrumented body per kernel costs minutes of compile time and tests nothing more.
#if defined(__SANITIZE_ADDRESS__)
#define STRAPBENCH_FLATTEN
#else
#define STRAPBENCH_FLATTEN [[gnu::flatten]]
#endif

namespace strapbench {

/// The SIMD lane type used by the batch paths: 8 doubles with AVX-512, 4 with AVX2.
using Batch = xsimd::batch<double>;

/// Number of vehicles one value of T carries.
template <class T>
struct LaneTraits {
  static constexpr std::size_t size = 1;
};
template <class A>
struct LaneTraits<xsimd::batch<double, A>> {
  static constexpr std::size_t size = xsimd::batch<double, A>::size;
};
template <class T>
inline constexpr std::size_t kLanes = LaneTraits<T>::size;

// --- select: per-lane choice. For double it is a plain conditional (compiles to a blend/cmov). ---
inline double select(bool cond, double a, double b) {
  return cond ? a : b;
}
using xsimd::select;

// --- sincos: one call for both, so that the batch path never falls back to scalar sin/cos. ---
inline std::pair<double, double> sincos(double x) {
  return {std::sin(x), std::cos(x)};
}
using xsimd::sincos;

// --- extraction of one lane (tests, I/O); the scalar overload makes generic code uniform. ---
inline double lane_get(double x, std::size_t /*lane*/) {
  return x;
}
template <class A>
inline double lane_get(const xsimd::batch<double, A>& x, std::size_t lane) {
  alignas(64) double buf[xsimd::batch<double, A>::size];
  x.store_aligned(buf);
  return buf[lane];
}

/// A lane mask is finite if the value is neither NaN nor Inf.
inline bool lane_isfinite(double x) {
  return std::isfinite(x);
}
template <class A>
inline auto lane_isfinite(const xsimd::batch<double, A>& x) {
  return xsimd::isfinite(x);
}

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
  const auto [s, c] = sincos(T(0.5) * x);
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
  const auto [sh, ch] = sincos(T(0.5) * x);
  const T sinc = T(2.0) * sh * ch / x;
  const T cosc = T(2.0) * sh * sh / x2_safe;
  const T series_a = T(1.0) + x2 * (T(-1.0 / 6.0) + x2 * (T(1.0 / 120.0) + x2 * T(-1.0 / 5040.0)));
  const T series_b = T(0.5) + x2 * (T(-1.0 / 24.0) + x2 * (T(1.0 / 720.0) + x2 * T(-1.0 / 40320.0)));
  return {select(small, series_a, sinc), select(small, series_b, cosc)};
}

}  // namespace strapbench
