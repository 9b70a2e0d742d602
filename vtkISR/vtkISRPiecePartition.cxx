#include "vtkISRPiecePartition.h"

#include <algorithm>

std::vector<vtkISRPiecePartition::Range> vtkISRPiecePartition::Share(
  const std::vector<std::uint64_t>& triangles, int piece, int pieces)
{
  pieces = std::max(1, pieces);
  piece = std::min(std::max(0, piece), pieces - 1);
  std::uint64_t total = 0;
  for (const auto count : triangles)
    total += count;
  // In 128 bits: total * pieces must not overflow for any count a file can hold.
  const auto bound = [&](int p)
  { return static_cast<std::uint64_t>(static_cast<unsigned __int128>(total) * p / pieces); };
  const std::uint64_t begin = bound(piece), end = bound(piece + 1);
  std::vector<Range> ranges(triangles.size());
  std::uint64_t offset = 0;
  for (std::size_t i = 0; i < triangles.size(); ++i)
  {
    const std::uint64_t first = std::max(begin, offset), last = std::min(end, offset + triangles[i]);
    if (first < last)
      ranges[i] = { first - offset, last - first };
    offset += triangles[i];
  }
  return ranges;
}
