// atan2 on the lane type: one source for double and xsimd::batch<double>, each lane's value its own
// arithmetic, so a batch lane equals the scalar result bit for bit on every architecture. It replaces
// std::atan2 (glibc picks an FMA or a plain variant at run time) and xsimd::atan2 (its own algorithm, other
// bits) where a kernel or a navigation output needs an angle from two components.
//
// Method: fdlibm's s_atan.c (Sun Microsystems, 1993): t = min(|y|, |x|) / max(|y|, |x|) in [0, 1], reduced
// to |t'| < 7/16 about 0, 1/2 or 1 (atan t = atan c + atan((t − c)/(1 + c t))), then fdlibm's degree-22
// odd minimax polynomial (|error| < 2^−58.3 on [0, 7/16]) and its split constants atan c = hi + lo; the
// octant and quadrant from the swap and the signs, with π/2 and π as hi + lo. Branch-free: the reduction is
// chosen per lane by selects and costs one division more than the ratio.
// Error ≤ 2 ulp (kernels/tests/trig_test.cpp measures it against long double atan2l). atan2(0, 0) = 0;
// signed zeros count as +0 (x = −0 gives 0, not π); NaN in either argument gives NaN.
#pragma once

#include <cmath>

#include "strapbench/lane/lane.hpp"

namespace strapbench {

namespace atan2_detail {
// fdlibm s_atan.c: atan(1/2) and atan(1), each as hi + lo.
inline constexpr double kAtanHalfHi = 4.63647609000806093515e-01, kAtanHalfLo = 2.26987774529616870924e-17;
inline constexpr double kAtanOneHi = 7.85398163397448278999e-01, kAtanOneLo = 3.06161699786838301793e-17;
inline constexpr double kAT[11] = {
    3.33333333333329318027e-01,  -1.99999999998764832476e-01, 1.42857142725034663711e-01,
    -1.11111104054623557880e-01, 9.09088713343650656196e-02,  -7.69187620504482999495e-02,
    6.66107313738753120669e-02,  -5.83357013379057348645e-02, 4.97687799461593236017e-02,
    -3.65315727442169155270e-02, 1.62858201153657823623e-02};
// π/2 and π as hi + lo (fdlibm e_atan2.c's pi_lo; π/2's low part is half of it).
inline constexpr double kPio2Hi = 1.57079632679489655800e+00, kPio2Lo = 6.12323399573676603587e-17;
inline constexpr double kPiHi = 3.14159265358979311600e+00, kPiLo = 1.2246467991473531772e-16;
}  // namespace atan2_detail

/// atan2(y, x) in (−π, π] for double and Batch: see the file comment for the method and its error.
template <class T>
inline T atan2_lanes(const T& y, const T& x) {
  using namespace atan2_detail;
  using std::abs;
  const T ax = abs(x), ay = abs(y);
  const auto swapped = ay > ax;  // the angle from the y axis, then π/2 minus it
  const T num = select(swapped, ax, ay), den = select(swapped, ay, ax);
  const T t = num / select(den == T(0.0), T(1.0), den);  // in [0, 1]; 0 for (0, 0)
  // Reduction about c = 0, 1/2 or 1 (fdlibm's intervals [0, 7/16), [7/16, 11/16), [11/16, 1]).
  const auto about_half = t >= T(0.4375), about_one = t >= T(0.6875);
  const T r = select(about_one, t - T(1.0), select(about_half, mul_add(T(2.0), t, T(-1.0)), t)) /
              select(about_one, t + T(1.0), select(about_half, t + T(2.0), T(1.0)));
  const T hi = select(about_one, T(kAtanOneHi), select(about_half, T(kAtanHalfHi), T(0.0)));
  const T lo = select(about_one, T(kAtanOneLo), select(about_half, T(kAtanHalfLo), T(0.0)));
  // atan r = r − r (s1 + s2), s1 the even-indexed terms in z = r², s2 the odd ones (fdlibm's split).
  const T z = r * r, w = z * z;
  const T s1 =
      z * mul_add(w,
                  mul_add(w, mul_add(w, mul_add(w, mul_add(w, T(kAT[10]), T(kAT[8])), T(kAT[6])), T(kAT[4])),
                          T(kAT[2])),
                  T(kAT[0]));
  const T s2 = w * mul_add(w, mul_add(w, mul_add(w, mul_add(w, T(kAT[9]), T(kAT[7])), T(kAT[5])), T(kAT[3])),
                           T(kAT[1]));
  const T a = hi - ((r * (s1 + s2) - lo) - r);  // atan t in [0, π/4]
  const T octant = select(swapped, T(kPio2Hi) - (a - T(kPio2Lo)), a);
  const T quadrant = select(x < T(0.0), T(kPiHi) - (octant - T(kPiLo)), octant);
  return select(y < T(0.0), -quadrant, quadrant);
}

/// The lane types' atan2 through one name: double and Batch take atan2_lanes. Any other type keeps its own
/// atan2 (found by argument-dependent lookup): the reference generator's long double takes libm's atan2l,
/// which has no per-CPU variants and is more precise than double; bench's counting type counts its ops.
inline double lane_atan2(double y, double x) {
  return atan2_lanes(y, x);
}
template <class A>
inline xsimd::batch<double, A> lane_atan2(const xsimd::batch<double, A>& y,
                                          const xsimd::batch<double, A>& x) {
  return atan2_lanes(y, x);
}
template <class T>
inline T lane_atan2(const T& y, const T& x) {
  using std::atan2;
  return atan2(y, x);
}

}  // namespace strapbench
