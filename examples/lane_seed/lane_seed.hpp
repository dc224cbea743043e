// strapbench's own seed kernel under another name, as a lane-generic plugin: the route a kernel written on
// strapbench's lane types takes. Its report rows, census and batch-engine results are the built-in seed's
// bit for bit (examples/README.md): the plugin route itself changes nothing.
#pragma once

#include <strapbench/kernels/seed.hpp>

struct LaneSeed : strapbench::SeedKernel {
  static constexpr strapbench::KernelInfo kInfo{
      .name = "lane-seed",
      .description = "the built-in seed, compiled into a lane-generic plugin",
      .source = "NOTES.md sections 4-6; strapbench/kernels/seed.hpp",
      .coning_order = 4,
      .sculling_order = 4,
      .samples = kSamples,
      .max_phi = strapbench::validity::kRotationHalf};
};
