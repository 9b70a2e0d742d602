/**
 * @brief   Which surfaces enclose a volume, alone or together: the condition for capping a cut.
 *
 * The rule: points are identified by position (a seam or an end ring with points of its own still
 * joins its neighbours), across all the surfaces given; a surface is closed within the set when
 * every side of its polygons is a side of an even number of polygons of the whole set (two in a
 * manifold). A vessel wall drawn as two elements, its outer surface and the lumen, is closed
 * together although each is open alone; the lumen alone is open. Vertices, lines and strips are not
 * looked at; a surface without polygons is open.
 *
 * Orientation: surfaces that share sides are wound alike when each shared side runs one way in
 * one and the other way in the other. Each group of surfaces joined by shared sides is made
 * consistent from its first surface, then turned as a whole so that its enclosed (signed) volume
 * is positive: Inverted marks a surface whose winding points into the volume (a lumen wound to
 * face the tissue around it, as a lumen drawn alone would be). Linear in the points and polygon
 * sides, plus sorts of the sides.
 */
#ifndef vtkISRSurfaceTopology_h
#define vtkISRSurfaceTopology_h

#include "vtkISRCoreModule.h"

#include <vector>

class vtkPolyData;

namespace vtkISRSurfaceTopology
{
struct Closure
{
  bool Closed = false;   ///< within the set
  bool Inverted = false; ///< its winding points into the volume (meaningful when closed)
  /// The surface of its group that encloses the most volume (its outer boundary: the wall, not
  /// the lumen): a cut through the group is one material, drawn in that surface's colour.
  int Outer = -1;
};

/// One entry per surface (null: open).
VTKISRCORE_EXPORT std::vector<Closure> ClosedTogether(const std::vector<vtkPolyData*>& surfaces);
/// Closed on its own.
VTKISRCORE_EXPORT bool IsClosed(vtkPolyData* surface);
}

#endif
