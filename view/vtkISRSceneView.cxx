#include "vtkISRSceneView.h"

#include "vtkCamera.h"
#include "vtkTransform.h"

#include "vtkISRCutoffMapper.h"
#include "vtkISRSceneViewInternals.h"

// The state and the per-frame logic are in vtkISRSceneViewInternals.h.

vtkStandardNewMacro(vtkISRSceneView);

vtkISRSceneView::vtkISRSceneView()
  : Internal(new Internals)
{
  this->Internal->Registry.LoadDirectory(
    vtkISRColorMaps::Registry::UserDirectory(), this->Internal->ColorMapWarnings);
  this->Internal->ClippingObserver->SetCallback(Internals::ResetClipping);
  this->Internal->ClippingObserver->SetClientData(this->Internal.get());
  // Stronger than the pass's defaults: stent struts and neointima folds are small against the
  // scene, and at the defaults their occlusion is within a few grey levels.
  this->Internal->ScalarBar->SetVisibility(0);
  this->Internal->ScalarBar->SetNumberOfLabels(5);
  this->Internal->ScalarBar->SetMaximumWidthInPixels(110);
  this->Internal->ScalarBar->SetPosition(0.85, 0.06);
  this->Internal->ScalarBar->SetPosition2(0.14, 0.78);
  this->Internal->ScalarBar->SetVerticalTitleSeparation(6);
  this->Internal->ScalarBar->SetBarRatio(0.2);
  this->Internal->ScalarBar->SetTextPad(4);
  // Fixed, plain text: VTK's default scales italic, shadowed labels with the viewport.
  this->Internal->ScalarBar->UnconstrainedFontSizeOn();
  this->Internal->BarCutoff->SetScalarBar(this->Internal->ScalarBar);
  for (vtkTextProperty* text :
    { this->Internal->ScalarBar->GetLabelTextProperty(), this->Internal->ScalarBar->GetTitleTextProperty() })
  {
    text->SetFontSize(13);
    text->SetItalic(0);
    text->SetShadow(0);
    text->SetBold(0);
    text->SetColor(0.15, 0.15, 0.15);
  }
}

vtkISRSceneView::~vtkISRSceneView()
{
  this->SetRenderer(nullptr);
}

void vtkISRSceneView::SetRenderer(vtkRenderer* renderer)
{
  Internals& in = *this->Internal;
  if (in.Renderer == renderer)
    return;
  if (in.Renderer)
  {
    in.Detach();
    in.Renderer->RemoveActor2D(in.ScalarBar);
    in.Renderer->RemoveActor2D(in.BarCutoff);
    in.Annotations.RemoveFrom(in.Renderer);
    in.Renderer->RemoveObserver(in.ClippingTag);
    in.Renderer->SetPass(nullptr);
  }
  in.Renderer = renderer;
  in.Pool->SetRenderer(renderer);
  in.CapMask->SetRenderer(renderer);
  in.Pool->SetStyler([&in](int e, vtkActor* actor) { in.StylePiece(e, actor); });
  if (renderer)
  {
    in.AttachActors();
    renderer->AddActor2D(in.ScalarBar);
    renderer->AddActor2D(in.BarCutoff); // after the bar: it shades the bar's last layout
    in.Annotations.AddTo(renderer);
    in.ClippingTag = renderer->AddObserver(vtkCommand::StartEvent, in.ClippingObserver);
    in.PassesDirty = true;
  }
  this->Modified();
}

vtkRenderer* vtkISRSceneView::GetRenderer() const
{
  return this->Internal->Renderer;
}

void vtkISRSceneView::SetReaderSettings(double cacheBudgetMB, int prefetchWindow, int ioThreads)
{
  this->Internal->CacheBudgetMB = cacheBudgetMB;
  this->Internal->PrefetchWindow = prefetchWindow;
  this->Internal->IOThreads = ioThreads;
}

