// Mat3<T>: a row-major 3×3 matrix over the lane type (DCMs, skew matrices).
#pragma once

#include "strapbench/lane/vec3.hpp"

namespace strapbench {

template <class T>
struct Mat3 {
  T m[3][3];

  static Mat3 identity() {
    return {{{T(1.0), T(0.0), T(0.0)}, {T(0.0), T(1.0), T(0.0)}, {T(0.0), T(0.0), T(1.0)}}};
  }
  /// [a×], so that skew(a) * b == cross(a, b).
  static Mat3 skew(const Vec3<T>& a) {
    return {{{T(0.0), -a.z, a.y}, {a.z, T(0.0), -a.x}, {-a.y, a.x, T(0.0)}}};
  }
  T& operator()(int r, int c) { return m[r][c]; }
  const T& operator()(int r, int c) const { return m[r][c]; }
};

template <class T>
inline Vec3<T> operator*(const Mat3<T>& A, const Vec3<T>& v) {
  return {mul_add(A.m[0][0], v.x, mul_add(A.m[0][1], v.y, A.m[0][2] * v.z)),
          mul_add(A.m[1][0], v.x, mul_add(A.m[1][1], v.y, A.m[1][2] * v.z)),
          mul_add(A.m[2][0], v.x, mul_add(A.m[2][1], v.y, A.m[2][2] * v.z))};
}
template <class T>
inline Mat3<T> operator*(const Mat3<T>& A, const Mat3<T>& B) {
  Mat3<T> C;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      C.m[r][c] = mul_add(A.m[r][0], B.m[0][c], mul_add(A.m[r][1], B.m[1][c], A.m[r][2] * B.m[2][c]));
  return C;
}
template <class T>
inline Mat3<T> operator+(const Mat3<T>& A, const Mat3<T>& B) {
  Mat3<T> C;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      C.m[r][c] = A.m[r][c] + B.m[r][c];
  return C;
}
template <class T>
inline Mat3<T> operator*(const std::type_identity_t<T>& s, const Mat3<T>& A) {
  Mat3<T> C;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      C.m[r][c] = s * A.m[r][c];
  return C;
}
/// Per-lane choice of a whole matrix.
template <class M, class T>
inline Mat3<T> select(const M& m, const Mat3<T>& a, const Mat3<T>& b) {
  Mat3<T> out;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      out.m[r][c] = select(m, a.m[r][c], b.m[r][c]);
  return out;
}
template <class T>
inline Mat3<T> transpose(const Mat3<T>& A) {
  Mat3<T> C;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      C.m[r][c] = A.m[c][r];
  return C;
}

}  // namespace strapbench
