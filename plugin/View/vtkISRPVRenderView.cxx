#include "vtkISRPVRenderView.h"

#include "vtkISRCapMask.h"
#include "vtkISRCutoffMapper.h"
#include "vtkISRElementMaterials.h"
#include "vtkISRPlaybackRepresentation.h"
#include "vtkISRRenderSteps.h"
#include "vtkISRSSAOPass.h"
#include "vtkISRShadowCubePass.h"

#include "vtkActor.h"
#include "vtkBoundingBox.h"
#include "vtkCallbackCommand.h"
#include "vtkCameraPass.h"
#include "vtkCommunicator.h"
#include "vtkCompositeDataIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMapper.h"
#include "vtkMath.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFXAAPass.h"
#include "vtkPVDefaultPass.h"
#include "vtkPVSynchronizedRenderer.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPropCollection.h"
#include "vtkRenderPass.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkViewport.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <vector>

vtkStandardNewMacro(vtkISRPVRenderView);

namespace
{
/**
 * A prop that draws nothing and has the shadow cube's box as its bounds. The walls are drawn by
 * the pass, not by a prop, so without it IceT (which composites only the screen area of each
 * rank's visible prop bounds) would cut them off, and the clipping range would ignore them.
 */
class BoxBoundsProp : public vtkProp
{
public:
  static BoxBoundsProp* New();
  vtkTypeMacro(BoxBoundsProp, vtkProp);
  double* GetBounds() override { return this->Box; }
  double Box[6] = { -1, 1, -1, 1, -1, 1 };
};
vtkStandardNewMacro(BoxBoundsProp);

/// In a parallel render with caps, makes every rank build the cap mask once per render whether
/// or not it draws a capped piece (a build combines the ranks' masks: a collective). It has no
/// bounds, so VTK never culls it.
class CapMaskTrigger : public vtkProp
{
public:
  static CapMaskTrigger* New();
  vtkTypeMacro(CapMaskTrigger, vtkProp);
  vtkTypeBool HasOpaqueGeometry() override { return 1; }
  int RenderOpaqueGeometry(vtkViewport* viewport) override
  {
    auto* renderer = vtkRenderer::SafeDownCast(viewport);
    if (renderer && !renderer->GetSelector() && this->Mask && this->Active && this->Active())
      this->Mask->Prepare(renderer);
    return 0;
  }
  vtkISRCapMask* Mask = nullptr;
  std::function<bool()> Active;
};
vtkStandardNewMacro(CapMaskTrigger);

/// The controller of a parallel (MPI) run, or nullptr in a single process.
vtkMultiProcessController* Parallel()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1 ? controller : nullptr;
}

/// ISRSeriesBounds (the ISR scene reader's field array) of a data object or its first leaf.
bool SeriesBoundsOf(vtkDataObject* data, double bounds[6])
{
  if (!data)
    return false;
  auto fromFieldData = [&](vtkFieldData* fields)
  {
    vtkDataArray* array = fields ? fields->GetArray("ISRSeriesBounds") : nullptr;
    if (!array || array->GetNumberOfValues() != 6)
      return false;
    for (int i = 0; i < 6; ++i)
      bounds[i] = array->GetComponent(0, i);
    return true;
  };
  if (fromFieldData(data->GetFieldData()))
    return true;
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(data))
  {
    vtkSmartPointer<vtkCompositeDataIterator> it = vtk::TakeSmartPointer(composite->NewIterator());
    for (it->InitTraversal(); !it->IsDoneWithTraversal(); it->GoToNextItem())
      if (fromFieldData(it->GetCurrentDataObject()->GetFieldData()))
        return true;
  }
  return false;
}
}

