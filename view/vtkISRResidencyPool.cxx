#include "vtkISRResidencyPool.h"
#include "vtkISRResidencyPoolInternals.h"

#include "vtkISRCache.h"
#include "vtkISRPiecePartition.h"
#include "vtkISRPrefetchPlan.h"
#include "vtkISRResidentMapper.h"
#include "vtkISRScene.h"
#include "vtkISRSceneRequests.h"
#include "vtkISRShadowCubePass.h"
#include "vtkISRUploadBudget.h"
#include "vtkISRZeroCopy.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

vtkStandardNewMacro(vtkISRResidencyPool);

namespace
{
using namespace vtkISRResidencyPoolParts;

/// The fixed part of a new mapper's cost (VTK generates its shaders on the first draw, whatever
/// the mesh's size: docs/performance.md, `scrub`), as bytes counted against the budget.
constexpr std::uint64_t PieceOverheadBytes = 256 << 10;

/// Indices per chunk of a large mesh. Small enough that a frame's budget holds several, large
/// enough that the per-mapper cost (PieceOverheadBytes) stays small against the chunk's.
constexpr std::uint64_t ChunkIndexBytes = 2 << 20;

/// Puts a piece where it draws no fragment (every vertex on one point) and marks it for the
/// passes, or back. Drawn parked once, a piece has its shaders built before it is shown.
void Park(vtkActor* actor, bool parked)
{
  actor->SetScale(parked ? 1e-30 : 1.0);
  // A parked piece sits at the origin: not part of any bounds (the shadow cube's, SSAO's, a
  // camera reset's), which would otherwise reach out to the origin for data far from it.
  actor->SetUseBounds(!parked);
  vtkInformation* keys = actor->GetPropertyKeys();
  if (parked)
  {
    if (!keys)
    {
      vtkNew<vtkInformation> fresh;
      actor->SetPropertyKeys(fresh);
      keys = fresh;
    }
    keys->Set(vtkISRShadowCubePass::PREPARING(), 1);
  }
  else if (keys && keys->Has(vtkISRShadowCubePass::PREPARING()))
    keys->Remove(vtkISRShadowCubePass::PREPARING());
}

/// Bytes VTK uploads for a mesh: positions and normals, one float per attribute, 32-bit indices.
std::uint64_t UploadBytes(std::uint64_t vertices, std::uint64_t triangles, std::size_t attributes)
{
  return vertices * (24 + 4 * attributes) + triangles * 12;
}
}

vtkISRResidencyPool::vtkISRResidencyPool()
  : Internal(new Internals)
{
  this->Internal->FrameObserver->SetClientData(this);
  this->Internal->FrameObserver->SetCallback(
    [](vtkObject*, unsigned long, void* self, void*) { static_cast<vtkISRResidencyPool*>(self)->Frame(); });
  this->Internal->EndObserver->SetClientData(this);
  this->Internal->EndObserver->SetCallback(
    [](vtkObject*, unsigned long, void* data, void*)
    {
      auto* self = static_cast<vtkISRResidencyPool*>(data);
      Internals& in = *self->Internal;
      if (!in.Timing)
        return;
      in.Timing = false;
      const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - in.WorkDone).count();
      in.Budget.AddFrame(self->LastFrameMilliseconds, ms, self->LastFrameBytes);
    });
  this->Scheduler.SetFrameBudget(this->Internal->FrameBudget);
}

vtkISRResidencyPool::~vtkISRResidencyPool()
{
  this->SetRenderer(nullptr);
}

void vtkISRResidencyPool::SetRenderer(vtkRenderer* renderer)
{
  Internals& in = *this->Internal;
  if (in.Renderer == renderer)
    return;
  this->Reset();
  if (in.Renderer)
  {
    in.Renderer->RemoveObserver(in.FrameTag);
    in.Renderer->RemoveObserver(in.EndTag);
  }
  in.Renderer = renderer;
  if (renderer)
  {
    in.FrameTag = renderer->AddObserver(vtkCommand::StartEvent, in.FrameObserver);
    in.EndTag = renderer->AddObserver(vtkCommand::EndEvent, in.EndObserver);
  }
  this->Modified();
}

