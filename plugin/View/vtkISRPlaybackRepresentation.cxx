#include "vtkISRPlaybackRepresentation.h"

#include "vtkISRCapMask.h"
#include "vtkISRCutoffMapper.h"
#include "vtkISRElementFiles.h"
#include "vtkISRHeapPolicy.h"
#include "vtkISRResidencyPool.h"
#include "vtkISRScene.h"
#include "vtkISRSceneReader.h"
#include "vtkISRSurfaceTopology.h"
#include "vtkISRZeroCopy.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCommunicator.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkDataArraySelection.h"
#include "vtkMatrix4x4.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPVLODActor.h"
#include "vtkPVPostFilter.h"
#include "vtkPVRenderView.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkScalarsToColors.h"
#include "vtkSmartPointer.h"

#include <algorithm>
#include <array>
#include <map>
#include <string>
#include <tuple>
#include <vector>

vtkStandardNewMacro(vtkISRPlaybackRepresentation);

namespace
{
/// What the pieces' colouring copies from the representation's mapper: when it changes, every
/// piece is restyled.
using Coloring = std::tuple<int, vtkScalarsToColors*, std::string, int, int, int, int, double, double>;

Coloring ColoringOf(vtkMapper* mapper)
{
  const char* array = mapper->GetArrayName();
  return { mapper->GetScalarVisibility(), mapper->GetLookupTable(), array ? array : "",
    mapper->GetScalarMode(), mapper->GetColorMode(), mapper->GetInterpolateScalarsBeforeMapping(),
    mapper->GetUseLookupTableScalarRange(), mapper->GetScalarRange()[0], mapper->GetScalarRange()[1] };
}

/// The parallel run's controller, or nullptr in one process.
vtkMultiProcessController* Parallel()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1 ? controller : nullptr;
}
}

struct vtkISRPlaybackRepresentation::Internals
{
  vtkNew<vtkISRResidencyPool> Pool;
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkNew<vtkCallbackCommand> StartObserver;
  unsigned long StartTag = 0;
  const vtkISRScene* Scene = nullptr;
  int LastStep = -1;
  /// Per shown element: the delivered block (its display attributes).
  std::map<int, vtkDataObject*> Blocks;
  /// Per element with its own colour or opacity: a copy of the property, kept (a new property
  /// would make VTK rebuild the piece's buffers) and updated in place.
  std::map<int, vtkSmartPointer<vtkProperty>> OwnProperties;
  /// What the pieces' style was made from: the style is rebuilt only when it changes.
  struct Style
  {
    vtkMTimeType Property = 0;
    Coloring Colors;
    std::map<int, std::array<double, 4>> Blocks; ///< element -> colour (or -1) and opacity (or -1)
    std::array<double, 16> Matrix{};
    bool operator==(const Style& o) const
    {
      return Property == o.Property && Colors == o.Colors && Blocks == o.Blocks && Matrix == o.Matrix;
    }
  } Styled;
  ///@{
  /// The view's clipping (SetClipping) and which elements bound a volume, for what.
  std::vector<vtkISRClipPlane> ClipPlanes;
  std::vector<std::string> Unclipped; ///< element names the planes leave whole
  bool Caps = false;
  vtkSmartPointer<vtkISRCapMask> CapMask;
  std::vector<vtkISRSurfaceTopology::Closure> Closed;
  std::string ClosedFor;              ///< the variant and shown elements Closed was found for
  int Variant = 0;                    ///< the variant of the frame being prepared
  std::vector<int> Hidden;            ///< the shown elements' blocks the user hid, this frame
  std::shared_ptr<vtkISRCache> Cache; ///< the reader's, for the whole meshes
  ///@}
};

vtkISRPlaybackRepresentation::vtkISRPlaybackRepresentation()
  : Internal(new Internals)
{
  Internals& in = *this->Internal;
  // Every frame shows the step ParaView asked for (an animation or a saved movie): no proxies.
  in.Pool->SetUseProxies(false);
  in.Pool->SetStyler(
    [this](int element, vtkActor* actor)
    {
      Internals& internals = *this->Internal;
      const auto own = internals.OwnProperties.find(element);
      actor->SetProperty(own != internals.OwnProperties.end() ? own->second.Get() : this->Property);
      // The colouring only, not the input (vtkPolyDataMapper::ShallowCopy would take that too).
      if (auto* mapper = vtkMapper::SafeDownCast(actor->GetMapper()))
        mapper->vtkMapper::ShallowCopy(this->Mapper);
      vtkNew<vtkMatrix4x4> matrix;
      this->Actor->GetMatrix(matrix);
      actor->SetUserMatrix(matrix->IsIdentity() ? nullptr : matrix.Get());
      actor->SetPickable(false);
      this->ApplyClipping(element, actor);
    });
  in.StartObserver->SetClientData(this);
  in.StartObserver->SetCallback([](vtkObject*, unsigned long, void* self, void*)
    { static_cast<vtkISRPlaybackRepresentation*>(self)->OnRenderStart(); });
}

