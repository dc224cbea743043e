// Closed-form motions for the algorithm tests, and a body-only ("inertial", non-rotating flat frame r)
// harness that runs one attitude and one velocity policy on them with the Earth terms switched off.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <span>

#include "strapbench/attitude/taylor_attitude.hpp"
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

/// The reference for one update: q̇ = ½ q ⊗ ω(t), v̇ = C(q) f(t) over [t0, t1] by classical RK4 in n steps,
/// from (q, v) on.
template <class Rate, class Force>
void rk4_attitude_velocity(Rate w_of, Force f_of, double t0, double t1, int n, Quat<double>& q,
                           Vec3<double>& v) {
  auto dq = [](const Quat<double>& a, const Vec3<double>& w) {
    const Quat<double> p = attitude::mul_pure(a, w);
    return Quat<double>{0.5 * p.w, 0.5 * p.x, 0.5 * p.y, 0.5 * p.z};
  };
  auto axpy = [](const Quat<double>& a, double s, const Quat<double>& b) {
    return Quat<double>{a.w + s * b.w, a.x + s * b.x, a.y + s * b.y, a.z + s * b.z};
  };
  const double h = (t1 - t0) / n;
  for (int i = 0; i < n; ++i) {
    const double t = t0 + i * h;
    const Quat<double> k1 = dq(q, w_of(t)), k2 = dq(axpy(q, h / 2, k1), w_of(t + h / 2));
    const Quat<double> k3 = dq(axpy(q, h / 2, k2), w_of(t + h / 2)), k4 = dq(axpy(q, h, k3), w_of(t + h));
    const Vec3<double> a1 = rotate(q, f_of(t)), a2 = rotate(axpy(q, h / 2, k1), f_of(t + h / 2));
    const Vec3<double> a3 = rotate(axpy(q, h / 2, k2), f_of(t + h / 2)),
                       a4 = rotate(axpy(q, h, k3), f_of(t + h));
    v += (h / 6) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
    q = {q.w + h / 6 * (k1.w + 2 * k2.w + 2 * k3.w + k4.w), q.x + h / 6 * (k1.x + 2 * k2.x + 2 * k3.x + k4.x),
         q.y + h / 6 * (k1.y + 2 * k2.y + 2 * k3.y + k4.y),
         q.z + h / 6 * (k1.z + 2 * k2.z + 2 * k3.z + k4.z)};
  }
}

/// Sculling policy Scul's body Δv for one update of N samples of length h at constant ω and f, the previous
/// sample the same.
template <class Scul, std::size_t N>
Vec3<double> constant_body_dv(const Vec3<double>& w, const Vec3<double>& f, double h) {
  NavState<double> s = NavState<double>::initial(Quat<double>::identity(), Vec3<double>::zero(), 0, 0, 0);
  s.dtheta_prev = w * h;
  s.dvel_prev = f * h;
  std::array<Increment<double>, N> in;
  for (auto& m : in)
    m = {w * h, f * h, h};
  return Scul::body_dv(s, std::span<const Increment<double>, N>(in));
}

}  // namespace strapbench::test
