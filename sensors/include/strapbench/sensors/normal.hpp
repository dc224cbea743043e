// Normal variates from Philox words: Box–Muller (Box & Muller, Ann. Math. Stat. 29(2), 1958) in single
// precision over twice the lanes, widened to double.
//
// Why float: the inputs are 32-bit words, so a normal carries ~2^-24 of relative information whatever
// precision transforms it; a double transform of the same words buys digits that no statistic can see, at
// twice the lanes' cost and with longer polynomials. A float lane type (batch<float, A>) holds two pairs of
// words for the same vehicles, pair a in the even 32-bit lanes and pair b in the odd ones, so one call
// transforms four normals per vehicle at the width of two. The logarithm and sin/cos are the project's own
// (short series, exact argument handling below), every step a single IEEE float operation without
// contraction (no mul_add): the same bits in scalar and SIMD lanes, on every machine and compiler.
// Branch-free: a lane's value depends on its own words only.
#pragma once

#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "strapbench/sensors/philox.hpp"

namespace strapbench::sensors {

namespace detail {
/// The float lane type with twice the lanes of T, and its 32-bit integer twin (T = double: one float).
template <class T>
struct FloatLanes {
  using F = float;
  using W = std::uint32_t;
};
template <class A>
struct FloatLanes<xsimd::batch<double, A>> {
  using F = xsimd::batch<float, A>;
  using W = xsimd::batch<std::uint32_t, A>;
};

inline float bits_to_float(std::uint32_t b) {
  return std::bit_cast<float>(b);
}
template <class A>
inline xsimd::batch<float, A> bits_to_float(const xsimd::batch<std::uint32_t, A>& b) {
  return xsimd::bitwise_cast<xsimd::batch<float, A>>(b);
}
inline std::uint32_t float_to_bits(float x) {
  return std::bit_cast<std::uint32_t>(x);
}
template <class A>
inline xsimd::batch<std::uint32_t, A> float_to_bits(const xsimd::batch<float, A>& x) {
  return xsimd::bitwise_cast<xsimd::batch<std::uint32_t, A>>(x);
}
/// (w >> 1) as a float, rounded to nearest: cvtdq2ps in SIMD lanes, the same rounding as the scalar cast.
inline float half_word_to_float(std::uint32_t w) {
  return static_cast<float>(static_cast<std::int32_t>(w >> 1));
}
template <class A>
inline xsimd::batch<float, A> half_word_to_float(const xsimd::batch<std::uint32_t, A>& w) {
  return xsimd::batch_cast<float>(xsimd::bitwise_cast<xsimd::batch<std::int32_t, A>>(w >> 1));
}
/// a·b + c rounded once (float), in every lane type: the FMA instruction where the target has one, the
/// correctly rounded software fmaf elsewhere (SSE-only builds), so that every build rounds alike.
inline float fused(float a, float b, float c) {
  return std::fma(a, b, c);
}
template <class A>
inline xsimd::batch<float, A> fused(const xsimd::batch<float, A>& a, const xsimd::batch<float, A>& b,
                                    const xsimd::batch<float, A>& c) {
#if XSIMD_WITH_AVX512F
  if constexpr (std::is_base_of_v<xsimd::avx512f, A>)
    return _mm512_fmadd_ps(a, b, c);
#endif
  if constexpr (kHasHardwareFma<A>) {
    return xsimd::fma(a, b, c);
  } else {
    constexpr std::size_t n = xsimd::batch<float, A>::size;
    alignas(64) float va[n], vb[n], vc[n];
    a.store_aligned(va);
    b.store_aligned(vb);
    c.store_aligned(vc);
    for (std::size_t i = 0; i < n; ++i)
      va[i] = std::fma(va[i], vb[i], vc[i]);
    return xsimd::batch<float, A>::load_aligned(va);
  }
}
inline float select_float(bool c, float a, float b) {
  return c ? a : b;
}
template <class A>
inline xsimd::batch<float, A> select_float(const xsimd::batch_bool<float, A>& c,
                                           const xsimd::batch<float, A>& a, const xsimd::batch<float, A>& b) {
  return xsimd::select(c, a, b);
}
}  // namespace detail

namespace detail {
inline std::int32_t as_signed(std::uint32_t w) {
  return static_cast<std::int32_t>(w);
}
template <class A>
inline xsimd::batch<std::int32_t, A> as_signed(const xsimd::batch<std::uint32_t, A>& w) {
  return xsimd::bitwise_cast<xsimd::batch<std::int32_t, A>>(w);
}
inline std::uint32_t as_unsigned(std::int32_t w) {
  return static_cast<std::uint32_t>(w);
}
template <class A>
inline xsimd::batch<std::uint32_t, A> as_unsigned(const xsimd::batch<std::int32_t, A>& w) {
  return xsimd::bitwise_cast<xsimd::batch<std::uint32_t, A>>(w);
}
inline float int_to_float(std::int32_t i) {
  return static_cast<float>(i);
}
template <class A>
inline xsimd::batch<float, A> int_to_float(const xsimd::batch<std::int32_t, A>& i) {
  return xsimd::batch_cast<float>(i);
}

/// Scale·ln u for u in [2^-32, 1] and Scale a power of two (1 or −2: a power of two scales every rounding
/// exactly, so −2·ln u costs no multiply of its own). u = 2^e·m, m in [√½, √2): subtracting the bits of
/// √½ (rounded up) from u's moves the mantissas at or above √½'s into the binade below, so that e is the
/// arithmetic shift of the difference and m its mantissa field put back, in integer operations only.
/// ln u = e·ln 2 + 2 atanh s, s = (m − 1)/(m + 1), |s| ≤ 0.1716, the atanh series to s^9 (first dropped
/// term < 2e-9 relative: under float rounding), ln 2 in fdlibm's two float parts.
template <int Scale, class F>
inline F scaled_log_unit_float(const F& u) {
  static_assert(Scale == 1 || Scale == -2,
                "Scale must be a power of two that scales every rounding exactly: 1 or -2");
  constexpr std::uint32_t kSqrtHalfBits = 0x3F3504F4u;  // the float above √½ = 0x1.6a09e6p-1 (0x3F3504F3)
  const auto x = detail::as_signed(detail::float_to_bits(u)) - std::int32_t(kSqrtHalfBits);
  using I = std::remove_cv_t<decltype(x)>;
  const F e = detail::int_to_float(x >> 23);
  const F m =
      detail::bits_to_float(detail::as_unsigned((x & I(0x007FFFFF)) + I(std::int32_t(kSqrtHalfBits))));
  const F s = (m - F(1.0f)) / (m + F(1.0f));
  const F z = s * s;
  using detail::fused;
  const F p = fused(fused(fused(z, F(1.0f / 9.0f), F(1.0f / 7.0f)), z, F(1.0f / 5.0f)), z, F(1.0f / 3.0f));
  const F two_s = s * F(2.0f * Scale);
  constexpr float kLn2Hi = 6.9313812256e-01f, kLn2Lo = 9.0580006145e-06f;  // e·kLn2Hi exact for |e| < 2^7
  return fused(e, F(Scale * kLn2Hi), fused(e, F(Scale * kLn2Lo), fused(two_s, z * p, two_s)));
}
}  // namespace detail

/// ln u for u in [2^-32, 1] (what `box_muller_float` feeds it; detail::scaled_log_unit_float says how).
/// Within 2 ulp (float) of the exact value (sensors/tests/philox_test.cpp checks against long double logl).
template <class F>
inline F log_unit_float(const F& u) {
  return detail::scaled_log_unit_float<1>(u);
}

/// Two standard normals per float lane from two 32-bit words: Box–Muller, z = √(−2 ln u)·(cos θ, sin θ).
/// u = (w1 >> 1)·2^-31 + 2^-32 in (0, 1] (rounded to float: full relative precision in the tail, |z| ≤ 6.66;
/// u = 1 gives z = 0). θ = qπ/2 + r without an argument reduction: w2's top two bits pick the quadrant q,
/// its low 22 bits r = ((n + ½)·2^-22 − ½)·π/2 in (−π/4, π/4), exact in float; sin r and cos r by Cephes'
/// single-precision minimax polynomials for |r| ≤ π/4 (Moshier, "Methods and Programs for Mathematical
/// Functions", 1989: sinf.c, cosf.c; within 1 float ulp there), the quadrant a swap and two sign flips.
template <class F, class W>
inline std::array<F, 2> box_muller_float(const W& w1, const W& w2) {
  using detail::fused;
  using std::sqrt;
  const F u = fused(detail::half_word_to_float(w1), F(0x1p-31f), F(0x1p-32f));
  const F radius = sqrt(detail::scaled_log_unit_float<-2>(u));  // −2 ln u, the bits of −2·log_unit_float(u)
  const F n = detail::bits_to_float((w2 & W(0x003FFFFFu)) | W(0x4B000000u)) - F(8388608.0f);  // exact
  const F r = fused(n + F(0.5f), F(0x1p-22f * 1.57079637f), F(-0.785398185f));
  const F z = r * r;
  const F ps = fused(fused(z, F(-1.9515295891e-4f), F(8.3321608736e-3f)), z, F(-1.6666654611e-1f));
  const F sin_r = fused(r * z, ps, r);
  const F pc =
      fused(fused(z, F(2.443315711809948e-5f), F(-1.388731625493765e-3f)), z, F(4.166664568298827e-2f));
  const F cos_r = fused(z * z, pc, fused(F(-0.5f), z, F(1.0f)));
  // (cos, sin)(qπ/2 + r) = (c, s), (−s, c), (−c, −s), (s, −c) for q = 0..3: bit 30 odd, bit 31 second half
  const auto odd = detail::bits_to_float(w2 & W(0x40000000u)) != F(0.0f);  // 2.0f or 0.0f
  const F cos_abs = detail::select_float(odd, sin_r, cos_r),
          sin_abs = detail::select_float(odd, cos_r, sin_r);
  const W cos_flip = (w2 ^ (w2 << 1)) & W(0x80000000u);  // q = 1 or 2: bit 30 ≠ bit 31
  const W sin_flip = w2 & W(0x80000000u);
  return {radius * detail::bits_to_float(detail::float_to_bits(cos_abs) ^ cos_flip),
          radius * detail::bits_to_float(detail::float_to_bits(sin_abs) ^ sin_flip)};
}

namespace detail {
/// The lower 32-bit halves of a's and b's 64-bit lanes, a's in the lower half of the result, b's in the upper
/// (one vpermt2d with AVX-512); the upper halves of a's and b's lanes are never read.
template <class A>
inline xsimd::batch<std::uint32_t, A> low_words(const xsimd::batch<std::uint64_t, A>& a,
                                                const xsimd::batch<std::uint64_t, A>& b) {
  using W = xsimd::batch<std::uint32_t, A>;
#if XSIMD_WITH_AVX512F
  if constexpr (std::is_base_of_v<xsimd::avx512f, A>)
    return W(_mm512_permutex2var_epi32(
        a, _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30), b));
#endif
#if XSIMD_WITH_AVX2
  if constexpr (std::is_base_of_v<xsimd::avx2, A> && !std::is_base_of_v<xsimd::avx512f, A>) {
    // [a0 a2 b0 b2 | a4 a6 b4 b6] in dwords, then the middle 64-bit pairs swapped
    const __m256 ab =
        _mm256_shuffle_ps(_mm256_castsi256_ps(a), _mm256_castsi256_ps(b), _MM_SHUFFLE(2, 0, 2, 0));
    return W(_mm256_castpd_si256(_mm256_permute4x64_pd(_mm256_castps_pd(ab), _MM_SHUFFLE(3, 1, 2, 0))));
  }
#endif
#if XSIMD_WITH_SSE2
  if constexpr (std::is_base_of_v<xsimd::sse2, A> && !std::is_base_of_v<xsimd::avx, A>)
    return W(
        _mm_castps_si128(_mm_shuffle_ps(_mm_castsi128_ps(a), _mm_castsi128_ps(b), _MM_SHUFFLE(2, 0, 2, 0))));
#endif
  constexpr std::size_t n = xsimd::batch<std::uint64_t, A>::size;
  alignas(64) std::uint64_t va[n], vb[n];
  alignas(64) std::uint32_t w[2 * n];
  a.store_aligned(va);
  b.store_aligned(vb);
  for (std::size_t i = 0; i < n; ++i)
    w[i] = std::uint32_t(va[i]), w[n + i] = std::uint32_t(vb[i]);
  return W::load_aligned(w);
}

/// The lower and the upper half of x's float lanes, each widened (exactly) to a double lane type of half the
/// width.
template <class A>
inline std::array<xsimd::batch<double, A>, 2> widen_halves(const xsimd::batch<float, A>& x) {
  using D = xsimd::batch<double, A>;
#if XSIMD_WITH_AVX512F
  if constexpr (std::is_base_of_v<xsimd::avx512f, A>) {
    const __m512 v = x;
    return {D(_mm512_cvtps_pd(_mm512_castps512_ps256(v))),
            D(_mm512_cvtps_pd(_mm256_castpd_ps(_mm512_extractf64x4_pd(_mm512_castps_pd(v), 1))))};
  }
#endif
#if XSIMD_WITH_AVX
  if constexpr (std::is_base_of_v<xsimd::avx, A> && !std::is_base_of_v<xsimd::avx512f, A>) {
    const __m256 v = x;
    return {D(_mm256_cvtps_pd(_mm256_castps256_ps128(v))), D(_mm256_cvtps_pd(_mm256_extractf128_ps(v, 1)))};
  }
#endif
#if XSIMD_WITH_SSE2
  if constexpr (std::is_base_of_v<xsimd::sse2, A> && !std::is_base_of_v<xsimd::avx, A>) {
    const __m128 v = x;
    return {D(_mm_cvtps_pd(v)), D(_mm_cvtps_pd(_mm_movehl_ps(v, v)))};
  }
#endif
  constexpr std::size_t n = D::size;
  alignas(64) float f[2 * n];
  alignas(64) double lo[n], hi[n];
  x.store_aligned(f);
  for (std::size_t i = 0; i < n; ++i)
    lo[i] = f[i], hi[i] = f[n + i];
  return {D::load_aligned(lo), D::load_aligned(hi)};
}
}  // namespace detail

