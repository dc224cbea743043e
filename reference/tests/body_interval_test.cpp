// The body-frame exact values of an interval (quadrature.hpp: body_interval) against a fine RK4 integration
// of the body kinematics on the exact rates, written here: dq/dt = ½ q ⊗ ω_ib^b from q = 1 gives
// C_{b(t)}^{b(a)}, and d(Δv)/dt = C_{b(t)}^{b(a)} f^b.
#include <gtest/gtest.h>

#include <cstdio>

#include "strapbench/reference/generator.hpp"
#include "support.hpp"

namespace strapbench::reference {
namespace {

using test::norm;

struct Body {
  Quat<Real> q;  // b(t) → b(a)
  Vec3<Real> dv;
};

Body integrate_body(const Trajectory& tr, Real a, Real b, int steps) {
  Body s{Quat<Real>::identity(), Vec3<Real>::zero()};
  const Real h = (b - a) / steps;
  auto rate = [&](const Body& x, Real t) {
    const Kinematics k = tr.at(t);
    const Quat<Real> dq = x.q * Quat<Real>{0, k.w_ib_b.x, k.w_ib_b.y, k.w_ib_b.z};
    return Body{{dq.w / 2, dq.x / 2, dq.y / 2, dq.z / 2}, rotate(x.q, k.f_b)};
  };
  auto add = [](const Body& x, Real c, const Body& d) {
    return Body{{x.q.w + c * d.q.w, x.q.x + c * d.q.x, x.q.y + c * d.q.y, x.q.z + c * d.q.z},
                x.dv + c * d.dv};
  };
  for (int i = 0; i < steps; ++i) {
    const Real t = a + h * i;
    const Body k1 = rate(s, t), k2 = rate(add(s, h / 2, k1), t + h / 2),
               k3 = rate(add(s, h / 2, k2), t + h / 2), k4 = rate(add(s, h, k3), t + h);
    s = add(add(add(add(s, h / 6, k1), h / 3, k2), h / 3, k3), h / 6, k4);
  }
  return s;
}

TEST(ReferenceBodyInterval, ExactAttitudeAndVelocityChangeMatchAFineIntegrationOfTheBodyKinematics) {
  double worst_phi = 0, worst_dv = 0;
  test::for_each_motion([&](const auto& m) {
    using M = std::decay_t<decltype(m)>;
    const TrajectoryOf<M> tr(m);
    for (const double t : {0.31, 100.0, 141.5}) {
      const Real a = t, b = t + 0.01L;
      const BodyInterval bi = body_interval(tr, a, b, choose_rule(tr.spectrum(), 0.01));
      const Body ref = integrate_body(tr, a, b, 400);
      const double e_phi = test::angle_between(bi.q_b1b0, normalized(ref.q));
      const double e_dv = norm(bi.dvel_b0 - ref.dv) / norm(ref.dv);
      EXPECT_LT(e_phi, 1e-14) << M::kName << " t=" << t;
      EXPECT_LT(e_dv, 1e-14) << M::kName << " t=" << t;
      // ϕ is q's rotation vector (checked in double, the precision quat_from_rotvec is written for: 1e-16)
      EXPECT_LT(norm(quat_from_rotvec(test::to_double(bi.phi)).vec() - test::to_double(bi.q_b1b0.vec())),
                2e-16);
      worst_phi = std::max(worst_phi, e_phi);
      worst_dv = std::max(worst_dv, e_dv);
    }
  });
  std::printf(
      "[ measured ] body interval (0.01 s) vs RK4 x400: attitude change %.1e rad, dv in b(k-1) %.1e "
      "relative\n",
      worst_phi, worst_dv);
}

TEST(ReferenceBodyInterval, ConstantRateGivesRotationVectorEqualToIncrement) {
  const TrajectoryOf<motion::Stationary> tr(test::make<motion::Stationary>("roll=10deg,yaw=-50deg"));
  const BodyInterval bi = body_interval(tr, 3.0L, 3.1L, {4, 1});
  // ϕ comes from a product of unit quaternions: exact to ~1e-19 rad absolute (long double), not relative.
  EXPECT_LT(norm(bi.phi - bi.inc.dtheta), 1e-18);
  // dv in b(k−1) = Δv + ½ Δθ × Δv for a constant rate and specific force, to second order in Δθ (~1e-10 here)
  const Vec3<Real> approx = bi.inc.dvel + Real(0.5) * cross(bi.inc.dtheta, bi.inc.dvel);
  EXPECT_LT(norm(bi.dvel_b0 - approx), 1e-11 * norm(bi.dvel_b0));
}

}  // namespace
}  // namespace strapbench::reference
