// Navigation errors of a kernel's output against reference truth: the metrics every accuracy figure of
// strapbench is made of. Attitude as the angle of the rotation between the two attitudes; position as metres
// north/east on the local radii and metres up; velocity as the norm of the NED difference; heading as the
// down component of the attitude error ψ^n (q_est = q(ψ^n) ⊗ q_true; Titterton & Weston 2004, §12.3).
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "strapbench/io/nav_file.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/run/mechanize.hpp"

namespace strapbench::validate {

struct NavErrors {
  double att_rad = 0;      ///< rotation angle between estimated and true attitude [rad]
  double vel_mps = 0;      ///< |v_est − v_true| [m/s]
  double horiz_m = 0;      ///< horizontal position error [m]
  double vert_m = 0;       ///< |h_est − h_true| [m]
  double heading_rad = 0;  ///< |ψ_D|: the down (azimuth) component of the attitude error in NED [rad]

  /// Element-wise maximum.
  void absorb(const NavErrors& e);
};

/// A truth record prepared for comparison (radians, the attitude as a quaternion, the local radii), so that
/// many kernels compared with one reference convert each record once.
struct TruthEpoch {
  Quat<double> q_bn;
  Vec3<double> v_n;
  double lat, lon, h;  ///< [rad, rad, m]
  double m_per_rad_north, m_per_rad_east;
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
