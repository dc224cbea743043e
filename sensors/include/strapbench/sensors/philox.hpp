// Philox4x32-10, a counter-based random number generator, over the lane type.
//
// Salmon, Moraes, Dror, Shaw, "Parallel random numbers: as easy as 1, 2, 3", SC11 (2011); the round, the
// multipliers and the Weyl key schedule as Random123's philox.h defines them. Checked against Random123's
// published known-answer vectors (sensors/tests/philox_test.cpp).
//
// A draw is a pure function of (key, counter): there is no state to advance, so vehicle i's numbers are the
// same whatever pack, lane, order, N or thread computes them. strapbench keys it by the seed and counts
// (sample, stream, vehicle) (see `philox_draw`).
//
// Lanes: each 32-bit word sits in the low half of a 64-bit integer lane (uint64_t for T = double,
// xsimd::batch<uint64_t> for T = xsimd::batch<double>), so the 32×32 → 64-bit product is one
// vpmuludq/pmuludq and every lane's arithmetic is integer and exact: the same bits on every machine.
#pragma once

#include <array>
#include <bit>
#include <cstdint>

#include <xsimd/xsimd.hpp>

#include "strapbench/lane/lane.hpp"

namespace strapbench::sensors {

/// The integer lane type that goes with a floating lane type: one 64-bit word per lane.
template <class T>
struct IntLanes {
  using type = std::uint64_t;
};
template <class A>
struct IntLanes<xsimd::batch<double, A>> {
  using type = xsimd::batch<std::uint64_t, A>;
};
template <class T>
using IntLanesOf = typename IntLanes<T>::type;

/// The low 32 bits of a and b multiplied to their 64-bit product (the high halves are ignored).
inline std::uint64_t mul_u32(std::uint64_t a, std::uint64_t b) {
  return (a & 0xffffffffu) * (b & 0xffffffffu);
}
template <class A>
inline xsimd::batch<std::uint64_t, A> mul_u32(const xsimd::batch<std::uint64_t, A>& a,
                                              const xsimd::batch<std::uint64_t, A>& b) {
#if XSIMD_WITH_AVX512F
  if constexpr (std::is_base_of_v<xsimd::avx512f, A>)
    return _mm512_mul_epu32(a, b);
#endif
#if XSIMD_WITH_AVX2
  if constexpr (std::is_base_of_v<xsimd::avx2, A> && !std::is_base_of_v<xsimd::avx512f, A>)
    return _mm256_mul_epu32(a, b);
#endif
#if XSIMD_WITH_SSE2
  if constexpr (std::is_base_of_v<xsimd::sse2, A> && !std::is_base_of_v<xsimd::avx, A>)
    return _mm_mul_epu32(a, b);
#endif
  using U = xsimd::batch<std::uint64_t, A>;
  const U m = U(std::uint64_t(0xffffffffu));
  return (a & m) * (b & m);
}

/// One Philox4x32 block: four 32-bit words, each in a 64-bit lane word.
template <class U>
using PhiloxBlock = std::array<U, 4>;

inline constexpr std::uint32_t kPhiloxM0 = 0xD2511F53u, kPhiloxM1 = 0xCD9E8D57u;  ///< round multipliers
inline constexpr std::uint32_t kPhiloxW0 = 0x9E3779B9u, kPhiloxW1 = 0xBB67AE85u;  ///< Weyl key increments

namespace detail {
/// R rounds of Philox4x32 from counter c under key (k0, k1) as the first round's key. Only the lower half of
/// each 64-bit word is read and the lower halves of the result are Random123's words; the upper halves may
/// carry garbage, in and out (the products read only the lower halves: one mask at the end of philox4x32
/// instead of two per round).
template <int R, class U>
inline PhiloxBlock<U> philox_rounds(PhiloxBlock<U> c, std::uint32_t k0, std::uint32_t k1) {
  const U m0 = U(std::uint64_t(kPhiloxM0)), m1 = U(std::uint64_t(kPhiloxM1));
  for (int r = 0; r < R; ++r) {
    if (r > 0) {  // the key schedule is uniform: a branch on the round, never on a lane
      k0 += kPhiloxW0;
      k1 += kPhiloxW1;
    }
    const U p0 = mul_u32(c[0], m0), p1 = mul_u32(c[2], m1);
    c = {(p1 >> 32) ^ c[1] ^ U(std::uint64_t(k0)), p1, (p0 >> 32) ^ c[3] ^ U(std::uint64_t(k1)), p0};
  }
  return c;
}
}  // namespace detail

/// Philox4x32 with R rounds (10: the published, crush-resistant choice) of counter c under key (k0, k1).
/// Every counter word must be below 2^32.
template <int R = 10, class U>
inline PhiloxBlock<U> philox4x32(PhiloxBlock<U> c, std::uint32_t k0, std::uint32_t k1) {
  const U lo_mask = U(std::uint64_t(0xffffffffu));
  c = detail::philox_rounds<R, U>(c, k0, k1);
  return {c[0] & lo_mask, c[1] & lo_mask, c[2] & lo_mask, c[3] & lo_mask};
}

/// The vehicle indices of one lane value: `first` for T = double; first, first + 1, ... across a batch.
template <class T>
inline IntLanesOf<T> vehicle_lanes(std::uint64_t first) {
  if constexpr (kLanes<T> == 1) {
    return first;
  } else {
    alignas(64) std::uint64_t v[kLanes<T>];
    for (std::size_t l = 0; l < kLanes<T>; ++l)
      v[l] = first + l;
    return IntLanesOf<T>::load_aligned(v);
  }
}

/// Rounds of the draws strapbench makes: 7, the fewest with which Philox4x32 passes TestU01's BigCrush
/// (Salmon et al. 2011, table 2: "Crush-resistant"), rather than Random123's default 10, whose three
/// further rounds are a margin against statistical tests no IMU noise needs, and would cost a Monte Carlo a
/// visible share of its time (montecarlo/README.md).
/// Both round counts are checked against Random123's answers.
inline constexpr int kPhiloxRounds = 7;

/// The strapbench keying: key = the 64-bit seed; counter = (sample, stream, vehicle low, vehicle high).
/// `stream` tells apart the draws of one sample (which quantity, which block of four).
///
/// Philox's first round multiplies counter words 0 (the sample, the same in every lane) and 2 (the vehicle's
/// low word, the same in every draw of that vehicle), so `VehicleKey` computes the vehicle's half of it once
/// per pack and the sample's half on the scalar unit: `block` gives philox4x32<kPhiloxRounds> of the counter
/// exactly (sensors/tests/philox_test.cpp checks it against the plain rounds), at six vector rounds of seven.
template <class U>
class VehicleKey {
 public:
  VehicleKey(std::uint64_t seed, const U& vehicle)
      : k0_(std::uint32_t(seed)),
        k1_(std::uint32_t(seed >> 32)),
        p1_(mul_u32(vehicle, U(std::uint64_t(kPhiloxM1)))),
        hi_p1_k0_((p1_ >> 32) ^ U(std::uint64_t(k0_))),
        hi_k1_((vehicle >> 32) ^ U(std::uint64_t(k1_))) {}