void vtkISRSceneView::Open(const std::string& path)
{
  Internals& in = *this->Internal;
  auto reader = vtkSmartPointer<vtkISRSceneReader>::New();
  vtkISRErrorCollector errors; // after reader: forgets it before it goes
  errors.Observe(reader);
  errors.Observe(reader->GetExecutive());
  reader->SetFileName(path.c_str());
  reader->SetCacheBudgetMB(in.CacheBudgetMB);
  reader->SetPrefetchWindow(in.PrefetchWindow);
  reader->SetIOThreads(in.IOThreads);
  reader->UpdateInformation();
  const vtkISRScene* scene = reader->GetScene();
  if (!errors.Empty() || !scene)
    throw std::runtime_error(errors.Empty() ? path + ": cannot open the scene" : errors.Joined());
  // The first step of every element shows that the meshes are there and readable; a scene whose
  // first picture would be broken is refused while the previous one is still shown.
  reader->GetAttributeSelection()->DisableAllArrays();
  reader->UpdateTimeStep(scene->TimeSteps.front().Time);
  if (!errors.Empty())
    throw std::runtime_error(errors.Joined());

  errors.ForgetAll();
  in.Errors.ForgetAll();
  in.Errors.Clear();
  in.Errors.Observe(reader);
  in.Errors.Observe(reader->GetExecutive());
  in.Detach();
  in.Reader = reader;
  in.FileName = path;
  in.TimeStep = 0;
  const std::size_t count = scene->Elements.size();
  in.Visible.clear();
  for (const auto& element : scene->Elements)
    in.Visible.push_back(element.Visible); // the scene says which elements it opens with
  in.ColorMapped.assign(count, true);
  in.Opacity.assign(count, 1.0);
  in.ClipMask.assign(count, ~0u);
  in.Closed.assign(count, vtkISRSurfaceTopology::Closure());
  in.ClosedFor.clear();
  in.AppliedColoring.assign(count, vtkISRAppliedColoring());
  in.ScalarBarConfigured.reset();
  if (!in.Attribute.empty() && scene->FindAttribute(in.Attribute) < 0)
    in.Attribute.clear();
  for (std::size_t e = 0; e < count; ++e)
  {
    const auto& element = scene->Elements[e];
    // Element actors draw with the pool off (and stand for the element's state with it on).
    vtkNew<vtkISRCutoffMapper> mapper;
    mapper->ScalarVisibilityOff();
    mapper->SetInputData(in.Empty);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(element.Color[0], element.Color[1], element.Color[2]);
    actor->GetProperty()->SetSpecular(element.Specular);
    actor->GetProperty()->SetSpecularPower(element.SpecularPower);
    in.Actors.push_back(actor);
  }
  in.ApplyClippingEverywhere();
  in.AttachActors();
  in.ConnectPool();
  this->Update();
  this->ResetCamera();
  this->Modified();
}

bool vtkISRSceneView::IsOpen() const
{
  return this->Internal->Reader != nullptr;
}

const std::string& vtkISRSceneView::GetFileName() const
{
  return this->Internal->FileName;
}

const vtkISRScene* vtkISRSceneView::GetScene() const
{
  return this->Internal->Scene();
}

vtkISRSceneReader* vtkISRSceneView::GetReader() const
{
  return this->Internal->Reader;
}

int vtkISRSceneView::GetNumberOfTimeSteps() const
{
  const vtkISRScene* scene = this->GetScene();
  return scene ? static_cast<int>(scene->TimeSteps.size()) : 0;
}

double vtkISRSceneView::GetTime(int timeStep) const
{
  const vtkISRScene* scene = this->GetScene();
  if (!scene || timeStep < 0 || timeStep >= static_cast<int>(scene->TimeSteps.size()))
    return 0.0;
  return scene->TimeSteps[timeStep].Time;
}

void vtkISRSceneView::SetTimeStep(int timeStep)
{
  const int count = this->GetNumberOfTimeSteps();
  if (count == 0)
    return;
  if (timeStep < 0)
    timeStep += count;
  timeStep = std::min(std::max(timeStep, 0), count - 1);
  if (timeStep != this->Internal->TimeStep)
  {
    this->Internal->TimeStep = timeStep;
    this->Modified();
  }
}

int vtkISRSceneView::GetTimeStep() const
{
  return this->Internal->TimeStep;
}

std::vector<std::string> vtkISRSceneView::GetVariants() const
{
  const vtkISRScene* scene = this->GetScene();
  return scene ? scene->Variants : std::vector<std::string>();
}

void vtkISRSceneView::SetVariant(const std::string& name)
{
  const vtkISRScene* scene = this->GetScene();
  if (!scene)
    return;
  if (scene->FindVariant(name) < 0)
    throw std::runtime_error("the scene has no variant \"" + name + "\"");
  this->Internal->Reader->SetVariant(name.c_str());
  this->Modified();
}

