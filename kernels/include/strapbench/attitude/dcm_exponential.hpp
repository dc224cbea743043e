// The DCM of a rotation vector, exp([ϕ×]) = I + a [ϕ×] + b [ϕ×]², exactly (Rodrigues: a = sin x / x,
// b = (1 − cos x)/x²) or truncated as embedded code does, and re-orthonormalization.
// Truncating the series at [ϕ×]^p leaves an error O(x^{p+1}) per update both in the rotation angle and in
// orthogonality (Savage, JGCD 21(1), 1998; Titterton & Weston, Strapdown Inertial
// Navigation Technology, 2nd ed., 2004).
#pragma once

#include "strapbench/lane/mat3.hpp"
#include "strapbench/lane/trig.hpp"

namespace strapbench::dcm {

/// I + a [ϕ×] + b [ϕ×]², with [ϕ×]² = ϕϕᵀ − x² I written out.
template <class T>
inline Mat3<T> exp_skew(const Vec3<T>& phi, const T& a, const T& b) {
  const T x2 = norm2(phi);
  const T d = mul_add(-b, x2, T(1.0));
  const Vec3<T> ap = a * phi;
  const Vec3<T> bp = b * phi;
  const T bxy = bp.x * phi.y, bxz = bp.x * phi.z, byz = bp.y * phi.z;
  return {{{mul_add(bp.x, phi.x, d), bxy - ap.z, bxz + ap.y},
           {bxy + ap.z, mul_add(bp.y, phi.y, d), byz - ap.x},
           {bxz - ap.y, byz + ap.x, mul_add(bp.z, phi.z, d)}}};
}

/// Exact Rodrigues matrix.
struct Rodrigues {
  static constexpr int kOrder = 99;  ///< no truncation error
  template <class T>
  static Mat3<T> matrix(const Vec3<T>& phi) {
    const auto [a, b] = sinc_cosc(norm2(phi));
    return exp_skew(phi, a, b);
  }
};

/// I + [ϕ×]: norm error x²/2 and angle error O(x³) per update: drift ∝ h².
struct Order1 {
  static constexpr int kOrder = 2;
  template <class T>
  static Mat3<T> matrix(const Vec3<T>& phi) {
    return exp_skew(phi, T(1.0), T(0.0));
  }
};

/// I + [ϕ×] + ½[ϕ×]²: the [ϕ×] coefficient still misses −x²/6, so the angle error is O(x³): drift ∝ h².
struct Order2 {
  static constexpr int kOrder = 2;
  template <class T>
  static Mat3<T> matrix(const Vec3<T>& phi) {
    return exp_skew(phi, T(1.0), T(0.5));
  }
};

/// I + (1 − x²/6)[ϕ×] + ½[ϕ×]²: angle error O(x⁵), orthogonality error O(x⁴) per update; drift ∝ h⁴.
struct Order3 {
  static constexpr int kOrder = 4;
  template <class T>
  static Mat3<T> matrix(const Vec3<T>& phi) {
    return exp_skew(phi, T(1.0) - T(1.0 / 6.0) * norm2(phi), T(0.5));
  }
};

/// One Newton step towards the nearest orthogonal matrix, C ← C − ½(C Cᵀ − I) C: an orthogonality error ε
/// becomes O(ε²) (Titterton & Weston, 2nd ed., 2004; Savage, JGCD 21(1), 1998).
template <class T>
inline Mat3<T> orthonormalized(const Mat3<T>& C) {
  const Mat3<T> CCt = C * transpose(C);
  const Mat3<T> E = CCt * C;
  Mat3<T> out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      out.m[r][c] = mul_sub(T(1.5), C.m[r][c], T(0.5) * E.m[r][c]);
  return out;
}

}  // namespace strapbench::dcm
