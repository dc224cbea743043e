// The ECEF derivation (kinematics.hpp: kinematics_ecef) and the polar motions: the ECEF path against the
// NED path on every NED motion and on NED forms of the polar motions away from the pole, closed forms at
// and around the poles, the pole convention in truth.txt, and truth_ecef.txt.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <unistd.h>

#include "strapbench/convert/ecef.hpp"
#include "strapbench/io/text_table.hpp"
#include "strapbench/reference/frames.hpp"
#include "strapbench/reference/generator.hpp"
#include "strapbench/reference/output.hpp"
#include "support.hpp"

namespace strapbench::reference {
namespace {

using test::make;
using test::norm;

constexpr double kGammaPolar =
    9.8321849378;  // WGS84 normal gravity at the poles [m/s²] (NIMA TR8350.2, 3rd ed., §4.2)

/// A NED motion re-posed in ECEF: r_e from convert/ecef.hpp's ecef_from_geodetic (jets), q_be = q_ne ⊗ q_bn.
template <class M>
struct AsEcef {
  M m;
  template <class S>
  EcefPose<S> pose(const S& t) const {
    const Pose<S> p = m.pose(t);
    return {ecef_from_geodetic(p.lat, p.lon, p.h), q_ne(p.lat, p.lon) * p.q_bn};
  }
  Spectrum spectrum() const { return m.spectrum(); }
};

double wrapped(Real a) {
  return std::abs(static_cast<double>(std::remainder(a, 2 * kPi)));
}

struct Worst {
  double f = 0, w = 0, v = 0, a = 0, w_nb = 0, w_in = 0, att = 0, lat = 0, lon = 0, h = 0, r = 0;
  void print(const char* what) const {
    std::printf(
        "[ measured ] %s: f %.1e, w_ib %.1e, v_n %.1e, dv_n/dt %.1e, w_nb %.1e, w_in %.1e (relative to "
        "1+|x|); "
        "q_bn %.1e rad, lat %.1e rad, lon %.1e rad, h %.1e m, r_e %.1e m\n",
        what, f, w, v, a, w_nb, w_in, att, lat, lon, h, r);
  }
};

double rel(const Vec3<Real>& a, const Vec3<Real>& b) {
  return norm(a - b) / (1 + norm(b));
}

/// Every field of the ECEF derivation `e` against the NED derivation `n` of the same trajectory.
void expect_same(const Kinematics& e, const Kinematics& n, const char* name, double t, Worst& w) {
  const double ef = rel(e.f_b, n.f_b), ew = rel(e.w_ib_b, n.w_ib_b), ev = rel(e.v_n, n.v_n),
               ea = rel(e.a_n, n.a_n), ewnb = rel(e.w_nb_b, n.w_nb_b), ewin = rel(e.w_in_n, n.w_in_n),
               eq = test::angle_between(e.q_bn, n.q_bn), elat = std::abs(double(e.lat - n.lat)),
               elon = wrapped(e.lon - n.lon), eh = std::abs(double(e.h - n.h)), er = norm(e.r_e - n.r_e);
  EXPECT_LT(ef, 1e-14) << name << " t=" << t;
  EXPECT_LT(ew, 1e-15) << name << " t=" << t;
  EXPECT_LT(ev, 1e-14) << name << " t=" << t;
  EXPECT_LT(ea, 1e-13) << name << " t=" << t;
  EXPECT_LT(ewnb, 1e-15) << name << " t=" << t;
  EXPECT_LT(ewin, 1e-15) << name << " t=" << t;
  EXPECT_LT(eq, 1e-15) << name << " t=" << t;
  EXPECT_LT(elat, 1e-15) << name << " t=" << t;
  EXPECT_LT(elon, 1e-15) << name << " t=" << t;
  EXPECT_LT(eh, 1e-8) << name << " t=" << t;
  EXPECT_LT(er, 1e-8) << name << " t=" << t;
  EXPECT_LT(rel(e.v_e, n.v_e), 1e-14) << name << " t=" << t;
  EXPECT_LT(test::angle_between(e.q_be, n.q_be), 1e-15) << name << " t=" << t;
  w.f = std::max(w.f, ef);
  w.w = std::max(w.w, ew);
  w.v = std::max(w.v, ev);
  w.a = std::max(w.a, ea);
  w.w_nb = std::max(w.w_nb, ewnb);
  w.w_in = std::max(w.w_in, ewin);
  w.att = std::max(w.att, eq);
  w.lat = std::max(w.lat, elat);
  w.lon = std::max(w.lon, elon);
  w.h = std::max(w.h, eh);
  w.r = std::max(w.r, er);
}

TEST(ReferencePolar, EcefDerivationAgreesWithTheNedDerivationOnEveryNedMotion) {
  Worst worst;
  test::for_each_motion([&](const auto& m) {
    using M = std::decay_t<decltype(m)>;
    if constexpr (!kHasEcefPose<M>) {
      const AsEcef<M> e{m};
      for (const double t : {0.0, 0.37, 15.2, 101.0, 143.0, 271.5, 441.0, 599.0})
        expect_same(kinematics(e, Real(t)), kinematics(m, Real(t)), M::kName, t, worst);
    }
  });
  worst.print("ECEF vs NED derivation, every NED motion re-posed in ECEF");
}

// The polar motions written as NED poses (lat, lon, h, q_bn) where NED is regular, from their documented
// geometry: transpolar on meridian λ0 at latitude π/2 + u before the pole, on λ0 + π at π/2 − u after it
// (heading 0, then 180°); pole-circle at latitude φc, longitude λ0 + Ωt, heading 90°.
struct TranspolarNed {
  motion::Transpolar m;
  template <class S>
  Pose<S> pose(const S& t) const {
    const S u = m.omega_u * (t - Real(m.t_pole));
    const bool after = value(u) > 0;
    const S lat = after ? S(0.5L * kPi) - u : S(0.5L * kPi) + u;
    const S lon = S(after ? Real(m.lon0) + kPi - 2 * kPi : Real(m.lon0));
    return {lat, lon, S(m.h0), motion::quat_rpy(S(m.roll), S(m.pitch), S(after ? kPi : 0.0L))};
  }
  Spectrum spectrum() const { return m.spectrum(); }
};
struct PoleCircleNed {
  motion::PoleCircle m;
  template <class S>
  Pose<S> pose(const S& t) const {
    return {S(m.lat_c), m.lon0 + m.omega * t, S(m.h), motion::quat_rpy(S(0), S(0), S(0.5L * kPi))};
  }
  Spectrum spectrum() const { return m.spectrum(); }
};

TEST(ReferencePolar, PolarMotionsAgreeWithTheirNedFormsAwayFromThePole) {
  Worst worst;
  const auto tp = make<motion::Transpolar>("lon=-70deg,roll=3deg,pitch=-2deg");
  const TranspolarNed tp_ned{tp};
  for (const double t : {0.0, 10.0, 300.0, 450.0, 750.0, 1100.0, 1200.0})
    expect_same(kinematics(tp, Real(t)), kinematics(tp_ned, Real(t)), "transpolar", t, worst);
  for (const char* params : {"", "pole=-1,lon=100deg,radius=20km,speed=80m/s,h=-200m"}) {
    const auto pc = make<motion::PoleCircle>(params);
    const PoleCircleNed pc_ned{pc};
    for (const double t : {0.0, 33.3, 301.0, 599.0})
      expect_same(kinematics(pc, Real(t)), kinematics(pc_ned, Real(t)), "pole-circle", t, worst);
  }
  worst.print("transpolar (lat <= 89.7 deg), pole-circle (89.97 deg): ECEF vs their NED forms");
}

TEST(ReferencePolar, PoleRestReadsEarthRateAndPolarGravity) {
  for (const double pole : {1.0, -1.0}) {
    const auto m = make<motion::PoleRest>(std::string("roll=5deg,pitch=-3deg,yaw=40deg,pole=") +
                                          (pole > 0 ? "1" : "-1"));
    const TrajectoryOf<motion::PoleRest> tr(m);
    // In the pole's NED frame (λ = 0) the Earth axis +z_e is up (−D) at the north pole, down at the south.
    const Quat<double> q_nb = conj(quat_from_euler(Euler<double>{m.roll, m.pitch, m.yaw}));
    const Vec3<double> w_expected = rotate(q_nb, Vec3<double>{0, 0, -pole * wgs84::kOmegaE});
    const Vec3<double> f_expected = rotate(q_nb, Vec3<double>{0, 0, -kGammaPolar});
    const double gamma_p = wgs84::kGammaE * (1 + wgs84::kSomiglianaK) / std::sqrt(1 - wgs84::kE2);
    for (const double t : {0.0, 1.0, 599.0}) {
      const Kinematics k = tr.at(t);
      EXPECT_EQ(k.r_e.x, 0);
      EXPECT_EQ(k.r_e.y, 0);
      EXPECT_NEAR(double(k.r_e.z), pole * wgs84::kB, 1e-8);
      EXPECT_NEAR(double(k.h), 0.0, 1e-8);
      EXPECT_EQ(k.lon, 0);
      EXPECT_NEAR(double(k.lat), pole * M_PI / 2, 1e-18);
      EXPECT_LT(std::abs(std::sqrt(norm2(k.w_ib_b)) - Real(wgs84::kOmegaE)),
                1e-15L * wgs84::kOmegaE);  // |q_be| = 1 to the sin/cos rounding
      EXPECT_LT(norm(test::to_double(k.w_ib_b) - w_expected), 4e-16 * wgs84::kOmegaE);  // double's C_nb
      // The published value is given to 1e-10 (truncated); Somigliana's closed form at the pole,
      // γ_p = γ_e (1 + k) / √(1 − e²), to the series' rounding.
      EXPECT_NEAR(norm(k.f_b), kGammaPolar, 1e-10);
      EXPECT_LT(norm(test::to_double(k.f_b) - f_expected), 1e-10);
      EXPECT_NEAR(double(k.gravity), kGammaPolar, 1e-10);
      EXPECT_NEAR(double(k.gravity), gamma_p, 4e-15 * gamma_p);
      EXPECT_LT(norm(k.v_n) + norm(k.v_e) + norm(k.a_n) + norm(k.w_nb_b), 1e-30);
      const io::NavRecord n = nav_record(k);
      EXPECT_NEAR(n.lat_deg, pole * 90.0, 1e-13);
      EXPECT_EQ(n.lon_deg, 0.0);
      EXPECT_NEAR(n.roll_deg, 5.0, 1e-12);
      EXPECT_NEAR(n.pitch_deg, -3.0, 1e-12);
      EXPECT_NEAR(n.yaw_deg, 40.0, 1e-12);
    }
    std::printf(
        "[ measured ] pole-rest pole=%+g: |f| - 9.8321849378 = %.1e m/s2, gamma/gamma_p(closed form) - 1 = "
        "%.1e, "
        "|w|/w_e - 1 = %.1e\n",
        pole, norm(tr.at(0).f_b) - kGammaPolar, double(tr.at(0).gravity) / gamma_p - 1,
        double(std::sqrt(norm2(tr.at(0).w_ib_b)) / Real(wgs84::kOmegaE) - 1));
  }
}

TEST(ReferencePolar, TranspolarCrossesThePoleAtConstantHeightAndDesignedSpeed) {
  const auto m = make<motion::Transpolar>("lon=30deg");
  const double lon0 = 30 * M_PI / 180, speed = 250, h = 10000;
  const TrajectoryOf<motion::Transpolar> tr(m);
  const Kinematics p = tr.at(600);
  EXPECT_EQ(p.r_e.x, 0);
  EXPECT_EQ(p.r_e.y, 0);
  EXPECT_NEAR(double(p.r_e.z), wgs84::kB + h, 1e-8);
  EXPECT_NEAR(norm(p.v_e), speed, 1e-12);
  EXPECT_LT(norm(test::to_double(p.v_e) - Vec3<double>{-speed * std::cos(lon0), -speed * std::sin(lon0), 0}),
            1e-12);
  // The pole convention: λ = 0, the λ = 0 meridian's NED frame (N = −x_e, E = y_e): v_N = V cos λ0,
  // v_E = −V sin λ0, yaw = −λ0, no NaN.
  const io::NavRecord n = nav_record(p);
  EXPECT_EQ(n.lon_deg, 0.0);
  EXPECT_NEAR(n.lat_deg, 90.0, 1e-13);
  EXPECT_NEAR(n.h, h, 1e-8);
  EXPECT_NEAR(n.v_N, speed * std::cos(lon0), 1e-12);
  EXPECT_NEAR(n.v_E, -speed * std::sin(lon0), 1e-12);
  EXPECT_NEAR(n.v_D, 0.0, 1e-12);
  EXPECT_NEAR(n.yaw_deg, -30.0, 1e-12);
  EXPECT_NEAR(n.roll_deg, 0.0, 1e-12);
  EXPECT_NEAR(n.pitch_deg, 0.0, 1e-12);
  for (const Vec3<Real>& v : {p.f_b, p.w_ib_b, p.w_nb_b, p.w_in_n, p.a_n})
    EXPECT_TRUE(std::isfinite(double(v.x)) && std::isfinite(double(v.y)) && std::isfinite(double(v.z)));
  // Height constant, ground speed (R_M(φ) + h) ω_u = V (R_M(φ) + h)/(R_M(π/2) + h), on meridian λ0 then λ0 +
  // π.
  const Real R_pole = wgs84::radii_from_sin(Real(1)).R_M;
  double worst_h = 0, worst_v = 0;
  for (int i = 0; i <= 120; ++i) {
    const Real t = 10.0L * i;
    const Kinematics k = tr.at(t);
    const Real R_M = wgs84::radii_from_sin(std::sin(k.lat)).R_M;
    const double ev = std::abs(norm(k.v_e) / double(speed * (R_M + h) / (R_pole + h)) - 1);
    worst_h = std::max(worst_h, std::abs(double(k.h) - h));
    worst_v = std::max(worst_v, ev);
    EXPECT_NEAR(double(k.h), h, 1e-8) << double(t);
    EXPECT_LT(ev, 1e-15) << double(t);
    if (i != 60) {  // along the meridian: v_N = ±|v|, v_E = 0
      EXPECT_NEAR(std::abs(double(k.v_n.x)), double(norm(k.v_e)), 1e-9) << double(t);
    }
    if (i < 60) {
      EXPECT_LT(wrapped(k.lon - Real(lon0)), 1e-15) << double(t);
    }
    if (i > 60) {
      EXPECT_LT(wrapped(k.lon - Real(lon0) - kPi), 1e-15) << double(t);
    }
  }
  const double ends = norm(tr.at(0).v_e) / speed - 1;
  std::printf(
      "[ measured ] transpolar: |h - 10 km| <= %.1e m, ground speed vs design %.1e relative; at 0 s "
      "it is %.2e below the pole's\n",
      worst_h, worst_v, -ends);
  EXPECT_NEAR(-ends, 5.6e-6, 0.2e-6);  // (3/2) e'^2 u^2, u = 150 km / R
}

TEST(ReferencePolar, PoleCircleKeepsItsDistanceFromTheAxisHeightAndSpeed) {
  for (const char* params : {"", "pole=-1,radius=500m,speed=5m/s,h=0m"}) {
    const auto m = make<motion::PoleCircle>(params);
    const TrajectoryOf<motion::PoleCircle> tr(m);
    const double lat0 = double(tr.at(0).lat);
    for (const double t : {0.0, 17.0, 250.0, 599.9}) {
      const Kinematics k = tr.at(t);
      EXPECT_NEAR(std::hypot(double(k.r_e.x), double(k.r_e.y)), m.radius, 1e-11) << params;
      EXPECT_NEAR(double(k.h), m.h, 1e-8) << params;
      EXPECT_NEAR(double(k.lat), lat0, 1e-16) << params;
      EXPECT_NEAR(norm(k.v_e), m.omega * m.radius, 1e-13) << params;
      EXPECT_NEAR(double(k.v_n.y), m.omega * m.radius, 1e-12) << params;  // eastward
      // Level, heading along the circle: yaw 90°.
      const io::NavRecord n = nav_record(k);
      EXPECT_NEAR(n.yaw_deg, 90.0, 1e-11) << params;
      EXPECT_NEAR(n.roll_deg, 0.0, 1e-11) << params;
      EXPECT_NEAR(n.pitch_deg, 0.0, 1e-11) << params;
    }
  }
}

// ECEF-level finite differences (pole-safe): ṙ_e and ω_eb^b = 2 vec(q_be* q̇_be) against 4th-order central
// differences of r_e and q_be, including the pole epoch.
TEST(ReferencePolar, EcefJetsAgreeWithCentralDifferencesAcrossThePole) {
  double worst_v = 0, worst_w = 0;
  const auto tp = make<motion::Transpolar>("lon=30deg,roll=2deg");
  const auto pc = make<motion::PoleCircle>();
  auto check = [&](const Trajectory& tr, Real t) {
    const Kinematics k = tr.at(t);
    const Real d = 1e-3L;
    auto c = [&](auto f) {
      return (Real(1) / (12 * d)) * (f(t - 2 * d) - f(t + 2 * d) + Real(8) * (f(t + d) - f(t - d)));
    };
    const Vec3<Real> v_fd = c([&](Real s) { return tr.at(s).r_e; });
    const auto qv = [&](Real s) { return tr.at(s).q_be.vec(); };
    const auto qw = [&](Real s) { return Vec3<Real>{tr.at(s).q_be.w, 0, 0}; };
    const Quat<Real> dq{c(qw).x, c(qv).x, c(qv).y, c(qv).z};
    const Vec3<Real> w_eb = Real(2) * (conj(k.q_be) * dq).vec();
    const Vec3<Real> w_eb_k = k.w_ib_b - rotate(conj(k.q_be), Vec3<Real>{0, 0, Real(wgs84::kOmegaE)});
    const double ev = rel(k.v_e, v_fd), ew = rel(w_eb_k, w_eb);
    EXPECT_LT(ev, 1e-8) << double(t);
    EXPECT_LT(ew, 1e-12) << double(t);
    worst_v = std::max(worst_v, ev);
    worst_w = std::max(worst_w, ew);
  };
  const TrajectoryOf<motion::Transpolar> ttp(tp);
  const TrajectoryOf<motion::PoleCircle> tpc(pc);
  for (const double t : {0.0, 599.0, 600.0, 600.001, 900.0})
    check(ttp, t);
  for (const double t : {0.0, 100.0})
    check(tpc, t);
  std::printf(
      "[ measured ] ECEF jets vs 4th-order differences (transpolar incl. the pole, pole-circle): v_e "
      "%.1e, w_eb %.1e (relative to 1 + |x|)\n",
      worst_v, worst_w);
}

std::string read_text(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ReferencePolar, TruthFilesAtThePoleEpochHoldNoNaNAndTheConvention) {
  const auto m = make<motion::Transpolar>("lon=-45deg");
  const TrajectoryOf<motion::Transpolar> tr(m);
  GenerateOptions opt;
  opt.rate = 100;
  opt.duration = 10;
  opt.t0 = 595;
  const ReferenceData d = generate(tr, opt);
  ASSERT_EQ(d.truth.size(), 1001u);
  ASSERT_EQ(d.truth_ecef.size(), 1001u);
  ASSERT_EQ(d.truth[500].t, 600.0);
  for (const auto& r : d.imu)
    for (double x : {r.dtheta.x, r.dtheta.y, r.dtheta.z, r.dvel.x, r.dvel.y, r.dvel.z})
      ASSERT_TRUE(std::isfinite(x));
  for (std::size_t k = 0; k < d.truth.size(); ++k) {
    const io::NavRecord& n = d.truth[k];
    for (double x : {n.lat_deg, n.lon_deg, n.h, n.v_N, n.v_E, n.v_D, n.roll_deg, n.pitch_deg, n.yaw_deg})
      ASSERT_TRUE(std::isfinite(x)) << k;
    const EcefRecord& e = d.truth_ecef[k];
    EXPECT_EQ(e.t, n.t);
    for (double x : {e.r_e.x, e.r_e.y, e.r_e.z, e.v_e.x, e.v_e.y, e.v_e.z, e.qw, e.qx, e.qy, e.qz})
      ASSERT_TRUE(std::isfinite(x)) << k;
  }
  const io::NavRecord& pole = d.truth[500];
  EXPECT_EQ(pole.lon_deg, 0.0);
  EXPECT_EQ(pole.lat_deg, 90.0);
  EXPECT_NEAR(pole.yaw_deg, 45.0, 1e-12);
  EXPECT_EQ(d.truth_ecef[500].r_e.x, 0.0);
  EXPECT_EQ(d.truth_ecef[500].r_e.y, 0.0);
  EXPECT_NEAR(d.truth[499].lon_deg, -45.0, 1e-12);
  EXPECT_NEAR(d.truth[501].lon_deg, 135.0, 1e-12);

  const auto dir =
      std::filesystem::temp_directory_path() / ("strapbench_polar_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  ParamValues params;
  make_motion("transpolar", "lon=-45deg", &params);
  write_reference(dir.string(), *find_motion("transpolar"), params, opt, d);
  for (const char* f : {"truth.txt", "truth_ecef.txt", "imu.txt", "meta.json"}) {
    const std::string text = read_text(dir / f);
    EXPECT_FALSE(text.empty()) << f;
    EXPECT_EQ(text.find("nan"), std::string::npos) << f;
    EXPECT_EQ(text.find("inf"), std::string::npos) << f;
  }
  EXPECT_NE(read_text(dir / "meta.json").find("\"truth_ecef\": \"truth_ecef.txt\""), std::string::npos);
  // truth_ecef.txt reads back exactly, 11 columns, its pole row on the axis.
  std::vector<std::vector<double>> rows;
  io::read_table((dir / "truth_ecef.txt").string(),
                 {"t", "x", "y", "z", "vx", "vy", "vz", "qw", "qx", "qy", "qz"},
                 [&](long, const std::vector<double>& f) { rows.push_back(f); });
  ASSERT_EQ(rows.size(), 1001u);
  EXPECT_EQ(rows[500][0], 600.0);
  EXPECT_EQ(rows[500][1], 0.0);
  EXPECT_EQ(rows[500][2], 0.0);
  EXPECT_EQ(rows[777][3], d.truth_ecef[777].r_e.z);
  EXPECT_EQ(rows[777][10], d.truth_ecef[777].qz);
  std::filesystem::remove_all(dir);
}

// body_interval on an interval that starts, contains or ends at the pole: q_bi from q_be, no NaN, and the
// attitude change equals the integrated body rate (a fine RK4 is in body_interval_test; here the interval
// is short and smooth, so Δθ and ϕ differ by the second-order coning term only, ≤ |Δθ|²).
TEST(ReferencePolar, BodyIntervalAcrossThePoleIsFinite) {
  const TrajectoryOf<motion::Transpolar> tr(make<motion::Transpolar>("roll=2deg"));
  for (const Real a : {599.99L, 599.995L, 600.0L}) {
    const BodyInterval bi = body_interval(tr, a, a + 0.01L, choose_rule(tr.spectrum(), 0.01));
    EXPECT_TRUE(std::isfinite(double(bi.phi.x)) && std::isfinite(double(bi.phi.y)) &&
                std::isfinite(double(bi.phi.z)));
    EXPECT_LT(norm(bi.phi - bi.inc.dtheta), norm2(bi.inc.dtheta) + 1e-18);
  }
}

}  // namespace
}  // namespace strapbench::reference
