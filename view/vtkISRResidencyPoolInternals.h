/**
 * The state of a vtkISRResidencyPool (private: included by its implementation only): the GL
 * pieces of resident steps, the pinned files of steps being uploaded, how each mesh is split,
 * the stamps of the files each step was built from, and the helpers that need all of it.
 */
#ifndef vtkISRResidencyPoolInternals_h
#define vtkISRResidencyPoolInternals_h

#include "vtkISRResidencyPool.h"

#include "vtkISRCache.h"
#include "vtkISRElementFiles.h"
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
/// Errors are reported once, however many frames meet them.
inline void AddOnce(std::vector<std::string>& errors, const std::string& error)
{
  if (std::find(errors.begin(), errors.end(), error) == errors.end())
    errors.push_back(error);
}

using Key = std::tuple<int, int, int>; // step, element, chunk

struct GLPiece
{
  int Element = 0;
  bool Warm = false; ///< drawn once (its shaders are built)
  vtkSmartPointer<vtkActor> Actor;
  vtkSmartPointer<vtkISRResidentMapper> Mapper;
};

/// The files of one element at one step (pinned by vtkISRElementFiles, whose rules the reader
/// shares) and the polydata its slices share.
struct ElementFiles
{
  std::shared_ptr<vtkISRBinFile> Mesh;
  std::vector<std::shared_ptr<vtkISRBinFile>> Attributes;
  vtkSmartPointer<vtkPolyData> Whole; ///< the slices' shared points and point arrays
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

  /// Whether the files a step was offered with (those it pinned then) are still in memory.
  bool OfferedInMemory(int step) const
  {
    const auto recorded = this->Stamps.find(step);
    if (!this->Chunks.count(step) || recorded == this->Stamps.end())
      return false;
    for (const auto& [key, stamp] : recorded->second)
      if (stamp.Exists && !this->Cache->IsResident(key))
        return false;
    return true;
  }

  /// Pins the files of a step's shown elements without scheduling a load (vtkISRElementFiles'
  /// rules). Other steps: only when all of them are in memory. `current`: the step the reader
  /// has just read; an element or attribute that is not in memory could not be read (the reader
  /// said so) and is left out.
  bool Pin(int step, bool current, std::map<int, ElementFiles>& files, std::vector<vtkISRCache::Pin>& pins,
    std::vector<std::string>& errors)
  {
    using Mode = vtkISRElementFiles::Mode;
    for (const int e : this->What.Elements)
    {
      vtkISRElementFiles element = vtkISRElementFiles::Pin(*this->Cache, *this->Scene,
        { this->What.Variant, e, step, false, this->What.Attributes },
        current ? Mode::ResidentMesh : Mode::Resident, errors);
      if (!element && !current)
        return false;
      if (!element)
        continue;
      files[e] = { element.GetMesh(), element.GetAttributeFiles(), nullptr };
      for (auto& pin : element.GetPins())
        pins.push_back(std::move(pin));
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
        std::vector<std::string> problems;
        vtkISRElementFiles files = vtkISRElementFiles::Pin(*this->Cache, *this->Scene,
          { this->What.Variant, e, step, true, this->What.Attributes }, vtkISRElementFiles::Mode::Load,
          problems);
        for (const auto& problem : problems)
          vtkISRResidencyPoolParts::AddOnce(errors, problem);
        if (!files)
          throw std::runtime_error(problems.empty() ? "proxy not readable" : problems.front());
        this->Proxies.push_back(
          this->MakePiece(e, vtkISRZeroCopy::MakePolyData(files.GetMesh(), files.GetAttributeFiles())));
        // A proxy is a simplified mesh that need not close where its element does: cut open.
        this->Proxies.back().Mapper->SetCapAllowed(false);
        for (auto& pin : files.GetPins())
          pins.push_back(std::move(pin));
      }
      this->ProxyPins = std::move(pins);
    }
    catch (const std::exception& ex)
    {
      vtkISRResidencyPoolParts::AddOnce(errors, ex.what());
      this->ProxyFailed.insert(step);
      this->ReleaseProxies();
      return false;
    }
    this->ProxyStep = step;
    return true;
  }
};

#endif
