// The batch engine of the seed and its one-axis variations (catalogue_batches.hpp).
#include "strapbench/engine/catalogue_batches.hpp"

namespace strapbench::batch {

static_assert(
    Catalogue::size == 34,
    "the catalogue changed: list the new kernel in strapbench/engine/catalogue_batches.hpp and in one "
    "of kernels/engine/src/batches_*.cpp");

template class VehicleBatch<SeedKernel>;
template class VehicleBatch<SeedConingNone>;
template class VehicleBatch<SeedSculNone>;
template class VehicleBatch<SeedRotationExact>;
template class VehicleBatch<SeedZetaMid>;
template class VehicleBatch<SeedQuatSeries2>;
template class VehicleBatch<SeedQuatSeries4>;
template class VehicleBatch<SeedDcm>;
template class VehicleBatch<SeedGravityPrevious>;
template class VehicleBatch<SeedGravityTwoPass>;
template class VehicleBatch<SeedPositionRectangular>;
template class VehicleBatch<SeedPositionTrapezoidal>;
template class VehicleBatch<SeedPositionQne>;
template class VehicleBatch<SeedWander>;

}  // namespace strapbench::batch
