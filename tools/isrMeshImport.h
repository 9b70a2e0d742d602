/**
 * @brief   Reading meshes VTK can read into the BIN layout, for `isr convert`.
 *
 * ReadSurface() picks the VTK reader by extension, extracts the surface of non-polygonal data,
 * triangulates, and keeps existing point normals (whatever the array is called, when the data
 * marks it as the active normals) or computes them without splitting, so points stay the
 * reader's points and attributes stay attached to them. Reader errors become exceptions that
 * name the file.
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

struct ImportedMesh
{
  vtkISRMeshBuffer Mesh;
  std::vector<Attribute> Attributes;
};

/// The triangulated surface with normals, as VTK objects (also what tests compare against).
vtkSmartPointer<vtkPolyData> ReadSurface(const std::string& path);

/// Converts a triangulated surface: float positions, normals, indices and one attribute per
/// numeric point array component (plus `_magnitude` for vectors).
ImportedMesh ToBuffers(vtkPolyData* surface, const std::string& source);

/// A decimated copy keeping about `fraction` of the triangles, attributes mapped from the
/// nearest original vertex.
ImportedMesh MakeProxy(
  vtkPolyData* surface, const ImportedMesh& full, double fraction, const std::string& source);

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
