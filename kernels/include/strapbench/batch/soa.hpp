// Structure-of-arrays plumbing of the batch engine: 64-byte aligned storage, and moving one pack of
// vehicles between memory and lane values through `for_each_field`, so that any struct that lists its lane
// values that way (NavState, Increment, and whatever fields they grow) is stored without edits here.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <limits>
#include <new>
#include <vector>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/lane/lane.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"

namespace strapbench::batch {

/// Vehicles per pack: one lane each.
inline constexpr std::size_t kPack = kLanes<Batch>;
/// Every row of a structure of arrays starts on a cache line (and a whole AVX-512 register).
inline constexpr std::size_t kAlignBytes = 64;

/// Arrays this large are aligned to, and asked to live on, 2 MiB transparent huge pages: a pack's 37 state
/// rows lie on 37 pages and the increments stream through a new 4 KiB page every half pack, and huge pages
/// spare the TLB those misses (bench/README.md, "The C++ interface").
inline constexpr std::size_t kHugePageBytes = std::size_t(2) << 20;
inline constexpr std::size_t kHugeArrayBytes = 2 * kHugePageBytes;

inline std::size_t alignment_for(std::size_t bytes) {
  return bytes >= kHugeArrayBytes ? kHugePageBytes : kAlignBytes;
}

/// std::allocator with 64-byte alignment (2 MiB and huge pages for large arrays), so that std::vector can
/// hold the arrays (copy, move, RAII).
template <class V>
struct AlignedAllocator {
  using value_type = V;
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U>&) noexcept {}
  V* allocate(std::size_t n) {
    const std::size_t bytes = n * sizeof(V);
    void* p = ::operator new (bytes, std::align_val_t{alignment_for(bytes)});
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    // Advice only, before the first touch: where THP is off, or the call fails, pages stay 4 KiB.
    if (bytes >= kHugeArrayBytes)
      (void)::madvise(p, bytes, MADV_HUGEPAGE);
#endif
    return static_cast<V*>(p);
  }
  void deallocate(V* p, std::size_t n) noexcept {
    ::operator delete (p, std::align_val_t{alignment_for(n * sizeof(V))});
  }
  template <class U>
  bool operator==(const AlignedAllocator<U>&) const noexcept {
    return true;
  }
};
using AlignedDoubles = std::vector<double, AlignedAllocator<double>>;

/// The number of lane values S lists through for_each_field (counted, not taken from kFields, so that a
/// field added to for_each_field is stored even if a constant is forgotten).
template <class S>
inline int field_count() {
  static const int n = [] {
    S s{};
    int k = 0;
    s.for_each_field([&](auto&) { ++k; });
    return k;
  }();
  return n;
}

inline std::size_t packs_for(std::size_t vehicles) {
  return (vehicles + kPack - 1) / kPack;
}

/// Row stride [doubles] for `vehicles` lanes: whole packs and whole cache lines, and an odd number of lines,
/// so that the rows of one pack fall into distinct L1 and L2 sets. With a stride of 4 KiB times anything,
/// all 37 rows share one 12-way L1 set; N = 10^6 (8 MB rows, 512 B mod 4 KiB) packs them into 8 sets and
/// the pack-ahead prefetches then evict the rows in use.
inline std::size_t row_stride(std::size_t vehicles) {
  constexpr std::size_t kLine = 64 / sizeof(double);
  constexpr std::size_t kUnit = kPack > kLine ? kPack : kLine;
  std::size_t stride = (packs_for(vehicles) * kPack + kUnit - 1) / kUnit * kUnit;
  if ((stride / kLine) % 2 == 0)
    stride += kUnit;
  return stride;
}

/// Loads one pack: field j from base[j * stride + lane]. base must be 64-byte aligned.
template <class S>
inline void load_pack(S& s, const double* base, std::size_t stride) {
  std::size_t j = 0;
  s.for_each_field([&](Batch& v) { v = Batch::load_aligned(base + stride * j++); });
}
template <class S>
inline void store_pack(S& s, double* base, std::size_t stride) {
  std::size_t j = 0;
  s.for_each_field([&](Batch& v) { v.store_aligned(base + stride * j++); });
}
/// One vehicle's values, from or to its column.
template <class S>
inline void load_lane(S& s, const double* base, std::size_t stride) {
  std::size_t j = 0;
  s.for_each_field([&](double& v) { v = base[stride * j++]; });
}
template <class S>
inline void store_lane(S s, double* base, std::size_t stride) {
  std::size_t j = 0;
  s.for_each_field([&](double& v) { base[stride * j++] = v; });
}

/// Zero for finite values, NaN once any of them is NaN or ±Inf: added into a sticky per-lane word, it
/// records non-finite vehicles without a branch or a mask extraction. (A sum of finite values overflows
/// only beyond 1e307, where a navigation state or IMU sample is meaningless anyway.)
/// Summed into 8 partial sums, not one chain: a serial chain of 37 adds after the last state value would
/// hold retirement while the next step fills the reorder buffer.
template <class... S>
inline Batch nonfinite_probe(S&... s) {
  std::array<Batch, 8> acc;
  std::size_t i = 0;
  const auto add = [&](Batch& v) {
    acc[i % acc.size()] = i < acc.size() ? v : acc[i % acc.size()] + v;
    ++i;
  };
  (s.for_each_field(add), ...);
  for (; i < acc.size(); ++i)
    acc[i] = Batch(0.0);
  return (((acc[0] + acc[1]) + (acc[2] + acc[3])) + ((acc[4] + acc[5]) + (acc[6] + acc[7]))) * Batch(0.0);
}
/// The same test for one vehicle's values: 0.0 or NaN, for the sticky word.
template <class S>
inline double nonfinite_word(S s) {
  bool finite = true;
  s.for_each_field([&](double& v) { finite = finite && std::isfinite(v); });
  return finite ? 0.0 : std::numeric_limits<double>::quiet_NaN();
}
/// What padding lanes (and increments never set) hold: a vehicle resting at the equator, body axes on NED,
/// fed the exact 100 Hz increments of rest. It stays put to rounding for as long as it runs, so padding
/// never produces NaN, Inf or subnormals, whatever the kernel and however long the run.
inline NavState<double> resting_state() {
  return NavState<double>::initial(Quat<double>::identity(), Vec3<double>::zero(), 0.0, 0.0, 0.0);
}
inline Increment<double> resting_increment() {
  constexpr double dt = 0.01;
  // At the equator ω_ie^n = (ω_e, 0, 0) and g_l^n = (0, 0, γ_e); with C_bn = I the body feels exactly that.
  return {Vec3<double>{wgs84::kOmegaE * dt, 0.0, 0.0}, Vec3<double>{0.0, 0.0, -wgs84::kGammaE * dt}, dt};
}

}  // namespace strapbench::batch