std::string vtkISRSceneView::GetVariant() const
{
  const vtkISRScene* scene = this->GetScene();
  if (!scene)
    return std::string();
  const char* variant = this->Internal->Reader->GetVariant();
  return variant && *variant ? variant : scene->Variants.front();
}

int vtkISRSceneView::GetNumberOfElements() const
{
  return static_cast<int>(this->Internal->Actors.size());
}

std::string vtkISRSceneView::GetElementName(int element) const
{
  const vtkISRScene* scene = this->GetScene();
  return scene && element >= 0 && element < this->GetNumberOfElements() ? scene->Elements[element].Name
                                                                        : std::string();
}

void vtkISRSceneView::SetElementVisible(int element, bool visible)
{
  if (element >= 0 && element < this->GetNumberOfElements() && this->Internal->Visible[element] != visible)
  {
    this->Internal->Visible[element] = visible;
    this->Modified();
  }
}

bool vtkISRSceneView::GetElementVisible(int element) const
{
  return element >= 0 && element < this->GetNumberOfElements() && this->Internal->Visible[element];
}

void vtkISRSceneView::SetElementColorMapped(int element, bool mapped)
{
  if (element >= 0 && element < this->GetNumberOfElements() && this->Internal->ColorMapped[element] != mapped)
  {
    this->Internal->ColorMapped[element] = mapped;
    this->Modified();
  }
}

void vtkISRSceneView::SetElementOpacity(int element, double opacity)
{
  opacity = std::clamp(opacity, 0.0, 1.0);
  Internals& in = *this->Internal;
  if (element < 0 || element >= this->GetNumberOfElements() || in.Opacity[element] == opacity)
    return;
  in.Opacity[element] = opacity;
  in.Actors[element]->GetProperty()->SetOpacity(opacity);
  in.Pool->ForEachActor(element, [=](vtkActor* actor) { actor->GetProperty()->SetOpacity(opacity); });
  this->Modified();
}

double vtkISRSceneView::GetElementOpacity(int element) const
{
  return element >= 0 && element < this->GetNumberOfElements() ? this->Internal->Opacity[element] : 1.0;
}

bool vtkISRSceneView::GetElementColorMapped(int element) const
{
  return element >= 0 && element < this->GetNumberOfElements() && this->Internal->ColorMapped[element];
}

vtkActor* vtkISRSceneView::GetElementActor(int element) const
{
  return element >= 0 && element < this->GetNumberOfElements() ? this->Internal->Actors[element].Get()
                                                               : nullptr;
}

std::vector<std::string> vtkISRSceneView::GetAttributes() const
{
  std::vector<std::string> names;
  if (const vtkISRScene* scene = this->GetScene())
    for (const auto& attribute : scene->Attributes)
      names.push_back(attribute.Name);
  return names;
}

void vtkISRSceneView::SetAttribute(const std::string& name)
{
  const vtkISRScene* scene = this->GetScene();
  if (!name.empty() && (!scene || scene->FindAttribute(name) < 0))
    throw std::runtime_error("the scene has no attribute \"" + name + "\"");
  if (name != this->Internal->Attribute)
  {
    this->Internal->Attribute = name;
    this->Internal->HasCutoff = false;
    this->Modified();
  }
}

const std::string& vtkISRSceneView::GetAttribute() const
{
  return this->Internal->Attribute;
}

void vtkISRSceneView::SetColorMap(const std::string& name)
{
  if (!this->Internal->Registry.FindColorMap(name))
    throw std::runtime_error("there is no colormap \"" + name + "\" (isr colormaps lists them)");
  this->Internal->ColorMap = name;
  this->Modified();
}

const std::string& vtkISRSceneView::GetColorMap() const
{
  return this->Internal->ColorMap;
}

void vtkISRSceneView::SetScale(const std::string& name)
{
  if (!this->Internal->Registry.FindScale(name))
    throw std::runtime_error("there is no colour scale \"" + name + "\" (isr colormaps lists them)");
  this->Internal->Scale = name;
  this->Modified();
}

const std::string& vtkISRSceneView::GetScale() const
{
  return this->Internal->Scale;
}

void vtkISRSceneView::SetRangeMode(RangeMode mode)
{
  this->Internal->Mode = mode;
  this->Modified();
}

vtkISRSceneView::RangeMode vtkISRSceneView::GetRangeMode() const
{
  return this->Internal->Mode;
}

