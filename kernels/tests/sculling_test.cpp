// Sculling compensation: exactness for a constant rate and specific force, the classical sculling error of
// every form against ρ_N A B (ΩT)^{2N} (the coning ρ_N, by duality), and the declared order by step halving.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "motion_support.hpp"
#include "strapbench/attitude/quaternion_attitude.hpp"
#include "strapbench/velocity/sculling.hpp"
#include "strapbench/velocity/taylor_velocity.hpp"

namespace strapbench {
namespace {

using test::ClassicalSculling;
using test::constant_body_dv;

// ∫₀ᵀ exp([ωt×]) f dt for constant ω, f, in closed form.
Vec3<double> exact_constant(const Vec3<double>& w, const Vec3<double>& f, double T) {
  const double x = std::sqrt(norm2(w)) * T;
  const Vec3<double> th = w * T, dv = f * T;
  const Vec3<double> c = cross(th, dv);
  return dv + ((1 - std::cos(x)) / (x * x)) * c + ((1 - std::sin(x) / x) / (x * x)) * cross(th, c);
}

template <class Scul, std::size_t N>
double relative_error(const Vec3<double>& w, const Vec3<double>& f, double h) {
  const Vec3<double> e = constant_body_dv<Scul, N>(w, f, h) - exact_constant(w, f, N * h);
  return std::sqrt(norm2(e) / norm2(f * (N * h)));
}

TEST(Sculling, EveryFormIsExactForConstantRateAndForceWithTheExactRotationTerm) {
  const Vec3<double> w{0.7, -1.1, 0.4}, f{3.0, -1.0, -9.8};
  const double h = 0.02, tol = 2e-15;  // ≈ 10 ulp; the first-order term alone misses by ≈ 1e-4
  using R = rotation::Exact;
  EXPECT_LT((relative_error<sculling::None<R>, 1>(w, f, h)), tol);
  EXPECT_LT((relative_error<sculling::OnePlusPrevious<R>, 1>(w, f, h)), tol);
  EXPECT_LT((relative_error<sculling::MultiSample<2, R>, 2>(w, f, h)), tol);
  EXPECT_LT((relative_error<sculling::MultiSample<3, R>, 3>(w, f, h)), tol);
  EXPECT_LT((relative_error<sculling::MultiSample<4, R>, 4>(w, f, h)), tol);
  EXPECT_LT((relative_error<sculling::MultiSample<5, R>, 5>(w, f, h)), tol);
  EXPECT_LT((relative_error<sculling::PolynomialTaylor<4>, 4>(w, f, h)), tol);
  // Both branches of the exact term's series switch (x² = 1e-2).
  EXPECT_LT((relative_error<sculling::MultiSample<4, R>, 4>(w, f, 0.05)), tol);
  EXPECT_LT((relative_error<sculling::MultiSample<4, R>, 4>(w, f, 0.002)), tol);
}

TEST(Sculling, TheFirstOrderRotationTermLeavesOneSixthThetaCrossThetaCrossV) {
  // The classical ½Δθ × Δv is exact to second order only: for a constant rate every sculling term cancels
  // and what remains is the dropped ⅙ Δθ × (Δθ × Δv) + O(x⁴).
  const Vec3<double> w{0.7, -1.1, 0.4}, f{3.0, -1.0, -9.8};
  const double h = 0.005, T = 4 * h;
  const Vec3<double> e = constant_body_dv<sculling::MultiSample<4>, 4>(w, f, h) - exact_constant(w, f, T);
  const Vec3<double> expected = (-1.0 / 6.0) * cross(w * T, cross(w * T, f * T));
  EXPECT_LT(std::sqrt(norm2(e - expected) / norm2(expected)), 0.01);
  const Vec3<double> e1 = constant_body_dv<sculling::OnePlusPrevious<>, 1>(w, f, h) - exact_constant(w, f, h);
  const Vec3<double> expected1 = (-1.0 / 6.0) * cross(w * h, cross(w * h, f * h));
  EXPECT_LT(std::sqrt(norm2(e1 - expected1) / norm2(expected1)), 0.01);
}

// Classical sculling: error rate [m/s²] of the rectified velocity over whole periods.
template <class Scul, std::size_t N>
double sculling_error_rate(const ClassicalSculling& m, int per_period, int periods) {
  using Att = attitude::Quaternion<coning::None>;  // exact here: every Δθ is along x
  const auto r =
      test::run_inertial<Att, Scul, N>(m, per_period, periods, Vec3<double>{0, 0, m.rectified_rate()});
  return -r.velocity_error.z / r.t;  // signed: the rectified component
}

template <class Scul, std::size_t N>
void check_sculling(double rho, int order, int per_period, const char* name) {
  const ClassicalSculling m{1e-3, 1.0, 2.0 * M_PI};  // A small: the ρ_N term is the part first order in A
  const double x = 2.0 * M_PI / per_period;
  const double expected = rho * m.A * m.B * std::pow(x, order);
  const double e1 = sculling_error_rate<Scul, N>(m, per_period, 100);
  const double e2 = sculling_error_rate<Scul, N>(m, 2 * per_period, 100);
  std::printf("  %-18s OmegaT=%.3f error=%.4e theory=%.4e ratio=%.4f order %.3f (declared %d)\n", name, x, e1,
              expected, e1 / expected, std::log2(e1 / e2), order);
  EXPECT_NEAR(e1 / expected, 1.0, 0.05) << name;
  EXPECT_NEAR(std::log2(e1 / e2), order, 0.15) << name;
}

TEST(Sculling, ClassicalErrorMatchesTheClosedFormAndItsOrder) {
  check_sculling<sculling::None<>, 1>(1.0 / 12.0, sculling::None<>::kOrder, 32, "none");
  check_sculling<sculling::OnePlusPrevious<>, 1>(1.0 / 60.0, sculling::OnePlusPrevious<>::kOrder, 32,
                                                 "one-plus-previous");
  check_sculling<sculling::MultiSample<2>, 2>(1.0 / 960.0, sculling::MultiSample<2>::kOrder, 16, "2-sample");
  check_sculling<sculling::MultiSample<3>, 3>(1.0 / 204120.0, sculling::MultiSample<3>::kOrder, 6,
                                              "3-sample");
}

// The seed kernel's own sculling function (seed.hpp calls it directly, not through the policy above): the
// same closed forms must hold for it. A 1% change of its 1/12 leaves (1 − 12 c)/12 · A B (ΩT)²
// uncancelled, 1.04× the ρ_1 = 1/60 term at ΩT = 2π/32 (the ratio moves to ≈ 2). Its ½ does not rectify in
// classical sculling (Δθ_k × Δv_k averages to zero over a period), so the constant-rate case checks it: there
// a 1% change adds 0.005 Δθ × Δv, 4.4× the expected ⅙ Δθ × (Δθ × Δv) at |Δθ| = 6.8e-3 rad.
struct SeedFunctionSculling {
  static constexpr int kOrder = 4;
  template <class T, std::size_t N>
  static Vec3<T> body_dv(const NavState<T>& s, std::span<const Increment<T>, N> in) {
    static_assert(N == 1);
    return sculling::one_plus_previous(s.dtheta_prev, s.dvel_prev, in[0].dtheta, in[0].dvel);
  }
};

TEST(Sculling, TheSeedsOwnFunctionHasTheOnePlusPreviousClosedFormError) {
  check_sculling<SeedFunctionSculling, 1>(1.0 / 60.0, SeedFunctionSculling::kOrder, 32, "seed function");
  const Vec3<double> w{0.7, -1.1, 0.4}, f{3.0, -1.0, -9.8};
  const double h = 0.005;
  const Vec3<double> e = constant_body_dv<SeedFunctionSculling, 1>(w, f, h) - exact_constant(w, f, h);
  const Vec3<double> expected = (-1.0 / 6.0) * cross(w * h, cross(w * h, f * h));
  const double rel = std::sqrt(norm2(e - expected) / norm2(expected));
  std::printf(
      "  seed function, constant rate: |error - (-1/6 dth x (dth x dv))| / |expected| = %.2e (bound 0.01)\n",
      rel);
  EXPECT_LT(rel, 0.01);
}

TEST(Sculling, FourAndFiveSampleFormsAtTheirSecondOrderPart) {
  // For N = 4, 5 the ρ_N term is below rounding wherever its leading term describes it, so check one update:
  // with θ along x only, the z error of Δv_b against ∫θ × f dt (all closed form) is the whole sculling error.
  auto one_update = [](auto tag, double x) {
    constexpr std::size_t N = decltype(tag)::value;
    const ClassicalSculling m{1e-3, 1.0, 1.0};
    const double h = x / N;
    double err = 0;
    const int phases = 16;  // the closed form is the average over the update's phase
    for (int p = 0; p < phases; ++p) {
      const double t0 = 2 * M_PI * p / phases;
      std::array<Increment<double>, N> in;
      for (std::size_t i = 0; i < N; ++i)
        in[i] = m.increment(t0 + i * h, t0 + (i + 1) * h);
      NavState<double> s = NavState<double>::initial(Quat<double>::identity(), Vec3<double>::zero(), 0, 0, 0);
      const Vec3<double> dv = sculling::MultiSample<N>::body_dv(s, std::span<const Increment<double>, N>(in));
      // ∫ A (sin t − sin t0) B sin t dt over [t0, t0 + x]
      const double t1 = t0 + x;
      const double truth = m.A * m.B *
                           ((x / 2 - (std::sin(2 * t1) - std::sin(2 * t0)) / 4) +
                            std::sin(t0) * (std::cos(t1) - std::cos(t0)));
      err += (dv.z - truth) / phases;
    }
    return err / (m.A * m.B);
  };
  struct C {
    double rho;
    int N;
  };
  const double e4 = one_update(std::integral_constant<std::size_t, 4>{}, 1.2);
  const double e4h = one_update(std::integral_constant<std::size_t, 4>{}, 0.6);
  const double e5 = one_update(std::integral_constant<std::size_t, 5>{}, 1.5);
  const double e5h = one_update(std::integral_constant<std::size_t, 5>{}, 0.75);
  const double t4 = -std::pow(1.2, 9) / 82575360.0, t5 = -std::pow(1.5, 11) / 54140625000.0;
  std::printf("  4-sample error/theory=%.4f order %.3f; 5-sample error/theory=%.4f order %.3f\n", e4 / t4,
              std::log2(e4 / e4h) - 1, e5 / t5, std::log2(e5 / e5h) - 1);
  EXPECT_NEAR(e4 / t4, 1.0, 0.05);
  EXPECT_NEAR(e5 / t5, 1.0, 0.05);
  EXPECT_NEAR(std::log2(e4 / e4h) - 1, 8.0, 0.2);
  EXPECT_NEAR(std::log2(e5 / e5h) - 1, 10.0, 0.2);
}

}  // namespace
}  // namespace strapbench
