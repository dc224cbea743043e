#include "strapbench/reference/quadrature.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "strapbench/reference/frames.hpp"

namespace strapbench::reference {

namespace {

GaussLegendre make_rule(int n) {
  GaussLegendre g;
  g.x.resize(n);
  g.w.resize(n);
  // P_n(x) and P_{n−1}(x) by the three-term recurrence (P_0 = 1, P_1 = x).
  auto legendre = [n](Real x, Real& p_n, Real& p_nm1) {
    Real p0 = 1, p1 = x;
    for (int k = 2; k <= n; ++k) {
      const Real p2 = ((2 * k - 1) * x * p1 - (k - 1) * p0) / k;
      p0 = p1;
      p1 = p2;
    }
    p_n = p1;
    p_nm1 = p0;
  };
  for (int i = 0; i < n; ++i) {
    Real x = std::cos(kPi * (i + 0.75L) / (n + 0.5L)), p = 0, pm1 = 0;  // Newton from the asymptotic guess
    for (int it = 0; it < 100; ++it) {
      legendre(x, p, pm1);
      const Real dx = p / (n * (x * p - pm1) / (x * x - 1));
      x -= dx;
      if (std::abs(dx) < 1e-21L)
        break;
    }
    legendre(x, p, pm1);
    const Real dp = n * (x * p - pm1) / (x * x - 1);
    g.x[i] = 0.5L * (1 + x);
    g.w[i] = 1 / ((1 - x * x) * dp * dp);  // 2/((1 − x²) P_n'²), halved for [0, 1]
  }
  return g;
}

// log of the sinusoid bound's constant (n!)^4 / ((2n+1) ((2n)!)^3).
double log_gl_constant(int n) {
  return 4 * std::lgamma(n + 1.0) - std::log(2.0 * n + 1) - 3 * std::lgamma(2.0 * n + 1);
}

}  // namespace

const GaussLegendre& gauss_legendre(int n) {
  static const std::array<GaussLegendre, 65> rules = [] {
    std::array<GaussLegendre, 65> r;
    for (int k = 1; k <= 64; ++k)
      r[k] = make_rule(k);
    return r;
  }();
  if (n < 1 || n > 64)
    throw std::invalid_argument("gauss_legendre: n outside [1, 64]");
  return rules[n];
}

QuadratureRule choose_rule(const Spectrum& s, double h) {
  const double log_target = std::log(1e-18);
  for (int m = 1;; m *= 2) {
    const double hs = h / m;
    for (int n = 3; n <= 10; ++n) {
      const double x_osc = 2.0 * s.omega * hs;
      const double x_step = 2.0 * hs / (std::numbers::pi * s.tau);
      const bool osc_ok = x_osc == 0 || 2 * n * std::log(x_osc) + log_gl_constant(n) < log_target;
      const bool step_ok = x_step == 0 || 2 * n * std::log(x_step) < log_target;
      if (osc_ok && step_ok)
        return {n, m};
    }
    if (m > (1 << 20))
      throw std::invalid_argument("choose_rule: motion too fast for its sample interval");
  }
}

Increments integrate(const Trajectory& tr, Real a, Real b, const QuadratureRule& rule) {
  const GaussLegendre& g = gauss_legendre(rule.nodes);
  const Real hs = (b - a) / rule.subintervals;
  Increments inc{Vec3<Real>::zero(), Vec3<Real>::zero()};
  for (int j = 0; j < rule.subintervals; ++j) {
    for (int i = 0; i < rule.nodes; ++i) {
      const Kinematics k = tr.at(a + hs * (j + g.x[i]));
      const Real w = hs * g.w[i];
      inc.dtheta += w * k.w_ib_b;
      inc.dvel += w * k.f_b;
    }
  }
  return inc;
}

Quat<Real> q_bi(const Kinematics& k, Real t_ref) {
  return q_ei(k.t - t_ref) * k.q_be;  // q_be, not q_ne(φ, λ) ⊗ q_bn: exact on a pole too
}

BodyInterval body_interval(const Trajectory& tr, Real a, Real b, const QuadratureRule& rule) {
  const GaussLegendre& g = gauss_legendre(rule.nodes);
  const Real hs = (b - a) / rule.subintervals;
  const Quat<Real> q_ib0 = conj(q_bi(tr.at(a), a));
  BodyInterval out{};
  out.inc = {Vec3<Real>::zero(), Vec3<Real>::zero()};
  out.dvel_b0 = Vec3<Real>::zero();
  for (int j = 0; j < rule.subintervals; ++j) {
    for (int i = 0; i < rule.nodes; ++i) {
      const Kinematics k = tr.at(a + hs * (j + g.x[i]));
      const Real w = hs * g.w[i];
      out.inc.dtheta += w * k.w_ib_b;
      out.inc.dvel += w * k.f_b;
      out.dvel_b0 += w * rotate(q_ib0 * q_bi(k, a), k.f_b);
    }
  }
  out.q_b1b0 = q_ib0 * q_bi(tr.at(b), a);
  out.phi = rotvec_from_quat(out.q_b1b0);
  return out;
}

}  // namespace strapbench::reference