vtkISRPVRenderView::vtkISRPVRenderView()
{
  this->SSAO->SetNormalsFromDepth(true);
  this->SSAO->SetIntensity(2.0);
  // Every rank bakes when one must (the combination is collective), and the union of the
  // coverage maps is the whole model's shadow.
  this->ShadowCube->SetBakeSynchronizer(
    [this](bool stale)
    {
      vtkMultiProcessController* controller = this->RenderingTogether ? Parallel() : nullptr;
      if (!controller)
        return stale;
      int local = stale ? 1 : 0, any = 0;
      controller->AllReduce(&local, &any, 1, vtkCommunicator::MAX_OP);
      return any != 0;
    });
  this->ShadowCube->SetCoverageCombiner(
    [this](std::vector<unsigned char>& maps)
    {
      vtkMultiProcessController* controller = this->RenderingTogether ? Parallel() : nullptr;
      if (!controller)
        return;
      std::vector<unsigned char> all(maps.size());
      controller->AllReduce(
        maps.data(), all.data(), static_cast<vtkIdType>(maps.size()), vtkCommunicator::MAX_OP);
      maps.swap(all);
    });
  this->CapMask->SetRenderer(this->GetRenderer());
  // Each rank draws its pieces into its mask; the parity is the XOR over the ranks (one process
  // needs no combiner, which would read the mask back at every build).
  if (Parallel())
    this->CapMask->SetCombiner(
      [this](std::vector<std::uint32_t>& texels)
      {
        vtkMultiProcessController* controller = this->RenderingTogether ? Parallel() : nullptr;
        if (!controller)
          return;
        std::vector<std::uint32_t> all(texels.size());
        controller->AllReduce(reinterpret_cast<const unsigned int*>(texels.data()),
          reinterpret_cast<unsigned int*>(all.data()), static_cast<vtkIdType>(texels.size()),
          vtkCommunicator::BITWISE_XOR_OP);
        texels.swap(all);
      });
  auto trigger = vtkSmartPointer<CapMaskTrigger>::New();
  trigger->Mask = this->CapMask;
  trigger->Active = [this] { return this->RenderingTogether && Parallel() && this->CapsShown(); };
  trigger->SetPickable(0);
  this->CapTrigger = trigger;
  this->GetRenderer()->AddViewProp(this->CapTrigger);
  this->BoxProp = vtkSmartPointer<BoxBoundsProp>::New();
  this->BoxProp->SetPickable(0);
  this->BoxProp->SetVisibility(0);
  this->GetRenderer()->AddViewProp(this->BoxProp);
  this->InstallPasses();
  // Before each render (after ParaView has given the mappers the new data and its block colours).
  this->Materials = std::make_unique<vtkISRElementMaterials>();
  vtkNew<vtkCallbackCommand> materials;
  materials->SetClientData(this);
  materials->SetCallback([](vtkObject*, unsigned long, void* self, void*)
    { static_cast<vtkISRPVRenderView*>(self)->Materials->Apply(static_cast<vtkISRPVRenderView*>(self)); });
  // First among the frame's observers: an ISR Surface representation restyles its pieces next.
  this->MaterialsObserver = this->GetRenderer()->AddObserver(vtkCommand::StartEvent, materials, 2.0f);
}

vtkISRPVRenderView::~vtkISRPVRenderView()
{
  this->GetRenderer()->RemoveObserver(this->MaterialsObserver);
  // The mask outlives the view in the mappers that hold it: nothing of it may call back here.
  this->CapMask->SetCombiner(nullptr);
  static_cast<CapMaskTrigger*>(this->CapTrigger.Get())->Active = nullptr;
  this->GetRenderer()->RemoveViewProp(this->CapTrigger);
}

void vtkISRPVRenderView::InstallPasses()
{
  vtkPVSynchronizedRenderer* renderers = this->SynchronizedRenderers;
  if (!renderers)
    return;
  this->RenderWithoutCompositing(false);
  // Before compositing, on every rank.
  this->Steps = this->ISRShadowCube ? vtkISRRenderSteps::MakeWithoutCamera(this->ShadowCube) : nullptr;
  renderers->SetRenderPass(this->Steps);
  // After compositing, with the composited depth.
  renderers->SetImageProcessingPass(this->ISRSSAO ? this->SSAO.GetPointer() : nullptr);
  renderers->SetUseDepthBuffer(this->ISRSSAO);
  // A tiled screenshot's guard band needs a delegate that draws props (a camera pass: one
  // process); IceT's compositing draws the tile's image only.
  this->SSAO->SetTiledGuardBand(Parallel() == nullptr);
}

