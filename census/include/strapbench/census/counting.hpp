// The operation census (strapbench::census). Counted: a scalar that behaves like double and counts every
// arithmetic operation done on it, so that a kernel's exact operation count per vehicle-step comes from
// instantiating the very template the scalar and batch paths run (no hand count to go stale when kernels
// change).
//
// The kernels are branch-free (both sides of every select are computed), so the count does not depend on
// the data: one step on any valid state gives the count of every step. Negation, copies and selects move
// data but compute nothing, so they are not flops (selects are counted apart).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "strapbench/lane/atan2.hpp"
#include "strapbench/lane/trig.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"

namespace strapbench::bench {

struct OpCounts {
  std::int64_t add = 0, mul = 0, div = 0, sqrt = 0, fma = 0;  ///< add counts subtractions too
  std::int64_t sin = 0, cos = 0, sincos = 0, atan2 = 0, other_math = 0;
  std::int64_t cmp = 0, select = 0;

  /// Flops in the usual sense: + − × ÷ √ one each, a fused multiply-add two. sin_cos is the kernels' own
  /// polynomial, so its flops are included (sincos counts its calls); other transcendentals are apart.
  std::int64_t flops() const { return add + mul + div + sqrt + 2 * fma; }
  std::int64_t transcendentals() const { return sin + cos + sincos + atan2 + other_math; }
  std::string summary() const {
    return std::to_string(flops()) + " flops (" + std::to_string(add) + " add, " + std::to_string(mul) +
           " mul, " + std::to_string(div) + " div, " + std::to_string(sqrt) + " sqrt, " +
           std::to_string(fma) + " fma; " + std::to_string(sincos) + " sin_cos in them) + " +
           std::to_string(sin) + " sin, " + std::to_string(cos) + " cos, " + std::to_string(atan2) +
           " atan2, " + std::to_string(other_math) + " other; " + std::to_string(select) + " select, " +
           std::to_string(cmp) + " cmp";
  }
  bool operator==(const OpCounts&) const = default;
};

/// Where Counted records; reset it, run one step, read it.
inline thread_local OpCounts g_ops;

class Counted {
 public:
  double v = 0.0;

  Counted() = default;
  // Implicit, as double's own literals are: kernels write T(0.5) and mix constants into expressions.
  Counted(double x) : v(x) {}  // NOLINT(google-explicit-constructor)

  Counted& operator+=(Counted o) { return *this = *this + o; }
  Counted& operator-=(Counted o) { return *this = *this - o; }
  Counted& operator*=(Counted o) { return *this = *this * o; }
  Counted& operator/=(Counted o) { return *this = *this / o; }

  friend Counted operator+(Counted a, Counted b) { return ++g_ops.add, Counted(a.v + b.v); }
  friend Counted operator-(Counted a, Counted b) { return ++g_ops.add, Counted(a.v - b.v); }
  friend Counted operator*(Counted a, Counted b) { return ++g_ops.mul, Counted(a.v * b.v); }
  friend Counted operator/(Counted a, Counted b) { return ++g_ops.div, Counted(a.v / b.v); }
  friend Counted operator-(Counted a) { return Counted(-a.v); }
  friend Counted operator+(Counted a) { return a; }

  friend bool operator<(Counted a, Counted b) { return ++g_ops.cmp, a.v < b.v; }
  friend bool operator>(Counted a, Counted b) { return ++g_ops.cmp, a.v > b.v; }
  friend bool operator<=(Counted a, Counted b) { return ++g_ops.cmp, a.v <= b.v; }
  friend bool operator>=(Counted a, Counted b) { return ++g_ops.cmp, a.v >= b.v; }
  friend bool operator==(Counted a, Counted b) { return ++g_ops.cmp, a.v == b.v; }
  friend bool operator!=(Counted a, Counted b) { return ++g_ops.cmp, a.v != b.v; }

