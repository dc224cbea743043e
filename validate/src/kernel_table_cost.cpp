// Cost of every catalogue kernel per navigation update: the operation census (census/counting.hpp; exact and
// data-independent, the kernels being branch-free) and short scalar and batched timings (machine- and
// load-dependent).
#include "strapbench/batch/time_batch.hpp"
#include "strapbench/census/counting.hpp"
#include "strapbench/engine/catalogue_batches.hpp"
#include "strapbench/kernels/catalogue.hpp"
#include "strapbench/validate/catalogue_census.hpp"
#include "strapbench/validate/kernel_table.hpp"
#include "strapbench/validate/scalar_timing.hpp"

namespace strapbench::validate::detail {

namespace {

template <class K>
double time_scalar_ns(const Reference& ref, int repeats) {
  return best_scalar_ns(ref, repeats, K::kSamples, [&](NavState<double>& s) {
    return mechanize<K>(s, ref.samples, [](std::size_t, const NavState<double>&) {});
  });
}

/// The batch engine on one thread over kBatchTimingPacks packs of vehicles (kernel_table.hpp), each fed the
/// reference's stream.
template <class K>
double time_batch_ns(const Reference& ref, int repeats) {
  return batch::best_batch_ns<K>(ref.samples, ref.initial, kBatchTimingPacks * batch::kPack, 1, repeats);
}

}  // namespace

std::vector<KernelCensus> censuses() {
  std::vector<KernelCensus> c;
  for (const bench::OpCounts& ops : catalogue_op_counts())
    c.push_back({ops.flops(), ops.transcendentals()});
  return c;
}

std::vector<TimeFn> timing_functions() {
  std::vector<TimeFn> f;
  for_each_kernel([&]<class K>() { f.push_back(&time_scalar_ns<K>); });
  return f;
}

std::vector<TimeFn> batch_timing_functions() {
  std::vector<TimeFn> f;
  for_each_kernel([&]<class K>() { f.push_back(&time_batch_ns<K>); });
  return f;
}

}  // namespace strapbench::validate::detail

namespace strapbench::validate {

std::vector<bench::OpCounts> catalogue_op_counts() {
  std::vector<bench::OpCounts> c;
  for_each_kernel([&]<class K>() { c.push_back(bench::census_of<K>()); });
  return c;
}

}  // namespace strapbench::validate