void vtkISRSceneView::SetManualRange(double low, double high)
{
  if (!(low < high) || !std::isfinite(low) || !std::isfinite(high))
    throw std::runtime_error("a colour range needs finite LO < HI");
  this->Internal->ManualRange = { { low, high } };
  this->Internal->Mode = RangeMode::Manual;
  this->Modified();
}

std::array<double, 2> vtkISRSceneView::GetColorRange() const
{
  return this->Internal->ColorRange();
}

void vtkISRSceneView::SetCutoff(double low, double high)
{
  Internals& in = *this->Internal;
  in.HasCutoff = true;
  in.Cutoff = { { low, high } };
  // The real-time path: uniforms on the mapped actors now, no pipeline work.
  for (std::size_t e = 0; e < in.Actors.size(); ++e)
    if (in.AppliedColoring[e].Mapped)
    {
      vtkISRColorMapping::SetCutoff(in.Actors[e], low, high);
      in.Pool->ForEachActor(
        static_cast<int>(e), [=](vtkActor* actor) { vtkISRColorMapping::SetCutoff(actor, low, high); });
    }
}

void vtkISRSceneView::ClearCutoff()
{
  this->SetCutoff(-1e300, 1e300);
  this->Internal->HasCutoff = false;
}

std::array<double, 2> vtkISRSceneView::GetCutoff() const
{
  return this->Internal->HasCutoff ? this->Internal->Cutoff : this->GetColorRange();
}

bool vtkISRSceneView::HasCutoff() const
{
  return this->Internal->HasCutoff;
}

const vtkISRColorMaps::Registry& vtkISRSceneView::GetRegistry() const
{
  return this->Internal->Registry;
}

void vtkISRSceneView::LoadColorMapFile(const std::string& path)
{
  this->Internal->Registry.LoadFile(path);
}

const std::vector<std::string>& vtkISRSceneView::GetColorMapWarnings() const
{
  return this->Internal->ColorMapWarnings;
}

const std::string& vtkISRSceneView::GetColorRangeNote() const
{
  return this->Internal->RangeNote;
}

void vtkISRSceneView::SetScalarBarVisible(bool visible)
{
  this->Internal->ScalarBarWanted = visible;
  this->Modified();
}

void vtkISRSceneView::SetSSAO(bool on)
{
  if (on != this->Internal->UseSSAO)
  {
    this->Internal->UseSSAO = on;
    this->Internal->PassesDirty = true;
    this->Modified();
  }
}

bool vtkISRSceneView::GetSSAO() const
{
  return this->Internal->UseSSAO;
}

void vtkISRSceneView::SetShadowCube(bool on)
{
  if (on != this->Internal->UseShadowCube)
  {
    this->Internal->UseShadowCube = on;
    this->Internal->PassesDirty = true;
    this->Modified();
  }
}

bool vtkISRSceneView::GetShadowCube() const
{
  return this->Internal->UseShadowCube;
}

void vtkISRSceneView::SetCutoffLayers(bool on)
{
  if (on != this->Internal->UseCutoffLayers)
  {
    this->Internal->UseCutoffLayers = on;
    this->Internal->PassesDirty = true;
    this->Modified();
  }
}

bool vtkISRSceneView::GetCutoffLayers() const
{
  return this->Internal->UseCutoffLayers;
}

vtkISRCutoffLayersPass* vtkISRSceneView::GetCutoffLayersPass() const
{
  return this->Internal->CutoffLayers;
}

vtkISRSSAOPass* vtkISRSceneView::GetSSAOPass() const
{
  return this->Internal->SSAO;
}

vtkISRShadowCubePass* vtkISRSceneView::GetShadowCubePass() const
{
  return this->Internal->ShadowCube;
}

void vtkISRSceneView::ResetCamera()
{
  this->SetCameraView(0.0, 0.0, 1.0);
}

void vtkISRSceneView::SetCameraView(double azimuth, double elevation, double zoom)
{
  Internals& in = *this->Internal;
  if (!in.Renderer)
    return;
  // With the shadow cube the walls are part of the picture: the fit includes them. The legend and
  // the annotations get their parts of the viewport to themselves.
  vtkISRCameraViews::Default(
    in.Renderer, in.SeriesBounds(), in.GrownBounds(0.0), azimuth, elevation, zoom, in.FreeArea());
  in.Renderer->ResetCameraClippingRange(in.ClippingBounds().data());
}

