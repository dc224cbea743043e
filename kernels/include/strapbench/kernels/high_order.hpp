// The high-order kernel: polynomial fit of ω and f over 4 samples with Taylor series of degree 20 for both
// the attitude and the specific-force integral (attitude/taylor_attitude.hpp, velocity/taylor_velocity.hpp),
// two-pass mid-point terms. It aims at the limit of double precision for smooth motion (exact for rates and
// forces that are cubics over the update; no α⁴ coning floor); it pays ≈ 5500 flops per update against ≈ 300
// for quat4, and its classical coning and sculling orders are 6, not quat4's 8.
#pragma once

#include "strapbench/attitude/taylor_attitude.hpp"
#include "strapbench/kernels/composed.hpp"
#include "strapbench/kernels/kernel_info.hpp"
#include "strapbench/kernels/validity.hpp"
#include "strapbench/position/midpoint.hpp"
#include "strapbench/velocity/taylor_velocity.hpp"
#include "strapbench/velocity/velocity_algorithm.hpp"

namespace strapbench {

struct Taylor4
    : Composed<4, attitude::PolynomialTaylor<4, 20, Epoch::midpoint>,
               velocity::Algorithm<sculling::PolynomialTaylor<4, 20>, gravity::TwoPass>, position::Midpoint> {
  static constexpr KernelInfo kInfo{
      .name = "taylor4",
      .description = "4-sample polynomial fit + degree-20 Taylor series for attitude and velocity",
      .source = "Wu, IEEE Trans. AES 56(3), 2020 (iNavFIter), monomial basis; Miller, JGCD 6(4), 1983",
      .coning_order = 6,
      .sculling_order = 6,
      .samples = kSamples,
      .max_phi = validity::kTaylor20};
  /// The engine copies each pack's block of increments to the stack before its epochs
  /// (batch/vehicle_batch.hpp): read straight from memory, this step's own loads miss at N = 10^6 whatever
  /// the prefetch, and the copy's many independent loads overlap their misses (bench/README.md, "`taylor4`
  /// at N = 10⁶").
  static constexpr bool kStageIncrements = true;
};

}  // namespace strapbench