vtkISRPlaybackRepresentation::~vtkISRPlaybackRepresentation()
{
  if (this->Internal->Renderer)
    this->Internal->Renderer->RemoveObserver(this->Internal->StartTag);
  this->Internal->Pool->SetRenderer(nullptr);
  this->Internal->Pool->SetStyler(nullptr); // it refers to this representation
}

vtkISRResidencyPool* vtkISRPlaybackRepresentation::GetResidencyPool()
{
  return this->Internal->Pool;
}

int vtkISRPlaybackRepresentation::GetPoolBufferBuilds()
{
  return static_cast<int>(this->Internal->Pool->GetBufferBuilds());
}

void vtkISRPlaybackRepresentation::SetUploadBudgetMB(double megabytes)
{
  this->Internal->Pool->SetFrameBudgetBytes(static_cast<std::uint64_t>(std::max(1.0, megabytes) * (1 << 20)));
  this->Modified();
}

void vtkISRPlaybackRepresentation::SetUploadFraction(double fraction)
{
  this->Internal->Pool->SetUploadFraction(fraction);
  this->Modified();
}

bool vtkISRPlaybackRepresentation::AddToView(vtkView* view)
{
  auto* renderView = vtkPVRenderView::SafeDownCast(view);
  if (renderView)
  {
    Internals& in = *this->Internal;
    if (in.Renderer)
      in.Renderer->RemoveObserver(in.StartTag);
    in.Renderer = renderView->GetRenderer();
    in.Pool->SetRenderer(in.Renderer);
    // After the view's own observers of the frame start (the ISR View's element colours), before
    // the pool's (which builds pieces with the style set here).
    in.StartTag = in.Renderer->AddObserver(vtkCommand::StartEvent, in.StartObserver, 1.0f);
  }
  return this->Superclass::AddToView(view);
}

bool vtkISRPlaybackRepresentation::RemoveFromView(vtkView* view)
{
  Internals& in = *this->Internal;
  if (in.Renderer)
    in.Renderer->RemoveObserver(in.StartTag);
  in.Pool->SetRenderer(nullptr);
  in.Renderer = nullptr;
  in.Scene = nullptr;
  in.Cache = nullptr;
  this->PoolDrawing = false;
  return this->Superclass::RemoveFromView(view);
}

void vtkISRPlaybackRepresentation::SetVisibility(bool visible)
{
  this->Visible = visible;
  this->Superclass::SetVisibility(visible);
  this->Internal->Pool->SetSuspended(!visible || !this->PoolDrawing);
  if (this->PoolDrawing)
    this->Actor->SetVisibility(false);
}

int vtkISRPlaybackRepresentation::ProcessViewRequest(
  vtkInformationRequestKey* request, vtkInformation* inInfo, vtkInformation* outInfo)
{
  const int result = this->Superclass::ProcessViewRequest(request, inInfo, outInfo);
  if (result && request == vtkPVView::REQUEST_RENDER())
    this->PrepareFrame(inInfo->Has(vtkPVRenderView::USE_LOD()) == 1);
  return result;
}

vtkISRSceneReader* vtkISRPlaybackRepresentation::FindReader()
{
  // ParaView puts a vtkPVPostFilter after every source's output port (array conversions, which
  // pass the reader's arrays through untouched when none is asked for); anything else in
  // between changes the data, and then ParaView's actor draws.
  vtkAlgorithm* upstream = this->GetNumberOfInputConnections(0) > 0 ? this->GetInputAlgorithm(0, 0) : nullptr;
  while (auto* post = vtkPVPostFilter::SafeDownCast(upstream))
    upstream = post->GetNumberOfInputConnections(0) > 0 ? post->GetInputAlgorithm(0, 0) : nullptr;
  return vtkISRSceneReader::SafeDownCast(upstream);
}

