// 4-sample DCM kernels: C_bn carried in the state and updated with the exact Rodrigues matrix or a truncated
// exponential, re-orthonormalized every `Period` updates; 4-sample sculling, two-pass mid-point terms.
#pragma once

#include "strapbench/attitude/dcm_attitude.hpp"
#include "strapbench/kernels/composed.hpp"
#include "strapbench/kernels/kernel_info.hpp"
#include "strapbench/kernels/validity.hpp"
#include "strapbench/position/midpoint.hpp"
#include "strapbench/velocity/velocity_algorithm.hpp"

namespace strapbench {

template <class E, int Period>
using Dcm4 = Composed<4, attitude::Dcm<coning::MultiSample<4>, E, Period, Epoch::midpoint>,
                      velocity::Algorithm<sculling::MultiSample<4>, gravity::TwoPass>, position::Midpoint>;

inline constexpr std::string_view kDcmSource =
    "Titterton & Weston, 2nd ed., 2004 (DCM update); Ignagni, JGCD 13(2), 1990 (4-sample coning)";

struct Dcm4Exact : Dcm4<dcm::Rodrigues, 1> {
  static constexpr KernelInfo kInfo{
      .name = "dcm4-exact",
      .description = "4-sample DCM, exact Rodrigues, orthonormalized every update",
      .source = kDcmSource,
      .coning_order = 8,
      .sculling_order = 8,
      .samples = kSamples,
      .max_phi = validity::kRotationHalf};
};
struct Dcm4Exp3 : Dcm4<dcm::Order3, 1> {
  static constexpr KernelInfo kInfo{
      .name = "dcm4-exp3",
      .description = "4-sample DCM, 3rd-order exponential, orthonormalized every update",
      .source = kDcmSource,
      .coning_order = 8,
      .sculling_order = 8,
      .samples = kSamples,
      .max_phi = validity::least(validity::kRotationHalf, validity::kDcmExp3)};
};
struct Dcm4Exp3Ortho16 : Dcm4<dcm::Order3, 16> {
  static constexpr KernelInfo kInfo{
      .name = "dcm4-exp3-ortho16",
      .description = "4-sample DCM, 3rd-order exponential, orthonormalized every 16 updates",
      .source = kDcmSource,
      .coning_order = 8,
      .sculling_order = 8,
      .samples = kSamples,
      .max_phi = validity::least(validity::kRotationHalf, validity::kDcmExp3)};
};
struct Dcm4Exp2 : Dcm4<dcm::Order2, 1> {
  static constexpr KernelInfo kInfo{
      .name = "dcm4-exp2",
      .description = "4-sample DCM, 2nd-order exponential, orthonormalized every update",
      .source = kDcmSource,
      .coning_order = 8,
      .sculling_order = 8,
      .samples = kSamples,
      .max_phi = validity::least(validity::kRotationHalf, validity::kDcmExp2)};
};
struct Dcm4Exp1 : Dcm4<dcm::Order1, 1> {
  static constexpr KernelInfo kInfo{
      .name = "dcm4-exp1",
      .description = "4-sample DCM, 1st-order exponential, orthonormalized every update",
      .source = kDcmSource,
      .coning_order = 8,
      .sculling_order = 8,
      .samples = kSamples,
      .max_phi = validity::least(validity::kRotationHalf, validity::kDcmExp1)};
};

}  // namespace strapbench
