/**
 * @brief   The point of a triangle mesh nearest a query point, and an attribute's value there as
 *          the renderer draws it.
 *
 * The rule: the nearest point is exact over every triangle of the mesh (ties: the first triangle
 * in index order); an attribute's value there is the barycentric interpolation of its three
 * vertex values, which is what the rasterizer shows between the vertices. So a probe under the
 * cursor reads the value whose colour it points at, and a point's history reads, at every step,
 * the value on the surface nearest that point.
 *
 * Works on a BIN file's arrays in place (positions as 3 floats a vertex, indices as 3 a
 * triangle), so a history over hundreds of steps builds no polydata. Nearest() scans the mesh
 * once: one query a mesh costs less than building a locator (vtkStaticCellLocator, which the
 * tests use as the reference); the scan rejects a triangle by its bounding box before measuring
 * it. Degenerate triangles (their vertices on a line or a point) count as their nearest side.
 */
#ifndef vtkISRSurfaceProbe_h
#define vtkISRSurfaceProbe_h

#include "vtkISRAnalysisModule.h"

#include <array>
#include <cstdint>

namespace vtkISRSurfaceProbe
{
struct Sample
{
  bool Found = false; ///< false: the mesh has no triangles (or the point is not finite)
  std::array<double, 3> Position{ {} };
  double Distance = 0.0;
  std::uint64_t Triangle = 0;
  std::array<std::uint32_t, 3> Vertices{ {} };
  std::array<double, 3> Weights{ {} }; ///< barycentric, >= 0, summing to 1
};

/// The nearest point of the mesh to `point`.
VTKISRANALYSIS_EXPORT Sample Nearest(const float* positions, const std::uint32_t* indices,
  std::uint64_t triangleCount, const std::array<double, 3>& point);

/// The nearest point of one triangle to `point` (a picked triangle: the point on it under the
/// cursor).
VTKISRANALYSIS_EXPORT Sample OnTriangle(const float* positions, const std::uint32_t* indices,
  std::uint64_t triangle, const std::array<double, 3>& point);

/// The value of a per-vertex attribute (one float a vertex) at the sample; NaN when not found.
VTKISRANALYSIS_EXPORT double Interpolate(const float* values, const Sample& sample);
}

#endif
