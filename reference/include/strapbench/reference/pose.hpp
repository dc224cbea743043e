// What a motion provides: its pose as closed-form functions of time. Everything the sensors read follows
// from it (kinematics.hpp), so adding a motion is writing one templated `pose`.
#pragma once

#include "strapbench/lane/quat.hpp"
#include "strapbench/reference/jet.hpp"

namespace strapbench::reference {

/// Position on WGS84 and attitude at one instant, over a scalar S (a Jet in time when differentiated).
template <class S>
struct Pose {
  S lat, lon;    ///< geodetic latitude, longitude [rad]
  S h;           ///< ellipsoidal height [m]
  Quat<S> q_bn;  ///< attitude, body (FRD) to NED; unit norm for every t
};

/// Position and attitude in Earth-centred Earth-fixed axes: the pose of a motion that crosses or sits on a
/// pole, where (φ, λ) and the NED frame are singular. kinematics.hpp derives it in ECEF, without (φ, λ).
template <class S>
struct EcefPose {
  Vec3<S> r_e;   ///< position, ECEF [m]
  Quat<S> q_be;  ///< attitude, body (FRD) to ECEF; unit norm for every t
};

/// How fast a motion varies, for the quadrature to resolve it (quadrature.hpp):
///   omega: the highest angular frequency [rad/s] of its sinusoidal parts, counting sums of frequencies
///          that products create (a roll at 9 Hz on a vibration at 12 Hz: 21 Hz);
///   tau:   the shortest time constant [s] of its smooth (tanh) steps; infinity if it has none.
struct Spectrum {
  double omega = 0.0;
  double tau = 1e300;
};

}  // namespace strapbench::reference
