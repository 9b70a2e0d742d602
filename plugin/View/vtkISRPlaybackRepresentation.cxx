#include "vtkISRPlaybackRepresentation.h"

#include "vtkISRHeapPolicy.h"
#include "vtkISRResidencyPool.h"
#include "vtkISRScene.h"
#include "vtkISRSceneReader.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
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
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkScalarsToColors.h"
#include "vtkSmartPointer.h"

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
  return { mapper->GetScalarVisibility(), mapper->GetLookupTable(), array ? array : "", mapper->GetScalarMode(),
    mapper->GetColorMode(), mapper->GetInterpolateScalarsBeforeMapping(), mapper->GetUseLookupTableScalarRange(),
    mapper->GetScalarRange()[0], mapper->GetScalarRange()[1] };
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
  /// Per element: the delivered block (its display attributes), and a copy of the property when
  /// the block has its own colour or opacity.
  std::map<int, vtkDataObject*> Blocks;
  std::map<int, vtkSmartPointer<vtkProperty>> OwnProperties;
  Coloring LastColoring;
  vtkMTimeType StyleTime = 0;
};

vtkISRPlaybackRepresentation::vtkISRPlaybackRepresentation()
  : Internal(new Internals)
{
  Internals& in = *this->Internal;
  // As isr-viewer runs (vtkISRHeapPolicy): without it, frames here ran up to twice as slow.
  vtkISRHeapPolicy::KeepFreedMemory();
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
}

vtkISRResidencyPool* vtkISRPlaybackRepresentation::GetResidencyPool()
{
  return this->Internal->Pool;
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
    this->PrepareFrame();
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

bool vtkISRPlaybackRepresentation::PoolCanDraw(vtkISRSceneReader* reader)
{
  Internals& in = *this->Internal;
  if (!reader || !reader->GetScene() || !in.Renderer || this->Representation != SURFACE)
    return false;
  // A parallel frame composited from every rank's piece (not the geometry collected on one).
  auto* view = vtkPVRenderView::SafeDownCast(this->GetView());
  if (Parallel() && !(view && view->GetUseDistributedRenderingForRender()))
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

void vtkISRPlaybackRepresentation::PrepareFrame()
{
  Internals& in = *this->Internal;
  vtkISRSceneReader* reader = this->FindReader();
  this->PoolDrawing = this->PoolCanDraw(reader);
  in.Pool->SetSuspended(!this->PoolDrawing || !this->Visible);
  this->Actor->SetVisibility(this->Visible && !this->PoolDrawing);
  if (!this->PoolDrawing)
    return;
  const vtkISRScene& scene = *reader->GetScene();
  if (&scene != in.Scene)
  {
    double bounds[6];
    in.Pool->SetScene(&scene, reader->GetCache(), reader->GetSeriesBounds(bounds) ? bounds : nullptr);
    in.Scene = &scene;
    in.LastStep = -1;
  }

  // What is shown: the reader's variant and elements, less the blocks the user hid.
  vtkISRResidencyPool::Content content;
  content.Variant = std::max(0, reader->GetVariant() && *reader->GetVariant() ? scene.FindVariant(reader->GetVariant()) : 0);
  auto* blocks = vtkMultiBlockDataSet::SafeDownCast(this->Mapper->GetInputDataObject(0, 0));
  auto* composite = vtkCompositePolyDataMapper2::SafeDownCast(this->Mapper);
  vtkCompositeDataDisplayAttributes* attributes = composite ? composite->GetCompositeDataDisplayAttributes() : nullptr;
  in.Blocks.clear();
  // A block's visibility is its own, else its parent's (ParaView hides the root and shows the
  // selected blocks).
  const bool rootVisible =
    !(blocks && attributes && attributes->HasBlockVisibility(blocks)) || attributes->GetBlockVisibility(blocks);
  unsigned int block = 0;
  for (int e = 0; e < static_cast<int>(scene.Elements.size()); ++e)
  {
    if (!reader->GetElementSelection()->ArrayIsEnabled(scene.Elements[e].Name.c_str()))
      continue;
    vtkDataObject* data = blocks && block < blocks->GetNumberOfBlocks() ? blocks->GetBlock(block) : nullptr;
    ++block;
    const bool visible = data && attributes && attributes->HasBlockVisibility(data)
      ? attributes->GetBlockVisibility(data)
      : rootVisible;
    if (!visible)
      continue;
    content.Elements.push_back(e);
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
  in.Pool->SetWindow(reader->GetPrefetchWindow());

  const double time = this->GetUpdateTimeValid() ? this->GetUpdateTime()
                                                 : (this->GetView() ? vtkPVView::SafeDownCast(this->GetView())->GetViewTime() : 0.0);
  const int step = reader->GetTimeStepIndex(time);
  in.Pool->SetCurrent(step, in.LastStep < 0 || step == in.LastStep ? 0 : (step > in.LastStep ? 1 : -1));
  in.LastStep = step;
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

  // Restyle when the colouring, the property, a block's colour or the transform changed.
  auto* composite = vtkCompositePolyDataMapper2::SafeDownCast(this->Mapper);
  vtkCompositeDataDisplayAttributes* attributes = composite ? composite->GetCompositeDataDisplayAttributes() : nullptr;
  const vtkMTimeType time = std::max({ this->Property->GetMTime(), attributes ? attributes->GetMTime() : 0,
    this->Actor->GetMTime() });
  const Coloring coloring = ColoringOf(this->Mapper);
  if (time == in.StyleTime && coloring == in.LastColoring)
    return;
  in.StyleTime = time;
  in.LastColoring = coloring;
  in.OwnProperties.clear();
  for (const auto& [element, data] : in.Blocks)
  {
    if (!attributes || !data || !(attributes->HasBlockColor(data) || attributes->HasBlockOpacity(data)))
      continue;
    auto property = vtkSmartPointer<vtkProperty>::New();
    property->DeepCopy(this->Property);
    if (attributes->HasBlockColor(data))
    {
      double color[3];
      attributes->GetBlockColor(data, color);
      // As VTK's composite mapper applies a block colour: the ambient and diffuse colours.
      property->SetAmbientColor(color);
      property->SetDiffuseColor(color);
    }
    if (attributes->HasBlockOpacity(data))
      property->SetOpacity(attributes->GetBlockOpacity(data));
    in.OwnProperties[element] = property;
  }
  in.Pool->Restyle();
}

void vtkISRPlaybackRepresentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PoolDrawing: " << this->PoolDrawing << "\n";
}
