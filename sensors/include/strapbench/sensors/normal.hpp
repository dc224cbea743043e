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

/// ln u for u in [2^-32, 1] (what `box_muller_float` feeds it): u = 2^e·m, m in [√½, √2),
/// ln u = e·ln 2 + 2 atanh s, s = (m − 1)/(m + 1), |s| ≤ 0.1716, the atanh series to s^9 (first dropped term
/// < 2e-9 relative: under float rounding), ln 2 in fdlibm's two float parts. Within 2 ulp (float) of the
/// exact value (sensors/tests/philox_test.cpp checks against long double logl).
template <class F>
inline F log_unit_float(const F& u) {
  const auto bits = detail::float_to_bits(u);
  using W = std::remove_cv_t<decltype(bits)>;
  const F m1 = detail::bits_to_float((bits & W(0x007FFFFFu)) | W(0x3F800000u));  // [1, 2)
  const auto big = m1 > F(1.41421354f);
  const F m = detail::select_float(big, F(0.5f) * m1, m1);
  // the biased exponent as an integer-valued float: 2^23 + field, exactly, then unbiased
  const F e = detail::bits_to_float((bits >> 23) | W(0x4B000000u)) - F(8388608.0f + 127.0f) +
              detail::select_float(big, F(1.0f), F(0.0f));
  const F s = (m - F(1.0f)) / (m + F(1.0f));
  const F z = s * s;
  using detail::fused;
  const F p = fused(fused(fused(z, F(1.0f / 9.0f), F(1.0f / 7.0f)), z, F(1.0f / 5.0f)), z, F(1.0f / 3.0f));
  const F two_s = s + s;
  constexpr float kLn2Hi = 6.9313812256e-01f, kLn2Lo = 9.0580006145e-06f;  // e·kLn2Hi exact for |e| < 2^7
  return fused(e, F(kLn2Hi), fused(e, F(kLn2Lo), fused(two_s, z * p, two_s)));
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
  const F radius = sqrt(F(-2.0f) * log_unit_float(u));
  const F n = detail::bits_to_float((w2 & W(0x003FFFFFu)) | W(0x4B000000u)) - F(8388608.0f);  // exact
  const F r = fused(n + F(0.5f), F(0x1p-22f * 1.57079637f), F(-0.785398185f));
  const F z = r * r;
  const F ps = fused(fused(z, F(-1.9515295891e-4f), F(8.3321608736e-3f)), z, F(-1.6666654611e-1f));
  const F sin_r = fused(r * z, ps, r);
  const F pc =
      fused(fused(z, F(2.443315711809948e-5f), F(-1.388731625493765e-3f)), z, F(4.166664568298827e-2f));
  const F cos_r = fused(z * z, pc, fused(F(-0.5f), z, F(1.0f)));
  // (cos, sin)(qπ/2 + r) = (c, s), (−s, c), (−c, −s), (s, −c) for q = 0..3: bit 30 odd, bit 31 second half
  const W odd = W(0u) - ((w2 >> 30) & W(1u));  // all ones where q is odd
  const W cb = detail::float_to_bits(cos_r), sb = detail::float_to_bits(sin_r);
  const W cos_abs = (cb & ~odd) | (sb & odd), sin_abs = (sb & ~odd) | (cb & odd);
  const W cos_flip = ((w2 ^ (w2 << 1)) & W(0x80000000u));  // q = 1 or 2: bit 30 ≠ bit 31
  const W sin_flip = w2 & W(0x80000000u);
  return {radius * detail::bits_to_float(cos_abs ^ cos_flip),
          radius * detail::bits_to_float(sin_abs ^ sin_flip)};
}

namespace detail {
/// The even and the odd float lanes of x, each widened (exactly) to a double lane type of half the width.
template <class A>
inline std::array<xsimd::batch<double, A>, 2> widen_even_odd(const xsimd::batch<float, A>& x) {
  using D = xsimd::batch<double, A>;
#if XSIMD_WITH_AVX512F
  if constexpr (std::is_base_of_v<xsimd::avx512f, A>) {
    const __m512i xi = _mm512_castps_si512(x);
    const __m256i even = _mm512_cvtepi64_epi32(xi), odd = _mm512_cvtepi64_epi32(_mm512_srli_epi64(xi, 32));
    return {D(_mm512_cvtps_pd(_mm256_castsi256_ps(even))), D(_mm512_cvtps_pd(_mm256_castsi256_ps(odd)))};
  }
#endif
#if XSIMD_WITH_AVX2
  if constexpr (std::is_base_of_v<xsimd::avx2, A> && !std::is_base_of_v<xsimd::avx512f, A>) {
    const __m256 p = _mm256_permutevar8x32_ps(x, _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7));
    return {D(_mm256_cvtps_pd(_mm256_castps256_ps128(p))), D(_mm256_cvtps_pd(_mm256_extractf128_ps(p, 1)))};
  }
#endif
#if XSIMD_WITH_SSE2
  if constexpr (std::is_base_of_v<xsimd::sse2, A> && !std::is_base_of_v<xsimd::avx, A>) {
    const __m128 v = x;
    return {D(_mm_cvtps_pd(_mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 0, 2, 0)))),
            D(_mm_cvtps_pd(_mm_shuffle_ps(v, v, _MM_SHUFFLE(3, 1, 3, 1))))};
  }
#endif
  constexpr std::size_t n = D::size;
  alignas(64) float f[2 * n];
  alignas(64) double even[n], odd[n];
  x.store_aligned(f);
  for (std::size_t i = 0; i < n; ++i)
    even[i] = f[2 * i], odd[i] = f[2 * i + 1];
  return {D::load_aligned(even), D::load_aligned(odd)};
}
}  // namespace detail

/// Four standard normals from one Philox block: Box–Muller on the pairs (w0, w1) and (w2, w3), in that
/// order. For a batch, both pairs go through one float transform of twice the lanes (pair (w0, w1) in the
/// even 32-bit lanes: each 64-bit word's low half; (w2, w3) in the odd ones).
template <class T>
inline std::array<T, 4> normals4(const PhiloxBlock<IntLanesOf<T>>& w) {
  if constexpr (kLanes<T> == 1) {
    const auto a = box_muller_float<float>(std::uint32_t(w[0]), std::uint32_t(w[1]));
    const auto b = box_muller_float<float>(std::uint32_t(w[2]), std::uint32_t(w[3]));
    return {T(a[0]), T(a[1]), T(b[0]), T(b[1])};
  } else {
    using F = typename detail::FloatLanes<T>::F;
    using W = typename detail::FloatLanes<T>::W;
    const W w1 = xsimd::bitwise_cast<W>(w[0] | (w[2] << 32)),
            w2 = xsimd::bitwise_cast<W>(w[1] | (w[3] << 32));
    const auto z = box_muller_float<F>(w1, w2);
    const auto [cos_a, cos_b] = detail::widen_even_odd(z[0]);
    const auto [sin_a, sin_b] = detail::widen_even_odd(z[1]);
    return {cos_a, sin_a, cos_b, sin_b};
  }
}

/// Four standard normals of (seed, sample, stream, vehicle lanes).
template <class T>
inline std::array<T, 4> normals4(std::uint64_t seed, std::uint32_t sample, std::uint32_t stream,
                                 const IntLanesOf<T>& vehicle) {
  return normals4<T>(philox_draw(seed, sample, stream, vehicle));
}

}  // namespace strapbench::sensors
