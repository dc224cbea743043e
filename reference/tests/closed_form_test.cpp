// The generator against closed forms: coning, stationary, the seed's moving-vehicle gyro reading (NOTES.md
// §3), sculling's rectification, and the NED derivation against an independent ECEF one.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "strapbench/convert/ecef.hpp"
#include "strapbench/earth/local_terms.hpp"
#include "strapbench/reference/frames.hpp"
#include "strapbench/reference/generator.hpp"
#include "support.hpp"

namespace strapbench::reference {
namespace {

using test::make;
using test::norm;

// Coning: Δθ = ∫ ω_cone dt + ∫ C_{b'}^{b}(t) w dt with w = C_n^{b'} ω_ie^n, and Δv likewise with w =
// C_n^{b'}(−g); C_{b'}^{b} = R(−α, u(t)), u = (cos Ωt, sin Ωt, 0): R(−α,u) w = w cos α − sin α u × w + (1 −
// cos α) u (u·w), integrated term by term (∫u, ∫u uᵀ in closed form). Differences of sines and cosines by
// product formulas, in full long double (sinl, cosl): the analytic values must not lose digits to
// cancellation over short intervals.
Real dsin(Real W, Real a, Real b) {
  return 2 * std::cos(W * (a + b) / 2) * std::sin(W * (b - a) / 2);
}
Real dcos(Real W, Real a, Real b) {
  return -2 * std::sin(W * (a + b) / 2) * std::sin(W * (b - a) / 2);
}

Vec3<Real> cone_integral(const motion::Coning& m, const Vec3<Real>& w, Real a, Real b) {
  const Real W = m.omega, sa = std::sin((long double)m.alpha), ca = std::cos((long double)m.alpha);
  const Vec3<Real> U{dsin(W, a, b) / W, -dcos(W, a, b) / W, 0};
  const Real d2 = dsin(2 * W, a, b) / (4 * W);
  const Real Icc = (b - a) / 2 + d2, Iss = (b - a) / 2 - d2;
  const Real Isc = std::sin(W * (b + a)) * std::sin(W * (b - a)) / (2 * W);  // (sin²Wb − sin²Wa)/(2W)
  const Vec3<Real> Iuu_w{Icc * w.x + Isc * w.y, Isc * w.x + Iss * w.y, 0};
  return ((b - a) * ca) * w - sa * cross(U, w) + (1 - ca) * Iuu_w;
}

TEST(ReferenceClosedForm, ConingIncrementsMatchTheAnalyticIntegralOfTheBodyRate) {
  for (const char* params : {"", "alpha=10deg,omega=0.5Hz,yaw=30deg,lat=-60deg", "alpha=0.1deg,omega=20Hz"}) {
    const auto m = make<motion::Coning>(params);
    const TrajectoryOf<motion::Coning> tr(m);
    GenerateOptions opt;
    opt.rate = 100;
    opt.duration = 2;
    const ReferenceData d = generate(tr, opt);
    const EarthAt e = earth_at(m.lat, m.h, Vec3<Real>::zero());
    const Quat<Real> q_nb1 = conj(axis_quat(2, Real(m.yaw)));  // C_n^{b'}
    const Vec3<Real> w_ie_b1 = rotate(q_nb1, e.w_ie_n), g_b1 = rotate(q_nb1, Vec3<Real>{0, 0, -e.gravity});
    double worst_theta = 0, worst_vel = 0;
    for (std::size_t k = 0; k < d.imu.size(); ++k) {
      const Real a = d.truth[k].t, b = d.imu[k].t;
      const Real W = m.omega, sa = std::sin((long double)m.alpha), ca = std::cos((long double)m.alpha);
      const Vec3<Real> cone{sa * dcos(W, a, b), sa * dsin(W, a, b), -W * (1 - ca) * (b - a)};  // ∫ ω_cone
      const Vec3<Real> dtheta = cone + cone_integral(m, w_ie_b1, a, b);
      const Vec3<Real> dvel = cone_integral(m, g_b1, a, b);
      worst_theta = std::max(worst_theta, norm(test::to_real(d.imu[k].dtheta) - dtheta) / norm(dtheta));
      worst_vel = std::max(worst_vel, norm(test::to_real(d.imu[k].dvel) - dvel) / norm(dvel));
    }
    std::printf("[ measured ] coning '%s' vs closed form: dtheta %.2e, dvel %.2e relative\n", params,
                worst_theta, worst_vel);
    EXPECT_LT(worst_theta, 1e-15) << params;
    EXPECT_LT(worst_vel, 1e-15) << params;
  }
}

TEST(ReferenceClosedForm, StationaryIncrementsAreEarthRateAndMinusGravity) {
  const auto m = make<motion::Stationary>("lat=-30deg,h=800m,roll=5deg,pitch=-3deg,yaw=140deg");
  const TrajectoryOf<motion::Stationary> tr(m);
  GenerateOptions opt;
  opt.rate = 10;
  opt.duration = 3;
  const ReferenceData d = generate(tr, opt);
  // Expected in long double from the shared model's templates (γ, ω_ie^n) and the ZYX convention, exact to
  // ~1e-19; then the kernels' own double-precision model (local_terms.hpp), equal to a few ulps.
  using J0 = Jet<Real, 0>;  // a long double whose sin/cos are the reference's, not double's
  const Quat<J0> qj = quat_from_euler(Euler<J0>{J0(m.roll), J0(m.pitch), J0(m.yaw)});
  const Quat<Real> q_nb_l = conj(Quat<Real>{qj.w.c[0], qj.x.c[0], qj.y.c[0], qj.z.c[0]});
  const EarthAt el = earth_at(m.lat, m.h, Vec3<Real>::zero());
  const Vec3<Real> w_l = rotate(q_nb_l, el.w_ie_n), f_l = rotate(q_nb_l, Vec3<Real>{0, 0, -el.gravity});
  const LocalEarth<double> e = local_earth(m.lat, m.h, Vec3<double>::zero());
  const Quat<double> q_nb = conj(quat_from_euler(Euler<double>{m.roll, m.pitch, m.yaw}));
  const Vec3<double> w = rotate(q_nb, e.w_ie_n), f = rotate(q_nb, Vec3<double>{0, 0, -e.gravity});
  for (std::size_t k = 0; k < d.imu.size(); ++k) {
    const auto& r = d.imu[k];
    const Real h = Real(r.t) - Real(d.truth[k].t);  // each interval's own length (t_k rounded to double)
    EXPECT_LT(norm(test::to_real(r.dtheta) - h * w_l), 2e-16 * norm(h * w_l));
    EXPECT_LT(norm(test::to_real(r.dvel) - h * f_l), 2e-16 * norm(h * f_l));
    EXPECT_LT(norm(r.dtheta - w * double(h)), 4e-15 * norm(w * double(h)));
    EXPECT_LT(norm(r.dvel - f * double(h)), 4e-15 * norm(f * double(h)));
  }
  // Truth: at rest, attitude as given.
  for (const auto& n : d.truth) {
    EXPECT_EQ(n.v_N, 0.0);
    EXPECT_NEAR(n.lat_deg, -30.0, 1e-13);
    EXPECT_NEAR(n.yaw_deg, 140.0, 1e-12);
  }
}

// NOTES.md §3's worked example: body axes aligned with NED, moving with v_N, v_E at height h. This motion is
// written here, in the test: adding a motion is one templated pose().
struct AlignedNed {
  double lat0, h, v_N, v_E;
  template <class S>
  Pose<S> pose(const S& t) const {
    const auto r = wgs84::radii(Real(lat0));
    const S lat = lat0 + (v_N / (r.R_M + h)) * t;
    const S lon = (v_E / ((r.R_N + h) * std::cos((long double)lat0))) * t;
    return {lat, lon, S(h), Quat<S>{S(1), S(0), S(0), S(0)}};
  }
  Spectrum spectrum() const { return {}; }
};

TEST(ReferenceClosedForm, SeedMovingVehicleGyrosReadEarthPlusTransportRate) {
  for (const double lat_deg : {0.0, 30.0, -55.0, 80.0}) {
    const AlignedNed m{lat_deg * M_PI / 180, 3000.0, 120.0, -75.0};
    const Kinematics k = kinematics(m, 0.0L);
    // The notes' formulas with the ellipsoid's radii (R_N for the east terms, R_M for the north one).
    const double phi = m.lat0, we = wgs84::kOmegaE;
    const auto r = wgs84::radii(phi);
    const Vec3<double> expected{m.v_E / (r.R_N + m.h) + we * std::cos(phi), -m.v_N / (r.R_M + m.h),
                                -m.v_E * std::tan(phi) / (r.R_N + m.h) - we * std::sin(phi)};
    EXPECT_NEAR(double(k.v_n.x), m.v_N, 1e-12);
    EXPECT_NEAR(double(k.v_n.y), m.v_E, 1e-12);
    EXPECT_LT(norm(test::to_double(k.w_ib_b) - expected), 1e-15 * norm(expected)) << lat_deg;
    EXPECT_LT(norm(k.w_nb_b), 1e-30);
  }
}

TEST(ReferenceClosedForm, ScullingRectifiesAtMinusAJ1) {
  const auto m = make<motion::Sculling>("theta=10deg,accel=2m/s2,omega=5Hz,lat=20deg");
  const TrajectoryOf<motion::Sculling> tr(m);
  GenerateOptions opt;
  opt.rate = 1000;
  opt.duration = 0.2;  // one period
  const ReferenceData d = generate(tr, opt);
  ASSERT_EQ(d.imu.size(), 200u);
  long double sum_z = 0;
  for (const auto& r : d.imu)
    sum_z += r.dvel.z;
  const double th = m.theta0, A = m.accel, W = m.omega, T = 2 * M_PI / W;
  const auto r = wgs84::radii(20.0 * M_PI / 180);
  const double gamma = wgs84::gravity(20.0 * M_PI / 180, 0.0);
  const double j0 = std::cyl_bessel_j(0.0, th), j1 = std::cyl_bessel_j(1.0, th),
               j2 = std::cyl_bessel_j(2.0, th);
  // ⟨f_z⟩ = −A J1 + (A/Ω)²/(R_N + h) (J0 + J2)/2 − γ J0  (Coriolis term 2ω_e cos φ v_E averages to zero)
  const double mean = -A * j1 + (A / W) * (A / W) / r.R_N * 0.5 * (j0 + j2) - gamma * j0;
  EXPECT_NEAR(double(sum_z), mean * T, 1e-14 * std::abs(mean * T));
  // and the rectification itself is visible: without it the sum would be off by A J1 T ≈ 0.035 m/s
  EXPECT_GT(A * j1 * T, 0.03);
}

// The NED derivation against an ECEF one that shares only the ellipsoid and γ: with r_e(t) from
// ecef_from_geodetic (convert/ecef.hpp), f^e = r̈_e + 2 ω_ie^e × ṙ_e − C_n^e g_l^n and
// ω_ib^b = ω_eb^b + C_e^b ω_ie^e, ω_eb^b from q_be = q_ne ⊗ q_bn (Groves 2nd ed. §5.3 ECEF mechanization).
// No R_M, R_N, ω_en or NED Coriolis term appears.
struct Worst {
  double f = 0, w = 0, v = 0;
};
template <class M>
void expect_ecef_agrees(const M& m, double t, Worst& worst) {
  using J = Jet<Real, 2>;
  const Pose<J> p = m.pose(J::variable(Real(t)));
  const Vec3<J> r_e = ecef_from_geodetic(p.lat, p.lon, p.h);
  const Vec3<Real> v_e{r_e.x.c[1], r_e.y.c[1], r_e.z.c[1]};
  const Vec3<Real> a_e{r_e.x.derivative(2), r_e.y.derivative(2), r_e.z.derivative(2)};
  const Quat<J> q_be = q_ne(p.lat, p.lon) * p.q_bn;
  const Quat<Real> q0{q_be.w.c[0], q_be.x.c[0], q_be.y.c[0], q_be.z.c[0]};
  const Quat<Real> q1{q_be.w.c[1], q_be.x.c[1], q_be.y.c[1], q_be.z.c[1]};
  const Vec3<Real> w_ie_e{0, 0, wgs84::kOmegaE};
  const Quat<Real> q_ne0{q_ne(p.lat, p.lon).w.c[0], q_ne(p.lat, p.lon).x.c[0], q_ne(p.lat, p.lon).y.c[0],
                         q_ne(p.lat, p.lon).z.c[0]};
  const Real gamma = wgs84::gravity(p.lat.c[0], p.h.c[0]);
  const Vec3<Real> f_e = a_e + Real(2) * cross(w_ie_e, v_e) - rotate(q_ne0, Vec3<Real>{0, 0, gamma});
  const Vec3<Real> f_b = rotate(conj(q0), f_e);
  const Vec3<Real> w_ib_b = Real(2) * (conj(q0) * q1).vec() + rotate(conj(q0), w_ie_e);

  const Kinematics k = kinematics(m, Real(t));
  worst.f = std::max(worst.f, norm(k.f_b - f_b) / (1 + norm(f_b)));
  worst.w = std::max(worst.w, norm(k.w_ib_b - w_ib_b) / (1 + norm(w_ib_b)));
  worst.v = std::max(worst.v, norm(rotate(q_ne0, k.v_n) - v_e) / (1 + norm(v_e)));
  EXPECT_LT(norm(k.f_b - f_b), 1e-14 * (1 + norm(f_b))) << M::kName << " t=" << t;
  EXPECT_LT(norm(k.w_ib_b - w_ib_b), 1e-15 * (1 + norm(w_ib_b))) << M::kName << " t=" << t;
  EXPECT_LT(norm(rotate(q_ne0, k.v_n) - v_e), 1e-14 * (1 + norm(v_e))) << M::kName << " t=" << t;
}

TEST(ReferenceClosedForm, NedDerivationAgreesWithAnIndependentEcefDerivation) {
  Worst worst;
  test::for_each_motion([&](const auto& m) {
    using M = std::decay_t<decltype(m)>;
    if constexpr (!kHasEcefPose<M>)  // the polar motions: polar_test.cpp
      for (const double t : {0.0, 0.37, 15.2, 101.0, 143.0, 271.5, 441.0, 599.0})
        expect_ecef_agrees(m, t, worst);
  });
  std::printf(
      "[ measured ] NED vs ECEF, all NED motions: |df|/(1+|f|) %.2e, |dw|/(1+|w|) %.2e, |dv|/(1+|v|) %.2e\n",
      worst.f, worst.w, worst.v);
}

}  // namespace
}  // namespace strapbench::reference
