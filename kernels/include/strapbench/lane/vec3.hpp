// Vec3<T>: a 3-vector over the lane type. Plain aggregate so that a state made of these stays a flat set of
// T values (the batch engine stores each field as its own array).
#pragma once

#include "strapbench/lane/lane.hpp"

namespace strapbench {

template <class T>
struct Vec3 {
  T x, y, z;

  static Vec3 zero() { return {T(0.0), T(0.0), T(0.0)}; }

  Vec3& operator+=(const Vec3& o) {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  Vec3& operator-=(const Vec3& o) {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  Vec3& operator*=(const T& s) {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
};

template <class T>
inline Vec3<T> operator+(Vec3<T> a, const Vec3<T>& b) {
  return a += b;
}
template <class T>
inline Vec3<T> operator-(Vec3<T> a, const Vec3<T>& b) {
  return a -= b;
}
template <class T>
inline Vec3<T> operator-(const Vec3<T>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class T>
inline Vec3<T> operator*(const std::type_identity_t<T>& s, const Vec3<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
inline Vec3<T> operator*(const Vec3<T>& a, const std::type_identity_t<T>& s) {
  return s * a;
}
// Sums of products fuse explicitly (mul_add): the build does not contract (kernels/README.md, the
// floating-point rule), and these are the kernels' most frequent operations.
template <class T>
inline T dot(const Vec3<T>& a, const Vec3<T>& b) {
  return mul_add(a.x, b.x, mul_add(a.y, b.y, a.z * b.z));
}
template <class T>
inline Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {mul_sub(a.y, b.z, a.z * b.y), mul_sub(a.z, b.x, a.x * b.z), mul_sub(a.x, b.y, a.y * b.x)};
}
/// s·a + b per component, each rounded once.
template <class T>
inline Vec3<T> mul_add(const std::type_identity_t<T>& s, const Vec3<T>& a, const Vec3<T>& b) {
  return {mul_add(s, a.x, b.x), mul_add(s, a.y, b.y), mul_add(s, a.z, b.z)};
}
template <class T>
inline T norm2(const Vec3<T>& a) {
  return dot(a, a);
}
/// Per-lane choice of a whole vector.
template <class M, class T>
inline Vec3<T> select(const M& m, const Vec3<T>& a, const Vec3<T>& b) {
  return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

}  // namespace strapbench
