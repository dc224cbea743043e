// The batch engine of the N-sample quaternion and the 4-sample DCM kernels (catalogue_batches.hpp).
#include "strapbench/engine/catalogue_batches.hpp"

namespace strapbench::batch {

template class VehicleBatch<Quat2>;
template class VehicleBatch<Quat3>;
template class VehicleBatch<Quat4>;
template class VehicleBatch<Quat5>;
template class VehicleBatch<Quat2Series2>;
template class VehicleBatch<Quat4Series4>;
template class VehicleBatch<Quat2Qne>;
template class VehicleBatch<Quat2Rot2>;
template class VehicleBatch<Quat3Rot2>;
template class VehicleBatch<Quat4Rot2>;
template class VehicleBatch<Quat5Rot2>;
template class VehicleBatch<Dcm4Exact>;
template class VehicleBatch<Dcm4Exp3>;
template class VehicleBatch<Dcm4Exp3Ortho16>;
template class VehicleBatch<Dcm4Exp2>;
template class VehicleBatch<Dcm4Exp1>;

}  // namespace strapbench::batch
