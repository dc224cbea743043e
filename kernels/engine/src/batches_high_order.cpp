// The batch engine of the high-order kernels: Taylor series and functional iteration (catalogue_batches.hpp).
#include "strapbench/engine/catalogue_batches.hpp"

namespace strapbench::batch {

template class VehicleBatch<Taylor4>;
template class VehicleBatch<FIter8>;
template class VehicleBatch<FIter10>;
template class VehicleBatch<FIter16>;

}  // namespace strapbench::batch
