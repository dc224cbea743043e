// The divider experiment of issue 14: how much of a batched step the divisions and square roots cost on
// this CPU, measured on the kernel itself. ProbeLane<kDiv, kSqrt> is xsimd::batch<double> with, when asked,
// every division a / b replaced by a · r(b), r(b) ≈ 1/b, and every square root by an estimate of √x, each
// one integer subtraction or shift-and-add on the bit pattern (the classic magic-constant estimates, within
// ~12% and ~4%), every other operation the batch's own. The kernel source is the catalogue's, unchanged;
// its values stay within those percentages, so the step takes the same paths (sin_cos's reduction, the
// uniform fast paths) and the difference in time is the divider's share. Timing only: not navigation.
#pragma once

#include <cstdint>
#include <utility>

#include "strapbench/lane/lane.hpp"
#include "strapbench/lane/trig.hpp"

namespace strapbench::bench {

template <bool kDiv, bool kSqrt>
struct ProbeMask {
  Batch::batch_bool_type m;
  friend ProbeMask operator&(const ProbeMask& a, const ProbeMask& b) { return {a.m & b.m}; }
  friend ProbeMask operator|(const ProbeMask& a, const ProbeMask& b) { return {a.m | b.m}; }
  friend ProbeMask operator!=(const ProbeMask& a, const ProbeMask& b) { return {a.m != b.m}; }
  friend ProbeMask operator==(const ProbeMask& a, const ProbeMask& b) { return {a.m == b.m}; }
  friend ProbeMask operator!(const ProbeMask& a) { return {!a.m}; }
  friend bool all_lanes(const ProbeMask& a) { return xsimd::all(a.m); }
};

template <bool kDiv, bool kSqrt>
struct ProbeLane {
  using Mask = ProbeMask<kDiv, kSqrt>;
  Batch v;

  ProbeLane() = default;
  ProbeLane(double x) : v(x) {}  // NOLINT(google-explicit-constructor): kernels write T(0.5)
  explicit ProbeLane(const Batch& b) : v(b) {}

  /// 1/b within ~12%: 0x7FDE6238DA3C2118 − bits(b) (Lomont's constant for double).
  static Batch recip_estimate(const Batch& b) {
    using I = xsimd::batch<std::int64_t, Batch::arch_type>;
    return xsimd::bitwise_cast<Batch>(I(std::int64_t(0x7FDE6238DA3C2118)) - xsimd::bitwise_cast<I>(b));
  }
  /// √x within ~4%: (bits(x) >> 1) + 0x1FF7A3BEA91D9B1B.
  static Batch sqrt_estimate(const Batch& x) {
    using I = xsimd::batch<std::int64_t, Batch::arch_type>;
    return xsimd::bitwise_cast<Batch>((xsimd::bitwise_cast<I>(x) >> 1) + I(std::int64_t(0x1FF7A3BEA91D9B1B)));
  }

#define STRAPBENCH_PROBE_OP(op)                                          \
  friend ProbeLane operator op(const ProbeLane& a, const ProbeLane& b) { \
    return ProbeLane(a.v op b.v);                                        \
  }                                                                      \
  ProbeLane& operator op##=(const ProbeLane& b) {                        \
    return *this = *this op b;                                           \
  }
  STRAPBENCH_PROBE_OP(+)
  STRAPBENCH_PROBE_OP(-)
  STRAPBENCH_PROBE_OP(*)
#undef STRAPBENCH_PROBE_OP
  friend ProbeLane operator/(const ProbeLane& a, const ProbeLane& b) {
    if constexpr (kDiv)
      return ProbeLane(a.v * recip_estimate(b.v));
    else
      return ProbeLane(a.v / b.v);
  }
  ProbeLane& operator/=(const ProbeLane& b) {
    return *this = *this / b;
  }
  friend ProbeLane operator-(const ProbeLane& a) {
    return ProbeLane(-a.v);
  }
#define STRAPBENCH_PROBE_CMP(op)                                    \
  friend Mask operator op(const ProbeLane& a, const ProbeLane& b) { \
    return {a.v op b.v};                                            \
  }
  STRAPBENCH_PROBE_CMP(<)
  STRAPBENCH_PROBE_CMP(>)
  STRAPBENCH_PROBE_CMP(<=)
  STRAPBENCH_PROBE_CMP(>=)
  STRAPBENCH_PROBE_CMP(==)
  STRAPBENCH_PROBE_CMP(!=)
#undef STRAPBENCH_PROBE_CMP

  friend ProbeLane select(const Mask& m, const ProbeLane& a, const ProbeLane& b) {
    return ProbeLane(xsimd::select(m.m, a.v, b.v));
  }
  friend ProbeLane mul_add(const ProbeLane& a, const ProbeLane& b, const ProbeLane& c) {
    return ProbeLane(strapbench::mul_add(a.v, b.v, c.v));
  }
  friend ProbeLane mul_sub(const ProbeLane& a, const ProbeLane& b, const ProbeLane& c) {
    return ProbeLane(strapbench::mul_sub(a.v, b.v, c.v));
  }
  friend ProbeLane neg_mul_add(const ProbeLane& a, const ProbeLane& b, const ProbeLane& c) {
    return ProbeLane(strapbench::neg_mul_add(a.v, b.v, c.v));
  }
  friend ProbeLane sqrt(const ProbeLane& a) {
    if constexpr (kSqrt)
      return ProbeLane(sqrt_estimate(a.v));
    else
      return ProbeLane(xsimd::sqrt(a.v));
  }
  friend ProbeLane abs(const ProbeLane& a) {
    return ProbeLane(xsimd::abs(a.v));
  }
  friend Mask bit_set(const ProbeLane& a, int bit) {
    return {strapbench::bit_set(a.v, bit)};
  }
  friend Mask lane_isfinite(const ProbeLane& a) {
    return {xsimd::isfinite(a.v)};
  }
  friend std::pair<ProbeLane, ProbeLane> sin_cos(const ProbeLane& x) {
    return sin_cos_lanes(x);
  }
};

}  // namespace strapbench::bench