bool vtkISRPlaybackRepresentation::PoolCanDraw(vtkISRSceneReader* reader, bool lod)
{
  Internals& in = *this->Internal;
  // Surfaces of the full meshes, delivered as ParaView's multiblock (the reader's default),
  // whose blocks the pool can match to elements.
  if (!reader || !reader->GetScene() || !in.Renderer || this->Representation != SURFACE ||
      reader->GetUseProxies() || !vtkMultiBlockDataSet::SafeDownCast(this->Mapper->GetInputDataObject(0, 0)))
    return false;
  // A parallel frame composited from every rank's piece (not the geometry collected on one);
  // interactive frames may be rendered otherwise than still ones.
  auto* view = vtkPVRenderView::SafeDownCast(this->GetView());
  if (Parallel() && !(view && (lod ? view->GetUseDistributedRenderingForLODRender()
                                   : view->GetUseDistributedRenderingForRender())))
    return false;
  // Colouring by an array the pool has: a point attribute of the scene that the reader reads.
  if (this->Mapper->GetScalarVisibility())
  {
    const char* array = this->Mapper->GetArrayName();
    const int attribute = array ? reader->GetScene()->FindAttribute(array) : -1;
    if (attribute < 0 || !reader->GetAttributeSelection()->ArrayIsEnabled(array) ||
        this->Mapper->GetScalarMode() != VTK_SCALAR_MODE_USE_POINT_FIELD_DATA)
      return false;
  }
  return true;
}

void vtkISRPlaybackRepresentation::PrepareFrame(bool lod)
{
  Internals& in = *this->Internal;
  vtkISRSceneReader* reader = this->FindReader();
  this->PoolDrawing = this->PoolCanDraw(reader, lod);
  in.Pool->SetSuspended(!this->PoolDrawing || !this->Visible);
  this->Actor->SetVisibility(this->Visible && !this->PoolDrawing);
  if (!this->PoolDrawing)
    return;
  // As isr-viewer runs (vtkISRHeapPolicy), in the processes where the pool draws: without it,
  // frames here ran up to twice as slow.
  vtkISRHeapPolicy::KeepFreedMemory();
  const vtkISRScene& scene = *reader->GetScene();
  if (&scene != in.Scene)
  {
    double bounds[6];
    in.Pool->SetScene(&scene, reader->GetCache(), reader->GetSeriesBounds(bounds) ? bounds : nullptr);
    in.Scene = &scene;
    in.Cache = reader->GetCache();
    in.ClosedFor.clear();
    in.LastStep = -1;
  }

  // What is uploaded: the reader's variant and elements (cut into pieces as the reader cuts
  // them); the blocks the user hid stay resident, hidden.
  vtkISRResidencyPool::Content content;
  content.Variant =
    std::max(0, reader->GetVariant() && *reader->GetVariant() ? scene.FindVariant(reader->GetVariant()) : 0);
  auto* blocks = vtkMultiBlockDataSet::SafeDownCast(this->Mapper->GetInputDataObject(0, 0));
  vtkCompositeDataDisplayAttributes* attributes = this->DisplayAttributes();
  // A block's visibility is its own, else its parent's (ParaView hides the root and shows the
  // selected blocks).
  const bool rootVisible =
    !(attributes && attributes->HasBlockVisibility(blocks)) || attributes->GetBlockVisibility(blocks);
  std::vector<int> hidden;
  in.Blocks.clear();
  unsigned int block = 0;
  for (int e = 0; e < static_cast<int>(scene.Elements.size()); ++e)
  {
    if (!reader->GetElementSelection()->ArrayIsEnabled(scene.Elements[e].Name.c_str()))
      continue;
    vtkDataObject* data = block < blocks->GetNumberOfBlocks() ? blocks->GetBlock(block) : nullptr;
    ++block;
    content.Elements.push_back(e);
    const bool visible = data && attributes && attributes->HasBlockVisibility(data)
                           ? attributes->GetBlockVisibility(data)
                           : rootVisible;
    if (!visible)
      hidden.push_back(e);
    in.Blocks[e] = data;
  }
  if (this->Mapper->GetScalarVisibility())
    content.Attributes.push_back(scene.FindAttribute(this->Mapper->GetArrayName()));
  if (vtkMultiProcessController* controller = Parallel())
  {
    content.Piece = controller->GetLocalProcessId();
    content.NumberOfPieces = controller->GetNumberOfProcesses();
  }
  in.Pool->SetContent(content);
  in.Pool->SetHiddenElements(hidden);
  in.Hidden = hidden;
  in.Variant = content.Variant;
  in.Pool->SetWindow(reader->GetPrefetchWindow());

  const double time = this->GetUpdateTimeValid()
                        ? this->GetUpdateTime()
                        : (this->GetView() ? vtkPVView::SafeDownCast(this->GetView())->GetViewTime() : 0.0);
  const int step = reader->GetTimeStepIndex(time);
  in.Pool->SetCurrent(step, in.LastStep < 0 || step == in.LastStep ? 0 : (step > in.LastStep ? 1 : -1));
  in.LastStep = step;
}

