// N-sample quaternion kernels: N-sample compressed coning and sculling, ζ at the two-pass mid-point,
// gravity/Coriolis by two-pass predict–correct, mid-point position; one navigation update per N samples.
#pragma once

#include "strapbench/attitude/quaternion_attitude.hpp"
#include "strapbench/kernels/composed.hpp"
#include "strapbench/kernels/kernel_info.hpp"
#include "strapbench/kernels/validity.hpp"
#include "strapbench/position/ne_quaternion.hpp"
#include "strapbench/velocity/second_order_sculling.hpp"
#include "strapbench/velocity/velocity_algorithm.hpp"

namespace strapbench {

template <int N, class Q = rotvec::Exact, class Position = position::Midpoint>
using QuatMultiSample = Composed<N, attitude::Quaternion<coning::MultiSample<N>, Q, Epoch::midpoint>,
                                 velocity::Algorithm<sculling::MultiSample<N>, gravity::TwoPass>, Position>;

inline constexpr std::string_view kMultiSampleSource =
    "Ignagni, JGCD 13(2), 1990 (coning); Savage, JGCD 21(1-2), 1998 (sculling, mid-point terms)";

struct Quat2 : QuatMultiSample<2> {
  static constexpr KernelInfo kInfo{
      .name = "quat2",
      .description = "2-sample quaternion, 2-sample sculling, two-pass mid-point",
      .source = kMultiSampleSource,
      .coning_order = 4,
      .sculling_order = 4,
      .samples = kSamples,
      .max_phi = validity::kRotationHalf};
};
struct Quat3 : QuatMultiSample<3> {
  static constexpr KernelInfo kInfo{
      .name = "quat3",
      .description = "3-sample quaternion, 3-sample sculling, two-pass mid-point",
      .source = kMultiSampleSource,
      .coning_order = 6,
      .sculling_order = 6,
      .samples = kSamples,
      .max_phi = validity::kRotationHalf};
};
struct Quat4 : QuatMultiSample<4> {
  static constexpr KernelInfo kInfo{
      .name = "quat4",
      .description = "4-sample quaternion, 4-sample sculling, two-pass mid-point",
      .source = kMultiSampleSource,
      .coning_order = 8,
      .sculling_order = 8,
      .samples = kSamples,
      .max_phi = validity::kRotationHalf};
};
struct Quat5 : QuatMultiSample<5> {
  static constexpr KernelInfo kInfo{
      .name = "quat5",
      .description = "5-sample quaternion, 5-sample sculling, two-pass mid-point",
      .source = kMultiSampleSource,
      .coning_order = 10,
      .sculling_order = 10,
      .samples = kSamples,
      .max_phi = validity::kRotationHalf};
};
// The same coning with the velocity algorithm of velocity/second_order_sculling.hpp: the exact rotation term
// on the update's totals and the second-order terms accumulated sample by sample, so that the velocity error
// is a function of the sample interval, not of the update interval (issue 16). The quatN entries above, with
// the first-order ½ ΣΔθ × ΣΔv, are the ablation: the difference is the rotation compensation only.
template <int N>
using QuatMultiSampleRot2 =
    Composed<N, attitude::Quaternion<coning::MultiSample<N>, rotvec::Exact, Epoch::midpoint>,
             velocity::Algorithm<sculling::SecondOrder<N>, gravity::TwoPass>, position::Midpoint>;

inline constexpr std::string_view kRot2Source =
    "Ignagni, JGCD 13(2), 1990 (coning); Savage, JGCD 21(2), 1998, Part 2 (rotation compensation, "
    "second-order terms at the sample rate); Ignagni, Navigation 45(2), 1998 (N-sample sculling)";

struct Quat2Rot2 : QuatMultiSampleRot2<2> {
  static constexpr KernelInfo kInfo{
      .name = "quat2-rot2",
      .description = "quat2, exact rotation term, sculling and 2nd-order terms per sample",
      .source = kRot2Source,
      .coning_order = 4,
      .sculling_order = 4,
      .samples = kSamples,
      .max_phi = validity::kCrossProductConing};
};
struct Quat3Rot2 : QuatMultiSampleRot2<3> {
  static constexpr KernelInfo kInfo{
      .name = "quat3-rot2",
      .description = "quat3, exact rotation term, sculling and 2nd-order terms per sample",
      .source = kRot2Source,
      .coning_order = 6,
      .sculling_order = 4,
      .samples = kSamples,
      .max_phi = validity::kCrossProductConing};
};
struct Quat4Rot2 : QuatMultiSampleRot2<4> {
  static constexpr KernelInfo kInfo{
      .name = "quat4-rot2",
      .description = "quat4, exact rotation term, sculling and 2nd-order terms per sample",
      .source = kRot2Source,
      .coning_order = 8,
      .sculling_order = 4,
      .samples = kSamples,
      .max_phi = validity::kCrossProductConing};
};
struct Quat5Rot2 : QuatMultiSampleRot2<5> {
  static constexpr KernelInfo kInfo{
      .name = "quat5-rot2",
      .description = "quat5, exact rotation term, sculling and 2nd-order terms per sample",
      .source = kRot2Source,
      .coning_order = 10,
      .sculling_order = 4,
      .samples = kSamples,
      .max_phi = validity::kCrossProductConing};
};
struct Quat2Series2 : QuatMultiSample<2, rotvec::Series2> {
  static constexpr KernelInfo kInfo{
      .name = "quat2-series2",
      .description = "quat2 with the 2nd-order quaternion series (embedded style)",
      .source = kMultiSampleSource,
      .coning_order = 4,
      .sculling_order = 4,
      .samples = kSamples,
      .max_phi = validity::least(validity::kRotationHalf, validity::kQuatSeries2)};
};
struct Quat4Series4 : QuatMultiSample<4, rotvec::Series4> {
  static constexpr KernelInfo kInfo{
      .name = "quat4-series4",
      .description = "quat4 with the 4th-order quaternion series (embedded style)",
      .source = kMultiSampleSource,
      .coning_order = 8,
      .sculling_order = 8,
      .samples = kSamples,
      .max_phi = validity::least(validity::kRotationHalf, validity::kQuatSeries4)};
};
struct Quat2Qne : QuatMultiSample<2, rotvec::Exact, position::NeQuaternion> {
  static constexpr KernelInfo kInfo{.name = "quat2-qne",
                                    .description = "quat2 with the pole-safe position quaternion q_ne",
                                    .source = kMultiSampleSource,
                                    .coning_order = 4,
                                    .sculling_order = 4,
                                    .samples = kSamples,
                                    .max_phi = validity::kRotationHalf};
};

}  // namespace strapbench