void vtkISRResidencyPool::SetScene(
  const vtkISRScene* scene, const std::shared_ptr<vtkISRCache>& cache, const double* seriesBounds)
{
  this->Reset();
  Internals& in = *this->Internal;
  in.Scene = scene;
  in.Cache = cache;
  in.ShiftScale = ChooseShiftScale(scene ? seriesBounds : nullptr);
  this->Current = -1;
  this->Modified();
}

void vtkISRResidencyPool::SetContent(const Content& content)
{
  if (content != this->Internal->What)
  {
    this->Reset();
    this->Internal->What = content;
    this->Modified();
  }
}

void vtkISRResidencyPool::SetStyler(Styler styler)
{
  this->Internal->Style = std::move(styler);
}

void vtkISRResidencyPool::Restyle()
{
  Internals& in = *this->Internal;
  if (!in.Style)
    return;
  for (auto& [key, piece] : in.Pieces)
    in.Style(piece.Element, piece.Actor);
  for (auto& piece : in.Proxies)
    in.Style(piece.Element, piece.Actor);
}

void vtkISRResidencyPool::ForEachActor(int element, const std::function<void(vtkActor*)>& function) const
{
  for (const auto& [key, piece] : this->Internal->Pieces)
    if (piece.Element == element)
      function(piece.Actor);
  for (const auto& piece : this->Internal->Proxies)
    if (piece.Element == element)
      function(piece.Actor);
}

void vtkISRResidencyPool::SetCurrent(int timeStep, int direction)
{
  this->Current = timeStep;
  this->Direction = direction;
}

void vtkISRResidencyPool::SetFrameBudgetBytes(std::uint64_t bytes)
{
  this->Internal->FrameBudget = bytes;
  this->Scheduler.SetFrameBudget(bytes);
}

std::uint64_t vtkISRResidencyPool::GetFrameBudgetBytes() const
{
  return this->Internal->FrameBudget;
}

int vtkISRResidencyPool::ChooseShiftScale(const double* bounds)
{
  // Positions are stored as 32-bit floats, which are as precise at any scale: only data far
  // from the origin relative to its size (VTK's criterion, distance/diagonal > 1000) loses
  // precision in the shader's transform, and a translation alone restores it. VTK's default
  // also shifts and scales for large or small diagonals (stents in metres or micrometres),
  // which repacks every vertex on the CPU and gains nothing for floats.
  double diagonal2 = 0, distance2 = 0;
  for (int i = 0; bounds && i < 3; ++i)
  {
    const double size = bounds[2 * i + 1] - bounds[2 * i];
    const double centre = 0.5 * (bounds[2 * i + 1] + bounds[2 * i]);
    diagonal2 += size * size;
    distance2 += centre * centre;
  }
  return diagonal2 > 0 && distance2 / diagonal2 > 1.0e6 ? vtkOpenGLVertexBufferObject::AUTO_SHIFT
                                                        : vtkOpenGLVertexBufferObject::DISABLE_SHIFT_SCALE;
}

int vtkISRResidencyPool::GetNumberOfPieceActors(int timeStep) const
{
  int count = timeStep < 0 ? static_cast<int>(this->Internal->Proxies.size()) : 0;
  for (const auto& [key, piece] : this->Internal->Pieces)
    count += timeStep < 0 || std::get<0>(key) == timeStep ? 1 : 0;
  return count;
}

int vtkISRResidencyPool::GetNumberOfVisiblePieceActors() const
{
  auto shown = [](const GLPiece& piece)
  {
    vtkInformation* keys = piece.Actor->GetPropertyKeys();
    return piece.Actor->GetVisibility() && !(keys && keys->Has(vtkISRShadowCubePass::PREPARING())) ? 1 : 0;
  };
  int count = 0;
  for (const auto& [key, piece] : this->Internal->Pieces)
    count += shown(piece);
  for (const auto& piece : this->Internal->Proxies)
    count += shown(piece);
  return count;
}

