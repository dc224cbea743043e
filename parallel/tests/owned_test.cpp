// The block decomposition: whole blocks per rank, contiguous, in rank order, covering every vehicle once;
// the block size a property of the run, not of the rank count.
#include <gtest/gtest.h>

#include "strapbench/parallel/world.hpp"

namespace strapbench::parallel {
namespace {

TEST(Owned, RanksTileTheVehiclesInWholeBlocksInRankOrder) {
  for (std::size_t n : {0, 1, 7, 64, 200, 1000, 4097})
    for (std::size_t block : {8, 64, 1024})
      for (int ranks : {1, 2, 3, 5, 16}) {
        std::size_t next = 0;
        for (int r = 0; r < ranks; ++r) {
          const Range g = owned(n, block, r, ranks);
          EXPECT_EQ(g.first, next) << n << " " << block << " " << ranks << " " << r;
          EXPECT_LE(g.first, g.last);
          EXPECT_EQ(g.first % block, 0u) << "a rank starts on a block boundary";
          EXPECT_TRUE(g.last == n || g.last % block == 0) << "and ends on one, or at the end";
          next = g.last;
        }
        EXPECT_EQ(next, n);
      }
}

TEST(Owned, BlocksAreSharedAsEvenlyAsWholeBlocksAllow) {
  // 200 vehicles in blocks of 64: blocks of 64, 64, 64, 8; three ranks own 1, 1 and 2 of them.
  EXPECT_EQ(owned(200, 64, 0, 3).size(), 64u);
  EXPECT_EQ(owned(200, 64, 1, 3).size(), 64u);
  EXPECT_EQ(owned(200, 64, 2, 3).first, 128u);
  EXPECT_EQ(owned(200, 64, 2, 3).size(), 72u);
  EXPECT_EQ(owned(200, 64, 0, 1).size(), 200u);
  // more ranks than blocks: some own none
  EXPECT_EQ(owned(100, 64, 0, 3).size(), 0u);
  EXPECT_EQ(owned(100, 64, 1, 3).size(), 64u);
  EXPECT_EQ(owned(100, 64, 2, 3).size(), 36u);
}

TEST(World, WithoutALauncherThereIsOneRankAndCollectivesAreCopies) {
  EXPECT_EQ(rank(), 0);
  EXPECT_EQ(size(), 1);
  const double x[3] = {1.5, -2.0, 3.0};
  EXPECT_EQ(gather(std::span<const double>(x), true), std::vector<double>(x, x + 3));
  EXPECT_EQ(sum(7), 7u);
  EXPECT_EQ(first_failure(0).rank, -1);
  EXPECT_EQ(first_failure(2).rank, 0);
  EXPECT_EQ(first_failure(2).code, 2);
}

}  // namespace
}  // namespace strapbench::parallel
