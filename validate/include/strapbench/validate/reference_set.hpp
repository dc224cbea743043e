// The references of one report run, generated once per (motion, parameters, rate, duration) and shared by
// every kernel that runs on them: increments, truth prepared for comparison, and (on demand) the exact
// body-frame values of each navigation update of N samples for the per-update algorithm errors.
#pragma once

#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include "strapbench/io/nav_file.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"
#include "strapbench/reference/params.hpp"
#include "strapbench/reference/trajectory.hpp"
#include "strapbench/validate/errors.hpp"

namespace strapbench::validate {

/// Exact values of consecutive updates of N samples (reference/quadrature.hpp: body_interval).
struct BodyTruth {
  std::vector<Vec3<double>> phi;      ///< ϕ_k: rotation vector of q_{b(k)}^{b(k−1)} [rad]
  std::vector<Vec3<double>> dvel_b0;  ///< ∫ C_{b(t)}^{b(k−1)} f^b dt over the update [m/s]
};

struct Reference {
  std::string motion, params;
  double rate = 0, duration = 0, t0 = 0;  ///< [Hz], [s], first epoch [s]
  reference::ParamValues resolved;
  std::unique_ptr<reference::Trajectory> trajectory;
  std::vector<Increment<double>> samples;
  std::vector<double> t;          ///< epochs: t[0] the initial one, t[k] after sample k − 1 [s]
  std::vector<TruthEpoch> truth;  ///< at the same epochs
  NavState<double> initial;       ///< the kernels' initial state (the truth at t[0], at rest in its history)
  io::NavRecord initial_record;   ///< the truth's record at t[0], which `initial` is made from (io::to_state)
  /// Per N (samples per update), filled by ReferenceSet::body.
  std::map<int, BodyTruth> body;
};

class ReferenceSet {
 public:
  /// The reference of (motion, params, rate, duration, t0), generated at the first request.
  /// Throws io::InputError for an unknown motion or parameter.
  Reference& get(const std::string& motion, const std::string& params, double rate, double duration,
                 double t0 = 0.0);
  /// Exact body-frame values of each update of N samples of `ref` (computed at the first request).
  static const BodyTruth& body(Reference& ref, int samples_per_update);
  /// Frees every reference (the runner keeps one motion's references at a time).
  void clear() { refs_.clear(); }
  double generation_seconds() const { return seconds_; }

 private:
  std::map<std::tuple<std::string, std::string, double, double, double>, std::unique_ptr<Reference>> refs_;
  double seconds_ = 0;
};

}  // namespace strapbench::validate
