// An independent round trip: the increments at a high rate, turned back into rates by differentiating a
// degree-5 interpolant of their running sums, drive a classical RK4 integration of the full strapdown
// kinematics (written here, not one of the kernels under test); it must reproduce the truth attitude,
// velocity and position. Any sign or frame error in the generator shows up as an error growing with time.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "strapbench/reference/generator.hpp"
#include "support.hpp"

namespace strapbench::reference {
namespace {

using test::norm;

struct State {
  Quat<Real> q_bn;
  Vec3<Real> v_n;
  Real lat, lon, h;
};

// q̇_bn = ½ q_bn ⊗ ω_ib^b − ½ ω_in^n ⊗ q_bn;  v̇ = C_bn f^b − (2ω_ie + ω_en) × v + g_l;
// φ̇ = v_N/(R_M + h), λ̇ = v_E/((R_N + h) cos φ), ḣ = −v_D.  (Titterton & Weston, Strapdown Inertial Navigation
// Technology, 2nd ed., §3.5, in quaternion form.)
State rates(const State& s, const Vec3<Real>& w_ib_b, const Vec3<Real>& f_b) {
  const EarthAt e = earth_at(s.lat, s.h, s.v_n);
  const auto r = wgs84::radii(s.lat);
  const Vec3<Real> w_in = e.w_ie_n + e.w_en_n;
  const Quat<Real> a = s.q_bn * Quat<Real>{0, w_ib_b.x, w_ib_b.y, w_ib_b.z};
  const Quat<Real> b = Quat<Real>{0, w_in.x, w_in.y, w_in.z} * s.q_bn;
  State d;
  d.q_bn = {0.5L * (a.w - b.w), 0.5L * (a.x - b.x), 0.5L * (a.y - b.y), 0.5L * (a.z - b.z)};
  d.v_n = rotate(s.q_bn, f_b) - cross(Real(2) * e.w_ie_n + e.w_en_n, s.v_n) + Vec3<Real>{0, 0, e.gravity};
  d.lat = s.v_n.x / (r.R_M + s.h);
  d.lon = s.v_n.y / ((r.R_N + s.h) * std::cos(s.lat));
  d.h = -s.v_n.z;
  return d;
}
State axpy(const State& s, Real c, const State& d) {
  return {
      {s.q_bn.w + c * d.q_bn.w, s.q_bn.x + c * d.q_bn.x, s.q_bn.y + c * d.q_bn.y, s.q_bn.z + c * d.q_bn.z},
      s.v_n + c * d.v_n,
      s.lat + c * d.lat,
      s.lon + c * d.lon,
      s.h + c * d.h};
}

// Rates from increments: Θ(t) = running sum of Δθ at the epochs, interpolated by the degree-5 polynomial
// through six neighbouring epochs and differentiated (Lagrange). Exact for rates of degree ≤ 4.
struct RateFromIncrements {
  const ReferenceData& d;
  double h;
  /// ω_ib^b and f^b at t_{k−1} + s·h, 0 ≤ s ≤ 1, inside sample k (1-based).
  std::pair<Vec3<Real>, Vec3<Real>> at(long k, Real s) const {
    const long n = static_cast<long>(d.imu.size());
    const long j0 = std::clamp(k - 3, 0L, n - 5);
    const Real x = Real(k - 1 - j0) + s;  // local abscissa; knots at 0..5
    Vec3<Real> th = Vec3<Real>::zero(), dv = Vec3<Real>::zero(), w = Vec3<Real>::zero(),
               f = Vec3<Real>::zero();
    for (int i = 1; i <= 5; ++i) {  // knot 0 has Θ = 0 (sums start there)
      th += test::to_real(d.imu[j0 + i - 1].dtheta);
      dv += test::to_real(d.imu[j0 + i - 1].dvel);
      Real dl = 0;  // L_i'(x)
      for (int m = 0; m <= 5; ++m) {
        if (m == i)
          continue;
        Real p = 1;
        for (int l = 0; l <= 5; ++l)
          if (l != i && l != m)
            p *= x - l;
        dl += p;
      }
      for (int l = 0; l <= 5; ++l)
        if (l != i)
          dl /= Real(i - l);
      w += (dl / h) * th;
      f += (dl / h) * dv;
    }
    return {w, f};
  }
};

struct Case {
  const char* motion;
  const char* params;
  double t0, duration, rate;
  double tol_att, tol_vel, tol_pos;  // [rad], [m/s], [m]
};

TEST(ReferenceRoundTrip, HighOrderIntegrationOfTheIncrementsReproducesTheTruth) {
  const Case cases[] = {
      {"stationary", "lat=-30deg,roll=5deg,pitch=-3deg,yaw=40deg", 0, 600, 10, 1e-15, 1e-11, 1e-9},
      {"cruise", "", 0, 120, 100, 1e-12, 1e-10, 1e-8},
      {"coning", "alpha=5deg", 0, 1, 5000, 1e-12, 1e-11, 1e-11},
      {"sculling", "theta=5deg,accel=5m/s2", 0, 1, 5000, 1e-12, 1e-11, 1e-11},
      {"spin-cone", "", 0, 0.5, 10000, 1e-10, 1e-10, 1e-10},
      {"drive", "", 137, 5, 2000, 1e-12, 1e-10, 1e-9},
      {"flight", "", 99.25, 1.5, 5000, 1e-12, 1e-11, 1e-8},
      {"high-dynamics", "", 0, 0.5, 10000, 1e-9, 1e-8, 1e-9},
  };
  for (const Case& c : cases) {
    const auto tr = make_motion(c.motion, c.params, nullptr);
    GenerateOptions opt;
    opt.t0 = c.t0;
    opt.duration = c.duration;
    opt.rate = c.rate;
    const ReferenceData d = generate(*tr, opt);
    const RateFromIncrements rec{d, 1.0 / c.rate};
    const Kinematics k0 = tr->at(c.t0);
    State s{k0.q_bn, k0.v_n, k0.lat, k0.lon, k0.h};
    double e_att = 0, e_vel = 0, e_pos = 0;
    for (long k = 1; k <= static_cast<long>(d.imu.size()); ++k) {
      const Real h = Real(d.imu[k - 1].t) - Real(d.truth[k - 1].t);
      const auto [w0, f0] = rec.at(k, 0);
      const auto [w1, f1] = rec.at(k, 0.5L);
      const auto [w2, f2] = rec.at(k, 1);
      const State r1 = rates(s, w0, f0), r2 = rates(axpy(s, h / 2, r1), w1, f1),
                  r3 = rates(axpy(s, h / 2, r2), w1, f1), r4 = rates(axpy(s, h, r3), w2, f2);
      s = axpy(axpy(axpy(axpy(s, h / 6, r1), h / 3, r2), h / 3, r3), h / 6, r4);
      s.q_bn = normalized(s.q_bn);
      // Compare with the truth at full precision (the generator's own state, not the rounded file).
      const Kinematics t = tr->at(d.imu[k - 1].t);
      const auto rad = wgs84::radii(t.lat);
      e_att = std::max(e_att, test::angle_between(s.q_bn, t.q_bn));
      e_vel = std::max(e_vel, norm(s.v_n - t.v_n));
      e_pos =
          std::max(e_pos, norm(Vec3<Real>{(s.lat - t.lat) * (rad.R_M + t.h),
                                          (s.lon - t.lon) * (rad.R_N + t.h) * std::cos(t.lat), s.h - t.h}));
    }
    std::printf(
        "[ measured ] round trip %-13s %6.0f Hz, %5.1f s: attitude %.1e rad, velocity %.1e m/s, position "
        "%.1e m\n",
        c.motion, c.rate, c.duration, e_att, e_vel, e_pos);
    EXPECT_LT(e_att, c.tol_att) << c.motion;
    EXPECT_LT(e_vel, c.tol_vel) << c.motion;
    EXPECT_LT(e_pos, c.tol_pos) << c.motion;
  }
}

}  // namespace
}  // namespace strapbench::reference