void vtkISRResidencyPool::Reset()
{
  Internals& in = *this->Internal;
  for (auto& [key, piece] : in.Pieces)
    in.ReleasePiece(piece);
  in.Pieces.clear();
  in.Chunks.clear();
  in.Sources.clear();
  in.SourcePins.clear();
  in.Failed.clear();
  in.ProxyFailed.clear();
  in.Stamps.clear();
  in.ReleaseProxies();
  in.Budget.Clear();
  in.Timing = false;
  in.LastCurrent = -1;
  this->Scheduler.Reset();
  this->Scheduler.TakeReleases();
  this->LastShown = Shown::Nothing;
}

void vtkISRResidencyPool::SetSuspended(bool suspended)
{
  if (suspended == this->Suspended)
    return;
  this->Suspended = suspended;
  if (suspended)
  {
    for (auto& [key, piece] : this->Internal->Pieces)
      piece.Actor->SetVisibility(false);
    for (auto& piece : this->Internal->Proxies)
      piece.Actor->SetVisibility(false);
  }
  this->Modified();
}

void vtkISRResidencyPool::SetHiddenElements(const std::vector<int>& elements)
{
  if (elements != this->HiddenElements)
  {
    this->HiddenElements = elements;
    this->Modified();
  }
}

std::uint64_t vtkISRResidencyPool::GetBufferBuilds() const
{
  std::uint64_t builds = this->Internal->ReleasedBuilds;
  for (const auto& [key, piece] : this->Internal->Pieces)
    builds += static_cast<std::uint64_t>(piece.Mapper->GetBuildCount());
  for (const auto& piece : this->Internal->Proxies)
    builds += static_cast<std::uint64_t>(piece.Mapper->GetBuildCount());
  return builds;
}

void vtkISRResidencyPool::Frame()
{
  Internals& in = *this->Internal;
  const auto start = std::chrono::steady_clock::now();
  this->LastFrameBytes = 0;
  this->LastFramePieces = 0;
  if (this->Suspended)
    return;
  if (!in.Renderer || !in.Scene || !in.Cache || this->Current < 0 || in.Renderer->GetSelector())
    return;
  if (this->Current >= static_cast<int>(in.Scene->TimeSteps.size()))
    return;
  if (this->Current != in.LastCurrent && in.LastCurrent >= 0)
    in.Budget.StepChanged();
  in.LastCurrent = this->Current;

  this->ForgetChangedCurrent();
  this->OfferSteps(this->PlanWantedSteps());
  this->PlanFrameBudget();
  // The current step's stand-in while it is not resident: its proxies, else its upload now.
  int urgent = -1;
  bool proxies = false;
  if (!this->Scheduler.IsResident(this->Current))
  {
    proxies = this->UseProxies && in.Scene->HasProxies() && in.ShowProxies(this->Current, this->Errors);
    if (!proxies)
      urgent = this->Current;
  }
  for (const auto& id : this->Scheduler.Plan(urgent))
    this->BuildPiece(id);
  this->ReleaseFinished();
  this->ShowCurrent(proxies);
  in.WorkDone = std::chrono::steady_clock::now();
  in.Timing = true;
  this->LastFrameMilliseconds = std::chrono::duration<double, std::milli>(in.WorkDone - start).count();
}

void vtkISRResidencyPool::ForgetChangedCurrent()
{
  Internals& in = *this->Internal;
  auto recorded = in.Stamps.find(this->Current);
  if (recorded == in.Stamps.end())
    return;
  for (const auto& [key, stamp] : recorded->second)
  {
    // Only the cache's resident entries count: one evicted since says nothing about its file
    // (the reader has just read the current step, so a changed file is in memory again).
    const vtkISRFileStamp loaded = in.Cache->GetLoadedStamp(key);
    if (loaded.Exists && loaded != stamp)
    {
      this->Scheduler.Forget(this->Current);
      // Released now: the pieces built again in this frame have the same keys.
      this->ReleaseHandedBack();
      in.Sources.erase(this->Current);
      in.SourcePins.erase(this->Current);
      in.Chunks.erase(this->Current);
      in.Failed.erase(this->Current);
      in.Stamps.erase(recorded);
      return;
    }
  }
}

