/**
 * @class   vtkISRResidencyPool
 * @brief   Keeps the current time step and its neighbours on the GPU, uploads them a few pieces
 *          per frame, and shows proxies until a step's full meshes are resident.
 *
 * The GPU cache of the original viewer (Molenaar 2016, sections 3.3.4 and 3.4), on VTK: a time
 * step change becomes a switch of which actors are visible, not an upload.
 *
 * - Every piece (a chunk of an element's mesh at one step) has its own actor and
 *   vtkISRResidentMapper in the renderer, hidden unless its step is the one shown. VTK keys a
 *   mapper's buffers to its actor and input, so neither changes after the upload.
 * - Once per frame (the renderer's StartEvent, with the context current) the pool offers the
 *   wanted steps whose CPU data the cache holds to a vtkISRUploadScheduler, builds the buffers of
 *   the pieces it plans for this frame (vtkISRResidentMapper::PrepareBuffers, within the frame's
 *   byte budget), releases cancelled and evicted pieces, and sets visibilities.
 * - Meshes larger than the chunk size are split into chunks of triangles (each with the vertices
 *   it uses, vtkISRZeroCopy::MakePolyDataSubset), so no piece is larger than the frame budget;
 *   smaller meshes are uploaded straight from the cache's memory (zero-copy).
 * - The CPU data of a step is pinned in the cache only while the step is partly uploaded; a
 *   pending step whose data the cache evicted is cancelled (the scheduler hands back its pieces).
 * - When the current step is not resident, its proxies (the scene's low-polygon meshes, with the
 *   same colour mapping) are shown until it is, and never after; a scene without proxies uploads
 *   the current step whole in the frame that shows it (what plain VTK does).
 *
 * The wanted steps are the current one and vtkISRPrefetchPlan's neighbours (the window, in the
 * playing direction), so the GPU holds a subset of what the CPU cache prefetches.
 *
 * Memory: a resident piece keeps its polydata (VTK's mapper draws from its input's structure);
 * whole meshes share the cache's memory, chunks are copies.
 */
#ifndef vtkISRResidencyPool_h
#define vtkISRResidencyPool_h

#include "vtkISRUploadScheduler.h"
#include "vtkISRViewModule.h"
#include "vtkObject.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

class vtkActor;
class vtkISRCache;
class vtkISRScene;
class vtkRenderer;

