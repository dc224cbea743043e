// One-axis variations of `seed`: each changes exactly one of its algorithms (the rest as seed.hpp), so that a
// difference against `seed` in the validation report is that algorithm's alone.
#pragma once

#include "strapbench/attitude/dcm_attitude.hpp"
#include "strapbench/attitude/quaternion_attitude.hpp"
#include "strapbench/kernels/composed.hpp"
#include "strapbench/kernels/kernel_info.hpp"
#include "strapbench/kernels/validity.hpp"
#include "strapbench/position/ne_quaternion.hpp"
#include "strapbench/position/rectangular.hpp"
#include "strapbench/position/trapezoidal.hpp"
#include "strapbench/velocity/velocity_algorithm.hpp"

namespace strapbench {

namespace seed_parts {
using Attitude = attitude::Quaternion<coning::OnePlusPrevious, rotvec::Exact, Epoch::previous>;
using Velocity = velocity::Algorithm<sculling::OnePlusPrevious<>, gravity::ExtrapolatedMid>;
using Position = position::Midpoint;
inline constexpr std::string_view kSource = "NOTES.md sections 4-6";
}  // namespace seed_parts

/// `seed` rebuilt from the policies; equal to SeedKernel (kernels/tests/catalogue_test.cpp). Not listed.
struct SeedComposed : Composed<1, seed_parts::Attitude, seed_parts::Velocity, seed_parts::Position> {
  static constexpr KernelInfo kInfo{.name = "seed-composed",
                                    .description = "seed from the policies",
                                    .source = seed_parts::kSource,
                                    .coning_order = 4,
                                    .sculling_order = 4,
                                    .samples = 1,
                                    .max_phi = validity::kRotationHalf};
};

struct SeedConingNone
    : Composed<1, attitude::Quaternion<coning::None>, seed_parts::Velocity, seed_parts::Position> {
  static constexpr KernelInfo kInfo{.name = "seed-coning-none",
                                    .description = "seed without coning compensation (phi = dtheta)",
                                    .source = "NOTES.md sections 4-6; uncompensated rotation vector",
                                    .coning_order = 2,
                                    .sculling_order = 4,
                                    .samples = kSamples,
                                    .max_phi = validity::kRotationHalf};
};

struct SeedSculNone
    : Composed<1, seed_parts::Attitude, velocity::Algorithm<sculling::None<>, gravity::ExtrapolatedMid>,
               seed_parts::Position> {
  static constexpr KernelInfo kInfo{.name = "seed-sculling-none",
                                    .description = "seed without sculling compensation (rotation term kept)",
                                    .source = "NOTES.md section 5 without its 1/12 term",
                                    .coning_order = 4,
                                    .sculling_order = 2,
                                    .samples = kSamples,
                                    .max_phi = validity::kRotationHalf};
};

struct SeedRotationExact
    : Composed<1, seed_parts::Attitude,
               velocity::Algorithm<sculling::OnePlusPrevious<rotation::Exact>, gravity::ExtrapolatedMid>,
               seed_parts::Position> {
  static constexpr KernelInfo kInfo{
      .name = "seed-rotation-exact",
      .description = "seed with the closed-form rotation term (exact for constant rate and force)",
      .source = "Savage, JGCD 21(2), 1998 (velocity rotation compensation)",
      .coning_order = 4,
      .sculling_order = 4,
      .samples = kSamples,
      .max_phi = validity::kCrossProductConing};
};

struct SeedZetaMid
    : Composed<1, attitude::Quaternion<coning::OnePlusPrevious, rotvec::Exact, Epoch::midpoint>,
               seed_parts::Velocity, seed_parts::Position> {
  static constexpr KernelInfo kInfo{.name = "seed-zeta-mid",
                                    .description = "seed with the attitude's zeta at the mid-point",
                                    .source = "NOTES.md section 4 (erratum: mid-point is more accurate)",
                                    .coning_order = 4,
                                    .sculling_order = 4,
                                    .samples = kSamples,
                                    .max_phi = validity::kRotationHalf};
};

struct SeedQuatSeries2 : Composed<1, attitude::Quaternion<coning::OnePlusPrevious, rotvec::Series2>,
                                  seed_parts::Velocity, seed_parts::Position> {
  static constexpr KernelInfo kInfo{
      .name = "seed-quat-series2",
      .description = "seed with a 2nd-order series for q(phi)",
      .source = "NOTES.md section 4; truncated quaternion series",
      .coning_order = 4,
      .sculling_order = 4,
      .samples = kSamples,
      .max_phi = validity::least(validity::kRotationHalf, validity::kQuatSeries2)};
};

struct SeedQuatSeries4 : Composed<1, attitude::Quaternion<coning::OnePlusPrevious, rotvec::Series4>,
                                  seed_parts::Velocity, seed_parts::Position> {
  static constexpr KernelInfo kInfo{
      .name = "seed-quat-series4",
      .description = "seed with a 4th-order series for q(phi)",
      .source = "NOTES.md section 4; truncated quaternion series",
      .coning_order = 4,
      .sculling_order = 4,
      .samples = kSamples,
      .max_phi = validity::least(validity::kRotationHalf, validity::kQuatSeries4)};
};

struct SeedDcm : Composed<1, attitude::Dcm<coning::OnePlusPrevious, dcm::Rodrigues, 1>, seed_parts::Velocity,
                          seed_parts::Position> {
  static constexpr KernelInfo kInfo{
      .name = "seed-dcm",
      .description = "seed with the DCM (exact Rodrigues, orthonormalized every update)",
      .source = "Titterton & Weston, Strapdown Inertial Navigation Technology, 2nd ed., 2004",
      .coning_order = 4,
      .sculling_order = 4,
      .samples = kSamples,
      .max_phi = validity::kRotationHalf};
};

struct SeedGravityPrevious
    : Composed<1, seed_parts::Attitude, velocity::Algorithm<sculling::OnePlusPrevious<>, gravity::AtPrevious>,
               seed_parts::Position> {
  static constexpr KernelInfo kInfo{.name = "seed-gravity-previous",
                                    .description = "seed with gravity/Coriolis and zeta at t(k-1)",
                                    .source = "NOTES.md section 5, terms at the previous epoch",
                                    .coning_order = 4,
                                    .sculling_order = 4,
                                    .samples = kSamples,
                                    .max_phi = validity::kRotationHalf};
};

struct SeedGravityTwoPass
    : Composed<1, seed_parts::Attitude, velocity::Algorithm<sculling::OnePlusPrevious<>, gravity::TwoPass>,
               seed_parts::Position> {
  static constexpr KernelInfo kInfo{
      .name = "seed-gravity-twopass",
      .description = "seed with a predict-correct mid-point for gravity/Coriolis",
      .source = "NOTES.md section 5; Savage, JGCD 21(2), 1998",
      .coning_order = 4,
      .sculling_order = 4,
      .samples = kSamples,
      .max_phi = validity::kRotationHalf};
};

struct SeedPositionRectangular
    : Composed<1, seed_parts::Attitude, seed_parts::Velocity, position::Rectangular> {
  static constexpr KernelInfo kInfo{.name = "seed-position-rectangular",
                                    .description = "seed with a rectangular (Euler) position update",
                                    .source = "NOTES.md section 6, rates at t(k-1)",
                                    .coning_order = 4,
                                    .sculling_order = 4,
                                    .samples = kSamples,
                                    .max_phi = validity::kRotationHalf};
};

struct SeedPositionTrapezoidal
    : Composed<1, seed_parts::Attitude, seed_parts::Velocity, position::Trapezoidal> {
  static constexpr KernelInfo kInfo{.name = "seed-position-trapezoidal",
                                    .description = "seed with a trapezoidal (Heun) position update",
                                    .source = "NOTES.md section 6, mean of the end-point rates",
                                    .coning_order = 4,
                                    .sculling_order = 4,
                                    .samples = kSamples,
                                    .max_phi = validity::kRotationHalf};
};

struct SeedPositionQne : Composed<1, seed_parts::Attitude, seed_parts::Velocity, position::NeQuaternion> {
  static constexpr KernelInfo kInfo{.name = "seed-position-qne",
                                    .description = "seed with the pole-safe position quaternion q_ne",
                                    .source = "Savage, JGCD 21(2), 1998 (wander-azimuth position update)",
                                    .coning_order = 4,
                                    .sculling_order = 4,
                                    .samples = kSamples,
                                    .max_phi = validity::kRotationHalf};
};

}  // namespace strapbench
