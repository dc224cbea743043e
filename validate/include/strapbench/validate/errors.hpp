// Navigation errors of a kernel's output against reference truth: the metrics every accuracy figure of
// strapbench is made of. Attitude as the angle of the rotation between the two attitudes; position as metres
// north/east on the local radii and metres up; velocity as the norm of the NED difference.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "strapbench/io/nav_file.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/run/mechanize.hpp"

namespace strapbench::validate {

struct NavErrors {
  double att_rad = 0;  ///< rotation angle between estimated and true attitude [rad]
  double vel_mps = 0;  ///< |v_est − v_true| [m/s]
  double horiz_m = 0;  ///< horizontal position error [m]
  double vert_m = 0;   ///< |h_est − h_true| [m]

  /// Element-wise maximum.
  void absorb(const NavErrors& e);
};

/// Errors of one estimated state against the truth record of the same epoch.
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
