// The high-order kernel: polynomial fit of ω and f over 4 samples with Taylor series of degree 12 for both
// the attitude and the specific-force integral (attitude/taylor_attitude.hpp, velocity/taylor_velocity.hpp),
// two-pass mid-point terms. It aims at the limit of double precision for smooth motion; it pays ≈ 3000 flops
// per update against ≈ 300 for quat4.
#pragma once

#include "strapbench/attitude/taylor_attitude.hpp"
#include "strapbench/kernels/composed.hpp"
#include "strapbench/kernels/kernel_info.hpp"
#include "strapbench/position/midpoint.hpp"
#include "strapbench/velocity/taylor_velocity.hpp"
#include "strapbench/velocity/velocity_algorithm.hpp"

namespace strapbench {

struct Taylor4
    : Composed<4, attitude::PolynomialTaylor<4, 12, Epoch::midpoint>,
               velocity::Algorithm<sculling::PolynomialTaylor<4, 12>, gravity::TwoPass>, position::Midpoint> {
  static constexpr KernelInfo kInfo{
      "taylor4",
      "4-sample polynomial fit + degree-12 Taylor series for attitude and velocity",
      "Wu, IEEE Trans. AES 56(3), 2020 (iNavFIter), monomial basis; Miller, JGCD 6(4), 1983",
      8,
      8,
      kSamples};
};

}  // namespace strapbench
