// A loose cross-check of the differentiation: the jets' v^n, dv^n/dt, ω_nb^b and hence f^b, ω_ib^b against
// fourth-order central differences of the truth itself (position through ECEF, velocity, attitude), for every
// motion (the polar ones too: polar_test.cpp differences r_e and q_be across the pole itself).
#include <gtest/gtest.h>

#include <cstdio>

#include "strapbench/reference/frames.hpp"
#include "support.hpp"

namespace strapbench::reference {
namespace {

using test::norm;

struct Vec4 {
  Real w, x, y, z;
};
Vec4 operator-(const Vec4& a, const Vec4& b) {
  return {a.w - b.w, a.x - b.x, a.y - b.y, a.z - b.z};
}
Vec4 operator+(const Vec4& a, const Vec4& b) {
  return {a.w + b.w, a.x + b.x, a.y + b.y, a.z + b.z};
}
Vec4 operator*(Real s, const Vec4& a) {
  return {s * a.w, s * a.x, s * a.y, s * a.z};
}

// (−x(t+2δ) + 8x(t+δ) − 8x(t−δ) + x(t−2δ)) / (12δ): error δ⁴ x⁽⁵⁾/30.
template <class F>
auto central(F&& x, Real t, Real d) {
  return (Real(1) / (12 * d)) * (x(t - 2 * d) - x(t + 2 * d) + Real(8) * (x(t + d) - x(t - d)));
}

// ECEF position with sinl/cosl (full long double: differences over δ ≈ 1e-5 s of 6e6 m need every digit).
Vec3<Real> ecef(const Kinematics& k) {
  const Real sl = std::sin(k.lat), cl = std::cos(k.lat), so = std::sin(k.lon), co = std::cos(k.lon);
  const Real R_N = wgs84::radii_from_sin(sl).R_N;
  return {(R_N + k.h) * cl * co, (R_N + k.h) * cl * so, (R_N * Real(1 - wgs84::kE2) + k.h) * sl};
}

TEST(ReferenceFiniteDifference, JetDerivativesAgreeWithCentralDifferencesOfTheTruth) {
  double worst_v = 0, worst_a = 0, worst_w = 0, worst_f = 0;
  test::for_each_motion([&](const auto& m) {
    using M = std::decay_t<decltype(m)>;
    const TrajectoryOf<M> tr(m);
    const Real d = 1e-3L / (1 + tr.spectrum().omega);
    for (const double t_d : {0.5, 14.0, 99.7, 143.0, 300.0, 439.1}) {
      const Real t = t_d;
      const Kinematics k = tr.at(t);
      const Quat<Real> q_ne_t = q_ne(k.lat, k.lon);
      // Velocity: d r_e/dt = C_n^e v^n (the Earth-fixed velocity).
      // ECEF: 6e6 m, needs a longer δ. A motion posed in ECEF has its r_e (rounded like the reference's
      // sin/cos, ~6e-10 m) and its (φ, λ) only through the geodetic inversion: its slow motions take δ = 1e-3
      // s.
      const Vec3<Real> v_fd = kHasEcefPose<M> ? central([&](Real s) { return tr.at(s).r_e; }, t, 1e-3L)
                                              : central([&](Real s) { return ecef(tr.at(s)); }, t, 1e-4L);
      const double ev = norm(rotate(q_ne_t, k.v_n) - v_fd) / (1 + norm(v_fd));
      // Acceleration dv^n/dt.
      const Vec3<Real> a_fd = central([&](Real s) { return tr.at(s).v_n; }, t, d);
      const double ea = norm(k.a_n - a_fd) / (1 + norm(a_fd));
      // Body rate: ω_nb^b = 2 vec(q* ⊗ q̇), q̇ by differences of the truth attitude (sign-continuous here).
      const auto q_at = [&](Real s) {
        const Quat<Real> q = tr.at(s).q_bn;
        const Real sgn = q.w * k.q_bn.w + dot(q.vec(), k.q_bn.vec()) < 0 ? -1 : 1;
        return Vec4{sgn * q.w, sgn * q.x, sgn * q.y, sgn * q.z};
      };
      const Vec4 dq = central(q_at, t, d);
      const Vec3<Real> w_nb_fd = Real(2) * (conj(k.q_bn) * Quat<Real>{dq.w, dq.x, dq.y, dq.z}).vec();
      const double ew = norm(k.w_nb_b - w_nb_fd) / (1 + norm(w_nb_fd));
      // Specific force rebuilt from the differenced acceleration.
      const EarthAt e = earth_at(k.lat, k.h, k.v_n);
      const Vec3<Real> f_fd = rotate(
          conj(k.q_bn), a_fd + cross(Real(2) * e.w_ie_n + e.w_en_n, k.v_n) - Vec3<Real>{0, 0, e.gravity});
      const double ef = norm(k.f_b - f_fd) / (1 + norm(f_fd));
      EXPECT_LT(ev, 1e-8) << M::kName << " t=" << t_d;
      EXPECT_LT(ea, 1e-8) << M::kName << " t=" << t_d;
      EXPECT_LT(ew, 1e-8) << M::kName << " t=" << t_d;
      EXPECT_LT(ef, 1e-8) << M::kName << " t=" << t_d;
      worst_v = std::max(worst_v, ev);
      worst_a = std::max(worst_a, ea);
      worst_w = std::max(worst_w, ew);
      worst_f = std::max(worst_f, ef);
    }
  });
  std::printf(
      "[ measured ] jets vs 4th-order differences, all motions: v %.1e, dv/dt %.1e, w_nb %.1e, f %.1e "
      "(relative to 1 + |x|)\n",
      worst_v, worst_a, worst_w, worst_f);
}

}  // namespace
}  // namespace strapbench::reference
