// One update of a kernel from the exact state against the exact truth (reference/: closed-form pose, jets,
// Gauss–Legendre increments), on a motion whose Earth terms change quickly: 80° latitude, 250 m/s north
// accelerating at 5 m/s², 100 m/s east, climbing at 60 m/s accelerating at 2 m/s², with NON-uniform steps
// (Δt_{k−1} = 7 ms, Δt_k = 13 ms). The state at t_{k−1} and its history (t_{k−2}, the previous sample's
// increments) are the truth's, so what remains after one update is the algorithm's local error. The body
// keeps a fixed attitude to NED: it turns at ω_in ≈ 1e-4 rad/s only, which makes every coning, sculling and
// rotation-term residue < 1e-13 (|Δθ| ≈ 1.3e-6 rad) and leaves the Earth-term and position policies exposed.
//
// Each test states the local error its algorithm must have here (the leading truncation term, evaluated for
// this motion, plus rounding), prints measured/bound, and says how far a 1% change of one of its coefficients
// moves the result (from 36× the bound up).
#include <cmath>
#include <cstdio>
#include <span>

#include <gtest/gtest.h>

#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/reference/kinematics.hpp"
#include "strapbench/reference/motions/common.hpp"
#include "strapbench/reference/quadrature.hpp"
#include "strapbench/reference/trajectory.hpp"

