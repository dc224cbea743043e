// The batch engine of every catalogue kernel, compiled once in strapbench::engine (kernels/engine/src/)
// instead of in every translation unit that runs it. Include this in place of
// strapbench/batch/vehicle_batch.hpp and link strapbench::engine: VehicleBatch<K> is then the library's
// instantiation (built with the engine's scheduling flags, cmake/strapbenchOptions.cmake), which
// strapbench_golden and kernels_batch_test check bit for bit. Not installed: a program of the installed
// package instantiates the engine itself.
#pragma once

#include "strapbench/batch/vehicle_batch.hpp"
#include "strapbench/kernels/catalogue.hpp"

namespace strapbench::batch {

// In catalogue order; batches_*.cpp hold the definitions (and fail to compile when the catalogue has a kernel
// these lines miss).
extern template class VehicleBatch<SeedKernel>;
extern template class VehicleBatch<SeedConingNone>;
extern template class VehicleBatch<SeedSculNone>;
extern template class VehicleBatch<SeedRotationExact>;
extern template class VehicleBatch<SeedZetaMid>;
extern template class VehicleBatch<SeedQuatSeries2>;
extern template class VehicleBatch<SeedQuatSeries4>;
extern template class VehicleBatch<SeedDcm>;
extern template class VehicleBatch<SeedGravityPrevious>;
extern template class VehicleBatch<SeedGravityTwoPass>;
extern template class VehicleBatch<SeedPositionRectangular>;
extern template class VehicleBatch<SeedPositionTrapezoidal>;
extern template class VehicleBatch<SeedPositionQne>;
extern template class VehicleBatch<SeedWander>;
extern template class VehicleBatch<Quat2>;
extern template class VehicleBatch<Quat3>;
extern template class VehicleBatch<Quat4>;
extern template class VehicleBatch<Quat5>;
extern template class VehicleBatch<Quat2Series2>;
extern template class VehicleBatch<Quat4Series4>;
extern template class VehicleBatch<Quat2Qne>;
extern template class VehicleBatch<Quat2Rot2>;
extern template class VehicleBatch<Quat3Rot2>;
extern template class VehicleBatch<Quat4Rot2>;
extern template class VehicleBatch<Quat5Rot2>;
extern template class VehicleBatch<Dcm4Exact>;
extern template class VehicleBatch<Dcm4Exp3>;
extern template class VehicleBatch<Dcm4Exp3Ortho16>;
extern template class VehicleBatch<Dcm4Exp2>;
extern template class VehicleBatch<Dcm4Exp1>;
extern template class VehicleBatch<Taylor4>;
extern template class VehicleBatch<FIter8>;
extern template class VehicleBatch<FIter10>;
extern template class VehicleBatch<FIter16>;

}  // namespace strapbench::batch