void vtkISRPVRenderView::RenderWithoutCompositing(bool alone)
{
  // In a parallel run the renderer's chain always contains IceT's compositing pass, even for a
  // frame that ParaView renders on the first rank alone (geometry collected there: the ranks'
  // display probe failed, for example). IceT's first use is collective, so that frame would
  // wait for ranks that never come (ParaView's own RenderView hangs there). Such a frame gets
  // the same passes without the compositor; the next frame rendered together gets IceT's back.
  if (alone == this->RenderingAlone)
    return;
  vtkRenderer* renderer = this->GetRenderer();
  if (alone)
  {
    this->CompositedChain = renderer->GetPass();
    this->CompositedSSAODelegate = this->SSAO->GetDelegatePass();
    if (!this->AloneCamera)
    {
      this->AloneCamera = vtkSmartPointer<vtkCameraPass>::New();
      this->AloneScene = vtkSmartPointer<vtkPVDefaultPass>::New();
    }
    static_cast<vtkCameraPass*>(this->AloneCamera.Get())
      ->SetDelegatePass(this->Steps ? this->Steps.Get() : this->AloneScene.Get());
    vtkRenderPass* chain = this->AloneCamera;
    if (this->ISRSSAO)
    {
      this->SSAO->SetDelegatePass(chain);
      this->SSAO->SetTiledGuardBand(true);
      chain = this->SSAO;
    }
    // As ParaView's own chain without compositing has it (IceT's applies it on the image).
    if (this->UseFXAA && !this->GetMakingSelection())
    {
      this->AloneFXAA->SetFXAAOptions(this->FXAAOptions);
      this->AloneFXAA->SetDelegatePass(chain);
      chain = this->AloneFXAA;
    }
    renderer->SetPass(chain);
  }
  else
  {
    this->SSAO->SetDelegatePass(this->CompositedSSAODelegate);
    this->SSAO->SetTiledGuardBand(Parallel() == nullptr);
    renderer->SetPass(this->CompositedChain);
    this->CompositedChain = nullptr;
    this->CompositedSSAODelegate = nullptr;
  }
  this->RenderingAlone = alone;
}

bool vtkISRPVRenderView::SceneBounds(double bounds[6])
{
  // The visible props' own bounds, not ParaView's GeometryBounds: those include every visible
  // prop's, the cube's box prop among them, so the box would grow by its padding on every
  // update (seen as the walls moving out after the first frame).
  vtkBoundingBox box;
  vtkPropCollection* props = this->GetRenderer()->GetViewProps();
  vtkCollectionSimpleIterator it;
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    if (prop == this->BoxProp || !prop->GetVisibility() || !prop->GetUseBounds())
      continue;
    if (const double* bounds = prop->GetBounds())
      if (vtkMath::AreBoundsInitialized(bounds))
        box.AddBounds(bounds);
    auto* actor = vtkActor::SafeDownCast(prop);
    double series[6];
    if (actor && actor->GetMapper() && SeriesBoundsOf(actor->GetMapper()->GetInputDataObject(0, 0), series))
      box.AddBounds(series);
  }
  // Every rank must draw the same box: the union over the ranks, when they render together.
  double local[6] = { VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX, -VTK_DOUBLE_MAX, VTK_DOUBLE_MAX,
    -VTK_DOUBLE_MAX };
  if (box.IsValid())
    box.GetBounds(local);
  if (vtkMultiProcessController* controller = this->RenderingTogether ? Parallel() : nullptr)
  {
    double minima[3] = { local[0], local[2], local[4] }, maxima[3] = { local[1], local[3], local[5] };
    double globalMinima[3], globalMaxima[3];
    controller->AllReduce(minima, globalMinima, 3, vtkCommunicator::MIN_OP);
    controller->AllReduce(maxima, globalMaxima, 3, vtkCommunicator::MAX_OP);
    for (int i = 0; i < 3; ++i)
    {
      local[2 * i] = globalMinima[i];
      local[2 * i + 1] = globalMaxima[i];
    }
  }
  for (int i = 0; i < 6; ++i)
    bounds[i] = local[i];
  return local[0] <= local[1] && local[2] <= local[3] && local[4] <= local[5];
}

void vtkISRPVRenderView::Update()
{
  this->Superclass::Update();
  // IceT skips the render pass on ranks whose bounds are empty or culled; the shadow cube's
  // combination of coverage maps and the cap mask's are collective, so every rank must take part.
  if (this->ISRShadowCube || (this->ISRClipCaps && !this->ClipPlanes.empty()))
    this->RenderEmptyImages = true;
}