namespace strapbench {
namespace {

using reference::Real;
constexpr double kDeg = M_PI / 180.0;

/// lat(t) = φ0 + (v_N0 t + ½ a_N t²)/(R_M0 + h0), λ(t) = λ0 + v_E0 t/((R_N0 + h0) cos φ0),
/// h(t) = h0 + c t + ½ a_c t²; attitude fixed to NED (roll 10°, pitch 5°, yaw 30°).
struct PolarClimb {
  Real lat0 = 80.0L * reference::kPi / 180, lon0 = 0.3L, h0 = 2000.0L;
  Real vN0 = 250.0L, aN = 5.0L, vE0 = 100.0L, climb = 60.0L, a_climb = 2.0L;
  template <class S>
  reference::Pose<S> pose(const S& t) const {
    using std::cos;
    const auto r = wgs84::radii(lat0);
    const S lat = lat0 + (vN0 * t + Real(0.5) * aN * t * t) / (r.R_M + h0);
    const S lon = lon0 + (vE0 / ((r.R_N + h0) * cos(lat0))) * t;
    const S h = h0 + climb * t + Real(0.5) * a_climb * t * t;
    const S roll(10.0L * reference::kPi / 180), pitch(5.0L * reference::kPi / 180),
        yaw(30.0L * reference::kPi / 180);
    return {lat, lon, h, reference::motion::quat_rpy(roll, pitch, yaw)};
  }
  reference::Spectrum spectrum() const { return {}; }
};

Vec3<double> to_double(const Vec3<Real>& v) {
  return {double(v.x), double(v.y), double(v.z)};
}
Quat<double> to_double(const Quat<Real>& q) {
  return {double(q.w), double(q.x), double(q.y), double(q.z)};
}

struct LocalError {
  Vec3<double> v;    ///< v_n − v_true [m/s]
  Vec3<double> pos;  ///< position error, north, east, down [m]
  double att;        ///< attitude error angle [rad]
};

/// One update of kernel K from the truth at t1 (history at t0 = t1 − dt_prev) over N samples of dt / N each.
template <class K>
LocalError one_update(double dt_prev, double dt, double t1 = 3.0) {
  const reference::TrajectoryOf<PolarClimb> tr(PolarClimb{});
  const reference::QuadratureRule rule{8, 1};
  constexpr int N = K::kSamples;
  const double t0 = t1 - dt_prev, t2 = t1 + dt;
  const reference::Kinematics a = tr.at(t0), b = tr.at(t1), c = tr.at(t2);
  NavState<double> s = NavState<double>::initial(to_double(b.q_bn), to_double(b.v_n), double(b.lat),
                                                 double(b.lon), double(b.h));
  s.v_n_prev = to_double(a.v_n);
  s.lat_prev = double(a.lat);
  s.h_prev = double(a.h);
  s.dt_prev = dt_prev;
  const reference::Increments prev = reference::integrate(tr, Real(t1) - Real(dt_prev) / N, Real(t1), rule);
  s.dtheta_prev = to_double(prev.dtheta);
  s.dvel_prev = to_double(prev.dvel);
  std::array<Increment<double>, N> in;
  for (int i = 0; i < N; ++i) {
    const Real ta = Real(t1) + Real(dt) * i / N, tb = Real(t1) + Real(dt) * (i + 1) / N;
    const reference::Increments inc = reference::integrate(tr, ta, tb, rule);
    in[i] = {to_double(inc.dtheta), to_double(inc.dvel), double(tb - ta)};
  }
  K::step(s, std::span<const Increment<double>, N>(in));
  const auto r = wgs84::radii(double(c.lat));
  LocalError e;
  e.v = s.v_n - to_double(c.v_n);
  e.pos = {double(Real(s.lat) - c.lat) * (r.R_M + s.h),
           double(Real(s.lon) - c.lon) * (r.R_N + s.h) * std::cos(double(c.lat)), -double(Real(s.h) - c.h)};
  const Quat<double> d = conj(s.q_bn) * to_double(c.q_bn);
  e.att = 2.0 * std::atan2(std::sqrt(d.x * d.x + d.y * d.y + d.z * d.z), std::abs(d.w));
  return e;
}

double report(const char* what, double measured, double bound) {
  std::printf("  %-52s %.3e  bound %.1e  (%.3f of it)\n", what, measured, bound, measured / bound);
  return measured;
}

// ---- Gravity/Coriolis policies: v_k. ----
// The motion's a = v̇ is constant in NED to 1e-6 relative, so the mid-point rule's own truncation
// (F'' Δt³/24) is < 1e-15 m/s and v_n extrapolates exactly (it is linear). What remains is the mid-point
// height: linear extrapolation of the quadratic h misses h(t_{k−1/2}) by ½ ḧ (Δt/2)(Δt/2 + Δt_{k−1}), which
// moves γ by the free-air gradient 3.086e-6 s⁻² times that, and v_D by Δt times that again (latitude alike
// moves the Earth rate by < 1e-16 rad/s). Bound: twice that term plus 1e-12 m/s of rounding (v ≈ 270 m/s,
// ≈ 30 operations of ulp 5.7e-14 m/s).
constexpr double kFreeAir = 3.086e-6;  // |∂γ/∂h| [s⁻²]
constexpr double kRoundingV = 1e-12;   // [m/s]
double extrapolation_bound(double dt_prev, double dt) {
  const double h_miss = 0.5 * double(PolarClimb{}.a_climb) * (dt / 2) * (dt / 2 + dt_prev);
  return 2.0 * kFreeAir * h_miss * dt + kRoundingV;
}

// A 1% change of the extrapolation ratio moves v_mid by 0.01 a Δt = 6.5e-4 m/s (Coriolis 2ω_ie × δv:
// 9.5e-8 m/s² → 1.2e-9 m/s) and h_mid by 0.01 ḣ Δt = 7.8e-3 m (γ: 2.4e-8 m/s² → 3.1e-10 m/s): ≈ 1.5e-9 m/s,
// 190× the bound.
TEST(OneStep, SeedExtrapolatesTheMidPointToSecondOrderOverNonUniformSteps) {
  const double bound = extrapolation_bound(0.007, 0.013);
  const LocalError e = one_update<SeedKernel>(0.007, 0.013);
  EXPECT_LT(report("seed |v - v_true| [m/s]", std::sqrt(norm2(e.v)), bound), bound);
  const LocalError c = one_update<SeedComposed>(0.007, 0.013);  // the policy gravity::ExtrapolatedMid
  EXPECT_LT(report("seed composed (ExtrapolatedMid) |v - v_true| [m/s]", std::sqrt(norm2(c.v)), bound),
            bound);
  // Reversed intervals (13 ms then 7 ms): the ratio Δt_k / (2 Δt_{k−1}) is 0.27 instead of 0.93.
  const double bound_r = extrapolation_bound(0.013, 0.007);
  const LocalError r = one_update<SeedKernel>(0.013, 0.007);
  EXPECT_LT(report("seed, reversed steps |v - v_true| [m/s]", std::sqrt(norm2(r.v)), bound_r), bound_r);
}

// Two-pass: h_mid = h − ½ v̄_D Δt with v̄ the mean of v and the predictor's v_k: for the quadratic h it
// misses h(t_{k−1/2}) by ⅛ ḧ Δt² (the mean velocity is the chord's, not the mid-point's); the predictor's
// own error (½ Ḟ Δt² ≈ 1e-7 m/s, halved in v̄) moves Coriolis by 1e-11 m/s², v by 1e-13 m/s. Bound: twice the
// h term through γ, plus rounding. A 1% change of its ½ in v_mid moves v_mid by 1% (2.7 m/s: Coriolis
// 4e-4 m/s²), of its ½ in h_mid moves h_mid by 0.005 ḣ Δt = 3.9e-3 m (1.6e-10 m/s, 36× the bound).
TEST(OneStep, TwoPassMidPointIsSecondOrderWithoutHistory) {
  auto bound = [](double dt) {
    return 2.0 * kFreeAir * (0.125 * double(PolarClimb{}.a_climb) * dt * dt) * dt + kRoundingV;
  };
  const LocalError e = one_update<SeedGravityTwoPass>(0.007, 0.013);
  EXPECT_LT(report("seed-gravity-twopass |v - v_true| [m/s]", std::sqrt(norm2(e.v)), bound(0.013)),
            bound(0.013));
  // TwoPass in a 2-sample kernel (26 ms updates); quat2's classical rotation term ½ΣΔθ × ΣΔv is exact here
  // to ⅙|Δθ|²|Δv| ≈ 3e-13 m/s.
  const LocalError q = one_update<Quat2>(0.014, 0.026);
  EXPECT_LT(report("quat2 |v - v_true| [m/s]", std::sqrt(norm2(q.v)), bound(0.026)), bound(0.026));
}

// Everything at t_{k−1}: first order, local error −½ Ḟ Δt² with F = g − (2ω_ie + ω_en) × v (and the ζ of
// [I − ½ζ×] at t_{k−1}). Checked against that closed form from the truth's own F at both ends (reference/
// kinematics): the difference is the O(Δt³) rest, ≈ Δt F̈/(3 Ḟ) ≈ 1e-5 relative; bound 1e-3.
TEST(OneStep, AtPreviousLeavesHalfTheChangeOfTheEarthTerms) {
  const double dt = 0.013;
  const reference::TrajectoryOf<PolarClimb> tr(PolarClimb{});
  const reference::Kinematics b = tr.at(3.0), c = tr.at(3.0 + dt);
  // F from the truth: a_n − C_bn f_b at both epochs, i.e. the gravity/Coriolis part of the motion.
  auto F = [](const reference::Kinematics& k) { return to_double(k.a_n - rotate(k.q_bn, k.f_b)); };
  const Vec3<double> expected = (-0.5 * dt) * (F(c) - F(b));
  const LocalError e = one_update<SeedGravityPrevious>(0.007, dt);
  const double rel = std::sqrt(norm2(e.v - expected) / norm2(expected));
  std::printf("  seed-gravity-previous: |v err| %.3e m/s, -1/2 dF dt^2 %.3e m/s\n", std::sqrt(norm2(e.v)),
              std::sqrt(norm2(expected)));
  EXPECT_LT(report("  |error - (-1/2 dF dt^2)| / |-1/2 dF dt^2|", rel, 1e-3), 1e-3);
}

// ---- Position policies: one update with the (near-exact) v_k of the seed's velocity. ----
// Mid-point: the mean velocity over Δt misses ∫v dt by v̈ Δt³/12 = 0 (constant a), and the mean of the rates
// by (d²λ̇/dt²) Δt³/12 ≈ 1e-10 m (cos φ's curvature at 80°); the velocity's own error (≤ 1e-11 m/s, above)
// moves it by ≤ 1e-13 m. Rounding of φ, λ ≈ 1.4 rad (ulp 2.2e-16 rad ≈ 1.4e-9 m) dominates: bound 5e-9 m.
// The longitude with the new latitude instead of the mid-point one moves east by v_E Δt tan φ Δφ/2 =
// 1.9e-6 m (380× the bound); a 1% change of the ½ in h̄ moves h̄ by 22 m (north by 1.1e-5 m), of the ½ in φ̄
// moves φ̄ by 0.014 rad.
TEST(OneStep, MidpointPositionIsExactToRoundingForConstantAcceleration) {
  const LocalError e = one_update<SeedKernel>(0.007, 0.013);
  EXPECT_LT(report("seed |position error| [m]", std::sqrt(norm2(e.pos)), 5e-9), 5e-9);
  const LocalError c = one_update<SeedComposed>(0.007, 0.013);
  EXPECT_LT(report("seed composed (Midpoint) |position error| [m]", std::sqrt(norm2(c.pos)), 5e-9), 5e-9);
}

TEST(OneStep, TrapezoidalAndQnePositionsAreSecondOrder) {
  // Trapezoidal (Heun): the mean of end-point rates, error −(d²ṙ/dt²) Δt³/12 with ṙ = v/(R + h): the
  // latitude rate's curvature through R_M(φ)'s and h's change, ≈ 2 (a/R) (ḣ/R) Δt³ R/12 ≈ 1e-12 m; its
  // Euler predictor's error enters only through R_M(φ*) (1e-7 relative of a 1e-12 term). Bound as mid-point.
  const LocalError t = one_update<SeedPositionTrapezoidal>(0.007, 0.013);
  EXPECT_LT(report("seed-position-trapezoidal |position error| [m]", std::sqrt(norm2(t.pos)), 5e-9), 5e-9);
  // q_ne: the velocity averaged in the wander frame, second order; the frame turns by ω_en Δt ≈ 6e-5 rad
  // over the step, which the mean takes to second order: residue ≈ (6e-5)² · 3.3 m / 12 ≈ 1e-9 m. Bound 5e-9
  // m.
  const LocalError q = one_update<SeedPositionQne>(0.007, 0.013);
  EXPECT_LT(report("seed-position-qne |position error| [m]", std::sqrt(norm2(q.pos)), 5e-9), 5e-9);
}

TEST(OneStep, RectangularPositionLeavesHalfTheCoordinateAccelerationTimesDtSquared) {
  // Forward Euler with the exact rates at t_{k−1} misses each coordinate by −½ ẍ Δt² − ⅙ x⃛ Δt³; here
  // φ̈ = a_N/(R_M0 + h0), λ̈ = 0, ḧ = a_c and every third derivative is zero, so the closed form is exact and
  // the bound is rounding (≈ 1.4e-9 m of 4.2e-4 m): 1e-4 relative.
  const double dt = 0.013;
  const LocalError e = one_update<SeedPositionRectangular>(0.007, dt);
  const PolarClimb m;
  const reference::TrajectoryOf<PolarClimb> tr(m);
  const reference::Kinematics c = tr.at(3.0 + dt);
  const auto r0 = wgs84::radii(double(m.lat0));
  const auto r = wgs84::radii(double(c.lat));
  const double lat_dd = double(m.aN) / (r0.R_M + double(m.h0));
  const Vec3<double> expected{-0.5 * lat_dd * dt * dt * (r.R_M + double(c.h)), 0.0,
                              0.5 * double(m.a_climb) * dt * dt};
  const double rel = std::sqrt(norm2(e.pos - expected) / norm2(expected));
  std::printf("  rectangular: error (%.6e, %.3e, %.6e) m, closed form (%.6e, %.3e, %.6e) m\n", e.pos.x,
              e.pos.y, e.pos.z, expected.x, expected.y, expected.z);
  EXPECT_LT(report("  |error - closed form| / |closed form|", rel, 1e-4), 1e-4);
}

// ---- Attitude: ζ at t_{k−1} (seed) or at the mid-point (seed-zeta-mid). ----
TEST(OneStep, AttitudeZetaErrorIsHalfTheChangeOfTheNavigationRate) {
  // ζ at t_{k−1} misses ∫ω_in dt by ½ ω̇_in Δt² = 6.6e-11 rad here (ω̇_en,E = −a_N/R and ω̇_en,D through
  // tan φ); the mid-point ζ (extrapolated) by ≈ 1e-14 rad. Checked: seed's error within 0.1% of ½|ω̇_in|Δt²
  // computed from the truth's ω_in at both ends, and seed-zeta-mid's below 1e-13 rad. A 1% change of ζ's
  // scale moves either by 0.01 |ω_in| Δt = 1.3e-8 rad (200× the seed's error).
  const double dt = 0.013;
  const reference::TrajectoryOf<PolarClimb> tr(PolarClimb{});
  const Vec3<double> dw = to_double(tr.at(3.0 + dt).w_in_n - tr.at(3.0).w_in_n);
  const double expected = 0.5 * std::sqrt(norm2(dw)) * dt;
  const LocalError e = one_update<SeedKernel>(0.007, dt);
  std::printf("  seed attitude error %.4e rad, 1/2 |dw_in| dt %.4e rad\n", e.att, expected);
  EXPECT_LT(report("  |seed error / (1/2 |dw_in| dt) - 1|", std::abs(e.att / expected - 1.0), 1e-3), 1e-3);
  const LocalError m = one_update<SeedZetaMid>(0.007, dt);
  EXPECT_LT(report("seed-zeta-mid attitude error [rad]", m.att, 1e-13), 1e-13);
}

}  // namespace
}  // namespace strapbench
