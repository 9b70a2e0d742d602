/**
 * @class   vtkISRVertexClustering
 * @brief   A reduced copy of a triangle mesh in linear time, for the proxies `isr convert` writes.
 *
 * The rule: space is cut into cubes of side `BinSize` (from the mesh's bounds' minimum); the
 * vertices in one cube become one vertex, the member nearest to their mean, with that member's
 * own position and normal (so a proxy vertex lies on the surface and its attributes are exact
 * values of the input: Sources names it). A triangle whose corners fall in fewer than three
 * cubes vanishes, as does a repeat of a triangle already kept (the same three vertices in any
 * order). The output is deterministic: vertices in the order of their first member, triangles
 * in input order.
 *
 * Reduce() picks the side for a wanted fraction of the triangles: a surface crossing cubes of
 * side h keeps about TrianglesPerBinArea * area / h^2 triangles; the side is corrected once
 * from the count the first grid gave.
 *
 * Why not VTK's decimators: quadric decimation costs many times the conversion itself, and
 * vtkQuadricClustering (the same grid, with a quadric per triangle) still cost more than
 * everything else a conversion does (docs/performance-conversion.md, `convert`).
 */
#ifndef vtkISRVertexClustering_h
#define vtkISRVertexClustering_h

#include "vtkISRCoreModule.h"
#include "vtkISRMeshBuffer.h"

#include <cstdint>
#include <vector>

class VTKISRCORE_EXPORT vtkISRVertexClustering
{
public:
  static constexpr double TrianglesPerBinArea = 3.0;

  struct Result
  {
    vtkISRMeshBuffer Mesh;
    std::vector<std::uint32_t> Sources; ///< per output vertex: the input vertex it is
    double BinSize = 0.0;
  };

  /// About `fraction` (0, 1] of the triangles of `mesh`. Needs Normals of Positions' size.
  static Result Reduce(const vtkISRMeshBuffer& mesh, double fraction);

  /// Cubes of side `binSize` (> 0; raised to the smallest side the bin keys can address).
  static Result ReduceWithBinSize(const vtkISRMeshBuffer& mesh, double binSize);

  /// Sum of the triangle areas.
  static double SurfaceArea(const vtkISRMeshBuffer& mesh);
};

#endif
