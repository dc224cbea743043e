// Lane-generic primitives: the few operations that plain `double` and `xsimd::batch<double>` spell
// differently (trig.hpp builds sin_cos and the small-angle series on them). Every kernel is written against
// these, so one source serves the scalar path (T = double) and the SIMD path (T = xsimd::batch<double>).
//
// Rule: no lane's value in kernels/ depends on a branch. Where a formula has a removable singularity
// (sin x / x at x = 0), both branches are computed and `select` picks per lane, with the argument of the
// unused branch made harmless so that no lane ever produces NaN or traps. A branch on all_lanes is allowed
// only where both sides give every lane the same bits (a fast path, as in sin_cos).
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include <xsimd/xsimd.hpp>

/// Inline everything a hot loop calls (GCC's inliner otherwise leaves the kernels' helpers as calls that
/// pass every lane value through the stack). Dropped under AddressSanitizer, where a
/// fully inlined, instrumented body per kernel costs minutes of compile time and tests nothing more.
#if defined(__SANITIZE_ADDRESS__)
#define STRAPBENCH_FLATTEN
#else
#define STRAPBENCH_FLATTEN [[gnu::flatten]]
#endif

/// `#pragma GCC unroll n` for the short fixed-trip loops of the polynomial schemes; dropped under
/// AddressSanitizer too, whose instrumentation keeps GCC from unrolling them (it then warns "ignoring loop
/// annotation" for every instantiation).
#if defined(__SANITIZE_ADDRESS__)
#define STRAPBENCH_UNROLL(n)
#else
#define STRAPBENCH_PRAGMA(x) _Pragma(#x)
#define STRAPBENCH_UNROLL(n) STRAPBENCH_PRAGMA(GCC unroll n)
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

// --- mul_add: a·b + c rounded once, in every lane type. Not xsimd::fma: xsimd 8's AVX-512 batches inherit
// its generic x·y + z, which is fused only if the compiler contracts it (GCC's default in GNU mode, not
// under -std=c++20 or -ffp-contract=off). Code whose accuracy rests on the single rounding (sin_cos's
// argument reduction) or whose lanes must equal the scalar result bit for bit calls this. ---
inline double mul_add(double a, double b, double c) {
  return std::fma(a, b, c);
}
template <class A>
inline xsimd::batch<double, A> mul_add(const xsimd::batch<double, A>& a, const xsimd::batch<double, A>& b,
                                       const xsimd::batch<double, A>& c) {
#if XSIMD_WITH_AVX512F
  if constexpr (std::is_base_of_v<xsimd::avx512f, A>)
    return _mm512_fmadd_pd(a, b, c);
  else
#endif
    // Fused on FMA3 architectures (xsimd's own kernel). Without hardware FMA this is x·y + z, and lanes
    // may then differ in the last bit from the scalar std::fma (done in software).
    return xsimd::fma(a, b, c);
}

// --- bit_set: is bit `bit` of a double's representation set (its last mantissa bits hold an integer n
// once 1.5·2^52 is added to n: sin_cos reads its quadrant so, without a floor or an integer conversion). ---
inline bool bit_set(double x, int bit) {
  return ((std::bit_cast<std::uint64_t>(x) >> bit) & 1u) != 0;
}
template <class A>
inline xsimd::batch_bool<double, A> bit_set(const xsimd::batch<double, A>& x, int bit) {
  using I = xsimd::batch<std::int64_t, A>;
  const I b = xsimd::bitwise_cast<I>(x) & I(std::int64_t(1) << bit);
  return xsimd::bool_cast(b != I(std::int64_t(0)));
}

// --- all_lanes: is a mask true in every lane (for a uniform fast path that gives the same bits). ---
inline bool all_lanes(bool m) {
  return m;
}
template <class A>
inline bool all_lanes(const xsimd::batch_bool<double, A>& m) {
  return xsimd::all(m);
}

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

}  // namespace strapbench