class VTKISRVIEW_EXPORT vtkISRResidencyPool : public vtkObject
{
public:
  static vtkISRResidencyPool* New();
  vtkTypeMacro(vtkISRResidencyPool, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// What is shown of a step; a change releases everything.
  struct Content
  {
    int Variant = 0;
    std::vector<int> Elements;   ///< shown elements, scene order
    std::vector<int> Attributes; ///< attribute indices to load with the meshes
    int Piece = 0;               ///< of NumberOfPieces: this rank's triangles (vtkISRPiecePartition)
    int NumberOfPieces = 1;
    bool operator==(const Content& other) const
    {
      return this->Variant == other.Variant && this->Elements == other.Elements &&
             this->Attributes == other.Attributes && this->Piece == other.Piece &&
             this->NumberOfPieces == other.NumberOfPieces;
    }
    bool operator!=(const Content& other) const { return !(*this == other); }
  };

  enum class Shown
  {
    Nothing, ///< no step yet, or its data is not in memory
    Proxy,   ///< the current step's proxies
    Full     ///< the current step's full meshes
  };

  /// Configures an actor for an element: material and colour mapping. Called for every new
  /// piece before its upload, and by Restyle(). `proxy`: a proxy piece.
  using Styler = std::function<void(int element, vtkActor* actor)>;

  /// The renderer the pieces are drawn in; the pool observes its StartEvent.
  void SetRenderer(vtkRenderer* renderer);
  /// The scene, the cache its data comes from (the reader's) and the series bounds of the
  /// variant (for the choice of VTK's coordinate shift, see the .cxx); releases everything.
  void SetScene(
    const vtkISRScene* scene, const std::shared_ptr<vtkISRCache>& cache, const double* seriesBounds);
  void SetContent(const Content& content);
  void SetStyler(Styler styler);
  /// Runs the styler on every piece again (colour settings changed).
  void Restyle();
  /// Calls `function` on every piece actor of `element`.
  void ForEachActor(int element, const std::function<void(vtkActor*)>& function) const;

  /// The step shown from the next frame on, and the playing direction (+1, -1, 0).
  void SetCurrent(int timeStep, int direction);
  int GetCurrent() const { return this->Current; }

  ///@{
  /// Neighbours on each side to hold (as vtkISRPrefetchPlan counts them; default 2).
  vtkSetMacro(Window, int);
  vtkGetMacro(Window, int);
  /// Upload bytes per frame at most (default 64 MiB, the `upload-budget` setting).
  void SetFrameBudgetBytes(std::uint64_t bytes);
  std::uint64_t GetFrameBudgetBytes() const;
  /// The share of a frame's rendering time the uploads may add (default 0.3): each frame's budget
  /// is this fraction of the median render time of the last 15 frames, at the build rate the pool
  /// measures, within the cap above. 0: the cap is the budget (tests use a fixed budget).
  vtkSetClampMacro(UploadFraction, double, 0.0, 10.0);
  vtkGetMacro(UploadFraction, double);
  /// The budget the last frame used.
  std::uint64_t GetEffectiveFrameBudgetBytes() const;
  /// GPU bytes the pool may hold (0: 2 * Window + 3 steps' worth, measured on the current step).
  vtkSetMacro(CapacityBytes, std::uint64_t);
  vtkGetMacro(CapacityBytes, std::uint64_t);
  /// Proxies stand in for a step that is not resident (default on when the scene has them).
  vtkSetMacro(UseProxies, bool);
  vtkGetMacro(UseProxies, bool);
  ///@}

  /// Elements whose pieces stay hidden (a block the user hid): uploaded and kept like the others,
  /// so showing them again costs nothing, and without a change of Content.
  void SetHiddenElements(const std::vector<int>& elements);

  /// Buffer builds of the piece mappers so far (vtkISRResidentMapper::GetBuildCount, summed over
  /// every piece ever made): a frame that shows resident steps adds none.
  std::uint64_t GetBufferBuilds() const;

  /// Suspended, the pool draws nothing (every piece hidden, kept resident) and uploads nothing:
  /// for a frame another actor draws instead (ParaView's selection renders).
  void SetSuspended(bool suspended);
  bool GetSuspended() const { return this->Suspended; }

  /// This frame's work; runs by itself in the renderer's StartEvent (public for tests).
  void Frame();

  /// Whether another frame would make progress: the last one uploaded, the current step is not
  /// shown in full, a piece waits for its parked draw, or a wanted step's data has arrived in
  /// the CPU cache since. A front end that renders on demand renders again while this holds.
  bool WantsFrame() const;

  /// What the last frame showed.
  Shown GetShown() const { return this->LastShown; }
  /// Bytes uploaded and pieces built in the last frame (proxies not included).
  std::uint64_t GetLastFrameUploadBytes() const { return this->LastFrameBytes; }
  int GetLastFramePieces() const { return this->LastFramePieces; }
  /// Milliseconds the last frame spent in Frame() (buffer builds, chunking).
  double GetLastFrameMilliseconds() const { return this->LastFrameMilliseconds; }
  const vtkISRUploadScheduler& GetScheduler() const { return this->Scheduler; }
  /// Piece actors in the renderer: of one step, or (-1) of all steps and the proxies.
  int GetNumberOfPieceActors(int timeStep = -1) const;
  /// Piece actors shown now (not counting pieces drawn parked to build their shaders).
  int GetNumberOfVisiblePieceActors() const;
  /// Messages of pieces that could not be built (each names its file), since the last clear.
  const std::vector<std::string>& GetErrors() const { return this->Errors; }
  void ClearErrors() { this->Errors.clear(); }

  /// Releases every piece and proxy.
  void Reset();

  /// The coordinate shift/scale method (vtkOpenGLVertexBufferObject) for data with these bounds:
  /// none, or a translation only when the data is far from the origin for its size.
  static int ChooseShiftScale(const double* bounds);

protected:
  vtkISRResidencyPool();
  ~vtkISRResidencyPool() override;

private:
  vtkISRResidencyPool(const vtkISRResidencyPool&) = delete;
  void operator=(const vtkISRResidencyPool&) = delete;

  ///@{
  /// The phases of Frame(), in order: forget changed, decide, offer, budget, build, release, show.
  /// Frame phase: the current step's files changed since its buffers were built: forget them.
  void ForgetChangedCurrent();
  /// Releases the buffers of the pieces the scheduler handed back (TakeReleases).
  void ReleaseHandedBack();
  std::vector<int> PlanWantedSteps();
  void OfferSteps(const std::vector<int>& wanted);
  void PlanFrameBudget();
  void BuildPiece(const vtkISRUploadScheduler::PieceId& id);
  void ReleaseFinished();
  void ShowCurrent(bool proxies);
  std::uint64_t LargestStepBytes() const;
  ///@}

  struct Internals;
  std::unique_ptr<Internals> Internal;
  vtkISRUploadScheduler Scheduler;
  int Current = -1;
  int Direction = 0;
  int Window = 2;
  std::uint64_t CapacityBytes = 0;
  bool UseProxies = true;
  bool Suspended = false;
  std::vector<int> HiddenElements;
  double UploadFraction = 0.3;
  Shown LastShown = Shown::Nothing;
  std::uint64_t LastFrameBytes = 0;
  int LastFramePieces = 0;
  double LastFrameMilliseconds = 0.0;
  std::vector<std::string> Errors;
};

#endif
