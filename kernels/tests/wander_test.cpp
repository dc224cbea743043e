// seed-wander (kernels/wander.hpp): the seed's solution at mid latitudes to the seed's order, rest at the
// pole itself, and a pass through the pole, against closed forms.
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "strapbench/convert/ecef.hpp"
#include "strapbench/kernels/seed.hpp"
#include "strapbench/kernels/seed_variants.hpp"
#include "strapbench/kernels/wander.hpp"
#include "test_support.hpp"

namespace strapbench {
namespace {

using test::kDeg;

template <class K>
void step(NavState<double>& s, const Increment<double>& in) {
  K::template step<double>(s, std::span<const Increment<double>, 1>(&in, 1));
}

/// What a NED-view state says in the Earth frame (well defined at the pole, where λ and the NED axes are
/// not).
struct EarthView {
  Vec3<double> r_e, v_e;
  Quat<double> q_be;
};
EarthView earth_view(const NavState<double>& s) {
  const Quat<double> q_ne = quat_ne_from_geodetic(s.lat, s.lon);
  return {ecef_from_geodetic(s.lat, s.lon, s.h), rotate(q_ne, s.v_n), q_ne * s.q_bn};
}
bool finite(const NavState<double>& s) {
  bool ok = true;
  NavState<double> c = s;
  c.for_each_field([&](double& x) { ok = ok && std::isfinite(x); });
  return ok;
}

// ---- A flight along the meridian plane λ = 0 (and on over the pole to λ = π), exact to rounding. ----
// Geodetic latitude φ(t) = φ0 + Ω t (also past 90°, where the point lies on the far meridian), constant h:
//   r_e = ((R_N + h) cos φ, 0, (R_N (1 − e²) + h) sin φ),  ṙ = (R_M + h) Ω t̂,  t̂ = (−sin φ, 0, cos φ).
// Body axes (t̂, ŷ, −n̂), n̂ = (cos φ, 0, sin φ) the normal: C_b^e = R_y(−φ − π/2), NED itself (yaw 0) before
// the pole, yaw π after it. Then, with V = (R_M + h) Ω and R_M' = dR_M/dφ = 3 a (1 − e²) e² sin φ cos φ / W⁵:
//   ω_ib^b = (ω_e cos φ, −Ω, −ω_e sin φ)                      (C_e^b ω_ie^e plus the pitch rate −Ω),
//   f^b = C_e^b (r̈ + 2 ω_ie × ṙ + γ n̂) = (R_M' Ω², −2 ω_e sin φ V, (R_M + h) Ω² − γ(sin φ, h)),
// g_l = −γ n̂ the model every kernel uses. Δθ in closed form; Δv by 8-point Gauss–Legendre over each sample
// (a smooth integrand over ≤ 0.04 s: exact to rounding).
struct MeridianFlight {
  double lat0, Omega, h;
  double lat(double t) const { return lat0 + Omega * t; }
  static double R_M(double s) {
    const double w2 = 1.0 - wgs84::kE2 * s * s;
    return wgs84::kA * (1.0 - wgs84::kE2) / (w2 * std::sqrt(w2));
  }
  Vec3<double> force(double t) const {
    const double p = lat(t), s = std::sin(p), c = std::cos(p);
    const double w2 = 1.0 - wgs84::kE2 * s * s;
    const double dR_M = 3.0 * wgs84::kA * (1.0 - wgs84::kE2) * wgs84::kE2 * s * c / (w2 * w2 * std::sqrt(w2));
    const double V = (R_M(s) + h) * Omega;
    return {dR_M * Omega * Omega, -2.0 * wgs84::kOmegaE * s * V,
            (R_M(s) + h) * Omega * Omega - wgs84::gravity_wgs84_from_sin(s, h)};
  }
  Increment<double> increment(double t0, double t1) const {
    static constexpr double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267,
                                    0.9602898564975363};
    static constexpr double wt[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745,
                                     0.1012285362903763};
    const double mid = 0.5 * (t0 + t1), half = 0.5 * (t1 - t0);
    Vec3<double> dv = Vec3<double>::zero();
    for (int i = 0; i < 4; ++i)
      dv += (wt[i] * half) * (force(mid - half * x[i]) + force(mid + half * x[i]));
    const double p0 = lat(t0), p1 = lat(t1);
    const Vec3<double> dth{wgs84::kOmegaE * (std::sin(p1) - std::sin(p0)) / Omega, -Omega * (t1 - t0),
                           wgs84::kOmegaE * (std::cos(p1) - std::cos(p0)) / Omega};
    return {dth, dv, t1 - t0};
  }
  EarthView truth(double t) const {
    const double p = lat(t), s = std::sin(p), c = std::cos(p);
    const double R_N = wgs84::kA / std::sqrt(1.0 - wgs84::kE2 * s * s);
    const double V = (R_M(s) + h) * Omega;
    const double b = 0.5 * p + 0.25 * M_PI;
    return {{(R_N + h) * c, 0.0, (R_N * (1.0 - wgs84::kE2) + h) * s},
            {-V * s, 0.0, V * c},
            {std::cos(b), 0.0, -std::sin(b), 0.0}};
  }
  /// The state at t = 0 with the sample over (−dt, 0] and the epoch t = −dt as history.
  NavState<double> initial(double dt) const {
    const double V0 = (R_M(std::sin(lat0)) + h) * Omega;
    NavState<double> s = NavState<double>::initial(Quat<double>::identity(), {V0, 0.0, 0.0}, lat0, 0.0, h);
    const Increment<double> prev = increment(-dt, 0.0);
    s.dtheta_prev = prev.dtheta;
    s.dvel_prev = prev.dvel;
    s.v_n_prev = {(R_M(std::sin(lat(-dt))) + h) * Omega, 0.0, 0.0};
    s.lat_prev = lat(-dt);
    s.dt_prev = dt;
    return s;
  }
};

struct Errors {
  double r, v, att;  ///< [m], [m/s], [rad]
};
Errors errors(const EarthView& a, const EarthView& b) {
  return {std::sqrt(norm2(a.r_e - b.r_e)), std::sqrt(norm2(a.v_e - b.v_e)),
          test::attitude_error(a.q_be, b.q_be)};
}
Errors errors(const NavState<double>& a, const NavState<double>& b) {
  return errors(earth_view(a), earth_view(b));
}

/// Flies the meridian flight for `duration` at sample interval dt; worst errors against the truth over it.
template <class K>
Errors fly(const MeridianFlight& m, double dt, double duration, NavState<double>* end = nullptr) {
  NavState<double> s = m.initial(dt);
  Errors worst{0.0, 0.0, 0.0};
  const long n = std::lround(duration / dt);
  for (long k = 0; k < n; ++k) {
    step<K>(s, m.increment(k * dt, (k + 1) * dt));
    const Errors e = errors(earth_view(s), m.truth((k + 1) * dt));
    worst = {std::max(worst.r, e.r), std::max(worst.v, e.v), std::max(worst.att, e.att)};
    if (!finite(s))
      worst = {NAN, NAN, NAN};
  }
  if (end)
    *end = s;
  return worst;
}

// ---- 1. Mid latitudes: the seed's solution, to the seed's order. ----

TEST(SeedWander, MeridianFlightAtMidLatitudeIsTheSeedsSolutionToSecondOrder) {
  // 250 m/s due north from 45°, 10 minutes, exact increments. seed takes the attitude's ζ at t_{k−1}, a
  // first- order error once ω_in varies (here ω_ie^n turns with φ); seed-zeta-mid takes it at the mid-point,
  // as seed-wander does. All three against the truth, and seed-wander against the other two.
  const MeridianFlight m{45 * kDeg, 250.0 / (MeridianFlight::R_M(std::sin(45 * kDeg)) + 1000.0), 1000.0};
  Errors prev_w{}, prev_s{}, prev_dz{};
  for (double dt : {0.8, 0.4, 0.2}) {
    NavState<double> a, b, c;
    const Errors ew = fly<SeedWander>(m, dt, 600.0, &a), es = fly<SeedKernel>(m, dt, 600.0, &b),
                 ez = fly<SeedZetaMid>(m, dt, 600.0, &c);
    const Errors ds = errors(a, b), dz = errors(a, c);
    std::printf(
        "  dt %.2f: wander %.3e m %.3e m/s %.3e rad; seed %.3e m %.3e m/s %.3e rad; seed-zeta-mid %.3e m "
        "%.3e m/s %.3e rad\n    wander - seed %.3e m, wander - seed-zeta-mid %.3e m %.3e m/s %.3e rad\n",
        dt, ew.r, ew.v, ew.att, es.r, es.v, es.att, ez.r, ez.v, ez.att, ds.r, dz.r, dz.v, dz.att);
    EXPECT_LT(dz.r, 1e-2 * ew.r) << dt;  // the same solution as seed-zeta-mid to far below its own error
    EXPECT_LT(dz.v, 1e-2 * ew.v) << dt;
    EXPECT_NEAR(ds.r, es.r, 1e-2 * es.r) << dt;  // the difference against seed is seed's own error
    if (prev_w.r > 0.0) {
      std::printf("    ratios: wander error %.2f, seed error %.2f, wander - seed-zeta-mid %.2f\n",
                  prev_w.r / ew.r, prev_s.r / es.r, prev_dz.r / dz.r);
      EXPECT_GT(prev_w.r / ew.r, 3.5) << dt;  // second order: 4 when dt halves
      EXPECT_GT(prev_w.v / ew.v, 3.5) << dt;
      EXPECT_GT(prev_dz.r / dz.r, 3.5) << dt;
      EXPECT_NEAR(prev_s.r / es.r, 2.0, 0.1) << dt;  // seed: first order
    }
    prev_w = ew, prev_s = es, prev_dz = dz;
  }
}

TEST(SeedWander, EastFlightAtMidLatitudeIsTheSeedsSolutionToSecondOrder) {
  // NOTES.md §3's worked example (constant ω_in^n and f^b, exact increments) at 60°: the wander frame turns
  // against NED at v_E tan φ/(R_N + h) all the way, so every Earth term of seed-wander differs from seed's.
  const double lat = 60 * kDeg, lon = 0.1, h = 3000.0, vE = 250.0;
  const Vec3<double> v{0.0, vE, 0.0};
  const LocalEarth<double> e = local_earth(lat, h, v);
  const Vec3<double> f = cross(2.0 * e.w_ie_n + e.w_en_n, v) - Vec3<double>{0.0, 0.0, e.gravity};
  Errors prev_w{}, prev_s{}, prev_d{};
  for (double dt : {0.4, 0.2, 0.1}) {
    const Increment<double> in{e.w_in_n() * dt, f * dt, dt};
    NavState<double> a = NavState<double>::initial(Quat<double>::identity(), v, lat, lon, h);
    NavState<double> b = a;
    const long n = std::lround(600.0 / dt);
    for (long k = 0; k < n; ++k) {
      step<SeedWander>(a, in);
      step<SeedKernel>(b, in);
    }
    NavState<double> truth = NavState<double>::initial(
        Quat<double>::identity(), v, lat, lon + vE * 600.0 / ((e.radii.R_N + h) * std::cos(lat)), h);
    const Errors ew = errors(a, truth), es = errors(b, truth), d = errors(a, b);
    std::printf(
        "  dt %.2f: wander %.3e m %.3e m/s %.3e rad; seed %.3e m %.3e m/s %.3e rad; difference "
        "%.3e m %.3e m/s %.3e rad\n",
        dt, ew.r, ew.v, ew.att, es.r, es.v, es.att, d.r, d.v, d.att);
    EXPECT_LT(d.r, std::max(ew.r, es.r)) << dt;  // both second order, the difference no larger than either
    EXPECT_LT(d.v, std::max(ew.v, es.v)) << dt;
    if (prev_w.r > 0.0) {
      std::printf("    ratios: wander error %.2f, seed error %.2f, difference %.2f\n", prev_w.r / ew.r,
                  prev_s.r / es.r, prev_d.r / d.r);
      EXPECT_GT(prev_w.r / ew.r, 3.5) << dt;
      EXPECT_GT(prev_w.att / ew.att, 3.5) << dt;
      EXPECT_GT(prev_s.r / es.r, 3.5) << dt;
      EXPECT_GT(prev_d.r / d.r, 3.5) << dt;
    }
    prev_w = ew, prev_s = es, prev_d = d;
  }
}

// ---- 2. At rest at the pole itself. ----

TEST(SeedWander, ViewAtThePoleIsConsistentWithQne) {
  // q_ne exactly at the north pole (w = z = 0) and the south pole (x = y = 0) with a wander angle: the view's
  // λ = 0 and α must rebuild q_ne as q_ne(NED at λ = 0) ⊗ q_z(α), and in/out must give q_bw back.
  for (double alpha : {0.0, 0.7, -2.5, 3.0}) {
    for (double lat : {M_PI / 2, -M_PI / 2}) {
      const Quat<double> qz{std::cos(0.5 * alpha), 0.0, 0.0, std::sin(0.5 * alpha)};
      Quat<double> q = quat_ne_from_geodetic(lat, 0.0) * qz;
      if (lat > 0)
        q.w = q.z = 0.0;
      else
        q.x = q.y = 0.0;
      const NePosition<double> p = wander::view_from_quat_ne(q);
      EXPECT_EQ(p.lon, 0.0);
      EXPECT_NEAR(p.cos_wa, std::cos(alpha), 1e-15) << alpha << " " << lat;
      EXPECT_NEAR(p.sin_wa, std::sin(alpha), 1e-15) << alpha << " " << lat;
      const Quat<double> rebuilt =
          quat_ne_from_geodetic(p.lat, p.lon) * wander::quat_z_from_cos_sin(p.cos_wa, p.sin_wa);
      EXPECT_LT(test::attitude_error(rebuilt, q), 1e-15) << alpha << " " << lat;
      // Mid latitude: geodetic_from_quat_ne's own α.
      const Quat<double> q45 = quat_ne_from_geodetic(0.8, 0.3) * qz;
      const NePosition<double> p45 = wander::view_from_quat_ne(q45);
      EXPECT_NEAR(p45.cos_wa, std::cos(alpha), 1e-15);
      EXPECT_NEAR(p45.sin_wa, std::sin(alpha), 1e-15);
    }
  }
}

/// One hour at 100 Hz at rest at latitude `lat` (λ = 0) with the closed-form increments
/// ω_ib^b = C_nb ω_ie^n, f^b = −C_nb g^n; `exact_pole` puts q_ne exactly on the pole (w = z = 0 at the north
/// pole, x = y = 0 at the south) with a wander angle of 1 rad. Worst position, speed and Earth-frame attitude
/// errors.
template <class K>
Errors rest(double lat, bool exact_pole) {
  const double h = 250.0, dt = 0.01;
  const Quat<double> q0 = quat_from_euler(Euler<double>{2 * kDeg, -3 * kDeg, 130 * kDeg});
  const Increment<double> in = test::resting_increment(q0, lat, h, dt);
  NavState<double> s = NavState<double>::initial(q0, Vec3<double>::zero(), lat, 0.0, h);
  if (exact_pole) {
    s.q_ne = quat_ne_from_geodetic(lat, 0.0) * Quat<double>{std::cos(0.5), 0.0, 0.0, std::sin(0.5)};
    if (lat > 0)
      s.q_ne.w = s.q_ne.z = 0.0;
    else
      s.q_ne.x = s.q_ne.y = 0.0;
  }
  const EarthView truth = earth_view(NavState<double>::initial(q0, Vec3<double>::zero(), lat, 0.0, h));
  Errors worst{0.0, 0.0, 0.0};
  for (int k = 0; k < 360000; ++k) {
    step<K>(s, in);
    if (k % 100 == 99 || k == 0) {
      const Errors e = errors(earth_view(s), truth);
      worst = {std::max(worst.r, e.r), std::max(worst.v, e.v), std::max(worst.att, e.att)};
      if (!finite(s))
        return {NAN, NAN, NAN};
    }
  }
  return worst;
}

/// Rounding level for 360000 identical steps: the step's own rounding (≈ 1e-16 relative, the in/out
/// conversion's two quaternion products included) repeats identically at rest and adds up linearly:
/// 360000 × 2.2e-16 = 8e-11 rad of attitude. The seed's own floor for this hour at 45° is 5.7e-5 m,
/// 1.0e-7 m/s, 3.5e-11 rad (OneHourAtRestNearThePoleLikeTheSeed prints it); seed_test.cpp allows 1e-3 m,
/// 1e-6 m/s, 1e-8 rad.
void expect_rounding_level(const Errors& e) {
  EXPECT_LT(e.att, 1e-10);
  EXPECT_LT(e.v, 2e-7);
  EXPECT_LT(e.r, 1e-4);
}

TEST(SeedWander, OneHourAtRestAtTheNorthPole) {
  for (bool exact : {false, true}) {
    const Errors e = rest<SeedWander>(M_PI / 2, exact);
    std::printf("  at the pole%s: worst %.3e m, %.3e m/s, %.3e rad\n", exact ? " (q_ne exactly on it)" : "",
                e.r, e.v, e.att);
    expect_rounding_level(e);
  }
}

TEST(SeedWander, OneHourAtRestAtTheSouthPole) {
  for (bool exact : {false, true}) {
    const Errors e = rest<SeedWander>(-M_PI / 2, exact);
    std::printf("  at the south pole%s: worst %.3e m, %.3e m/s, %.3e rad\n",
                exact ? " (q_ne exactly on it)" : "", e.r, e.v, e.att);
    expect_rounding_level(e);
  }
}

TEST(SeedWander, OneHourAtRestNearThePoleLikeTheSeed) {
  const double lat = 89.9999 * kDeg;
  const Errors w = rest<SeedWander>(lat, false), s = rest<SeedKernel>(lat, false);
  std::printf("  at 89.9999 deg: wander %.3e m, %.3e m/s, %.3e rad; seed %.3e m, %.3e m/s, %.3e rad\n", w.r,
              w.v, w.att, s.r, s.v, s.att);
  expect_rounding_level(w);
  // The same hour at 45°, where nothing is near a pole: the wander step's rounding floor there.
  const Errors w45 = rest<SeedWander>(45 * kDeg, false), s45 = rest<SeedKernel>(45 * kDeg, false);
  std::printf("  at 45 deg: wander %.3e m, %.3e m/s, %.3e rad; seed %.3e m, %.3e m/s, %.3e rad\n", w45.r,
              w45.v, w45.att, s45.r, s45.v, s45.att);
  expect_rounding_level(w45);
}

// ---- 3. Through the pole. ----

TEST(SeedWander, PassThroughThePoleIsLikeAMidLatitudePass) {
  // 250 m/s due north from 500 m before the pole to 500 m past it (over λ = π), 100 Hz, against the same
  // flight at 45°.
  const double h = 1000.0, dt = 0.01;
  const double R_pole = MeridianFlight::R_M(1.0) + h, R_45 = MeridianFlight::R_M(std::sin(45 * kDeg)) + h;
  const MeridianFlight pole{M_PI / 2 - 500.0 / R_pole, 250.0 / R_pole, h};
  const MeridianFlight mid{45 * kDeg, 250.0 / R_45, h};
  NavState<double> end;
  const Errors w = fly<SeedWander>(pole, dt, 4.0, &end), wm = fly<SeedWander>(mid, dt, 4.0);
  const Errors s = fly<SeedKernel>(pole, dt, 4.0), sm = fly<SeedKernel>(mid, dt, 4.0);
  std::printf(
      "  pole pass: wander %.3e m %.3e m/s %.3e rad (at 45 deg %.3e m %.3e m/s %.3e rad); end lat %.6f "
      "deg lon %.6f deg\n",
      w.r, w.v, w.att, wm.r, wm.v, wm.att, end.lat / kDeg, end.lon / kDeg);
  std::printf("  pole pass: seed %.3e m %.3e m/s %.3e rad (at 45 deg %.3e m %.3e m/s %.3e rad)\n", s.r, s.v,
              s.att, sm.r, sm.v, sm.att);
  EXPECT_TRUE(std::isfinite(w.r) && std::isfinite(w.v) && std::isfinite(w.att));
  EXPECT_LT(w.r, 10 * wm.r + 1e-6);
  EXPECT_LT(w.v, 10 * wm.v + 1e-9);
  EXPECT_LT(w.att, 10 * wm.att + 1e-12);
  EXPECT_NEAR(end.lat, M_PI - pole.lat(4.0), 1e-9);
  EXPECT_NEAR(std::abs(end.lon), M_PI, 1e-9);
  EXPECT_FALSE(s.att < 1e-3);  // the NED kernel does fail there (or is NaN)
}

// ---- 4. The pole's selects in the batch lanes. ----

TEST(SeedWander, ScalarAndBatchAgreeBitForBitOnAndThroughThePoles) {
  // Lanes exactly on either pole (q_ne components zero, a wander angle), at 89.9999°, at 45°, and on the pole
  // pass: the pole masks of every lane are the scalar step's, to the bit, after 400 samples.
  constexpr std::size_t L = kLanes<Batch>;
  const double h = 1000.0, dt = 0.01, R_pole = MeridianFlight::R_M(1.0) + h;
  const MeridianFlight pass{M_PI / 2 - 500.0 / R_pole, 250.0 / R_pole, h};
  std::array<NavState<double>, L> scalar;
  for (std::size_t i = 0; i < L; ++i) {
    const double lat = std::array<double, 4>{M_PI / 2, -M_PI / 2, 89.9999 * kDeg, 45 * kDeg}[i % 4];
    scalar[i] = NavState<double>::initial(quat_from_euler(Euler<double>{0.1 * i, -0.05 * i, 0.3 * i}),
                                          Vec3<double>{10.0 * i, -5.0, 0.1}, lat, 0.0, 100.0 * i);
    const Quat<double> qz{std::cos(0.3 * i), 0.0, 0.0, std::sin(0.3 * i)};
    scalar[i].q_ne = scalar[i].q_ne * qz;
    if (i % 4 == 0)
      scalar[i].q_ne.w = scalar[i].q_ne.z = 0.0;
    if (i % 4 == 1)
      scalar[i].q_ne.x = scalar[i].q_ne.y = 0.0;
  }
  scalar[L - 1] = pass.initial(dt);
  NavState<Batch> batch = test::pack(scalar);
  for (int k = 0; k < 400; ++k) {
    std::array<Increment<double>, L> lanes;
    for (std::size_t i = 0; i < L; ++i) {
      lanes[i] = i == L - 1 ? pass.increment(k * dt, (k + 1) * dt)
                            : Increment<double>{{1e-4 * i, -2e-4, 3e-4}, {0.01 * i, 0.02, -0.098}, dt};
      step<SeedWander>(scalar[i], lanes[i]);
    }
    const Increment<Batch> in = test::pack(lanes);
    SeedWander::step<Batch>(batch, std::span<const Increment<Batch>, 1>(&in, 1));
  }
  for (std::size_t i = 0; i < L; ++i) {
    std::vector<double> expect, got;
    NavState<double> c = scalar[i];
    c.for_each_field([&](double& v) { expect.push_back(v); });
    NavState<Batch> b = batch;
    b.for_each_field([&](Batch& v) { got.push_back(lane_get(v, i)); });
    for (std::size_t f = 0; f < got.size(); ++f) {
      EXPECT_TRUE(std::isfinite(got[f])) << "lane " << i << " field " << f;
      EXPECT_EQ(std::bit_cast<std::uint64_t>(got[f]), std::bit_cast<std::uint64_t>(expect[f]))
          << "lane " << i << " field " << f << ": " << got[f] << " vs " << expect[f];
    }
  }
}

}  // namespace
}  // namespace strapbench
