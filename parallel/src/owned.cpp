// The block decomposition: shared by the MPI and the one-rank builds.
#include "strapbench/parallel/world.hpp"

namespace strapbench::parallel {

Range owned(std::size_t n, std::size_t block, int r, int ranks) {
  const std::size_t blocks = (n + block - 1) / block;
  const auto edge = [&](int q) {
    const std::size_t b = blocks * std::size_t(q) / std::size_t(ranks);
    return b * block < n ? b * block : n;
  };
  return {edge(r), edge(r + 1)};
}

}  // namespace strapbench::parallel
