/**
 * @brief   Cross-sections of a vessel's lumen by planes across its axis, and the axis itself.
 *
 * The rule: `count` planes normal to the axis, at the centres of `count` equal slabs that span
 * the surface's extent along the axis (its points' positions on the axis; each plane 1e-7 of a
 * slab past its centre, so that none runs exactly through a ring of vertices), cut the surface in
 * one pass (vtkCutter with one contour value a plane); the contours are joined into polylines
 * (vtkStripper). A section's area is the sum of its closed loops' areas, each the loop's
 * vector area (Newell) projected on the axis, less the areas of loops inside an odd number of
 * others (holes: an island of tissue, a strut inside the lumen); where any contour of a section is
 * open (the cut of a clipped variant, a hole in the mesh), the section has no area (NaN): an open
 * contour encloses nothing. A surface flat across the axis (no extent along it) has no sections. The midpoint
 * rule over the slabs, sum of area x slab length, is then the volume the surface encloses between its ends,
 * for open tubes as for closed casts.
 *
 * Positions along the axis are the dot product with the unit axis: the same numbers as the
 * coordinate along x for an axis (1, 0, 0).
 */
#ifndef vtkISRVesselSections_h
#define vtkISRVesselSections_h

#include "vtkISRAnalysisModule.h"

#include <array>
#include <vector>

class vtkPolyData;

namespace vtkISRVesselSections
{
struct Section
{
  double Position = 0.0;              ///< along the unit axis
  double Area = 0.0;                  ///< NaN: no closed section here
  std::array<double, 3> Centre{ {} }; ///< the mean of its loops' points, by loop area
  int Loops = 0;
};

struct Sections
{
  std::array<double, 3> Axis{ { 0.0, 0.0, 1.0 } }; ///< unit
  double Start = 0.0, SlabLength = 0.0;            ///< the first slab begins at Start
  std::vector<Section> List;
};

/// `count` (>= 1) sections of `surface` across `axis` (not zero; normalised here).
VTKISRANALYSIS_EXPORT Sections Cut(vtkPolyData* surface, const std::array<double, 3>& axis, int count);

/// The direction of the points' largest spread (the principal axis of their covariance), for a
/// vessel longer than it is wide; its sign makes the largest component positive.
VTKISRANALYSIS_EXPORT std::array<double, 3> PrincipalAxis(vtkPolyData* surface);

/// Unit `axis`; throws std::invalid_argument for a zero or non-finite one.
VTKISRANALYSIS_EXPORT std::array<double, 3> Normalized(const std::array<double, 3>& axis);
}

#endif