/// Four standard normals from one Philox block (each word in the lower half of its lane; the upper halves
/// are not read): Box–Muller on the pairs (w0, w1) and (w2, w3), in that order. For a batch, both pairs go
/// through one float transform of twice the lanes (pair (w0, w1) in the lower half of the float lanes,
/// (w2, w3) in the upper).
template <class T>
inline std::array<T, 4> normals4(const PhiloxBlock<IntLanesOf<T>>& w) {
  if constexpr (kLanes<T> == 1) {
    const auto a = box_muller_float<float>(std::uint32_t(w[0]), std::uint32_t(w[1]));
    const auto b = box_muller_float<float>(std::uint32_t(w[2]), std::uint32_t(w[3]));
    return {T(a[0]), T(a[1]), T(b[0]), T(b[1])};
  } else {
    using F = typename detail::FloatLanes<T>::F;
    const auto z = box_muller_float<F>(detail::low_words(w[0], w[2]), detail::low_words(w[1], w[3]));
    const auto [cos_a, cos_b] = detail::widen_halves(z[0]);
    const auto [sin_a, sin_b] = detail::widen_halves(z[1]);
    return {cos_a, sin_a, cos_b, sin_b};
  }
}

/// Four standard normals of block (sample, stream) of key's vehicles.
template <class T>
inline std::array<T, 4> normals4(const VehicleKey<IntLanesOf<T>>& key, std::uint32_t sample,
                                 std::uint32_t stream) {
  return normals4<T>(key.block_low_words(sample, stream));
}

/// Four standard normals of (seed, sample, stream, vehicle lanes).
template <class T>
inline std::array<T, 4> normals4(std::uint64_t seed, std::uint32_t sample, std::uint32_t stream,
                                 const IntLanesOf<T>& vehicle) {
  return normals4<T>(VehicleKey<IntLanesOf<T>>(seed, vehicle), sample, stream);
}

}  // namespace strapbench::sensors