void vtkISRPVRenderView::AddISRClipPlane(double ox, double oy, double oz, double nx, double ny, double nz)
{
  const vtkISRClipPlane plane{ { { ox, oy, oz } }, { { nx, ny, nz } } };
  const std::string problem = plane.Problem();
  if (!problem.empty())
  {
    vtkErrorMacro(<< "ISRClipPlanes: " << plane.Format() << ": " << problem << "; the plane is left out");
    return;
  }
  if (this->ClipPlanes.size() >= static_cast<std::size_t>(vtkISRClipPlane::MaximumCount))
  {
    vtkErrorMacro(<< "ISRClipPlanes: at most " << vtkISRClipPlane::MaximumCount << " planes; "
                  << plane.Format() << " is left out");
    return;
  }
  this->ClipPlanes.push_back(plane);
  this->Modified();
}

bool vtkISRPVRenderView::CapsShown()
{
  if (!this->ISRClipCaps || this->ClipPlanes.empty())
    return false;
  for (int i = 0; i < this->GetNumberOfRepresentations(); ++i)
    if (auto* surface = vtkISRPlaybackRepresentation::SafeDownCast(this->GetRepresentation(i)))
      if (surface->GetPoolDrawing() && !surface->GetCappedElements().empty())
        return true;
  return false;
}

void vtkISRPVRenderView::AddISRUnclippedElement(const char* name)
{
  if (name && *name)
  {
    this->Unclipped.emplace_back(name);
    this->Modified();
  }
}

void vtkISRPVRenderView::RemoveAllISRUnclippedElements()
{
  if (!this->Unclipped.empty())
  {
    this->Unclipped.clear();
    this->Modified();
  }
}

void vtkISRPVRenderView::SetISRClipCaps(bool on)
{
  if (on != this->ISRClipCaps)
  {
    this->ISRClipCaps = on;
    this->Modified();
  }
}

void vtkISRPVRenderView::RemoveAllISRClipPlanes()
{
  if (!this->ClipPlanes.empty())
  {
    this->ClipPlanes.clear();
    this->Modified();
  }
}

void vtkISRPVRenderView::ApplyClipPlanes()
{
  if (this->ClipCollection->GetNumberOfItems() != static_cast<int>(this->ClipPlanes.size()))
  {
    this->ClipCollection->RemoveAllItems();
    for (std::size_t i = 0; i < this->ClipPlanes.size(); ++i)
    {
      vtkNew<vtkPlane> plane;
      this->ClipCollection->AddItem(plane);
    }
  }
  for (std::size_t i = 0; i < this->ClipPlanes.size(); ++i)
  {
    const auto e = this->ClipPlanes[i].Equation();
    vtkPlane* plane = this->ClipCollection->GetItem(static_cast<int>(i));
    plane->SetNormal(e[0], e[1], e[2]);
    plane->SetOrigin(this->ClipPlanes[i].Origin.data());
  }
  vtkPlaneCollection* wanted = this->ClipPlanes.empty() ? nullptr : this->ClipCollection.Get();
  vtkCollectionSimpleIterator it;
  vtkPropCollection* props = this->GetRenderer()->GetViewProps();
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
  {
    auto* actor = vtkActor::SafeDownCast(prop);
    vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
    // The pool's pieces clip in their own shaders (their representation sets them, below).
    vtkPlaneCollection* planes = vtkISRCutoffMapper::SafeDownCast(mapper) ? nullptr : wanted;
    // Only the planes this view set: a mapper with planes of its own keeps them.
    if (mapper && mapper->GetClippingPlanes() != planes &&
        (!mapper->GetClippingPlanes() || mapper->GetClippingPlanes() == this->ClipCollection.Get()))
      mapper->SetClippingPlanes(planes);
  }
  std::vector<std::string> unknown = this->Unclipped;
  for (int i = 0; i < this->GetNumberOfRepresentations(); ++i)
    if (auto* surface = vtkISRPlaybackRepresentation::SafeDownCast(this->GetRepresentation(i)))
    {
      surface->SetClipping(this->ClipPlanes, this->ISRClipCaps, this->CapMask, this->Unclipped);
      unknown.erase(std::remove_if(unknown.begin(), unknown.end(),
                      [surface](const std::string& name) { return surface->HasElement(name); }),
        unknown.end());
    }
  std::string report;
  for (const auto& name : unknown)
    report += (report.empty() ? "" : ", ") + name;
  if (report != this->UnknownReported && !report.empty())
    vtkErrorMacro(<< "ISRUnclippedElements: no element named " << report << " in the scenes shown");
  this->UnknownReported = report;
}