std::vector<int> vtkISRResidencyPool::PlanWantedSteps()
{
  Internals& in = *this->Internal;
  // The current step, then the neighbours the CPU cache prefetches; room for 2 x window + 3
  // steps of the largest size offered so far.
  const std::uint64_t stepBytes = this->LargestStepBytes();
  std::vector<int> wanted{ this->Current };
  for (const int t : vtkISRPrefetchPlan::Plan(this->Current, this->Direction,
         static_cast<int>(in.Scene->TimeSteps.size()), this->Window, stepBytes, in.Cache->GetBudgetBytes()))
    wanted.push_back(t);
  this->Scheduler.SetWanted(wanted);
  this->Scheduler.SetCapacity(
    this->CapacityBytes > 0
      ? this->CapacityBytes
      : (stepBytes > 0 ? stepBytes * static_cast<std::uint64_t>(2 * this->Window + 3) : 0));
  return wanted;
}

std::uint64_t vtkISRResidencyPool::LargestStepBytes() const
{
  std::uint64_t bytes = 0;
  for (const int step : this->Scheduler.GetKnownSteps())
    bytes = std::max(bytes, this->Scheduler.GetStepBytes(step));
  return bytes;
}

void vtkISRResidencyPool::OfferSteps(const std::vector<int>& wanted)
{
  Internals& in = *this->Internal;
  for (const int step : wanted)
  {
    if (this->Scheduler.GetState(step) != vtkISRUploadScheduler::State::Unknown || in.Failed.count(step))
      continue;
    std::map<int, ElementFiles> files;
    std::vector<vtkISRCache::Pin> pins;
    if (!in.Pin(step, step == this->Current, files, pins, this->Errors))
      continue;
    // The pinned files' stamps; a file of an element left out (not in memory) has none.
    std::unordered_map<vtkISRCache::Key, vtkISRFileStamp, vtkISRCache::KeyHash> pinned;
    for (const auto& pin : pins)
      pinned[pin.GetKey()] = pin.GetFile()->GetMapping()->GetStamp();
    auto& stamps = in.Stamps[step];
    stamps.clear();
    for (const int e : in.What.Elements)
      for (const auto& request : in.Requests(step, false, e))
        stamps.emplace_back(request.Id, pinned[request.Id]);
    const auto shares = in.Shares(step, files);
    std::vector<vtkISRUploadScheduler::Piece> pieces;
    in.Chunks[step].clear();
    for (std::size_t i = 0; i < in.What.Elements.size(); ++i)
    {
      const int e = in.What.Elements[i];
      const ElementFiles& element = files[e];
      if (!element.Mesh || shares[i].Count == 0)
        continue;
      // Slices of a mesh share its vertex buffers: the first slice uploads them (and its share
      // of the indices), the others only their indices. A mesh whose vertices alone are more
      // than a chunk, or a part of one (a parallel piece), is split into compact chunks instead
      // (each with a copy of the vertices it uses): slices would put its whole vertex buffer
      // into one frame, and the renderer runs the vertex stage over the index range each spans.
      Internals::Split split;
      split.First = shares[i].First;
      split.Count = shares[i].Count;
      const std::uint64_t vertexBytes =
        UploadBytes(element.Mesh->GetVertexCount() * split.Count /
                      std::max<std::uint64_t>(1, element.Mesh->GetTriangleCount()),
          0, element.Attributes.size());
      const std::uint64_t indexBytes = UploadBytes(0, split.Count, 0);
      split.Compact =
        vertexBytes > 2 * ChunkIndexBytes || !shares[i].IsWhole(element.Mesh->GetTriangleCount());
      const std::uint64_t splitBytes = split.Compact ? vertexBytes + indexBytes : indexBytes;
      split.Chunks = static_cast<int>(std::max<std::uint64_t>(
        1, std::min<std::uint64_t>((splitBytes + ChunkIndexBytes - 1) / ChunkIndexBytes, split.Count)));
      in.Chunks[step][e] = split;
      for (int c = 0; c < split.Chunks; ++c)
        pieces.push_back({ e, c,
          (split.Compact ? splitBytes / split.Chunks
                         : (c == 0 ? vertexBytes : 0) + indexBytes / split.Chunks) +
            PieceOverheadBytes });
    }
    this->Scheduler.Offer(step, pieces);
  }
}

