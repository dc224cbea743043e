// Navigation errors of a kernel's output against reference truth: the metrics every accuracy figure of
// strapbench is made of. All of them exist at the poles, so one definition serves every motion (issue 20):
//   position: the ECEF chord r_e(est) − r_e(true) (convert/ecef.hpp's ecef_difference, exact to ulps of
//             the chord): horizontal is its part normal to the truth's vertical, vertical is |h_est −
//             h_true|;
//   velocity: |v_e(est) − v_e(true)|, each record's NED velocity turned into ECEF by its own C_n^e;
//   attitude: the angle of the rotation between the two body-to-ECEF attitudes C_b^e = C_n^e C_b^n
//             (the ψ-angle error of Titterton & Weston 2004 §12.3 plus the navigation frame's own error,
//             which a comparison of C_b^n alone would leave out);
//   heading:  the component of that rotation along the truth's vertical.
// At mid latitudes they equal the NED component-wise errors to first order in the position error over the
// Earth's radius (1 m of horizontal error turns the local frame by 1.6e-7 rad).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "strapbench/io/nav_file.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/run/mechanize.hpp"

namespace strapbench::validate {

struct NavErrors {
  double att_rad = 0;      ///< rotation angle between estimated and true C_b^e [rad]
  double vel_mps = 0;      ///< |v_e,est − v_e,true| [m/s]
  double horiz_m = 0;      ///< the ECEF position error's part normal to the truth's vertical [m]
  double vert_m = 0;       ///< |h_est − h_true| [m]
  double heading_rad = 0;  ///< |ψ·u|: the attitude error's component along the truth's vertical u [rad]

  /// Element-wise maximum.
  void absorb(const NavErrors& e);
};

/// A truth record prepared for comparison (radians, the attitude as quaternions, ECEF velocity and vertical),
/// so that many kernels compared with one reference convert each record once.
struct TruthEpoch {
  Quat<double> q_bn;
  Vec3<double> v_n;
  double lat, lon, h;  ///< [rad, rad, m]
  Quat<double> q_be;   ///< body to ECEF
  Vec3<double> v_e;    ///< ECEF velocity [m/s]
  Vec3<double> up_e;   ///< the ellipsoid normal (up) in ECEF
};
TruthEpoch truth_epoch(const io::NavRecord& truth);

/// Errors of one estimated state against the truth of the same epoch.
NavErrors nav_error(const TruthEpoch& truth, const NavState<double>& est);
NavErrors nav_error(const io::NavRecord& truth, const NavState<double>& est);

/// Runs kernel K (scalar path) over a reference's increments from its first truth epoch, and returns the
/// largest errors over all navigation epochs (every K::kSamples samples). truth[k] is the epoch after
/// sample k − 1, truth[0] the initial one, as the reference generator writes them.
template <class K>
NavErrors max_errors(std::span<const Increment<double>> samples, std::span<const io::NavRecord> truth) {
  NavState<double> s = io::to_state(truth.front());
  NavErrors worst;
  mechanize<K>(s, samples, [&](std::size_t last, const NavState<double>& st) {
    worst.absorb(nav_error(truth[last + 1], st));
  });
  return worst;
}

}  // namespace strapbench::validate