  // The functions kernels call unqualified (found here by ADL), as lane.hpp provides them for double/Batch.
  friend Counted sqrt(Counted a) { return ++g_ops.sqrt, Counted(std::sqrt(a.v)); }
  friend Counted fma(Counted a, Counted b, Counted c) {
    return ++g_ops.fma, Counted(std::fma(a.v, b.v, c.v));
  }
  friend Counted mul_add(Counted a, Counted b, Counted c) { return fma(a, b, c); }
  friend Counted mul_sub(Counted a, Counted b, Counted c) { return fma(a, b, -c); }
  friend Counted neg_mul_add(Counted a, Counted b, Counted c) { return fma(-a, b, c); }
  friend Counted sin(Counted a) { return ++g_ops.sin, Counted(std::sin(a.v)); }
  friend Counted cos(Counted a) { return ++g_ops.cos, Counted(std::cos(a.v)); }
  // The kernels' own polynomial sin_cos, so that its arithmetic is counted in the flops like the rest;
  // always the reducing path (the batch pays it whenever one lane of a pack needs it).
  friend std::pair<Counted, Counted> sin_cos(Counted a) {
    ++g_ops.sincos;
    return sin_cos_reduced(a);
  }
  // The extrapolation ratio's general path, its division included (nav/extrapolate.hpp skips it by a
  // uniform branch when the intervals are equal): the census counts what a step may cost, as for sin_cos.
  friend Counted half_interval_ratio(Counted dt, Counted dt_prev) { return Counted(0.5) * dt / dt_prev; }
  friend Counted atan2(Counted y, Counted x) { return ++g_ops.atan2, Counted(std::atan2(y.v, x.v)); }
  // The kernels' own atan2 (lane/atan2.hpp), counted like sin_cos: its arithmetic in the flops.
  friend Counted lane_atan2(Counted y, Counted x) {
    ++g_ops.atan2;
    return atan2_lanes(y, x);
  }
  friend Counted tan(Counted a) { return ++g_ops.other_math, Counted(std::tan(a.v)); }
  friend Counted atan(Counted a) { return ++g_ops.other_math, Counted(std::atan(a.v)); }
  friend Counted asin(Counted a) { return ++g_ops.other_math, Counted(std::asin(a.v)); }
  friend Counted acos(Counted a) { return ++g_ops.other_math, Counted(std::acos(a.v)); }
  friend Counted exp(Counted a) { return ++g_ops.other_math, Counted(std::exp(a.v)); }
  friend Counted log(Counted a) { return ++g_ops.other_math, Counted(std::log(a.v)); }
  friend Counted pow(Counted a, Counted b) { return ++g_ops.other_math, Counted(std::pow(a.v, b.v)); }
  friend Counted cbrt(Counted a) { return ++g_ops.other_math, Counted(std::cbrt(a.v)); }
  friend Counted hypot(Counted a, Counted b) { return ++g_ops.other_math, Counted(std::hypot(a.v, b.v)); }
  // Sign and magnitude operations are one vector instruction each: counted as adds.
  friend Counted abs(Counted a) { return ++g_ops.add, Counted(std::abs(a.v)); }
  friend Counted fabs(Counted a) { return ++g_ops.add, Counted(std::fabs(a.v)); }
  friend Counted min(Counted a, Counted b) { return ++g_ops.add, Counted(std::fmin(a.v, b.v)); }
  friend Counted max(Counted a, Counted b) { return ++g_ops.add, Counted(std::fmax(a.v, b.v)); }
  friend Counted floor(Counted a) { return ++g_ops.add, Counted(std::floor(a.v)); }
  friend bool bit_set(Counted a, int bit) { return ++g_ops.add, strapbench::bit_set(a.v, bit); }
  friend Counted round(Counted a) { return ++g_ops.add, Counted(std::round(a.v)); }
  friend Counted nearbyint(Counted a) { return ++g_ops.add, Counted(std::nearbyint(a.v)); }
  friend Counted copysign(Counted a, Counted b) { return ++g_ops.add, Counted(std::copysign(a.v, b.v)); }

  // Found by argument-dependent lookup from any kernel header, whatever the include order.
  friend Counted select(bool m, Counted a, Counted b) { return ++g_ops.select, m ? a : b; }
  friend bool lane_isfinite(Counted a) { return std::isfinite(a.v); }
  friend double lane_get(Counted a, std::size_t) { return a.v; }
};

inline double value_of(double x) {
  return x;
}
inline double value_of(Counted x) {
  return x.v;
}

/// The same fields in another lane type (NavState, Increment): Counted ↔ double.
template <class To, class From, template <class> class S>
S<To> convert_fields(S<From> src) {
  std::vector<double> vals;
  src.for_each_field([&](From& v) { vals.push_back(value_of(v)); });
  S<To> dst;
  std::size_t j = 0;
  dst.for_each_field([&](To& v) { v = To(vals[j++]); });
  return dst;
}

struct CountedStep {
  OpCounts ops;            ///< the census of this one step
  NavState<double> after;  ///< the state it produced (the same arithmetic as T = double, unfused)
};

/// One step of kernel K instantiated on Counted, from a state and K::kSamples increments.
template <class K>
CountedStep count_step(const NavState<double>& state,
                       std::span<const Increment<double>, std::size_t(K::kSamples)> in) {
  NavState<Counted> s = convert_fields<Counted>(state);
  std::array<Increment<Counted>, K::kSamples> m;
  for (int k = 0; k < K::kSamples; ++k)
    m[k] = convert_fields<Counted>(in[k]);
  g_ops = {};
  K::template step<Counted>(s, std::span<const Increment<Counted>, K::kSamples>(m));
  return {g_ops, convert_fields<double>(s)};
}

/// The census of one step of K for a moving vehicle: any valid state and increments give the same count
/// (the kernels have no data-dependent branch; bench/tests/counting_test.cpp checks it), so this one stands
/// for the kernel in the report and in a plugin's table.
template <class K>
OpCounts census_of() {
  const NavState<double> s =
      NavState<double>::initial(Quat<double>::identity(), Vec3<double>{100.0, 20.0, -1.0}, 0.7, 0.1, 1000.0);
  std::array<Increment<double>, K::kSamples> in;
  for (int k = 0; k < K::kSamples; ++k)
    in[k] = {Vec3<double>{1e-3, -2e-3, 5e-4 * (k + 1)}, Vec3<double>{0.1, 0.05, -0.098}, 0.01};
  return count_step<K>(s, in).ops;
}

}  // namespace strapbench::bench
