// Jet<T, N>: a truncated Taylor series in one variable (time), forward-mode automatic differentiation.
// c[k] = f^(k)(t0) / k!. Arithmetic and the elementary functions propagate all N+1 coefficients exactly
// (Griewank & Walther, "Evaluating Derivatives", 2nd ed., §13.2, the Taylor recurrences). T is the scalar
// (Real) or itself a Jet: nesting gives derivatives of derivatives with full information, e.g. the tangent
// dP/ds of a path evaluated at s = s(t), still as a jet in t.
//
// The scalar is long double (64-bit mantissa on x86): a motion's phases Ω·t reach 1e4–1e5 rad after
// minutes, and in double their rounding (≈ 1e-16·Ω·t) would perturb increments by ~1e-12 relative.
// Transcendental functions reduce their argument in long double and finish in double plus a first-order
// residual correction, which keeps the result at double accuracy at a fraction of sinl's cost.
#pragma once

#include <cmath>
#include <type_traits>
#include <utility>

namespace strapbench::reference {

using Real = long double;

// ---------------------------------------------------------------------------------------------------------
// Real-level primitives (declared before the Jet templates, which call them unqualified).

inline constexpr Real kPi = 3.141592653589793238462643383279502884L;
inline constexpr Real kTwoPi = 2.0L * kPi;
// 2π in three parts for Cody–Waite reduction (≈ 128 bits in all): the high part has 32 significant bits, so
// k·hi is exact for |k| < 2^32; the others carry the bits that 2π's own long double rounding would lose.
inline constexpr Real kTwoPiHi = 3373259426.0L * 0x1p-29L;
inline constexpr Real kTwoPiMid = 9629550130899814958.0L * 0x1p-95L;
inline constexpr Real kTwoPiLo = 3.39137106414756e-31L;

/// sin and cos with the argument reduced to [−π, π] in long double; finished in double with the residual
/// r − (double)r as a first-order correction (its square is below 1e-32).
inline std::pair<Real, Real> sin_cos(Real x) {
  Real r = x;
  if (!(x >= -kPi && x <= kPi)) {
    // Round to nearest by truncation of ±0.5 offsets: nearbyintl saves and restores the FP environment and
    // cost more than the rest of this function.
    const Real q = x / kTwoPi;
    const Real k = static_cast<Real>(static_cast<long long>(q + (q >= 0 ? 0.5L : -0.5L)));
    r = ((x - k * kTwoPiHi) - k * kTwoPiMid) - k * kTwoPiLo;
  }
  const double rd = static_cast<double>(r);
  const Real rl = r - rd;
  const Real s = std::sin(rd), c = std::cos(rd);
  return {s + c * rl, c - s * rl};
}
inline Real sin(Real x) {
  return sin_cos(x).first;
}
inline Real cos(Real x) {
  return sin_cos(x).second;
}
inline Real sqrt(Real x) {
  return std::sqrt(x);
}  // hardware, exact to long double
inline Real exp(Real x) {
  const double xd = static_cast<double>(x);
  return std::exp(xd) * (1.0L + (x - xd));
}
inline Real log(Real x) {
  return std::log(static_cast<double>(x)) + (x - static_cast<double>(x)) / x;
}
inline Real tanh(Real x) {
  const double xd = static_cast<double>(x);
  const Real t = std::tanh(xd);
  return t + (1.0L - t * t) * (x - xd);
}
inline Real atan(Real x) {
  const double xd = static_cast<double>(x);
  return std::atan(xd) + (x - xd) / (1.0L + x * x);
}
inline Real atanh(Real x) {
  const double xd = static_cast<double>(x);
  return std::atanh(xd) + (x - xd) / (1.0L - x * x);
}
inline Real atan2(Real y, Real x) {
  const double yd = static_cast<double>(y), xd = static_cast<double>(x);
  // First-order correction for the parts of x and y that double cannot hold.
  return std::atan2(yd, xd) + (xd * (y - yd) - yd * (x - xd)) / (x * x + y * y);
}
inline Real log1p(Real x) {
  const double xd = static_cast<double>(x);
  return std::log1p(xd) + (x - xd) / (1.0L + x);
}
/// 1 − tanh²x without the cancellation of that form for large |x|: 4e/(1 + e)², e = exp(−2|x|).
inline Real sech2(Real x) {
  const Real e = exp(-2 * (x < 0 ? -x : x));
  return 4 * e / ((1 + e) * (1 + e));
}
inline Real value(Real x) {
  return x;
}

// ---------------------------------------------------------------------------------------------------------

template <class T, int N>
struct Jet {
  static_assert(N >= 0, "a jet's order N is the number of derivatives carried: not negative");
  T c[N + 1]{};

