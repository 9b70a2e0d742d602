/**
 * @class   vtkISRZeroCopy
 * @brief   Wraps arrays of a vtkISRBinFile as VTK arrays without copying, and builds polydata.
 *
 * VTK arrays accept foreign memory with a user-defined free function, but that function gets
 * only the data pointer. A process-wide registry maps each lent pointer to the shared mapping it
 * lives in; the free function drops that reference, so a mapping is unmapped exactly when the
 * last VTK array using it is deleted, whoever holds the array (a filter, a cache, ParaView).
 */
#ifndef vtkISRZeroCopy_h
#define vtkISRZeroCopy_h

#include "vtkISRBinFile.h"
#include "vtkISRCoreModule.h"

#include "vtkSmartPointer.h"

#include <cstdint>
#include <memory>
#include <vector>

class vtkFloatArray;
class vtkPolyData;
class vtkTypeInt32Array;

namespace vtkISRZeroCopy
{
/// A float array of `components` per tuple over memory owned by `owner`.
VTKISRCORE_EXPORT vtkSmartPointer<vtkFloatArray> WrapFloats(const std::shared_ptr<const void>& owner,
  const float* data, std::uint64_t tuples, int components, const char* name);

/// An int32 array over memory owned by `owner` (BIN indices are validated below INT32_MAX).
VTKISRCORE_EXPORT vtkSmartPointer<vtkTypeInt32Array> WrapInt32(
  const std::shared_ptr<const void>& owner, const std::int32_t* data, std::uint64_t count);

/**
 * Render-ready polydata of a mesh file: points and `Normals` (active normals) in place,
 * triangles as 32-bit cell array storage over the mapped indices, and one point array per
 * attribute file (each must have the mesh's vertex count; throws naming the file otherwise).
 */
VTKISRCORE_EXPORT vtkSmartPointer<vtkPolyData> MakePolyData(const std::shared_ptr<vtkISRBinFile>& mesh,
  const std::vector<std::shared_ptr<vtkISRBinFile>>& attributes = {});

/**
 * Polydata of an agents file (BIN version 2): the centres as points in place, the radii as the
 * point array `radius` in place, a vertex cell per agent (over a shared counting table, nothing
 * per file), and one point array per attribute file (each of the agents' count; throws naming
 * the file otherwise). "radius" is not an active attribute: colouring is the caller's choice.
 */
VTKISRCORE_EXPORT vtkSmartPointer<vtkPolyData> MakeAgentsPolyData(
  const std::shared_ptr<vtkISRBinFile>& agents,
  const std::vector<std::shared_ptr<vtkISRBinFile>>& attributes = {});

/**
 * Polydata of the triangles [first, first + count) of a mesh, with only the vertices they use
 * (copied, compacted in first-use order) and the attributes' values of those vertices. What a
 * piece of a split element gets; MakePolyData() remains the zero-copy path for whole meshes.
 */
VTKISRCORE_EXPORT vtkSmartPointer<vtkPolyData> MakePolyDataSubset(const std::shared_ptr<vtkISRBinFile>& mesh,
  const std::vector<std::shared_ptr<vtkISRBinFile>>& attributes, std::uint64_t first, std::uint64_t count);

/**
 * Polydata of the triangles [first, first + count) of `whole` (made by MakePolyData from `mesh`)
 * that shares whole's points and point arrays (the same objects: VTK's buffer cache uploads them
 * once for every slice) and wraps that range of the mesh's indices in place. Nothing is copied;
 * the slices of a mesh drawn together draw the mesh.
 */
VTKISRCORE_EXPORT vtkSmartPointer<vtkPolyData> MakePolyDataSlice(
  vtkPolyData* whole, const std::shared_ptr<vtkISRBinFile>& mesh, std::uint64_t first, std::uint64_t count);

/// Wraps one attribute file as a point array named after its attribute.
VTKISRCORE_EXPORT vtkSmartPointer<vtkFloatArray> MakeAttributeArray(
  const std::shared_ptr<vtkISRBinFile>& attribute);

/// Number of pointers currently lent to VTK arrays (tests check that it returns to zero).
VTKISRCORE_EXPORT std::size_t GetLentCount();
}

#endif
