// The IMU error model against its definitions: units, each term alone, the noise's rate independence, the
// Gauss–Markov statistics, quantization, and lanes equal to the scalar path vehicle by vehicle.
#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <vector>

#include "strapbench/io/json.hpp"
#include "strapbench/sensors/grades.hpp"
#include "strapbench/sensors/imu_error.hpp"

namespace strapbench::sensors {
namespace {

constexpr double kDeg = 3.141592653589793 / 180.0;

TEST(ImuErrorUnits, DataSheetUnitsToSi) {
  ImuErrorSpec p;
  p.gyro_bias_deg_h = 1.0;
  p.gyro_arw_deg_rt_h = 1.0;
  p.accel_bias_ug = 1.0;
  p.accel_vrw_ug_rt_hz = 1.0;
  p.gyro_misalign_arcsec = 3600.0;
  p.accel_nonlinearity_ug_g2 = 1.0;
  const ImuErrorSi s = to_si(p);
  EXPECT_DOUBLE_EQ(s.gyro_bias, 4.84813681109536e-6);  // 1 deg/h in rad/s
  EXPECT_DOUBLE_EQ(s.gyro_arw, kDeg / 60.0);           // 1 deg/√h = 2.909e-4 rad/√s
  EXPECT_DOUBLE_EQ(s.accel_bias, 9.80665e-6);
  EXPECT_DOUBLE_EQ(s.accel_vrw, 9.80665e-6);  // 1 µg/√Hz = 9.80665e-6 m/s/√s
  EXPECT_DOUBLE_EQ(s.gyro_misalign, kDeg);
  EXPECT_DOUBLE_EQ(s.accel_nonlin, 1e-6 / 9.80665);  // µg/g² in 1/(m/s²)
}

TEST(ImuGrades, FourGradesOrderedFromConsumerToNavigation) {
  const char* names[] = {"consumer-mems", "industrial-mems", "tactical", "navigation"};
  double prev_bias = 1e300, prev_arw = 1e300;
  for (const char* n : names) {
    const ImuGrade* g = find_imu_grade(n);
    ASSERT_NE(g, nullptr) << n;
    EXPECT_FALSE(g->device_class.empty());
    EXPECT_LT(g->spec.gyro_bias_deg_h, prev_bias) << n;
    EXPECT_LT(g->spec.gyro_arw_deg_rt_h, prev_arw) << n;
    prev_bias = g->spec.gyro_bias_deg_h, prev_arw = g->spec.gyro_arw_deg_rt_h;
  }
}

TEST(ImuGrades, JsonHasNameClassAndEveryFieldAndEscapesTheName) {
  ImuGrade g = *find_imu_grade("tactical");
  g.name = "my \"grade\"\\file\x01.txt";
  g.spec.gyro_bias_deg_h = 0.1 + 0.2;
  const io::Json j = io::Json::parse(io::json_text(imu_grade_json(g)));
  EXPECT_EQ(j["name"].get<std::string>(), g.name);
  EXPECT_EQ(j["device_class"].get<std::string>(), g.device_class);
  EXPECT_EQ(j.size(), 2 + spec_fields().size());
  for (const SpecField& f : spec_fields())
    EXPECT_EQ(j[f.name].get<double>(), g.spec.*f.member) << f.name;
  EXPECT_EQ(j.begin().key(), "name");
}

// A constant bias adds b·Δt, a scale factor M·Δθ: vehicle by vehicle, against the drawn constants, the model
// evaluated in long double. Each component is rounded once (ImuError's corrupt_sample): within ½ ulp of the
// model, plus the roundings of the error terms before it (~1e-3 ulp here).
TEST(ImuError, BiasAndScaleAreAppliedAsDefined) {
  ImuErrorSpec spec;
  spec.gyro_bias_deg_h = 10.0;
  spec.gyro_scale_ppm = 1000.0;
  spec.gyro_misalign_arcsec = 100.0;
  spec.accel_bias_ug = 1000.0;
  spec.accel_scale_ppm = 500.0;
  const ImuErrorCoefficients c(spec, 0.01);
  const Increment<double> exact{{0.01, -0.02, 0.005}, {0.05, 0.0, -0.098}, 0.01};
  using L = long double;
  const auto model = [&](const Mat3<double>& M, const Vec3<double>& x, const Vec3<double>& b) {
    const double xs[3] = {x.x, x.y, x.z}, bs[3] = {b.x, b.y, b.z};
    std::array<L, 3> y{};
    for (int r = 0; r < 3; ++r) {
      y[std::size_t(r)] = L(xs[r]) + L(c.dt) * L(bs[r]);
      for (int k = 0; k < 3; ++k)
        y[std::size_t(r)] += L(M.m[r][k]) * L(xs[k]);
    }
    return y;
  };
  const auto ulp = [](double x) { return std::nextafter(std::abs(x), 1e300) - std::abs(x); };
  for (std::uint64_t v = 0; v < 20; ++v) {
    ImuErrorState<double> e = draw_imu_errors<double>(c.si, 9, v);
    const ImuErrorState<double> e0 = e;
    const Increment<double> out = corrupt(exact, e, c, 9, 0, v);
    const auto want_dtheta = model(e0.M_g, exact.dtheta, e0.b_g),
               want_dvel = model(e0.M_a, exact.dvel, e0.b_a);
    EXPECT_NEAR(out.dtheta.x, double(want_dtheta[0]), 1e-18);
    EXPECT_NEAR(out.dtheta.z, double(want_dtheta[2]), 1e-18);
    EXPECT_NEAR(out.dvel.x, double(want_dvel[0]), 1e-17);
    EXPECT_NEAR(out.dvel.z, double(want_dvel[2]), 1e-17);
    const double got_dtheta[3] = {out.dtheta.x, out.dtheta.y, out.dtheta.z},
                 got_dvel[3] = {out.dvel.x, out.dvel.y, out.dvel.z};
    for (std::size_t r = 0; r < 3; ++r) {
      EXPECT_LE(double(std::abs(L(got_dtheta[r]) - want_dtheta[r])), 0.501 * ulp(got_dtheta[r]))
          << "vehicle " << v << " axis " << r;
      EXPECT_LE(double(std::abs(L(got_dvel[r]) - want_dvel[r])), 0.501 * ulp(got_dvel[r]))
          << "vehicle " << v << " axis " << r;
      // the scale factors lie on the grid of 1 + S (what makes I + M exact)
      EXPECT_EQ((1.0 + e0.M_g.m[r][r]) - 1.0, e0.M_g.m[r][r]);
      EXPECT_EQ((1.0 + e0.M_a.m[r][r]) - 1.0, e0.M_a.m[r][r]);
    }
    EXPECT_NE(e0.M_g.m[0][1], 0.0);
  }
}

// Drawn constants have the spec's σ: over 4096 vehicles the sample variance of each is within the 99.9%
// interval of σ²χ²_{n}/n (≈ ±5.2% at n = 12288 values: 5σ of √(2/n)).
TEST(ImuError, DrawnConstantsHaveTheSpecsSigma) {
  ImuErrorSpec spec;
  spec.gyro_bias_deg_h = 1.0;
  spec.accel_scale_ppm = 300.0;
  const ImuErrorSi si = to_si(spec);
  double sb = 0, ss = 0;
  std::size_t n = 0;
  for (std::uint64_t v = 0; v < 4096; v += kLanes<Batch>) {
    const auto e = draw_imu_errors<Batch>(si, 1234, vehicle_lanes<Batch>(v));
    for (std::size_t l = 0; l < kLanes<Batch>; ++l)
      for (int a = 0; a < 3; ++a) {
        const double b = lane_get(a == 0 ? e.b_g.x : a == 1 ? e.b_g.y : e.b_g.z, l);
        const double s = lane_get(e.M_a.m[a][a], l);
        sb += b * b, ss += s * s, ++n;
      }
  }
  const double rb = sb / double(n) / (si.gyro_bias * si.gyro_bias),
               rs = ss / double(n) / (si.accel_scale * si.accel_scale);
  const double bound = 5.0 * std::sqrt(2.0 / double(n));
  std::printf("[ measured ] var/sigma^2: gyro bias %.4f, accel scale %.4f (bound 1 +- %.4f)\n", rb, rs,
              bound);
  EXPECT_LT(std::abs(rb - 1.0), bound);
  EXPECT_LT(std::abs(rs - 1.0), bound);
}

// Angle random walk: the error summed over 1 s has variance N²·1 s whatever the sample rate (100 Hz and
// 1 kHz), within 5 standard errors of the sample variance (√(2/n)) over 4096 vehicles × 3 axes.
TEST(ImuError, RandomWalkStatisticsDoNotDependOnTheRate) {
  ImuErrorSpec spec;
  spec.gyro_arw_deg_rt_h = 0.125;
  spec.accel_vrw_ug_rt_hz = 50.0;
  const ImuErrorSi si = to_si(spec);
  for (double rate : {100.0, 1000.0}) {
    const ImuErrorCoefficients c(spec, 1.0 / rate);
    const Increment<Batch> exact{Vec3<Batch>::zero(), Vec3<Batch>::zero(), Batch(1.0 / rate)};
    double sg = 0, sa = 0;
    std::size_t n = 0;
    for (std::uint64_t v = 0; v < 4096; v += kLanes<Batch>) {
      const auto lanes = vehicle_lanes<Batch>(v);
      ImuErrorState<Batch> e = draw_imu_errors<Batch>(c.si, 5, lanes);
      Vec3<Batch> th = Vec3<Batch>::zero(), dv = Vec3<Batch>::zero();
      for (std::uint32_t k = 0; k < std::uint32_t(rate); ++k) {
        const auto out = corrupt(exact, e, c, 5, k, lanes);
        th += out.dtheta, dv += out.dvel;
      }
      for (std::size_t l = 0; l < kLanes<Batch>; ++l) {
        for (const Batch* x : {&th.x, &th.y, &th.z})
          sg += lane_get(*x, l) * lane_get(*x, l);
        for (const Batch* x : {&dv.x, &dv.y, &dv.z})
          sa += lane_get(*x, l) * lane_get(*x, l);
        n += 3;
      }
    }
    const double rg = sg / double(n) / (si.gyro_arw * si.gyro_arw),
                 ra = sa / double(n) / (si.accel_vrw * si.accel_vrw);
    const double bound = 5.0 * std::sqrt(2.0 / double(n));
    std::printf("[ measured ] %g Hz: var of 1 s of ARW / N^2 = %.4f, VRW %.4f (bound 1 +- %.4f)\n", rate, rg,
                ra, bound);
    EXPECT_LT(std::abs(rg - 1.0), bound);
    EXPECT_LT(std::abs(ra - 1.0), bound);
  }
}

// Gauss–Markov: stationary variance σ² and correlation e^{−lag/τ} at lag τ, over 4096 vehicles.
TEST(ImuError, GaussMarkovBiasHasItsVarianceAndCorrelationTime) {
  ImuErrorSpec spec;
  spec.gyro_bias_instability_deg_h = 0.1;
  spec.gyro_bias_tau_s = 2.0;
  const double dt = 0.01;
  const ImuErrorCoefficients c(spec, dt);
  const Increment<Batch> exact{Vec3<Batch>::zero(), Vec3<Batch>::zero(), Batch(dt)};
  double s00 = 0, s11 = 0, s01 = 0;
  std::size_t n = 0;
  for (std::uint64_t v = 0; v < 4096; v += kLanes<Batch>) {
    const auto lanes = vehicle_lanes<Batch>(v);
    ImuErrorState<Batch> e = draw_imu_errors<Batch>(c.si, 77, lanes);
    const Vec3<Batch> b0 = e.gm_g;
    for (std::uint32_t k = 0; k < 200; ++k)  // lag τ = 2 s
      corrupt(exact, e, c, 77, k, lanes);
    for (std::size_t l = 0; l < kLanes<Batch>; ++l)
      for (int a = 0; a < 3; ++a) {
        const double x0 = lane_get(a == 0 ? b0.x : a == 1 ? b0.y : b0.z, l);
        const double x1 = lane_get(a == 0 ? e.gm_g.x : a == 1 ? e.gm_g.y : e.gm_g.z, l);
        s00 += x0 * x0, s11 += x1 * x1, s01 += x0 * x1, ++n;
      }
  }
  const double var = c.si.gyro_gm_sigma * c.si.gyro_gm_sigma, dn = double(n);
  const double r0 = s00 / dn / var, r1 = s11 / dn / var, rho = s01 / std::sqrt(s00 * s11);
  // correlation coefficient: standard error (1 − ρ²)/√n
  const double rho_se = (1.0 - std::exp(-2.0)) / std::sqrt(dn);
  std::printf(
      "[ measured ] GM: var/sigma^2 %.4f at start, %.4f after tau; rho(tau) %.4f vs e^-1 = %.4f (5se %.4f)\n",
      r0, r1, rho, std::exp(-1.0), 5 * rho_se);
  EXPECT_LT(std::abs(r0 - 1.0), 5.0 * std::sqrt(2.0 / dn));
  EXPECT_LT(std::abs(r1 - 1.0), 5.0 * std::sqrt(2.0 / dn));
  EXPECT_LT(std::abs(rho - std::exp(-1.0)), 5.0 * rho_se);
}

// Quantization: every output a whole number of LSBs, and the running sum never more than half an LSB from
// the unquantized one (the residual is carried).
TEST(ImuError, QuantizationCarriesItsResidual) {
  ImuErrorSpec spec;
  spec.dtheta_lsb_urad = 1.0;
  spec.dvel_lsb_mm_s = 0.5;
  const ImuErrorCoefficients c(spec, 0.01);
  ImuErrorState<double> e = draw_imu_errors<double>(c.si, 3, 0);
  double sum_in = 0, sum_out = 0, sum_vin = 0, sum_vout = 0, worst = 0, worst_v = 0;
  for (std::uint32_t k = 0; k < 10000; ++k) {
    const Increment<double> exact{{3.3e-7 * std::sin(0.01 * k), 0, 0}, {0, 0, -0.0981 + 1e-5 * k}, 0.01};
    const auto out = corrupt(exact, e, c, 3, k, 0);
    EXPECT_EQ(out.dtheta.x / 1e-6, std::nearbyint(out.dtheta.x / 1e-6));
    sum_in += exact.dtheta.x, sum_out += out.dtheta.x, sum_vin += exact.dvel.z, sum_vout += out.dvel.z;
    worst = std::max(worst, std::abs(sum_out - sum_in) / 1e-6);
    worst_v = std::max(worst_v, std::abs(sum_vout - sum_vin) / 0.5e-3);
  }
  // Half an LSB (a tie rounds to even), plus the rounding of 10^4 running sums (< 1e-8 of an LSB here).
  std::printf(
      "[ measured ] quantized running sums within %.9f (dtheta), %.9f (dvel) LSB of the exact ones "
      "(bound 0.5)\n",
      worst, worst_v);
  EXPECT_LE(worst, 0.5 + 1e-6);
  EXPECT_LE(worst_v, 0.5 + 1e-6);
}

// A run of samples drawn at once (NoiseChunk, as the Monte Carlo draws them) gives each sample the normals
// its definition names: white noise from block (k, 0) and half of (k with the last bit cleared, 1), the
// Gauss–Markov drive from (k, 2) and (k, 3) at k ≡ 0 (mod 8); for runs of every length up to 16 from even
// and odd starts, bit for bit.
TEST(ImuError, NoiseChunkGivesEachSampleItsOwnDraws) {
  const ImuErrorCoefficients c(find_imu_grade("tactical")->spec, 0.01);
  const std::uint64_t seed = 77;
  const auto lanes = vehicle_lanes<Batch>(40);
  const VehicleKey<IntLanesOf<Batch>> key(seed, lanes);
  const auto same = [](const Batch& a, const Batch& b) {
    for (std::size_t l = 0; l < kLanes<Batch>; ++l)
      if (std::bit_cast<std::uint64_t>(lane_get(a, l)) != std::bit_cast<std::uint64_t>(lane_get(b, l)))
        return false;
    return true;
  };
  NoiseChunk<Batch, 16> chunk;
  for (std::uint32_t k0 : {0u, 1u, 6u, 7u, 8u, 13u, 1000001u})
    for (std::size_t n = 1; n <= 16; ++n) {
      chunk.draw(key, c, k0, n);
      for (std::size_t j = 0; j < n; ++j) {
        const std::uint32_t k = k0 + std::uint32_t(j);
        const auto own = normals4<Batch>(seed, k, 0, lanes),
                   shared = normals4<Batch>(seed, k & ~1u, 1, lanes);
        const WhiteNoise<Batch> w = chunk.white(j);
        for (std::size_t i = 0; i < 4; ++i)
          EXPECT_TRUE(same(w.n[i], own[i]))
              << "k0 " << k0 << " n " << n << " sample " << k << " normal " << i;
        for (std::size_t i = 0; i < 2; ++i)
          EXPECT_TRUE(same(w.n[4 + i], shared[2 * (k & 1u) + i]))
              << "k0 " << k0 << " n " << n << " sample " << k;
        if (k % kGaussMarkovEvery == 0) {
          const auto [g0, g1] = chunk.gauss_markov(j);
          const auto w0 = normals4<Batch>(seed, k, 2, lanes), w1 = normals4<Batch>(seed, k, 3, lanes);
          for (std::size_t i = 0; i < 4; ++i) {
            EXPECT_TRUE(same(g0[i], w0[i])) << "k0 " << k0 << " n " << n << " Gauss-Markov sample " << k;
            EXPECT_TRUE(same(g1[i], w1[i])) << "k0 " << k0 << " n " << n << " Gauss-Markov sample " << k;
          }
        }
      }
    }
}

// Every lane of a batch equals the scalar model for its vehicle, bit for bit, over a tactical grade's
// whole error model (noise, Gauss–Markov, nonlinearity), whichever pack the vehicle sits in.
TEST(ImuError, BatchLanesEqualTheScalarModelVehicleByVehicle) {
  const ImuErrorCoefficients c(find_imu_grade("tactical")->spec, 0.01);
  const Increment<double> exact{{1e-4, -2e-4, 3e-3}, {0.2, -0.1, -0.0981}, 0.01};
  Increment<Batch> exact_b;
  exact_b.dtheta = {Batch(exact.dtheta.x), Batch(exact.dtheta.y), Batch(exact.dtheta.z)};
  exact_b.dvel = {Batch(exact.dvel.x), Batch(exact.dvel.y), Batch(exact.dvel.z)};
  exact_b.dt = Batch(exact.dt);
  for (std::uint64_t first : {0ull, 13ull}) {
    const auto lanes = vehicle_lanes<Batch>(first);
    ImuErrorState<Batch> eb = draw_imu_errors<Batch>(c.si, 99, lanes);
    std::vector<ImuErrorState<double>> es;
    for (std::size_t l = 0; l < kLanes<Batch>; ++l)
      es.push_back(draw_imu_errors<double>(c.si, 99, first + l));
    for (std::uint32_t k = 0; k < 50; ++k) {
      const auto ob = corrupt(exact_b, eb, c, 99, k, lanes);
      for (std::size_t l = 0; l < kLanes<Batch>; ++l) {
        const auto os = corrupt(exact, es[l], c, 99, k, first + l);
        EXPECT_EQ(lane_get(ob.dtheta.y, l), os.dtheta.y);
        EXPECT_EQ(lane_get(ob.dvel.z, l), os.dvel.z);
        EXPECT_EQ(lane_get(eb.gm_a.x, l), es[l].gm_a.x);
      }
    }
  }
}

}  // namespace
}  // namespace strapbench::sensors
