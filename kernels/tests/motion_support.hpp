// Closed-form motions for the algorithm tests, and a body-only ("inertial", non-rotating flat frame r)
// harness that runs one attitude and one velocity policy on them with the Earth terms switched off.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <span>

#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"
#include "test_support.hpp"

namespace strapbench::test {

/// Classical coning: q_br(t) = (cos(α/2), 0, sin(α/2) cos Ωt, sin(α/2) sin Ωt), a rotation by α about an axis
/// turning in the y-z plane. Its body rate ω = 2 q* ⊗ q̇ is
///   ω_b = (−2Ω sin²(α/2), −Ω sin α sin Ωt, Ω sin α cos Ωt)
/// (coning_test.cpp checks this against q(t) by finite differences), so the increments are closed-form.
struct ClassicalConing {
  double alpha, Omega;
  Quat<double> q(double t) const {
    const double s = std::sin(0.5 * alpha);
    return {std::cos(0.5 * alpha), 0.0, s * std::cos(Omega * t), s * std::sin(Omega * t)};
  }
  Vec3<double> rate(double t) const {
    return {-2.0 * Omega * std::pow(std::sin(0.5 * alpha), 2), -Omega * std::sin(alpha) * std::sin(Omega * t),
            Omega * std::sin(alpha) * std::cos(Omega * t)};
  }
  Increment<double> increment(double t0, double t1) const {
    const double sa = std::sin(alpha);
    return {Vec3<double>{-2.0 * Omega * std::pow(std::sin(0.5 * alpha), 2) * (t1 - t0),
                         sa * (std::cos(Omega * t1) - std::cos(Omega * t0)),
                         sa * (std::sin(Omega * t1) - std::sin(Omega * t0))},
            Vec3<double>::zero(), t1 - t0};
  }
};

/// Classical sculling: θ_x(t) = A sin Ωt about body x (so every coning form is exact), f_b = (0, B sin Ωt,
/// 0). In r (the body frame at t = 0) f_r = (0, B sin Ωt cos θ, B sin Ωt sin θ): over whole periods the
/// velocity is exactly (0, 0, B J₁(A) t).
struct ClassicalSculling {
  double A, B, Omega;
  Quat<double> q(double t) const {
    const double th = A * std::sin(Omega * t);
    return {std::cos(0.5 * th), std::sin(0.5 * th), 0.0, 0.0};
  }
  Increment<double> increment(double t0, double t1) const {
    return {Vec3<double>{A * (std::sin(Omega * t1) - std::sin(Omega * t0)), 0.0, 0.0},
            Vec3<double>{0.0, B * (std::cos(Omega * t0) - std::cos(Omega * t1)) / Omega, 0.0}, t1 - t0};
  }
  double rectified_rate() const { return B * std::cyl_bessel_j(1.0, A); }
};

/// A state in r at the motion's t = 0 with the previous sample's increments as history.
template <class Motion>
NavState<double> inertial_initial(const Motion& m, double h) {
  NavState<double> s = NavState<double>::initial(m.q(0.0), Vec3<double>::zero(), 0.0, 0.0, 0.0);
  const Increment<double> prev = m.increment(-h, 0.0);
  s.dtheta_prev = prev.dtheta;
  s.dvel_prev = prev.dvel;
  return s;
}

/// One update of N samples without Earth: attitude with ζ = 0, velocity v += C_br Δv_b.
template <class Attitude, class Sculling, std::size_t N>
void inertial_update(NavState<double>& s, const std::array<Increment<double>, N>& in) {
  const std::span<const Increment<double>, N> sp(in);
  const Vec3<double> dv = Attitude::to_nav(s, Sculling::body_dv(s, sp));
  Attitude::update(s, sp, Vec3<double>::zero());
  s.v_n += dv;
  s.dtheta_prev = in[N - 1].dtheta;
  s.dvel_prev = in[N - 1].dvel;
}

template <std::size_t N, class Motion>
std::array<Increment<double>, N> samples(const Motion& m, long update, double h) {
  std::array<Increment<double>, N> in;
  for (std::size_t i = 0; i < N; ++i) {
    const double t0 = (double(update) * N + i) * h;
    in[i] = m.increment(t0, t0 + h);
  }
  return in;
}

struct RunResult {
  double attitude_error;        ///< [rad] at the end
  Vec3<double> velocity_error;  ///< [m/s] at the end
  double t;                     ///< duration [s]
  long updates;
};

/// Runs `periods` whole periods of the motion with `per_period` updates of N samples each per period
/// (ΩT = 2π / per_period, h = T / N).
template <class Attitude, class Sculling, std::size_t N, class Motion>
RunResult run_inertial(const Motion& m, int per_period, int periods, const Vec3<double>& v_true_rate) {
  const double T = 2.0 * M_PI / (m.Omega * per_period), h = T / double(N);
  const long updates = long(per_period) * periods;
  const double t_end = double(updates) * T;
  NavState<double> s = inertial_initial(m, h);
  for (long k = 0; k < updates; ++k)
    inertial_update<Attitude, Sculling>(s, samples<N>(m, k, h));
  return {attitude_error(s.q_bn, m.q(t_end)), s.v_n - v_true_rate * t_end, t_end, updates};
}

}  // namespace strapbench::test
