/**
 * @class   vtkISRMeshBuffer
 * @brief   A triangle mesh in the BIN layout (float positions and normals, uint32 indices), in memory.
 *
 * What generators and converters fill before writing a BIN file. Normals are area-weighted
 * averages of the incident triangles' normals, so the winding decides which way they face;
 * degenerate neighbourhoods get a fallback normal instead of NaN.
 */
#ifndef vtkISRMeshBuffer_h
#define vtkISRMeshBuffer_h

#include "vtkISRBinWriter.h"
#include "vtkISRCoreModule.h"

#include <cstdint>
#include <vector>

class VTKISRCORE_EXPORT vtkISRMeshBuffer
{
public:
  std::vector<float> Positions;
  std::vector<float> Normals;
  std::vector<std::uint32_t> Indices;

  std::uint32_t GetVertexCount() const { return static_cast<std::uint32_t>(this->Positions.size() / 3); }
  std::uint64_t GetTriangleCount() const { return this->Indices.size() / 3; }

  std::uint32_t AddVertex(double x, double y, double z);
  void AddTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
  /// Two triangles a-b-c, a-c-d (counter-clockwise seen from the side the normal faces).
  void AddQuad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d);

  /// Recomputes Normals from the triangles (area-weighted).
  void ComputeNormals();

  /// Appends another mesh, offsetting its indices.
  void Append(const vtkISRMeshBuffer& other);

  vtkISRBinWriter::MeshView View() const;
};

#endif