void vtkISRResidencyPool::PlanFrameBudget()
{
  Internals& in = *this->Internal;
  // This frame's budget (vtkISRUploadBudget), or the fixed one.
  in.EffectiveBudget = this->UploadFraction > 0
                         ? in.Budget.Budget(this->LargestStepBytes(), 2 * PieceOverheadBytes, in.FrameBudget,
                             this->UploadFraction)
                         : in.FrameBudget;
  this->Scheduler.SetFrameBudget(in.EffectiveBudget);
  // A step not started whose data the cache let go will not be completed.
  for (const int step : this->Scheduler.GetKnownSteps())
    if (this->Scheduler.GetState(step) == vtkISRUploadScheduler::State::Pending && !in.OfferedInMemory(step))
      this->Scheduler.Cancel(step);
}

void vtkISRResidencyPool::BuildPiece(const vtkISRUploadScheduler::PieceId& id)
{
  Internals& in = *this->Internal;
  if (!in.Sources.count(id.TimeStep))
  {
    std::map<int, ElementFiles> files;
    std::vector<vtkISRCache::Pin> pins;
    if (!in.Pin(id.TimeStep, id.TimeStep == this->Current, files, pins, this->Errors))
    {
      this->Scheduler.Cancel(id.TimeStep); // the CPU data went before the upload started
      return;
    }
    in.Sources[id.TimeStep] = std::move(files);
    in.SourcePins[id.TimeStep] = std::move(pins);
  }
  ElementFiles& files = in.Sources[id.TimeStep][id.Element];
  if (!files.Mesh)
  {
    this->Scheduler.Cancel(id.TimeStep);
    return;
  }
  const Internals::Split split = in.Chunks[id.TimeStep][id.Element];
  const std::uint64_t first = split.First + split.Count * id.Chunk / split.Chunks;
  const std::uint64_t count = split.First + split.Count * (id.Chunk + 1) / split.Chunks - first;
  vtkSmartPointer<vtkPolyData> data;
  try
  {
    if (split.Compact)
      data = vtkISRZeroCopy::MakePolyDataSubset(files.Mesh, files.Attributes, first, count);
    else
    {
      if (!files.Whole)
        files.Whole = vtkISRZeroCopy::MakePolyData(files.Mesh, files.Attributes);
      data = split.Chunks > 1 ? vtkISRZeroCopy::MakePolyDataSlice(files.Whole, files.Mesh, first, count)
                              : files.Whole;
    }
  }
  catch (const std::exception& ex)
  {
    // The file could not be turned into VTK data (it names itself): the step is not shown.
    vtkISRResidencyPoolParts::AddOnce(this->Errors, ex.what());
    in.Failed.insert(id.TimeStep);
    this->Scheduler.Cancel(id.TimeStep);
    return;
  }
  in.Pieces[{ id.TimeStep, id.Element, id.Chunk }] = in.MakePiece(id.Element, data);
  this->Scheduler.MarkUploaded(id);
  ++this->LastFramePieces;
  this->LastFrameBytes +=
    UploadBytes(split.Compact || id.Chunk == 0 ? static_cast<std::uint64_t>(data->GetNumberOfPoints()) : 0,
      static_cast<std::uint64_t>(data->GetNumberOfCells()), files.Attributes.size());
}

void vtkISRResidencyPool::ReleaseHandedBack()
{
  Internals& in = *this->Internal;
  for (const auto& id : this->Scheduler.TakeReleases())
  {
    auto found = in.Pieces.find({ id.TimeStep, id.Element, id.Chunk });
    if (found != in.Pieces.end())
    {
      in.ReleasePiece(found->second);
      in.Pieces.erase(found);
    }
  }
}

