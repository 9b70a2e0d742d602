/**
 * @class   vtkISRElementFiles
 * @brief   The files of one element at one time step, pinned in the cache: what the scene reader
 *          and the GPU residency pool both build an element's polydata from.
 *
 * One definition of what is shown, so that the two data paths of vtkISRSceneView show the same
 * element for the same files:
 * - The mesh (full or proxy) is required: when it cannot be had, the element is absent (empty
 *   result; in Mode::Load with an error naming the file).
 * - Of the wanted attributes, those the scene gives the element are pinned after its mesh. An
 *   attribute file that cannot be read, or whose stored name is not the attribute's, drops that
 *   array, not the element, with an error naming the file and saying that the element "is shown
 *   without" the attribute at this time step.
 * - Mode::Load waits for what is not in memory (vtkISRCache::Get). Mode::Resident never schedules
 *   a load: it pins only when the mesh and every attribute are in memory, else returns nothing
 *   (a step to upload later). Mode::ResidentMesh needs the mesh in memory and drops attributes
 *   that are not (the step the reader has just read, which reported what it could not read).
 */
#ifndef vtkISRElementFiles_h
#define vtkISRElementFiles_h

#include "vtkISRCache.h"
#include "vtkISRCoreModule.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class vtkISRBinFile;
class vtkISRScene;

class VTKISRCORE_EXPORT vtkISRElementFiles
{
public:
  enum class Mode
  {
    Load,
    Resident,
    ResidentMesh
  };

  /// Which files: the scene's variant, element and step, full meshes or proxies, and the
  /// attributes wanted (scene indices; those the element lacks are ignored).
  struct Selection
  {
    int Variant = 0;
    int Element = 0;
    int TimeStep = 0;
    bool Proxy = false;
    std::vector<int> Attributes;
  };

  /// Pins the selection's files by the rules above; problems are appended to `errors`.
  static vtkISRElementFiles Pin(vtkISRCache& cache, const vtkISRScene& scene, const Selection& selection,
    Mode mode, std::vector<std::string>& errors);

  explicit operator bool() const { return static_cast<bool>(this->Mesh); }
  const std::shared_ptr<vtkISRBinFile>& GetMesh() const { return this->Mesh; }
  /// The attributes present, as scene indices, and their files (same order).
  const std::vector<int>& GetAttributeIndices() const { return this->AttributeIndices; }
  const std::vector<std::shared_ptr<vtkISRBinFile>>& GetAttributeFiles() const
  {
    return this->AttributeFiles;
  }
  /// The cache generations of the mesh and then of each attribute: a file that changed and was
  /// loaded again has a new one.
  std::vector<std::uint64_t> GetGenerations() const;
  /// The pins (the mesh first); moving them out keeps the data resident elsewhere.
  std::vector<vtkISRCache::Pin>& GetPins() { return this->Pins; }

private:
  std::shared_ptr<vtkISRBinFile> Mesh;
  std::vector<int> AttributeIndices;
  std::vector<std::shared_ptr<vtkISRBinFile>> AttributeFiles;
  std::vector<vtkISRCache::Pin> Pins;
};

#endif
