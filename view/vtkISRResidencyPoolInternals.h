/**
 * The state of a vtkISRResidencyPool (private: included by its implementation only): the GL
 * pieces of resident steps, the pinned files of steps being uploaded, how each mesh is split,
 * the stamps of the files each step was built from, and the helpers that need all of it.
 */
#ifndef vtkISRResidencyPoolInternals_h
#define vtkISRResidencyPoolInternals_h

#include "vtkISRResidencyPool.h"

#include "vtkISRCache.h"
#include "vtkISRPiecePartition.h"
#include "vtkISRResidentMapper.h"
#include "vtkISRScene.h"
#include "vtkISRSceneRequests.h"
#include "vtkISRUploadBudget.h"
#include "vtkISRZeroCopy.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <set>
#include <tuple>

namespace vtkISRResidencyPoolParts
{
using Key = std::tuple<int, int, int>; // step, element, chunk

struct GLPiece
{
  int Element = 0;
  bool Warm = false; ///< drawn once (its shaders are built)
  vtkSmartPointer<vtkActor> Actor;
  vtkSmartPointer<vtkISRResidentMapper> Mapper;
};

/// The files of one element at one step: the mesh and its attributes, pinned.
struct ElementFiles
{
  std::shared_ptr<vtkISRBinFile> Mesh;
  std::vector<std::shared_ptr<vtkISRBinFile>> Attributes;
  vtkSmartPointer<vtkPolyData> Whole; ///< the slices' shared points and point arrays

  void Add(const vtkISRCache::Request& request, const std::shared_ptr<vtkISRBinFile>& file)
  {
    if (request.Id.Attribute < 0)
      this->Mesh = file;
    else
      this->Attributes.push_back(file);
  }
};
}

struct vtkISRResidencyPool::Internals
{
  using Key = vtkISRResidencyPoolParts::Key;
  using GLPiece = vtkISRResidencyPoolParts::GLPiece;
  using ElementFiles = vtkISRResidencyPoolParts::ElementFiles;

  vtkSmartPointer<vtkRenderer> Renderer;
  vtkNew<vtkCallbackCommand> FrameObserver;
  vtkNew<vtkCallbackCommand> EndObserver;
  unsigned long FrameTag = 0;
  unsigned long EndTag = 0;
  vtkISRUploadBudget Budget;
  std::chrono::steady_clock::time_point WorkDone;
  bool Timing = false;
  int LastCurrent = -1;
  std::uint64_t EffectiveBudget = 0;
  const vtkISRScene* Scene = nullptr;
  std::shared_ptr<vtkISRCache> Cache;
  Content What;
  Styler Style;
  std::uint64_t FrameBudget = 64ull << 20; // the cap (the upload-budget setting)
  int ShiftScale = vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE;

  std::map<Key, GLPiece> Pieces;
  struct Split
  {
    std::uint64_t First = 0, Count = 0; ///< this piece's triangles of the mesh (Content.Piece)
    int Chunks = 1;
    bool Compact = false; ///< chunks with their own vertices (copies), not slices
  };
  std::map<int, std::map<int, Split>> Chunks;         // step -> element -> how its mesh is split
  std::map<int, std::map<int, ElementFiles>> Sources; // pinned files of steps being uploaded
  std::map<int, std::vector<vtkISRCache::Pin>> SourcePins;
  std::set<int> Failed;
  std::set<int> ProxyFailed;
  /// Per offered step, the stamp of every file it was built from (Exists false: that file was
  /// not in memory and its element left out): a file loaded since with another stamp (the file
  /// changed, or was readable again) makes the pool forget the step and build it again.
  std::map<int, std::vector<std::pair<vtkISRCache::Key, vtkISRFileStamp>>> Stamps;
  std::vector<GLPiece> Proxies;
  std::vector<vtkISRCache::Pin> ProxyPins;
  int ProxyStep = -1;

  std::vector<vtkISRCache::Request> Requests(int step, bool proxy, int element) const
  {
    return vtkISRSceneRequests::ForElement(
      *this->Scene, this->What.Variant, element, step, proxy, this->What.Attributes);
  }

  /// Whether the files of the elements a step was offered with are still in memory.
  bool OfferedInMemory(int step) const
  {
    auto offered = this->Chunks.find(step);
    if (offered == this->Chunks.end())
      return false;
    for (const auto& [e, chunks] : offered->second)
      for (const auto& request : this->Requests(step, false, e))
        if (!this->Cache->IsResident(request.Id))
          return false;
    return true;
  }