  Jet() = default;
  template <class S>
  requires std::is_arithmetic_v<S> Jet(
      S v) {  // NOLINT: implicit, so that constants mix with jets in generic formulas
    c[0] = T(v);
  }
  Jet(const T& v) requires(!std::is_arithmetic_v<T>) { c[0] = v; }
  /// The independent variable at t: value t, derivative 1.
  static Jet variable(const T& t) {
    Jet j;
    j.c[0] = t;
    if constexpr (N >= 1)
      j.c[1] = T(1);
    return j;
  }
  /// The k-th derivative (k ≤ N) as a T.
  T derivative(int k) const {
    Real f = 1;
    for (int i = 2; i <= k; ++i)
      f *= i;
    return c[k] * f;
  }

  Jet& operator+=(const Jet& o) {
    for (int k = 0; k <= N; ++k)
      c[k] += o.c[k];
    return *this;
  }
  Jet& operator-=(const Jet& o) {
    for (int k = 0; k <= N; ++k)
      c[k] -= o.c[k];
    return *this;
  }
};

template <class X>
struct IsJet : std::false_type {};
template <class T, int N>
struct IsJet<Jet<T, N>> : std::true_type {};

template <class T, int N>
inline Real value(const Jet<T, N>& x) {
  return value(x.c[0]);
}

/// d/dt as a jet of the same type; its top coefficient is unknown and set to zero (use only up to N−1).
template <class T, int N>
inline Jet<T, N> shift_derivative(const Jet<T, N>& a) {
  Jet<T, N> d;
  for (int k = 0; k < N; ++k)
    d.c[k] = a.c[k + 1] * Real(k + 1);
  return d;
}

// --- arithmetic ---
template <class T, int N>
inline Jet<T, N> operator-(const Jet<T, N>& a) {
  Jet<T, N> r;
  for (int k = 0; k <= N; ++k)
    r.c[k] = -a.c[k];
  return r;
}
template <class T, int N>
inline Jet<T, N> operator+(Jet<T, N> a, const Jet<T, N>& b) {
  return a += b;
}
template <class T, int N>
inline Jet<T, N> operator-(Jet<T, N> a, const Jet<T, N>& b) {
  return a -= b;
}
template <class T, int N>
inline Jet<T, N> operator*(const Jet<T, N>& a, const Jet<T, N>& b) {
  Jet<T, N> r;
  for (int k = 0; k <= N; ++k) {
    T s = a.c[0] * b.c[k];
    for (int j = 1; j <= k; ++j)
      s += a.c[j] * b.c[k - j];
    r.c[k] = s;
  }
  return r;
}
template <class T, int N>
inline Jet<T, N> operator/(const Jet<T, N>& a, const Jet<T, N>& b) {
  Jet<T, N> q;
  const T inv = T(1) / b.c[0];
  for (int k = 0; k <= N; ++k) {
    T s = a.c[k];
    for (int j = 1; j <= k; ++j)
      s -= b.c[j] * q.c[k - j];
    q.c[k] = s * inv;
  }
  return q;
}
// With a plain number (any arithmetic type) or with the coefficient type T of a nested jet.
template <class T, int N, class S>
requires(std::is_arithmetic_v<S> || std::is_same_v<S, T>) inline Jet<T, N> operator*(const Jet<T, N>& a,
                                                                                     const S& s) {
  Jet<T, N> r;
  for (int k = 0; k <= N; ++k)
    r.c[k] = a.c[k] * s;
  return r;
}
template <class T, int N, class S>
requires(std::is_arithmetic_v<S> || std::is_same_v<S, T>) inline Jet<T, N> operator*(const S& s,
                                                                                     const Jet<T, N>& a) {
  return a * s;
}
template <class T, int N, class S>
requires(std::is_arithmetic_v<S> || std::is_same_v<S, T>) inline Jet<T, N> operator/(const Jet<T, N>& a,
                                                                                     const S& s) {
  return a * (T(1) / T(s));
}
template <class T, int N, class S>
requires(std::is_arithmetic_v<S> || std::is_same_v<S, T>) inline Jet<T, N> operator/(const S& s,
                                                                                     const Jet<T, N>& a) {
  return Jet<T, N>(T(s)) / a;
}
template <class T, int N, class S>
requires(std::is_arithmetic_v<S> || std::is_same_v<S, T>) inline Jet<T, N> operator+(Jet<T, N> a,
                                                                                     const S& s) {
  a.c[0] += T(s);
  return a;
}
template <class T, int N, class S>
requires(std::is_arithmetic_v<S> || std::is_same_v<S, T>) inline Jet<T, N> operator+(const S& s,
                                                                                     Jet<T, N> a) {
  a.c[0] += T(s);
  return a;
}
template <class T, int N, class S>
requires(std::is_arithmetic_v<S> || std::is_same_v<S, T>) inline Jet<T, N> operator-(Jet<T, N> a,
                                                                                     const S& s) {
  a.c[0] -= T(s);
  return a;
}
template <class T, int N, class S>
requires(std::is_arithmetic_v<S> || std::is_same_v<S, T>) inline Jet<T, N> operator-(const S& s,
                                                                                     const Jet<T, N>& a) {
  Jet<T, N> r = -a;
  r.c[0] += T(s);
  return r;
}
template <class T, int N>
inline bool operator<(const Jet<T, N>& a, const Jet<T, N>& b) {
  return value(a) < value(b);
}

// --- elementary functions: Taylor recurrences. Each uses y' = g·a' for a known jet g, i.e.
//     y_k = (1/k) Σ_{j=1..k} j a_j g_{k−j}, with g either independent of y or needing only y_0..y_{k−1}. ---

template <class T, int N>
inline std::pair<Jet<T, N>, Jet<T, N>> sin_cos(const Jet<T, N>& a) {
  Jet<T, N> s, c;
  auto [s0, c0] = sin_cos(a.c[0]);
  s.c[0] = s0;
  c.c[0] = c0;
  for (int k = 1; k <= N; ++k) {
    T ss = a.c[1] * c.c[k - 1], cc = a.c[1] * s.c[k - 1];
    for (int j = 2; j <= k; ++j) {
      const T ja = a.c[j] * Real(j);
      ss += ja * c.c[k - j];
      cc += ja * s.c[k - j];
    }
    s.c[k] = ss * (1.0L / k);
    c.c[k] = cc * (-1.0L / k);
  }
  return {s, c};
}
template <class T, int N>
inline Jet<T, N> sin(const Jet<T, N>& a) {
  return sin_cos(a).first;
}
template <class T, int N>
inline Jet<T, N> cos(const Jet<T, N>& a) {
  return sin_cos(a).second;
}
template <class T, int N>
inline Jet<T, N> sqrt(const Jet<T, N>& a) {
  Jet<T, N> r;
  r.c[0] = sqrt(a.c[0]);
  const T inv2 = T(0.5) / r.c[0];
  for (int k = 1; k <= N; ++k) {
    T s = a.c[k];
    for (int j = 1; j < k; ++j)
      s -= r.c[j] * r.c[k - j];
    r.c[k] = s * inv2;
  }
  return r;
}
/// Coefficient k of y where y' = g · a' (the chain rule on Taylor coefficients):
/// y_k = (1/k) Σ_{j=1..k} j a_j g_{k−j}. It reads g only up to k − 1, so g may be y itself (exp) or be
/// filled alongside y (tanh). Shared by exp, tanh, log1p, atan and atanh.
template <class T, int N>
inline T chain_coefficient(const Jet<T, N>& a, const Jet<T, N>& g, int k) {
  T s = a.c[1] * g.c[k - 1];
  for (int j = 2; j <= k; ++j)
    s += a.c[j] * Real(j) * g.c[k - j];
  return s * (1.0L / k);
}
template <class T, int N>
inline Jet<T, N> exp(const Jet<T, N>& a) {
  Jet<T, N> e;
  e.c[0] = exp(a.c[0]);
  for (int k = 1; k <= N; ++k) {
    e.c[k] = chain_coefficient(a, e, k);
  }
  return e;
}
template <class T, int N>
inline Jet<T, N> log(const Jet<T, N>& a) {
  Jet<T, N> l;
  l.c[0] = log(a.c[0]);
  const T inv = T(1) / a.c[0];
  for (int k = 1; k <= N; ++k) {
    T s = a.c[k];
    for (int j = 1; j < k; ++j)
      s -= l.c[j] * a.c[k - j] * (Real(j) / k);
    l.c[k] = s * inv;
  }
  return l;
}
/// y = tanh a, y' = (1 − y²) a'.
template <class T, int N>
inline Jet<T, N> tanh(const Jet<T, N>& a) {
  Jet<T, N> y, g;  // g = 1 − y², filled as far as known
  y.c[0] = tanh(a.c[0]);
  if constexpr (std::is_same_v<T, Real>) {
    g.c[0] = sech2(a.c[0]);  // exact to rounding where tanh saturates
  } else {
    g.c[0] = T(1) - y.c[0] * y.c[0];
  }
  for (int k = 1; k <= N; ++k) {
    y.c[k] = chain_coefficient(a, g, k);
    T yy = y.c[0] * y.c[k];
    for (int j = 1; j <= k; ++j)
      yy += y.c[j] * y.c[k - j];
    g.c[k] = -yy;
  }
  return y;
}
/// y = log(1 + a), y' = a' / (1 + a): accurate for small a, where log(1 + a) would round 1 + a.
template <class T, int N>
inline Jet<T, N> log1p(const Jet<T, N>& a) {
  const Jet<T, N> g = Jet<T, N>(1) / (Jet<T, N>(1) + a);
  Jet<T, N> y;
  y.c[0] = log1p(a.c[0]);
  for (int k = 1; k <= N; ++k) {
    y.c[k] = chain_coefficient(a, g, k);
  }
  return y;
}
/// y = atan a, y' = a' / (1 + a²).
template <class T, int N>
inline Jet<T, N> atan(const Jet<T, N>& a) {
  const Jet<T, N> g = Jet<T, N>(1) / (Jet<T, N>(1) + a * a);
  Jet<T, N> y;
  y.c[0] = atan(a.c[0]);
  for (int k = 1; k <= N; ++k) {
    y.c[k] = chain_coefficient(a, g, k);
  }
  return y;
}
/// y = atanh a, y' = a' / (1 − a²).
template <class T, int N>
inline Jet<T, N> atanh(const Jet<T, N>& a) {
  const Jet<T, N> g = Jet<T, N>(1) / (Jet<T, N>(1) - a * a);
  Jet<T, N> y;
  y.c[0] = atanh(a.c[0]);
  for (int k = 1; k <= N; ++k) {
    y.c[k] = chain_coefficient(a, g, k);
  }
  return y;
}
/// z = atan2(y, x), z' = (x y' − y x') / (x² + y²): well defined wherever (x, y) ≠ 0, with no branch in the
/// derivatives (the value's 2π cut does not reach them).
template <class T, int N>
inline Jet<T, N> atan2(const Jet<T, N>& y, const Jet<T, N>& x) {
  const Jet<T, N> g = (x * shift_derivative(y) - y * shift_derivative(x)) / (x * x + y * y);  // valid to N−1
  Jet<T, N> z;
  z.c[0] = atan2(y.c[0], x.c[0]);
  for (int k = 1; k <= N; ++k)
    z.c[k] = g.c[k - 1] * (1.0L / k);
  return z;
}

/// f evaluated on a jet of order K around the value t (any scalar or jet type S): the Taylor coefficients
/// of f at t, each an S. taylor<1>(f, s).c[1] is f'(s) carrying all of s's own derivatives.
template <int K, class F, class S>
inline auto taylor(F&& f, const S& t) {
  return f(Jet<S, K>::variable(t));
}

}  // namespace strapbench::reference
