#include <gtest/gtest.h>

#include "rubdyn/solvers/dof_partition.hpp"

namespace rubdyn {
namespace {

TEST(DofPartition, FindsIndependentBlocks) {
  SparseMatrix a(5, 5), b(5, 5);
  a.insert(0, 3) = 1.0;
  b.insert(4, 1) = 2.0;
  b.insert(2, 2) = 1.0;
  const auto blocks = coupled_blocks(5, {&a, &b});
  ASSERT_EQ(blocks.size(), 3u);
  EXPECT_EQ(blocks[0], (std::vector<Index>{0, 3}));
  EXPECT_EQ(blocks[1], (std::vector<Index>{1, 4}));
  EXPECT_EQ(blocks[2], (std::vector<Index>{2}));
  const SparseMatrix sub = extract_block(b, blocks[1]);
  EXPECT_EQ(sub.coeff(1, 0), 2.0);
  EXPECT_EQ(sub.nonZeros(), 1);
}

}  // namespace
}  // namespace rubdyn