void vtkISRPVRenderView::AboutToRenderOnLocalProcess(bool interactive)
{
  this->Superclass::AboutToRenderOnLocalProcess(interactive);
  this->ApplyClipPlanes();
  // Collective calls only when every rank renders this frame: ParaView also renders on the first
  // rank alone (for example an image capture of geometry delivered to it), and a collective
  // there waits for ranks that never come (seen as a hang of the parallel test).
  this->RenderingTogether = interactive ? this->GetUseDistributedRenderingForLODRender()
                                        : this->GetUseDistributedRenderingForRender();
  this->RenderWithoutCompositing(Parallel() && !this->RenderingTogether);
  if (!this->ISRSSAO && !this->ISRShadowCube)
    return;
  double bounds[6];
  if (!this->SceneBounds(bounds))
  {
    this->ShadowCube->ClearBounds();
    return;
  }
  this->ShadowCube->SetBounds(bounds);
  const double diagonal = vtkBoundingBox(bounds).GetDiagonalLength();
  // Modified only on change: the shadow cube re-bakes when a prop's time changes.
  auto* box = static_cast<BoxBoundsProp*>(this->BoxProp.Get());
  const double padding = this->ShadowCube->GetPadding() * diagonal;
  bool changed = false;
  for (int i = 0; i < 6; ++i)
  {
    const double value = bounds[i] + (i % 2 ? padding : -padding);
    changed = changed || value != box->Box[i];
    box->Box[i] = value;
  }
  if (changed)
    box->Modified();
  box->SetVisibility(this->ISRShadowCube);
  // The same radius on every rank and in serial: from the global bounds, not the local props.
  this->SSAO->SetRadius(
    this->ISRSSAORadius > 0 ? this->ISRSSAORadius : this->ISRSSAORelativeRadius * diagonal);
}

void vtkISRPVRenderView::SetISRSSAO(bool on)
{
  if (on != this->ISRSSAO)
  {
    this->ISRSSAO = on;
    this->InstallPasses();
    this->Modified();
  }
}

void vtkISRPVRenderView::SetISRSSAORadius(double radius)
{
  this->ISRSSAORadius = radius;
  this->Modified();
}

void vtkISRPVRenderView::SetISRSSAORelativeRadius(double fraction)
{
  this->ISRSSAORelativeRadius = fraction;
  this->Modified();
}

void vtkISRPVRenderView::SetISRSSAOKernelSize(int size)
{
  this->SSAO->SetKernelSize(size);
  this->Modified();
}

void vtkISRPVRenderView::SetISRSSAOMode(int mode)
{
  this->SSAO->SetMode(mode);
  this->Modified();
}

void vtkISRPVRenderView::SetISRSSAOResolution(double scale)
{
  this->SSAO->SetResolutionScale(scale);
  this->Modified();
}

void vtkISRPVRenderView::SetISRSSAOBlur(int radius)
{
  this->SSAO->SetBlurRadius(radius);
  this->Modified();
}

void vtkISRPVRenderView::SetISRSSAOIntensity(double intensity)
{
  this->SSAO->SetIntensity(intensity);
  this->Modified();
}

void vtkISRPVRenderView::SetISRShadowCube(bool on)
{
  if (on != this->ISRShadowCube)
  {
    this->ISRShadowCube = on;
    this->InstallPasses();
    this->Modified();
  }
}

void vtkISRPVRenderView::SetISRShadowCubePadding(double padding)
{
  this->ShadowCube->SetPadding(padding);
  this->Modified();
}

void vtkISRPVRenderView::SetISRShadowCubeResolution(int texels)
{
  this->ShadowCube->SetDepthResolution(texels);
  this->Modified();
}

void vtkISRPVRenderView::SetISRShadowCubeStrength(double strength)
{
  this->ShadowCube->SetShadowStrength(strength);
  this->Modified();
}

void vtkISRPVRenderView::SetISRShadowCubeElementColors(bool on)
{
  this->ShadowCube->SetElementColors(on);
  this->Modified();
}

vtkISRSSAOPass* vtkISRPVRenderView::GetSSAOPass()
{
  return this->SSAO;
}

vtkISRShadowCubePass* vtkISRPVRenderView::GetShadowCubePass()
{
  return this->ShadowCube;
}

void vtkISRPVRenderView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ISRSSAO: " << this->ISRSSAO << " (radius " << this->ISRSSAORadius << ")\n";
  os << indent << "ISRShadowCube: " << this->ISRShadowCube << "\n";
}