vtkCompositeDataDisplayAttributes* vtkISRPlaybackRepresentation::DisplayAttributes()
{
  auto* composite = vtkCompositePolyDataMapper2::SafeDownCast(this->Mapper);
  return composite ? composite->GetCompositeDataDisplayAttributes() : nullptr;
}

void vtkISRPlaybackRepresentation::OnRenderStart()
{
  Internals& in = *this->Internal;
  if (!this->PoolDrawing)
    return;
  // A selection render (picking, hovering) draws ParaView's own actor with its ids.
  if (in.Renderer && in.Renderer->GetSelector())
  {
    in.Pool->SetSuspended(true);
    this->Actor->SetVisibility(this->Visible);
    return;
  }
  in.Pool->SetSuspended(!this->Visible);
  this->Actor->SetVisibility(false);
  this->Restyle();
  // After the view's SetClipping for this frame (in its AboutToRenderOnLocalProcess).
  this->UpdateClosedElements();
  for (const auto& [element, data] : in.Blocks)
    in.Pool->ForEachActor(element, [&, e = element](vtkActor* piece) { this->ApplyClipping(e, piece); });
}

void vtkISRPlaybackRepresentation::SetClipping(const std::vector<vtkISRClipPlane>& planes, bool caps,
  vtkISRCapMask* mask, const std::vector<std::string>& unclipped)
{
  Internals& in = *this->Internal;
  in.ClipPlanes = planes;
  in.Caps = caps;
  in.CapMask = mask;
  in.Unclipped = unclipped;
}

bool vtkISRPlaybackRepresentation::HasElement(const std::string& name)
{
  // The reader's scene, not the one the pool last drew (it may have been reloaded since).
  vtkISRSceneReader* reader = this->FindReader();
  return reader && reader->GetScene() && reader->GetScene()->FindElement(name) >= 0;
}

std::vector<int> vtkISRPlaybackRepresentation::GetCappedElements() const
{
  const Internals& in = *this->Internal;
  std::vector<int> capped;
  if (in.Caps && !in.ClipPlanes.empty() && in.Scene)
    for (std::size_t e = 0; e < in.Closed.size() && e < in.Scene->Elements.size(); ++e)
    {
      const int element = static_cast<int>(e);
      const bool whole =
        std::find(in.Unclipped.begin(), in.Unclipped.end(), in.Scene->Elements[e].Name) != in.Unclipped.end();
      const bool hidden = std::find(in.Hidden.begin(), in.Hidden.end(), element) != in.Hidden.end();
      if (in.Closed[e].Closed && in.Blocks.count(element) && !whole && !hidden)
        capped.push_back(element);
    }
  return capped;
}

void vtkISRPlaybackRepresentation::UpdateClosedElements()
{
  Internals& in = *this->Internal;
  if (!in.Caps || in.ClipPlanes.empty() || !in.Scene || !in.Cache || in.LastStep < 0)
    return;
  // The meshes of a series change in shape, not in how they close: found once per variant and
  // set of shown elements. On the whole meshes of the step, not the delivered blocks: in a
  // parallel run those are this rank's pieces, and every rank must find the same.
  // Shown: selected in the reader and not hidden (PrepareFrame's rule). In parallel the ranks
  // agree on it (a rank without a block of an element falls back to the root's visibility): an
  // element counts only where every rank shows it.
  std::vector<int> shown(in.Scene->Elements.size(), 0);
  for (const auto& [element, data] : in.Blocks)
    shown[static_cast<std::size_t>(element)] =
      std::find(in.Hidden.begin(), in.Hidden.end(), element) == in.Hidden.end() ? 1 : 0;
  if (vtkMultiProcessController* controller = Parallel())
  {
    std::vector<int> everywhere(shown.size(), 0);
    controller->AllReduce(
      shown.data(), everywhere.data(), static_cast<vtkIdType>(shown.size()), vtkCommunicator::MIN_OP);
    shown.swap(everywhere);
  }
  std::string key = std::to_string(in.Variant) + ':';
  for (std::size_t e = 0; e < shown.size(); ++e)
    if (shown[e])
      key += std::to_string(e) + ',';
  if (key == in.ClosedFor)
    return;
  std::vector<vtkSmartPointer<vtkPolyData>> meshes(in.Scene->Elements.size());
  std::vector<vtkPolyData*> surfaces(meshes.size(), nullptr);
  std::vector<vtkISRElementFiles> pinned; // the meshes' memory stays theirs while in use
  bool complete = true;
  for (int element = 0; element < static_cast<int>(shown.size()); ++element)
  {
    if (!shown[static_cast<std::size_t>(element)])
      continue;
    std::vector<std::string> problems; // a mesh that cannot be read is left open (the pool says why)
    vtkISRElementFiles files = vtkISRElementFiles::Pin(*in.Cache, *in.Scene,
      { in.Variant, element, in.LastStep, false, {} }, vtkISRElementFiles::Mode::Load, problems);
    if (!files)
    {
      complete = false; // tried again at the next frame
      continue;
    }
    meshes[static_cast<std::size_t>(element)] = vtkISRZeroCopy::MakePolyData(files.GetMesh(), {});
    surfaces[static_cast<std::size_t>(element)] = meshes[static_cast<std::size_t>(element)];
    pinned.push_back(std::move(files));
  }
  in.Closed = vtkISRSurfaceTopology::ClosedTogether(surfaces);
  in.ClosedFor = complete ? key : std::string();
}