void vtkISRSceneView::OrbitCamera(double azimuth)
{
  Internals& in = *this->Internal;
  if (!in.Renderer)
    return;
  // About the axis through the model's centre along the view up, camera and focal point alike:
  // where the fit moved the model aside for the legend, it stays aside on every turn.
  vtkCamera* camera = in.Renderer->GetActiveCamera();
  const auto bounds = in.SeriesBounds();
  const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
    0.5 * (bounds[4] + bounds[5]) };
  vtkNew<vtkTransform> turn;
  turn->Translate(centre);
  turn->RotateWXYZ(azimuth, camera->GetViewUp());
  turn->Translate(-centre[0], -centre[1], -centre[2]);
  double position[3], focal[3];
  turn->TransformPoint(camera->GetPosition(), position);
  turn->TransformPoint(camera->GetFocalPoint(), focal);
  camera->SetPosition(position);
  camera->SetFocalPoint(focal);
  camera->OrthogonalizeViewUp();
  in.Renderer->ResetCameraClippingRange(in.ClippingBounds().data());
}

void vtkISRSceneView::ViewAlongAxis(int axis, bool positive)
{
  Internals& in = *this->Internal;
  if (!in.Renderer)
    return;
  vtkISRCameraViews::AlongAxis(in.Renderer, in.SeriesBounds(), axis, positive);
  in.Renderer->ResetCameraClippingRange(in.ClippingBounds().data());
}

namespace
{
/// The element an option names; throws std::runtime_error listing the scene's elements.
int ElementForOption(const vtkISRSceneView* view, const char* option, const std::string& name)
{
  std::string names;
  for (int e = 0; e < view->GetNumberOfElements(); ++e)
  {
    if (view->GetElementName(e) == name)
      return e;
    names += (names.empty() ? "" : ", ") + view->GetElementName(e);
  }
  throw std::runtime_error(
    std::string(option) + ": the scene has no element \"" + name + "\" (its elements: " + names + ")");
}
}

void vtkISRSceneView::Apply(const vtkISRViewOptions& options)
{
  if (!options.Variant.empty())
    this->SetVariant(options.Variant);
  if (const vtkISRScene* scene = this->GetScene())
    this->SetTimeStep(options.ResolveTimeStep(*scene));
  this->SetColorMap(options.ColorMap);
  this->SetScale(options.Scale);
  this->SetAttribute(options.Attribute);
  if (options.HasRange)
    this->SetManualRange(options.Range[0], options.Range[1]);
  else
    this->SetRangeMode(options.RangeMode == "current"  ? RangeMode::Current
                       : options.RangeMode == "manual" ? RangeMode::Manual
                                                       : RangeMode::Series);
  if (options.HasCutoff)
  {
    if (options.Attribute.empty())
      throw std::runtime_error("--cutoff needs --attribute");
    this->SetCutoff(options.Cutoff[0], options.Cutoff[1]);
  }
  for (const auto& [name, opacity] : options.Opacities)
    this->SetElementOpacity(ElementForOption(this, "--opacity", name), opacity);
  this->SetClipPlanes(options.ClipPlanes);
  this->SetClipCaps(options.Caps);
  for (int e = 0; e < this->GetNumberOfElements(); ++e)
    this->SetElementClipMask(e, ~0u);
  for (const auto& name : options.Unclipped)
    this->SetElementClipMask(ElementForOption(this, "--unclipped", name), 0u);
  this->SetTitle(options.Title);
  this->SetLegend(options.Legend);
  this->SetTimeLabel(options.TimeLabel);
  this->SetTimeFormat(options.TimeFormat);
  this->SetSSAO(options.SSAO);
  this->SetShadowCube(options.ShadowCube);
  this->SetCutoffLayers(options.CutoffLayers);
  this->ApplyPassSettings(options);
  if (options.HasCamera)
    this->SetCameraView(options.Camera[0], options.Camera[1], options.Camera[2]);
  else
    this->ResetCamera();
}

void vtkISRSceneView::ApplyPassSettings(const vtkISRViewOptions& options)
{
  vtkISRSSAOPass* ssao = this->GetSSAOPass();
  ssao->SetRadius(options.SSAORadius);
  ssao->SetRelativeRadius(options.SSAORelativeRadius);
  ssao->SetKernelSize(options.SSAOKernelSize);
  ssao->SetIntensity(options.SSAOIntensity);
  ssao->SetMode(vtkISRSSAOPass::ModeNamed(options.SSAOMode));
  ssao->SetBlurRadius(options.SSAOBlur);
  ssao->SetResolutionScale(options.SSAOResolution);
  this->GetShadowCubePass()->SetDepthResolution(options.ShadowResolution);
  this->GetShadowCubePass()->SetShadowStrength(options.ShadowStrength);
  this->GetShadowCubePass()->SetPadding(options.ShadowPadding);
  this->GetShadowCubePass()->SetElementColors(options.ShadowElementColors);
}

