// The per-vehicle baselines' timed loops, the own scalar kernels and the plain Eigen seed, compiled in a
// translation unit of their own (baselines.cpp): bench_main.cpp, which runs the batch engine, is compiled
// with GCC's pre-register-allocation scheduler (STRAPBENCH_ENGINE_SCHED_FLAGS,
// cmake/strapbenchOptions.cmake), which makes these loops slower, so each side is built the way it runs
// fastest (bench/README, "Build flags").
#pragma once

#include <cstddef>
#include <string_view>

#include "eigen_seed.hpp"
#include "strapbench/nav/increment.hpp"
#include "strapbench/nav/state.hpp"

namespace strapbench::bench {

/// Epochs per benchmark iteration: vehicle-major runs hold their state in registers over this many updates.
inline constexpr std::size_t kEpochs = 16;

/// Flies vehicles [0, n) of `s` through kEpochs updates each; vehicle v reads its samples from
/// in[v · kEpochs · K::kSamples] on (array of structures per vehicle).
using ScalarRun = void (*)(NavState<double>* s, std::size_t n, const Increment<double>* in);
/// The scalar run of the catalogue kernel named `kernel`, nullptr if there is none.
ScalarRun scalar_run(std::string_view kernel);

/// The plain Eigen seed over vehicles [0, n), kEpochs updates each, vehicle v reading in[v · kEpochs] on.
void eigen_seed_run(eigen_seed::EigenSeedState* s, std::size_t n, const Increment<double>* in);

}  // namespace strapbench::bench
