// The operation census of every catalogue kernel, in the catalogue's order (census/counting.hpp: each
// kernel's step instantiated on the counting scalar). Counted in strapbench::validate alone, so that the
// bench reads it instead of instantiating every kernel on Counted once more.
#pragma once

#include <vector>

#include "strapbench/census/counting.hpp"

namespace strapbench::validate {

/// census_of<K>() for each K of for_each_kernel, in its order.
std::vector<bench::OpCounts> catalogue_op_counts();

}  // namespace strapbench::validate
