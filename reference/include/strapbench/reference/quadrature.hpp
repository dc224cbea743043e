// Gauss–Legendre quadrature of the sensor outputs over sample intervals: the IMU increments
// Δθ = ∫ ω_ib^b dt, Δv = ∫ f^b dt, and the body-frame exact values of an interval.
#pragma once

#include <vector>

#include "strapbench/reference/trajectory.hpp"

namespace strapbench::reference {

/// n-point Gauss–Legendre rule on [0, 1]: nodes and weights (weights sum to 1), exact for degree 2n − 1.
struct GaussLegendre {
  std::vector<Real> x, w;
};
/// Cached, thread-safe; n in [1, 64]. Nodes by Newton's method on P_n in long double.
const GaussLegendre& gauss_legendre(int n);

/// `nodes` points on each of `subintervals` equal pieces of a sample interval.
struct QuadratureRule {
  int nodes = 8;
  int subintervals = 1;
};

/// The cheapest rule (fewest nodes × pieces) whose a-priori error bound is below 1e-18 relative for a motion
/// of this spectrum over an interval of length h, with a factor 2 of margin on both ω and 1/τ:
///   sinusoids: (ω h_s)^{2n} (n!)⁴ / ((2n + 1) ((2n)!)³)   (the Gauss–Legendre remainder, Abramowitz & Stegun
///              25.4.30, relative to h_s·max|f|, with |f^{(2n)}| ≤ ω^{2n} max|f|)
///   tanh steps: (h_s / (π τ))^{2n}   (geometric convergence for a function analytic in a strip of half-width
///              πτ/2 about the interval; Trefethen, Approximation Theory and Approximation Practice, ch. 19).
QuadratureRule choose_rule(const Spectrum& s, double h);

struct Increments {
  Vec3<Real> dtheta;  ///< ∫ ω_ib^b dt [rad]
  Vec3<Real> dvel;    ///< ∫ f^b dt [m/s]
};
Increments integrate(const Trajectory& tr, Real a, Real b, const QuadratureRule& rule);

/// The exact body-frame values of (a, b], for coning and sculling algorithms judged without Earth terms.
struct BodyInterval {
  Quat<Real> q_b1b0;  ///< attitude change relative to inertial space: maps b(b) into b(a) (q_{b(k)}^{b(k−1)})
  Vec3<Real> phi;     ///< its rotation vector (the ϕ_k of NOTES.md §4, exact)
  Vec3<Real> dvel_b0;  ///< ∫ C_{b(t)}^{b(a)} f^b dt: the velocity change in the start-of-interval body frame
  Increments inc;      ///< the raw increments, same rule
};
BodyInterval body_interval(const Trajectory& tr, Real a, Real b, const QuadratureRule& rule);

/// Body attitude relative to the inertial frame that coincides with ECEF at time t_ref:
/// q_bi(t) = q_ei(t − t_ref) ⊗ q_be (= q_ei ⊗ q_ne(φ, λ) ⊗ q_bn away from the poles).
Quat<Real> q_bi(const Kinematics& k, Real t_ref);

}  // namespace strapbench::reference
