/**
 * @brief   What changed between two runs on one surface: B minus A of an attribute, or the signed
 *          distance of B's surface from A's, at each vertex of A's mesh.
 *
 * The rule:
 * - Same topology (the same vertex count and the same triangles, index for index: a run and its
 *   rerun with another parameter): per vertex, B's value minus A's; the geometry's difference is
 *   the vertex's displacement from A to B along A's unit vertex normal (a vertex sliding along an
 *   unchanged surface does not count).
 * - Different meshes: at each vertex of A, the point of B's surface nearest it (exact, through a
 *   vtkStaticCellLocator over B's triangles); the attribute's difference is B's value there
 *   (interpolated on its triangle, as drawn) minus A's at the vertex; the geometry's difference is
 *   the distance to that point, positive when it lies on the side of A's normal.
 * - The sign follows A's normals as its file has them (the demo's and ISR3D conversions' lumen
 *   normals face the axis: a lumen that narrowed more in B is positive).
 * - Values are NaN where either value is not finite, or where B has no triangles.
 * The meshes are BIN files (vtkISRBinFile) as the cache holds them; nothing is copied (B's is
 * shared with the locator's polydata for the call).
 */
#ifndef vtkISRRunDifference_h
#define vtkISRRunDifference_h

#include "vtkISRAnalysisModule.h"

#include <cstddef>
#include <memory>
#include <vector>

class vtkISRBinFile;

namespace vtkISRRunDifference
{
VTKISRANALYSIS_EXPORT bool SameTopology(const vtkISRBinFile& a, const vtkISRBinFile& b);

/// B - A of a per-vertex attribute (one float a vertex on each mesh), one value a vertex of A.
VTKISRANALYSIS_EXPORT std::vector<float> Attribute(const vtkISRBinFile& a, const float* valuesA,
  const std::shared_ptr<vtkISRBinFile>& b, const float* valuesB);

/// The signed distance of B's surface from each vertex of A (positive along A's normal).
VTKISRANALYSIS_EXPORT std::vector<float> SignedDistance(
  const vtkISRBinFile& a, const std::shared_ptr<vtkISRBinFile>& b);

/// The largest magnitude of the finite values (0 when none): a colour range symmetric about 0.
VTKISRANALYSIS_EXPORT double LargestMagnitude(const std::vector<float>& values);

/// The finite values' mean, extremes and mean magnitude (all NaN when there are none).
struct Summary
{
  std::size_t Count = 0;
  double Mean = 0.0, Minimum = 0.0, Maximum = 0.0, MeanMagnitude = 0.0;
};
VTKISRANALYSIS_EXPORT Summary Summarize(const std::vector<float>& values);
}

#endif
