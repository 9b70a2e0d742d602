/**
 * @brief   Shared helpers of the C++ tests: scratch folders, crafted bad BIN files, running `isr`.
 */
#ifndef isrTestUtilities_h
#define isrTestUtilities_h

#include "vtkISRBinFormat.h"
#include "vtkISRBinWriter.h"
#include "vtkISRChecksum.h"
#include "vtkISRMeshBuffer.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkNew.h"
#include "vtkObject.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

namespace isrTest
{
/// A fresh folder under the build tree, removed when the object goes away.
class ScratchDirectory
{
public:
  ScratchDirectory()
  {
    const std::filesystem::path base = std::filesystem::path(ISR_BINARY_DIR) / "Testing" / "scratch";
    std::filesystem::create_directories(base);
    std::string pattern = (base / "t-XXXXXX").string();
    if (!::mkdtemp(pattern.data()))
      throw std::runtime_error("cannot create a scratch directory");
    this->Path = pattern;
  }
  ~ScratchDirectory()
  {
    std::error_code ignored;
    std::filesystem::remove_all(this->Path, ignored);
  }
  std::string operator/(const std::string& name) const { return this->Path + "/" + name; }
  std::string Path;
};

/// Copies a scene folder `from` over `to`, the scene file last and by a rename, as a conversion
/// commits a scene (a reader of `to` sees the old scene until the new one is complete).
inline void CopySceneCommittingLast(const std::filesystem::path& from, const std::filesystem::path& to)
{
  namespace fs = std::filesystem;
  for (const auto& entry : fs::recursive_directory_iterator(from))
  {
    const fs::path target = to / fs::relative(entry.path(), from);
    if (entry.is_directory())
      fs::create_directories(target);
    else if (entry.path().filename() != "scene.isr")
      fs::copy_file(entry.path(), target, fs::copy_options::overwrite_existing);
  }
  fs::copy_file(from / "scene.isr", to / "scene.isr.new", fs::copy_options::overwrite_existing);
  fs::rename(to / "scene.isr.new", to / "scene.isr");
}

/// The message of the VTK error `action` raises on `object` ("" when it raises none).
inline std::string VtkError(vtkObject* object, const std::function<void()>& action)
{
  std::string message;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetClientData(&message);
  observer->SetCallback([](vtkObject*, unsigned long, void* client, void* call)
    { *static_cast<std::string*>(client) = call ? static_cast<const char*>(call) : ""; });
  const unsigned long tag = object->AddObserver(vtkCommand::ErrorEvent, observer);
  action();
  object->RemoveObserver(tag);
  return message;
}

inline std::vector<char> ReadBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void WriteBytes(const std::string& path, const std::vector<char>& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// Changes the header of a BIN file; with `rechecksum` the header checksum is made valid again,
/// so the test reaches the field it breaks instead of stopping at the checksum.
inline void PatchHeader(
  const std::string& path, const std::function<void(vtkISRBinFormat::Header&)>& patch, bool rechecksum = true)
{
  std::vector<char> bytes = ReadBytes(path);
  vtkISRBinFormat::Header header;
  std::memcpy(&header, bytes.data(), sizeof(header));
  patch(header);
  if (rechecksum)
    header.HeaderChecksum = vtkISRBinFormat::ComputeHeaderChecksum(header);
  std::memcpy(bytes.data(), &header, sizeof(header));
  WriteBytes(path, bytes);
}

/// A closed tetrahedron-like test mesh: a unit octahedron (6 vertices, 8 triangles).
/// Writes a mesh of `positions` and `normals` (3 floats a vertex) whose triangles are the
/// consecutive vertex triples (0 1 2, 3 4 5, ...): a large mesh without a topology to build.
inline void WriteTriplesMesh(
  const std::string& path, const std::vector<float>& positions, const std::vector<float>& normals)
{
  const std::uint64_t vertices = positions.size() / 3;
  std::vector<std::uint32_t> indices;
  for (std::uint32_t i = 0; i + 2 < vertices; i += 3)
    indices.insert(indices.end(), { i, i + 1, i + 2 });
  vtkISRBinWriter::MeshView view;
  view.Positions = positions.data();
  view.Normals = normals.data();
  view.VertexCount = vertices;
  view.Indices = indices.data();
  view.TriangleCount = indices.size() / 3;
  vtkISRBinWriter::WriteMesh(path, view);
}

inline vtkISRMeshBuffer MakeOctahedron(double scale = 1.0)
{
  vtkISRMeshBuffer mesh;
  const double p[6][3] = { { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 } };
  for (const auto& v : p)
    mesh.AddVertex(scale * v[0], scale * v[1], scale * v[2]);
  const std::uint32_t t[8][3] = { { 0, 2, 4 }, { 2, 1, 4 }, { 1, 3, 4 }, { 3, 0, 4 }, { 2, 0, 5 },
    { 1, 2, 5 }, { 3, 1, 5 }, { 0, 3, 5 } };
  for (const auto& tri : t)
    mesh.AddTriangle(tri[0], tri[1], tri[2]);
  mesh.ComputeNormals();
  return mesh;
}

struct CommandResult
{
  int ExitCode = -1;
  std::string Output; ///< stdout and stderr together
};

/// Runs a program with arguments (quoted for the shell); `environment` is prepended as is
/// ("NAME=value ...").
inline CommandResult RunProgram(const std::string& executable, const std::vector<std::string>& arguments,
  const std::string& environment = "")
{
  std::string command = environment + " '" + executable + "'";
  for (const auto& argument : arguments)
  {
    std::string quoted = "'";
    for (const char c : argument)
      quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    command += " " + quoted + "'";
  }
  command += " 2>&1";
  CommandResult result;
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe)
    return result;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0)
    result.Output.append(buffer, n);
  const int status = ::pclose(pipe);
  result.ExitCode = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  return result;
}

/// Runs the built `isr` tool.
inline CommandResult RunIsr(const std::vector<std::string>& arguments)
{
  return RunProgram(ISR_EXECUTABLE, arguments);
}
}

#endif
