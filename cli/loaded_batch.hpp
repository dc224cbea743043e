// A loaded kernel (--plugin) over many vehicles, with the part of batch::VehicleBatch's interface that
// `propagate` uses: each vehicle through the kernel's own run (the plugin's scalar driver, validate/
// plugin.hpp), vehicles spread over OpenMP threads. The same numbers as the plugin's `mechanize`, vehicle by
// vehicle; a lane-generic plugin's run is the catalogue's scalar path, which the batch engine equals bit for
// bit, so its propagate output is the built-in kernel's.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "strapbench/batch/increment_block.hpp"
#include "strapbench/batch/vehicle_batch.hpp"
#include "strapbench/validate/kernel_table.hpp"

namespace strapbench::cli {

class LoadedBatch {
 public:
  LoadedBatch(const validate::KernelEntry& k, std::vector<NavState<double>> states, int threads)
      : kernel_(k),
        samples_(k.info->samples),
        states_(std::move(states)),
        bad_(states_.size(), 0),
        threads_(threads > 0 ? threads : omp_get_max_threads()) {
    for (std::size_t i = 0; i < states_.size(); ++i)
      bad_[i] = !finite(states_[i]);
  }

  batch::IncrementBlock make_increments(std::size_t epochs) const {
    return batch::IncrementBlock(states_.size(), epochs, samples_);
  }
  batch::IncrementBlock make_shared_increments(std::size_t epochs) const {
    return batch::IncrementBlock::shared(states_.size(), epochs, samples_);
  }

  /// Every vehicle through the block's samples (the order does not change a vehicle's numbers).
  void run(const batch::IncrementBlock& in, batch::Order) {
    const long n = long(states_.size());
    const validate::EpochFn none = [](std::size_t, const NavState<double>&) {};
#pragma omp parallel num_threads(threads_)
    {
      std::vector<Increment<double>> mine(in.samples());
#pragma omp for schedule(dynamic, 64)
      for (long i = 0; i < n; ++i) {
        for (std::size_t k = 0; k < mine.size(); ++k)
          mine[k] = in.get(std::size_t(i), k);
        kernel_.run(states_[std::size_t(i)], mine, none);
        bad_[std::size_t(i)] = bad_[std::size_t(i)] || !finite(states_[std::size_t(i)]);
      }
    }
  }

  NavState<double> state(std::size_t i) const {
    return states_[i];
  }
  /// Vehicles whose state has been non-finite after any block (sticky, as the engine's record).
  std::vector<bool> nonfinite() const {
    return {bad_.begin(), bad_.end()};
  }
  std::size_t nonfinite_count() const {
    return std::size_t(std::count(bad_.begin(), bad_.end(), 1));
  }
  int thread_count() const {
    return threads_;
  }

 private:
  static bool finite(NavState<double> s) {
    bool ok = true;
    s.for_each_field([&](double& v) { ok = ok && std::isfinite(v); });
    return ok;
  }

  const validate::KernelEntry& kernel_;
  int samples_;
  std::vector<NavState<double>> states_;
  std::vector<char> bad_;
  int threads_;
};

}  // namespace strapbench::cli
