// Smooth (analytic) building blocks for motions: logistic (tanh) steps, their exact integrals, windows, and
// the map from local north/east/up offsets to geodetic coordinates. Analytic pieces keep every derivative
// continuous, so quadrature converges geometrically and kernels' error orders can be measured.
#pragma once

#include "strapbench/earth/wgs84.hpp"
#include "strapbench/reference/jet.hpp"

namespace strapbench::reference {

/// The logistic function 1/(1 + e^{−y}) and its integral softplus(y) = log(1 + e^y), each in the form that
/// keeps full relative accuracy on its side of zero (no 1 + tanh or x + log cosh x cancellations: a vehicle
/// at rest before a step must see exactly the tiny speed the step gives it, not rounding noise).
template <class S>
inline S logistic(const S& y) {
  if (value(y) < 0) {
    const S e = exp(y);
    return e / (S(1) + e);
  }
  return S(1) / (S(1) + exp(-y));
}
template <class S>
inline S softplus(const S& y) {
  if (value(y) < 0)
    return log1p(exp(y));
  return y + log1p(exp(-y));
}

/// σ(t) = ½ (1 + tanh((t − t_c)/τ)) = logistic(2(t − t_c)/τ): 0 → 1 around t_c; peak slope 1/(2τ).
template <class S>
inline S step(const S& t, double t_c, double tau) {
  return logistic((t - t_c) * (2.0 / tau));
}
/// ∫_{−∞}^t σ = (τ/2) softplus(2(t − t_c)/τ): exact, so a speed made of steps has a closed-form distance.
template <class S>
inline S step_integral(const S& t, double t_c, double tau) {
  return (0.5 * tau) * softplus((t - t_c) * (2.0 / tau));
}
/// 1 on (a, b), 0 outside, with tanh edges of time constant τ.
template <class S>
inline S window(const S& t, double a, double b, double tau) {
  return step(t, a, tau) - step(t, b, tau);
}

/// Maps local offsets (north, east, up) [m] from an origin to geodetic coordinates with the origin's radii:
/// lat = lat0 + north/(R_M0 + h0), lon = lon0 + east/((R_N0 + h0) cos lat0), h = h0 + up. A smooth
/// closed-form map, not a projection: the truth is whatever it gives, and v^n follows exactly from it.
struct LocalOrigin {
  Real lat0, lon0, h0;
  Real k_north, k_east;  ///< [rad/m]

  LocalOrigin(double lat, double lon, double h) : lat0(lat), lon0(lon), h0(h) {
    const auto [s, c] = sin_cos(Real(lat));
    const auto r = wgs84::radii_from_sin(s);
    k_north = 1 / (r.R_M + h0);
    k_east = 1 / ((r.R_N + h0) * c);
  }
  template <class S>
  void apply(const S& north, const S& east, const S& up, S& lat, S& lon, S& h) const {
    lat = lat0 + north * k_north;
    lon = lon0 + east * k_east;
    h = h0 + up;
  }
};

}  // namespace strapbench::reference
