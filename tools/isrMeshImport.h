/**
 * @brief   Reading meshes VTK can read into the BIN layout, for `isr convert`.
 *
 * ReadSurface() picks the VTK reader by extension, extracts the surface of non-polygonal data,
 * triangulates, and keeps existing point normals (whatever the array is called, when the data
 * marks it as the active normals) or computes them without splitting, so points stay the
 * reader's points and attributes stay attached to them. Reader errors become exceptions that
 * name the file.
 *
 * What the import changes without being asked is said in a Notice: cell arrays averaged onto
 * the points, a volume mesh reduced to its outer surface, non-finite values replaced. Volumes
 * whose surface says nothing about their content (image data, rectilinear grids: the surface is
 * the bounding box) are refused, with what to do instead.
 */
#ifndef isrMeshImport_h
#define isrMeshImport_h

#include "vtkISRMeshBuffer.h"

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkPolyData;

namespace isrMeshImport
{
struct Attribute
{
  std::string Name;
  std::vector<float> Values;
};

/// Something the import did to the data that its user should know; `Kind` groups the same
/// notice over the files of a series (one line is enough for a hundred time steps).
struct Notice
{
  std::string Kind;
  std::string Text;
};
using Notices = std::vector<Notice>;

struct ImportOptions
{
  /// Cell arrays become point arrays (each point takes the mean of its cells), or are left out.
  bool CellDataToPoints = true;
  /// NaN and infinite values are an error naming the first, unless they are replaced.
  bool ReplaceNonFinite = false;
  float NonFiniteReplacement = 0.0f;
};

struct ImportedMesh
{
  vtkISRMeshBuffer Mesh;
  std::vector<Attribute> Attributes;
};

/// The triangulated surface with normals, as VTK objects (also what tests compare against).
vtkSmartPointer<vtkPolyData> ReadSurface(
  const std::string& path, const ImportOptions& options = {}, Notices* notices = nullptr);

/// Converts a triangulated surface: float positions, normals, indices and one attribute per
/// numeric point array component (plus `_magnitude` for vectors).
ImportedMesh ToBuffers(vtkPolyData* surface, const std::string& source, const ImportOptions& options = {},
  Notices* notices = nullptr);

/// A reduced copy keeping about `fraction` of the triangles (vtkISRVertexClustering): each
/// proxy vertex is an input vertex, with its normal and attribute values.
ImportedMesh MakeProxy(const ImportedMesh& full, double fraction);

/// An attribute name safe in file names and the BIN header (1 to 63 bytes, no . / { }).
std::string SanitizeName(const std::string& name);

/// Entries of a ParaView .pvd collection: (time, part, absolute file path), in file order.
struct CollectionEntry
{
  double Time;
  int Part;
  std::string File;
};
std::vector<CollectionEntry> ReadCollection(const std::string& pvdPath);
}

#endif