void vtkISRSceneView::Update()
{
  Internals& in = *this->Internal;
  const vtkISRScene* scene = in.Scene();
  if (!scene)
    return;
  in.UpdateSelections();
  in.Reader->UpdateTimeStep(scene->TimeSteps[in.TimeStep].Time);
  in.UpdateActors();
  in.UpdateClosedElements();
  if (in.UsePool)
    in.UpdatePool();
  in.UpdatePasses();
  if (in.Renderer)
  {
    const auto& step = scene->TimeSteps[in.TimeStep];
    in.Annotations.Update(in.Renderer,
      { step.Time, scene->TimeUnit, step.Index, in.TimeStep, static_cast<int>(scene->TimeSteps.size()) },
      in.ScalarBar);
  }
}

void vtkISRSceneView::SetTitle(const std::string& title)
{
  this->Internal->Annotations.SetTitle(title);
  this->Modified();
}

const std::string& vtkISRSceneView::GetTitle() const
{
  return this->Internal->Annotations.GetTitle();
}

void vtkISRSceneView::SetTimeLabel(bool on)
{
  this->Internal->Annotations.SetTimeLabel(on);
  this->Internal->ScalarBarConfigured.reset();
  this->Modified();
}

bool vtkISRSceneView::GetTimeLabel() const
{
  return this->Internal->Annotations.GetTimeLabel();
}

void vtkISRSceneView::SetTimeFormat(const std::string& format)
{
  this->Internal->Annotations.SetTimeFormat(format);
  this->Modified();
}

void vtkISRSceneView::SetLegendPlacement(int placement)
{
  this->Internal->Annotations.SetLegendPlacement(static_cast<vtkISRViewAnnotations::Placement>(
    std::min(std::max(placement, 0), static_cast<int>(vtkISRViewAnnotations::Placement::Top))));
  this->Modified();
}

void vtkISRSceneView::SetLegend(const std::string& name)
{
  if (name != "off")
    this->SetLegendPlacement(static_cast<int>(vtkISRViewAnnotations::PlacementNamed(name)));
  this->SetScalarBarVisible(name != "off");
}

int vtkISRSceneView::GetLegendPlacement() const
{
  return static_cast<int>(this->Internal->Annotations.GetLegendPlacement());
}

std::string vtkISRSceneView::GetTimeLabelText() const
{
  return this->Internal->Annotations.GetTimeText();
}

void vtkISRSceneView::SetGPUPool(bool on)
{
  Internals& in = *this->Internal;
  if (on == in.UsePool)
    return;
  in.UsePool = on;
  in.AttachActors();
  in.ConnectPool();
  this->Modified();
}

bool vtkISRSceneView::GetGPUPool() const
{
  return this->Internal->UsePool;
}

vtkISRResidencyPool* vtkISRSceneView::GetResidencyPool() const
{
  return this->Internal->Pool;
}

bool vtkISRSceneView::IsShownInFull() const
{
  const Internals& in = *this->Internal;
  return !in.UsePool || in.Pool->GetShown() == vtkISRResidencyPool::Shown::Full;
}

const std::vector<std::string>& vtkISRSceneView::GetErrors() const
{
  return this->Internal->Errors.GetMessages();
}

void vtkISRSceneView::ClearErrors()
{
  this->Internal->Errors.Clear();
}

void vtkISRSceneView::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const Internals& in = *this->Internal;
  os << indent << "FileName: " << in.FileName << "\n";
  os << indent << "TimeStep: " << in.TimeStep << "\n";
  os << indent << "Variant: " << this->GetVariant() << "\n";
  os << indent << "Attribute: " << in.Attribute << "\n";
  os << indent << "ColorMap: " << in.ColorMap << ", Scale: " << in.Scale << "\n";
  os << indent << "SSAO: " << in.UseSSAO << ", ShadowCube: " << in.UseShadowCube
     << ", CutoffLayers: " << in.UseCutoffLayers << "\n";
}
