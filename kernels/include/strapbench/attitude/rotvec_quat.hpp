// Rotation vector → quaternion q = (cos(x/2), sin(x/2)/x · ϕ), x = |ϕ|: exact and the truncated series
// embedded code uses to avoid sin/cos. The attitude update normalizes the product every update, so a
// truncation shows as an error of the rotation angle about ϕ, not as a loss of norm.
#pragma once

#include "strapbench/lane/quat.hpp"

namespace strapbench::rotvec {

/// The coefficients' full Taylor series (to (x/2)^32, quat_from_rotvec_series): exact to rounding for
/// |ϕ| ≤ 2π, i.e. for any update an IMU can deliver; no error.
struct Exact {
  template <class T>
  static Quat<T> quat(const Vec3<T>& phi) {
    return quat_from_rotvec_series(phi);
  }
};

/// q ≈ (1 − x²/8, ϕ/2). After normalization tan(θ/2) = (x/2)/(1 − x²/8): angle error θ − x = x³/24 + O(x⁵)
/// per update, so a drift ∝ h² wherever ϕ keeps a direction (Savage, JGCD 21(1), 1998).
struct Series2 {
  static constexpr int kOrder = 2;
  template <class T>
  static Quat<T> quat(const Vec3<T>& phi) {
    const T x2 = norm2(phi);
    const T c = T(1.0) - T(1.0 / 8.0) * x2;
    return {c, T(0.5) * phi.x, T(0.5) * phi.y, T(0.5) * phi.z};
  }
};

/// q ≈ (1 − x²/8 + x⁴/384, (1/2 − x²/48) ϕ). Angle error −x⁵/1920 + O(x⁷) per update: drift ∝ h⁴.
struct Series4 {
  static constexpr int kOrder = 4;
  template <class T>
  static Quat<T> quat(const Vec3<T>& phi) {
    const T x2 = norm2(phi);
    const T c = T(1.0) + x2 * (T(-1.0 / 8.0) + x2 * T(1.0 / 384.0));
    const T s = T(0.5) - x2 * T(1.0 / 48.0);
    return {c, s * phi.x, s * phi.y, s * phi.z};
  }
};

}  // namespace strapbench::rotvec