void vtkISRPlaybackRepresentation::ApplyClipping(int element, vtkActor* piece)
{
  Internals& in = *this->Internal;
  auto* mapper = vtkISRCutoffMapper::SafeDownCast(piece->GetMapper());
  if (!mapper)
    return;
  const bool whole = in.Scene && element >= 0 && element < static_cast<int>(in.Scene->Elements.size()) &&
                     std::find(in.Unclipped.begin(), in.Unclipped.end(), in.Scene->Elements[element].Name) !=
                       in.Unclipped.end();
  mapper->SetClipPlanes(whole ? std::vector<vtkISRClipPlane>() : in.ClipPlanes);
  const bool known = element >= 0 && element < static_cast<int>(in.Closed.size());
  mapper->SetCapClipped(in.Caps && !in.ClipPlanes.empty() && known && in.Closed[element].Closed);
  mapper->SetCapFrontFaces(known && in.Closed[element].Inverted);
  // A cut through surfaces that close one volume together is one material: the colour of the
  // one enclosing the others, which also names the group.
  const int outer = known && in.Closed[element].Outer >= 0 ? in.Closed[element].Outer : element;
  mapper->SetCapMask(in.CapMask, outer);
  const auto own = in.OwnProperties.find(outer);
  std::array<double, 3> color;
  (own != in.OwnProperties.end() ? own->second.Get() : this->Property)->GetDiffuseColor(color.data());
  mapper->SetCapColor(color);
}

void vtkISRPlaybackRepresentation::Restyle()
{
  // What the style depends on, by value: ParaView re-sets its block attributes (and so their
  // modification time) on every time step, and a restyle for nothing would cost buffer builds.
  Internals& in = *this->Internal;
  vtkCompositeDataDisplayAttributes* attributes = this->DisplayAttributes();
  Internals::Style style;
  style.Property = this->Property->GetMTime();
  style.Colors = ColoringOf(this->Mapper);
  vtkNew<vtkMatrix4x4> matrix;
  this->Actor->GetMatrix(matrix);
  std::copy(matrix->GetData(), matrix->GetData() + 16, style.Matrix.begin());
  for (const auto& [element, data] : in.Blocks)
  {
    std::array<double, 4> block{ { -1, -1, -1, -1 } };
    if (attributes && data && attributes->HasBlockColor(data))
      attributes->GetBlockColor(data, block.data());
    if (attributes && data && attributes->HasBlockOpacity(data))
      block[3] = attributes->GetBlockOpacity(data);
    if (block[0] >= 0 || block[3] >= 0)
      style.Blocks[element] = block;
  }
  if (style == in.Styled)
    return;
  for (auto it = in.OwnProperties.begin(); it != in.OwnProperties.end();)
    it = style.Blocks.count(it->first) ? std::next(it) : in.OwnProperties.erase(it);
  for (const auto& [element, block] : style.Blocks)
  {
    auto& property = in.OwnProperties[element];
    if (!property)
      property = vtkSmartPointer<vtkProperty>::New();
    if (style.Property != in.Styled.Property || !in.Styled.Blocks.count(element))
      property->DeepCopy(this->Property);
    // As VTK's composite mapper applies a block colour: the ambient and diffuse colours.
    if (block[0] >= 0)
    {
      property->SetAmbientColor(block.data());
      property->SetDiffuseColor(block.data());
    }
    if (block[3] >= 0)
      property->SetOpacity(block[3]);
  }
  in.Styled = style;
  in.Pool->Restyle();
}

void vtkISRPlaybackRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PoolDrawing: " << this->PoolDrawing << "\n";
}
