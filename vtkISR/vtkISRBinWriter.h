/**
 * @class   vtkISRBinWriter
 * @brief   Writes ISR BIN mesh, attribute and agents files (docs/bin-format.md).
 *
 * Computes bounds, value ranges and both checksums, pads every array to a 64-byte boundary and
 * writes through a temporary file renamed into place, so a reader never sees half a file.
 * Rejects non-finite positions and values, out-of-range indices and radii not above 0 up front: a
 * file it writes
 * always passes `isr verify`.
 */
#ifndef vtkISRBinWriter_h
#define vtkISRBinWriter_h

#include "vtkISRBinFormat.h"
#include "vtkISRCoreModule.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace vtkISRBinWriter
{
struct MeshView
{
  const float* Positions = nullptr; ///< 3 per vertex
  const float* Normals = nullptr;   ///< 3 per vertex
  std::uint64_t VertexCount = 0;
  const std::uint32_t* Indices = nullptr; ///< 3 per triangle
  std::uint64_t TriangleCount = 0;
};

/// Throws std::runtime_error naming the file on invalid data or an IO failure.
VTKISRCORE_EXPORT void WriteMesh(const std::string& path, const MeshView& mesh);
VTKISRCORE_EXPORT void WriteAttribute(
  const std::string& path, const std::string& name, const float* values, std::uint64_t count);

/// The header WriteMesh would write (also used to compute cached scene limits in memory).
VTKISRCORE_EXPORT vtkISRBinFormat::Header MakeMeshHeader(const MeshView& mesh);

/// Agents (version 2): `count` centres (3 floats each) and radii (finite, above 0).
VTKISRCORE_EXPORT void WriteAgents(
  const std::string& path, const float* centers, const float* radii, std::uint64_t count);
/// The header WriteAgents would write.
VTKISRCORE_EXPORT vtkISRBinFormat::Header MakeAgentsHeader(
  const float* centers, const float* radii, std::uint64_t count);
}

#endif