  /// Block (sample, stream) of this key's vehicles: Philox4x32-kPhiloxRounds of (sample, stream, vehicle),
  /// each word in the lower half of its lane; the upper halves are unspecified (what `normals4` reads).
  PhiloxBlock<U> block_low_words(std::uint32_t sample, std::uint32_t stream) const {
    static_assert(kPhiloxRounds > 1,
                  "the first round is computed apart from the loop of the others: at least two rounds");
    const std::uint64_t p0 = std::uint64_t(sample) * kPhiloxM0;  // the round's other product: scalar
    // After round 1: (hi(p1) ^ stream ^ k0, p1, hi(p0) ^ vehicle_hi ^ k1, p0), read in their lower halves.
    const PhiloxBlock<U> c{hi_p1_k0_ ^ U(std::uint64_t(stream)), p1_, hi_k1_ ^ U(p0 >> 32), U(p0)};
    return detail::philox_rounds<kPhiloxRounds - 1, U>(c, k0_ + kPhiloxW0, k1_ + kPhiloxW1);
  }
  /// The same with the upper halves cleared: the words as philox4x32 gives them.
  PhiloxBlock<U> block(std::uint32_t sample, std::uint32_t stream) const {
    const U lo_mask = U(std::uint64_t(0xffffffffu));
    const PhiloxBlock<U> c = block_low_words(sample, stream);
    return {c[0] & lo_mask, c[1] & lo_mask, c[2] & lo_mask, c[3] & lo_mask};
  }

 private:
  std::uint32_t k0_, k1_;
  U p1_, hi_p1_k0_, hi_k1_;
};

template <class U>
inline PhiloxBlock<U> philox_draw(std::uint64_t seed, std::uint32_t sample, std::uint32_t stream,
                                  const U& vehicle) {
  return VehicleKey<U>(seed, vehicle).block(sample, stream);
}

}  // namespace strapbench::sensors
