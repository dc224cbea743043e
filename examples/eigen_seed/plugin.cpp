// The Eigen seed (eigen_seed.hpp) as a scalar-only strapbench plugin. All that the plugin adds is this
// adapter: the kernel's metadata, and the conversion of its own state from and to strapbench's NavState —
// once per run in, and out only at the epochs strapbench scores (plugin/export.hpp).
// EIGEN_SEED_CONING=0 builds the same kernel with the coning term removed (examples/README.md).
#include <span>

#include <strapbench/plugin/export.hpp>

#include "eigen_seed.hpp"

#ifndef EIGEN_SEED_CONING
#define EIGEN_SEED_CONING 1
#endif

namespace {

using strapbench::Increment;
using strapbench::NavState;

Eigen::Vector3d eigen(const strapbench::Vec3<double>& v) {
  return {v.x, v.y, v.z};
}
strapbench::Vec3<double> ours(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

struct EigenSeed {
  static constexpr int kSamples = 1;
  static constexpr strapbench::KernelInfo kInfo{
      .name = "eigen-seed",
      .description = EIGEN_SEED_CONING ? "the seed's step in plain Eigen, a scalar-only plugin"
                                       : "the seed's step in plain Eigen without its coning term",
      .source = "NOTES.md sections 4-6; examples/eigen_seed/eigen_seed.hpp",
      .coning_order = 4,
      .sculling_order = 4,
      .samples = kSamples,
      .max_phi = 0.3};  // the seed's bound (strapbench validity::kRotationHalf): the same algorithm

  using State = eigen_seed::EigenSeedState;

  /// The whole state in, history included, so that a run may start anywhere.
  static State load(const NavState<double>& s) {
    State e;
    e.q_bn = Eigen::Quaterniond(s.q_bn.w, s.q_bn.x, s.q_bn.y, s.q_bn.z);
    e.v_n = eigen(s.v_n);
    e.lat = s.lat, e.lon = s.lon, e.h = s.h;
    e.dtheta_prev = eigen(s.dtheta_prev), e.dvel_prev = eigen(s.dvel_prev), e.v_n_prev = eigen(s.v_n_prev);
    e.lat_prev = s.lat_prev, e.h_prev = s.h_prev, e.dt_prev = s.dt_prev;
    return e;
  }
  /// The solution out: what strapbench scores.
  static void store(const State& e, NavState<double>& s) {
    s.q_bn = {e.q_bn.w(), e.q_bn.x(), e.q_bn.y(), e.q_bn.z()};
    s.v_n = ours(e.v_n);
    s.lat = e.lat, s.lon = e.lon, s.h = e.h;
  }
  static void step(State& e, std::span<const Increment<double>> in) {
    const Increment<double>& m = in[0];
    eigen_seed::eigen_seed_step<EIGEN_SEED_CONING != 0>(e, eigen(m.dtheta), eigen(m.dvel), m.dt);
  }
};

}  // namespace

STRAPBENCH_EXPORT_KERNELS(EigenSeed)
