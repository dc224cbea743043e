// Structure-of-arrays plumbing of the batch engine: 64-byte aligned storage, and moving one pack of
// vehicles between memory and lane values through `for_each_field`, so that any struct that lists its lane
// values that way (NavState, Increment, and whatever fields they grow) is stored without edits here.
#pragma once

#include <cstddef>
#include <cstdlib>
#include <new>
#include <vector>

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/lane/lane.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"

namespace strapbench::batch {

/// Vehicles per pack: one lane each.
inline constexpr std::size_t kPack = kLanes<Batch>;
/// Every row of a structure of arrays starts on a cache line (and a whole AVX-512 register).
inline constexpr std::size_t kAlignBytes = 64;

/// std::allocator with 64-byte alignment, so that std::vector can hold the arrays (copy, move, RAII).
template <class V>
struct AlignedAllocator {
  using value_type = V;
  AlignedAllocator() = default;
  template <class U>
  AlignedAllocator(const AlignedAllocator<U>&) noexcept {}
  V* allocate(std::size_t n) {
    return static_cast<V*>(::operator new (n * sizeof(V), std::align_val_t{kAlignBytes}));
  }
  void deallocate(V* p, std::size_t) noexcept { ::operator delete (p, std::align_val_t{kAlignBytes}); }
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

/// Row stride [doubles] for `vehicles` lanes: whole packs, and never a multiple of 4 KiB, so that the rows
/// of one pack do not all fall into the same L1 set (22 rows against 12 ways would evict each other).
inline std::size_t row_stride(std::size_t vehicles) {
  std::size_t stride = packs_for(vehicles) * kPack;
  if (stride % 512 == 0)
    stride += kPack;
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

/// Zero for a finite state, NaN once any of its values is NaN or ±Inf: added into a sticky per-lane word
/// after every step, it records non-finite vehicles without a branch or a mask extraction. (A sum of
/// finite values overflows only beyond 1e307, where the state is meaningless anyway.)
template <class S>
inline Batch nonfinite_probe(S& s) {
  Batch sum(0.0);
  s.for_each_field([&](Batch& v) { sum += v; });
  return sum * Batch(0.0);
}

/// What padding lanes (and increments never set) hold: a vehicle resting at the equator, body axes on NED,
/// fed the exact 100 Hz increments of rest. It stays put to rounding for as long as it runs, so padding
/// never produces NaN, Inf or subnormals, whatever the kernel and however long the run.
inline NavState<double> resting_state() {
  return NavState<double>::initial(Quat<double>::identity(), Vec3<double>::zero(), 0.0, 0.0, 0.0);
}
inline Increment<double> resting_increment() {
  constexpr double dt = 0.01;
  // At the equator ω_ie^n = (ω_e, 0, 0) and g_l^n = (0, 0, γ_a); with C_bn = I the body feels exactly that.
  return {Vec3<double>{wgs84::kOmegaE * dt, 0.0, 0.0}, Vec3<double>{0.0, 0.0, -wgs84::kGammaA * dt}, dt};
}

}  // namespace strapbench::batch
