// End-to-end runs of every catalogue kernel (nav_metrics.hpp), instantiated once here.
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/validate/kernel_table.hpp"

namespace strapbench::validate::detail {

std::vector<NavFn> nav_functions() {
  std::vector<NavFn> f;
  for_each_kernel([&]<class K>() { f.push_back(&nav_metrics<K>); });
  return f;
}

}  // namespace strapbench::validate::detail