  /// Pins the files of a step (only when all are in memory: TryGet would schedule loads).
  /// `allowMissing`: an element whose files are not in memory is left empty (the current step,
  /// which the reader has just read: what is missing could not be read, and the reader said so).
  bool Pin(
    int step, bool allowMissing, std::map<int, ElementFiles>& files, std::vector<vtkISRCache::Pin>& pins)
  {
    for (const int e : this->What.Elements)
    {
      const auto requests = this->Requests(step, false, e);
      const bool there = std::all_of(requests.begin(), requests.end(),
        [this](const vtkISRCache::Request& request) { return this->Cache->IsResident(request.Id); });
      if (!there && !allowMissing)
        return false;
      if (!there)
        continue;
      ElementFiles element;
      for (const auto& request : requests)
      {
        vtkISRCache::Pin pin = this->Cache->TryGet(request);
        if (!pin)
          return false; // evicted in between
        element.Add(request, pin.GetFile());
        pins.push_back(std::move(pin));
      }
      files[e] = std::move(element);
    }
    return true;
  }

  /// This piece's share of each shown element at `step` (vtkISRPiecePartition, as the reader
  /// cuts): the triangle counts of the scene's cached limits where it has them, as the reader
  /// uses, else of the files.
  std::vector<vtkISRPiecePartition::Range> Shares(int step, const std::map<int, ElementFiles>& files) const
  {
    std::vector<std::uint64_t> triangles;
    for (const int e : this->What.Elements)
    {
      const auto found = files.find(e);
      std::uint64_t count =
        found != files.end() && found->second.Mesh ? found->second.Mesh->GetTriangleCount() : 0;
      if (this->What.NumberOfPieces > 1 && this->Scene->HasCachedLimits())
        count = this->Scene->GetLimits(this->What.Variant, e, step).Triangles;
      triangles.push_back(count);
    }
    return vtkISRPiecePartition::Share(triangles, this->What.Piece, this->What.NumberOfPieces);
  }

  GLPiece MakePiece(int element, vtkPolyData* data)
  {
    GLPiece piece;
    piece.Element = element;
    piece.Mapper = vtkSmartPointer<vtkISRResidentMapper>::New();
    piece.Mapper->SetInputData(data);
    piece.Mapper->ScalarVisibilityOff();
    piece.Mapper->SetStatic(true);
    piece.Mapper->SetVBOShiftScaleMethod(this->ShiftScale);
    piece.Actor = vtkSmartPointer<vtkActor>::New();
    piece.Actor->SetMapper(piece.Mapper);
    piece.Actor->SetVisibility(false);
    if (this->Style)
      this->Style(element, piece.Actor);
    this->Renderer->AddActor(piece.Actor);
    piece.Mapper->PrepareBuffers(this->Renderer, piece.Actor);
    return piece;
  }

  std::uint64_t ReleasedBuilds = 0; ///< buffer builds of the pieces released so far

  void ReleasePiece(GLPiece& piece)
  {
    this->ReleasedBuilds += static_cast<std::uint64_t>(piece.Mapper->GetBuildCount());
    // Removing the prop releases its buffers (vtkRenderer::RemoveActor).
    if (this->Renderer)
      this->Renderer->RemoveActor(piece.Actor);
  }

  void ReleaseProxies()
  {
    for (auto& piece : this->Proxies)
      this->ReleasePiece(piece);
    this->Proxies.clear();
    this->ProxyPins.clear();
    this->ProxyStep = -1;
  }

  /// The current step's proxies, read if need be and uploaded now: they are a small fraction of
  /// a step (the demo's are 1/64). False (and the error recorded) when they cannot be read.
  bool ShowProxies(int step, std::vector<std::string>& errors)
  {
    if (this->ProxyStep == step)
      return true;
    if (this->ProxyFailed.count(step))
      return false;
    this->ReleaseProxies();
    try
    {
      std::vector<vtkISRCache::Pin> pins;
      for (const int e : this->What.Elements)
      {
        ElementFiles files;
        for (const auto& request : this->Requests(step, true, e))
        {
          pins.push_back(this->Cache->Get(request));
          files.Add(request, pins.back().GetFile());
        }
        this->Proxies.push_back(
          this->MakePiece(e, vtkISRZeroCopy::MakePolyData(files.Mesh, files.Attributes)));
      }
      this->ProxyPins = std::move(pins);
    }
    catch (const std::exception& ex)
    {
      if (std::find(errors.begin(), errors.end(), ex.what()) == errors.end())
        errors.push_back(ex.what());
      this->ProxyFailed.insert(step);
      this->ReleaseProxies();
      return false;
    }
    this->ProxyStep = step;
    return true;
  }
};

#endif
