// The catalogue: every named kernel, in the order reports list them. Adding a kernel is writing its struct
// (kInfo, kSamples, a `step` template over the lane type) and adding it to `Catalogue` below; the CLI,
// validation and benchmarks enumerate this list and need no other edit.
#pragma once

#include <string_view>

#include "strapbench/kernels/dcm.hpp"
#include "strapbench/kernels/functional_iteration.hpp"
#include "strapbench/kernels/high_order.hpp"
#include "strapbench/kernels/kernel_info.hpp"
#include "strapbench/kernels/multi_sample.hpp"
#include "strapbench/kernels/seed.hpp"
#include "strapbench/kernels/seed_variants.hpp"
#include "strapbench/kernels/wander.hpp"

namespace strapbench {

template <class... K>
struct KernelList {
  static constexpr int size = sizeof...(K);
};

using Catalogue =
    KernelList<SeedKernel,  // first: the reference every report compares against
               SeedConingNone, SeedSculNone, SeedRotationExact, SeedZetaMid, SeedQuatSeries2, SeedQuatSeries4,
               SeedDcm, SeedGravityPrevious, SeedGravityTwoPass, SeedPositionRectangular,
               SeedPositionTrapezoidal,
               SeedPositionQne,  // one-axis variations of seed
               SeedWander,       // seed in the wander-azimuth frame (pole-safe)
               Quat2, Quat3, Quat4, Quat5, Quat2Series2, Quat4Series4, Quat2Qne,  // N-sample quaternion
               Quat2Rot2, Quat3Rot2, Quat4Rot2, Quat5Rot2,  // N-sample, second-order rotation terms
               Dcm4Exact, Dcm4Exp3, Dcm4Exp3Ortho16, Dcm4Exp2, Dcm4Exp1,  // 4-sample DCM
               Taylor4, FIter8, FIter10, FIter16>;                        // high order

namespace detail {
template <class F, class... K>
constexpr void for_each_kernel_impl(KernelList<K...>, F&& f) {
  (f.template operator()<K>(), ...);
}
}  // namespace detail

/// Calls f.template operator()<K>() for every kernel type K of the catalogue, in order.
template <class F>
constexpr void for_each_kernel(F&& f) {
  detail::for_each_kernel_impl(Catalogue{}, f);
}

/// Calls f.template operator()<K>() for the kernel named `name`; false when no kernel has that name.
template <class F>
bool with_kernel(std::string_view name, F&& f) {
  bool found = false;
  for_each_kernel([&]<class K>() {
    if (!found && K::kInfo.name == name) {
      found = true;
      f.template operator()<K>();
    }
  });
  return found;
}

/// The catalogue's metadata, for listings.
inline const KernelInfo* find_kernel_info(std::string_view name) {
  const KernelInfo* info = nullptr;
  with_kernel(name, [&]<class K>() { info = &K::kInfo; });
  return info;
}

}  // namespace strapbench
