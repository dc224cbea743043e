// Invariants over long runs, for every catalogue kernel: 10⁶ IMU samples (1000 s at 1 kHz) of classical
// coning at rest (α = 2°, Ω = 2 Hz, 45° N; reference/'s exact increments: two periods, 1000 samples, cycled,
// which is the exact stream since the motion repeats every 500 samples) must leave
//   |q_bn| − 1 at rounding (every quaternion update normalizes),
//   C_bn orthonormal at rounding where the kernel re-orthonormalizes (the DCM kernels, checked right after a
//   re-orthonormalization; `dcm4-exp1` at its own truncation floor, below),
//   q_bn and C_bn the same rotation for the DCM kernels (q is written from C),
//   q_ne unit and its down axis on the (lat, lon) it reports, where q_ne is carried.
// Under AddressSanitizer 10⁵ samples (the sanitizers slow the kernels ≈ 10×): a missing normalization still
// drifts |q| by a random walk of ≈ 1e-16 √steps (3e-14 at 10⁵), 30× the bound.
#include <cmath>
#include <cstdio>
#include <span>

#include <gtest/gtest.h>

#include "strapbench/io/imu_file.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/reference/catalogue.hpp"
#include "strapbench/reference/generator.hpp"

namespace strapbench {
namespace {

#if defined(STRAPBENCH_ASAN)  // strapbench/lane/lane.hpp
constexpr long kSamples = 102'400;  // a multiple of 4 · 16: dcm4-exp3-ortho16 ends on a re-orthonormalization
#else
constexpr long kSamples = 1'000'000;  // 250 000 four-sample updates, a multiple of 16
#endif

double orthonormality_error(const Mat3<double>& C) {  // max |C Cᵀ − I|
  const Mat3<double> E = C * transpose(C);
  double worst = 0.0;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      worst = std::max(worst, std::abs(E.m[r][c] - (r == c ? 1.0 : 0.0)));
  return worst;
}

TEST(Invariants, EveryKernelKeepsItsAttitudeUnitAndOrthonormalOverAMillionSamples) {
  const auto motion = reference::make_motion("coning", "alpha=2deg,omega=2Hz,lat=45deg", nullptr);
  const auto ref = reference::generate(*motion, {.rate = 1000.0, .duration = 1.0});
  const std::vector<Increment<double>> samples = io::to_increments(ref.imu, ref.truth.front().t);
  ASSERT_EQ(samples.size(), 1000u);
  // Bounds. |q| − 1: normalized() divides by √(q·q), ≤ 2 ulp of 1 plus the last product's rounding: 1e-15.
  // Orthonormality after a Newton step C ← 1.5 C − 0.5 C Cᵀ C: rounding of 27-term dot products, 2e-15.
  // dcm4-exp1 (I + [ϕ×]) enters each Newton step with a defect |ϕ|² (ϕ ≤ Ω sin α T = 1.75e-3 rad per
  // 4-sample update) and leaves ≈ ¾ |ϕ|⁴ = 7e-12: its floor, 1e-11.
  const double q_bound = 1e-15, ortho_bound = 2e-15, ortho_exp1_bound = 1e-11;
  for_each_kernel([&]<class K>() {
    constexpr int N = K::kSamples;
    NavState<double> s = io::to_state(ref.truth.front());
    std::array<Increment<double>, N> in;
    const long updates = kSamples / N;
    for (long u = 0; u < updates; ++u) {
      for (int i = 0; i < N; ++i)
        in[i] = samples[std::size_t((u * N + i) % long(samples.size()))];
      K::step(s, std::span<const Increment<double>, N>(in));
    }
    const std::string name(K::kInfo.name);
    ASSERT_TRUE(std::isfinite(s.lat) && std::isfinite(s.h)) << name;
    const double q_err = std::abs(std::sqrt(norm2(s.q_bn)) - 1.0);
    const double c_err = orthonormality_error(s.C_bn);
    const bool dcm = name.rfind("dcm", 0) == 0 || name == "seed-dcm";
    const double c_bound = name == "dcm4-exp1" ? ortho_exp1_bound : ortho_bound;
    // q_bn against C_bn: the angle of dcm(q_bn)ᵀ C_bn (DCM kernels only; the others never move C_bn).
    double qc_err = 0.0;
    if (dcm) {
      const Mat3<double> D = transpose(dcm_from_quat(s.q_bn)) * s.C_bn;
      qc_err = std::sqrt(std::pow(D.m[2][1] - D.m[1][2], 2) + std::pow(D.m[0][2] - D.m[2][0], 2) +
                         std::pow(D.m[1][0] - D.m[0][1], 2)) /
               2.0;
    }
    const double qne_err = std::abs(std::sqrt(norm2(s.q_ne)) - 1.0);
    // The down axis of q_ne (third column of C_ne) against −(cos φ cos λ, cos φ sin λ, sin φ).
    const Mat3<double> C_ne = dcm_from_quat(s.q_ne);
    const Vec3<double> d_q{C_ne.m[0][2], C_ne.m[1][2], C_ne.m[2][2]};
    const Vec3<double> d_ll{-std::cos(s.lat) * std::cos(s.lon), -std::cos(s.lat) * std::sin(s.lon),
                            -std::sin(s.lat)};
    const bool qne = name.find("qne") != std::string::npos || name == "seed-wander";
    const double down_err = qne ? std::sqrt(norm2(cross(d_q, d_ll))) : 0.0;
    std::printf(
        "  %-20s |q|-1 %.1e (%.2f of bound)  |CC'-I| %.1e (%.2f)  q vs C %.1e  |q_ne|-1 %.1e  down %.1e\n",
        name.c_str(), q_err, q_err / q_bound, c_err, c_err / c_bound, qc_err, qne_err, down_err);
    EXPECT_LT(q_err, q_bound) << name;
    EXPECT_LT(c_err, c_bound) << name;
    EXPECT_LT(qc_err, 1e-14 + c_err) << name;  // Shepperd's quaternion of an orthonormal C: rounding
    EXPECT_LT(qne_err, q_bound) << name;
    EXPECT_LT(down_err, 1e-15) << name;  // lat, lon are written from q_ne: rounding of atan2 and of the axis
  });
}

}  // namespace
}  // namespace strapbench
