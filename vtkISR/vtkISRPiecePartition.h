/**
 * @class   vtkISRPiecePartition
 * @brief   Which triangles of a time step each piece of a parallel run draws.
 *
 * The rule: the selected elements' triangles are concatenated in element order, and piece p of
 * N takes triangles [p T / N, (p + 1) T / N) of the T in all (integer division), so pieces differ
 * by at most one triangle, every triangle is in exactly one piece, and a small element is not
 * split across ranks unless the boundary falls in it. The reader (vtkISRSceneReader) and the
 * GPU pool (vtkISRResidencyPool) both cut with it, so a rank's pool draws what its reader
 * delivers.
 */
#ifndef vtkISRPiecePartition_h
#define vtkISRPiecePartition_h

#include "vtkISRCoreModule.h"

#include <cstdint>
#include <vector>

namespace vtkISRPiecePartition
{
struct Range
{
  std::uint64_t First = 0; ///< the first triangle of the element in this piece
  std::uint64_t Count = 0; ///< 0: the piece has none of the element
  /// The whole element (0, all of its triangles).
  bool IsWhole(std::uint64_t triangles) const { return this->First == 0 && this->Count == triangles; }
};

/// One range per element, for `triangles` (each element's count, in order); `pieces` >= 1 and
/// 0 <= `piece` < `pieces` (anything else is clamped).
VTKISRCORE_EXPORT std::vector<Range> Share(
  const std::vector<std::uint64_t>& triangles, int piece, int pieces);
}

#endif