void vtkISRResidencyPool::ReleaseFinished()
{
  Internals& in = *this->Internal;
  this->ReleaseHandedBack();
  // A step's CPU data stays pinned only while it is partly uploaded.
  for (auto it = in.Sources.begin(); it != in.Sources.end();)
  {
    const auto state = this->Scheduler.GetState(it->first);
    if (state == vtkISRUploadScheduler::State::Resident || state == vtkISRUploadScheduler::State::Unknown)
    {
      in.SourcePins.erase(it->first);
      it = in.Sources.erase(it);
    }
    else
      ++it;
  }
  for (auto it = in.Chunks.begin(); it != in.Chunks.end();)
    it = this->Scheduler.GetState(it->first) == vtkISRUploadScheduler::State::Unknown ? in.Chunks.erase(it)
                                                                                      : std::next(it);
  // A failed step keeps its stamps: a change of its files is what lets it be tried again.
  for (auto it = in.Stamps.begin(); it != in.Stamps.end();)
    it = this->Scheduler.GetState(it->first) == vtkISRUploadScheduler::State::Unknown &&
             !in.Failed.count(it->first)
           ? in.Stamps.erase(it)
           : std::next(it);
}

void vtkISRResidencyPool::ShowCurrent(bool proxies)
{
  Internals& in = *this->Internal;
  const bool full = this->Scheduler.IsResident(this->Current);
  auto hidden = [this](int element)
  {
    return std::find(this->HiddenElements.begin(), this->HiddenElements.end(), element) !=
           this->HiddenElements.end();
  };
  for (auto& [key, piece] : in.Pieces)
  {
    const bool drawable = piece.Mapper->GetInput()->GetNumberOfCells() > 0;
    const bool show = full && std::get<0>(key) == this->Current && drawable && !hidden(piece.Element);
    // A piece built in this frame and not shown draws parked, so the frame that shows it has
    // nothing left to build.
    const bool park = !show && !piece.Warm && drawable;
    Park(piece.Actor, park);
    piece.Actor->SetVisibility(show || park);
    piece.Warm = piece.Warm || show || park;
  }
  if (full)
    in.ReleaseProxies(); // never drawn once the full meshes are there
  for (auto& piece : in.Proxies)
    piece.Actor->SetVisibility(
      !full && piece.Mapper->GetInput()->GetNumberOfCells() > 0 && !hidden(piece.Element));
  this->Scheduler.Touch(this->Current);
  this->LastShown = full ? Shown::Full : (proxies ? Shown::Proxy : Shown::Nothing);
}

bool vtkISRResidencyPool::WantsFrame() const
{
  const Internals& in = *this->Internal;
  if (!in.Renderer || !in.Scene || !in.Cache || this->Current < 0)
    return false;
  if (this->LastFramePieces > 0 || this->LastShown != Shown::Full)
    return true;
  for (const auto& [key, piece] : in.Pieces)
    if (!piece.Warm)
      return true;
  for (const int step : this->Scheduler.GetWanted())
  {
    if (this->Scheduler.GetState(step) != vtkISRUploadScheduler::State::Unknown || in.Failed.count(step))
      continue;
    bool there = true;
    for (const int e : in.What.Elements)
      for (const auto& request : in.Requests(step, false, e))
        there = there && in.Cache->IsResident(request.Id);
    if (there)
      return true;
  }
  return false;
}

std::uint64_t vtkISRResidencyPool::GetEffectiveFrameBudgetBytes() const
{
  return this->Internal->EffectiveBudget;
}

void vtkISRResidencyPool::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Current: " << this->Current << "\n";
  os << indent << "Window: " << this->Window << "\n";
  os << indent << "FrameBudgetBytes: " << this->Internal->FrameBudget << "\n";
  os << indent << "CapacityBytes: " << this->CapacityBytes << "\n";
  os << indent << "UseProxies: " << this->UseProxies << "\n";
  os << indent << "UploadFraction: " << this->UploadFraction << "\n";
  os << indent << "Pieces: " << this->Internal->Pieces.size() << "\n";
}
