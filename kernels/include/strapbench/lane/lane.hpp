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

/// Whether this translation unit is built with AddressSanitizer (GCC defines __SANITIZE_ADDRESS__; Clang 14
/// answers __has_feature only).
#if defined(__SANITIZE_ADDRESS__)
#define STRAPBENCH_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define STRAPBENCH_ASAN 1
#endif
#endif

/// Inline everything a hot loop calls (GCC's inliner otherwise leaves the kernels' helpers as calls that
/// pass every lane value through the stack). Dropped under AddressSanitizer, where a
/// fully inlined, instrumented body per kernel costs minutes of compile time and tests nothing more.
#if defined(STRAPBENCH_ASAN)
#define STRAPBENCH_FLATTEN
#else
#define STRAPBENCH_FLATTEN [[gnu::flatten]]
#endif

/// `#pragma GCC unroll n` for the short fixed-trip loops of the polynomial schemes; dropped under
/// AddressSanitizer too, whose instrumentation keeps GCC from unrolling them (it then warns "ignoring loop
/// annotation" for every instantiation).
#if defined(STRAPBENCH_ASAN)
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

/// a·b + c rounded once, in every lane type and on every architecture.
///
/// The floating-point rule (kernels/README.md): strapbench builds with -ffp-contract=off, so a fused
/// operation happens only where a kernel asks for it here, and every build (native AVX-512, AVX2, SSE-only;
/// GCC or Clang; scalar or batch) rounds the same way. Not xsimd::fma alone: xsimd 8's AVX-512 batches
/// inherit its generic x·y + z, and its SSE batches have no fused form at all; without hardware FMA each lane
/// takes the software std::fma, slow but exact, so that lanes still equal the scalar step bit for bit.
inline double mul_add(double a, double b, double c) {
  return std::fma(a, b, c);
}
template <class A>
inline constexpr bool kHasHardwareFma =
    std::is_base_of_v<xsimd::fma3<xsimd::sse4_2>, A> || std::is_base_of_v<xsimd::fma3<xsimd::avx>, A> ||
    std::is_base_of_v<xsimd::fma3<xsimd::avx2>, A>;
template <class A>
inline xsimd::batch<double, A> mul_add(const xsimd::batch<double, A>& a, const xsimd::batch<double, A>& b,
                                       const xsimd::batch<double, A>& c) {
#if XSIMD_WITH_AVX512F
  if constexpr (std::is_base_of_v<xsimd::avx512f, A>)
    return _mm512_fmadd_pd(a, b, c);
#endif
  if constexpr (kHasHardwareFma<A>) {
    return xsimd::fma(a, b, c);  // xsimd's FMA3 kernel: one vfmadd
  } else {
    constexpr std::size_t n = xsimd::batch<double, A>::size;
    alignas(64) double va[n], vb[n], vc[n];
    a.store_aligned(va);
    b.store_aligned(vb);
    c.store_aligned(vc);
    for (std::size_t i = 0; i < n; ++i)
      va[i] = std::fma(va[i], vb[i], vc[i]);
    return xsimd::batch<double, A>::load_aligned(va);
  }
}
/// The arithmetic types other than double that lane code is instantiated for (long double, the reference's
/// jets, bench's counting type brings its own overloads).
template <class T>
concept OtherArithmetic = !std::is_same_v<T, double>;

/// a·b − c and c − a·b, rounded once: mul_add(a, b, −c) and mul_add(−a, b, c) without the negation, which
/// xsimd spells 0 − x for AVX-512 (one subtraction more, and +0 where the scalar −0.0 is −0).
inline double mul_sub(double a, double b, double c) {
  return std::fma(a, b, -c);
}
inline double neg_mul_add(double a, double b, double c) {
  return std::fma(-a, b, c);
}
template <class A>
inline xsimd::batch<double, A> mul_sub(const xsimd::batch<double, A>& a, const xsimd::batch<double, A>& b,
                                       const xsimd::batch<double, A>& c) {
#if XSIMD_WITH_AVX512F
  if constexpr (std::is_base_of_v<xsimd::avx512f, A>)
    return _mm512_fmsub_pd(a, b, c);
#endif
  if constexpr (kHasHardwareFma<A>) {
    return xsimd::fms(a, b, c);
  } else {
    return mul_add(a, b, -c);  // the software path; −c is exact there (SSE negates by the sign bit)
  }
}
template <class A>
inline xsimd::batch<double, A> neg_mul_add(const xsimd::batch<double, A>& a, const xsimd::batch<double, A>& b,
                                           const xsimd::batch<double, A>& c) {
#if XSIMD_WITH_AVX512F
  if constexpr (std::is_base_of_v<xsimd::avx512f, A>)
    return _mm512_fnmadd_pd(a, b, c);
#endif
  if constexpr (kHasHardwareFma<A>) {
    return xsimd::fnma(a, b, c);
  } else {
    return mul_add(-a, b, c);
  }
}
template <OtherArithmetic T>
inline T mul_sub(const T& a, const T& b, const T& c) {
  return a * b - c;
}
template <OtherArithmetic T>
inline T neg_mul_add(const T& a, const T& b, const T& c) {
  return c - a * b;
}

/// Any other arithmetic type (the reference generator's long double and its Taylor jets): a·b + c as written,
/// in the type's own precision. x87 long double has no fused operation, and the generator's extra
/// rounding, ~1e-19 relative, lies far below the double results it produces.
template <OtherArithmetic T>
inline T mul_add(const T& a, const T& b, const T& c) {
  return a * b + c;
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
