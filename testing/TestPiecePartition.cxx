// vtkISRPiecePartition: the triangles each piece of a parallel run draws.
#include "vtkISRPiecePartition.h"

#include <gtest/gtest.h>

#include <numeric>

using vtkISRPiecePartition::Range;
using vtkISRPiecePartition::Share;

TEST(PiecePartition, OnePieceHasEverythingWhole)
{
  const auto ranges = Share({ 10, 0, 7 }, 0, 1);
  ASSERT_EQ(ranges.size(), 3u);
  EXPECT_TRUE(ranges[0].IsWhole(10));
  EXPECT_EQ(ranges[1].Count, 0u);
  EXPECT_TRUE(ranges[2].IsWhole(7));
}

TEST(PiecePartition, EveryTriangleIsInExactlyOnePieceAndPiecesDifferByOneAtMost)
{
  const std::vector<std::uint64_t> triangles{ 5, 1, 0, 13, 2, 9 };
  const std::uint64_t total = std::accumulate(triangles.begin(), triangles.end(), std::uint64_t{ 0 });
  for (int pieces = 1; pieces <= 40; ++pieces)
  {
    std::vector<std::vector<int>> owner(triangles.size());
    for (std::size_t e = 0; e < triangles.size(); ++e)
      owner[e].assign(triangles[e], -1);
    std::uint64_t smallest = total, largest = 0;
    for (int piece = 0; piece < pieces; ++piece)
    {
      const auto ranges = Share(triangles, piece, pieces);
      std::uint64_t mine = 0;
      for (std::size_t e = 0; e < triangles.size(); ++e)
      {
        ASSERT_LE(ranges[e].First + ranges[e].Count, triangles[e]);
        for (std::uint64_t t = ranges[e].First; t < ranges[e].First + ranges[e].Count; ++t)
        {
          EXPECT_EQ(owner[e][t], -1) << "triangle " << t << " of element " << e << " in two pieces";
          owner[e][t] = piece;
        }
        mine += ranges[e].Count;
      }
      smallest = std::min(smallest, mine);
      largest = std::max(largest, mine);
    }
    for (std::size_t e = 0; e < triangles.size(); ++e)
      for (const int o : owner[e])
        EXPECT_GE(o, 0) << pieces << " pieces leave a triangle of element " << e << " out";
    EXPECT_LE(largest - smallest, 1u) << pieces << " pieces";
  }
}

TEST(PiecePartition, PiecesFollowTheElementOrder)
{
  // Two pieces of 10 + 10: the first has the first element whole, the second the second whole.
  const auto first = Share({ 10, 10 }, 0, 2), second = Share({ 10, 10 }, 1, 2);
  EXPECT_TRUE(first[0].IsWhole(10));
  EXPECT_EQ(first[1].Count, 0u);
  EXPECT_EQ(second[0].Count, 0u);
  EXPECT_TRUE(second[1].IsWhole(10));
}

TEST(PiecePartition, HugeCountsDoNotOverflowAndBadPiecesAreClamped)
{
  const std::uint64_t huge = std::uint64_t{ 1 } << 62;
  const auto last = Share({ huge, huge }, 3, 4);
  EXPECT_EQ(last[0].Count, 0u);
  EXPECT_EQ(last[1].First, huge / 2);
  EXPECT_EQ(last[1].Count, huge / 2);
  EXPECT_TRUE(Share({ 4 }, 7, 0)[0].IsWhole(4));  // 0 pieces: one piece
  EXPECT_EQ(Share({ 4 }, -3, 2)[0].Count, 2u);    // piece < 0: the first
}
