#include "vtkISRSceneView.h"

#include "vtkISRCameraViews.h"
#include "vtkISRColorMapping.h"
#include "vtkISRRenderSteps.h"
#include "vtkISRSSAOPass.h"
#include "vtkISRScene.h"
#include "vtkISRSceneReader.h"
#include "vtkISRShadowCubePass.h"
#include "vtkISRViewOptions.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArraySelection.h"
#include "vtkExecutive.h"
#include "vtkLookupTable.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkTextProperty.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

vtkStandardNewMacro(vtkISRSceneView);

namespace
{
/// The message of a VTK error or warning event without its "ERROR: In file, line" preamble.
std::string MessageOf(const char* text)
{
  std::string message = text ? text : "";
  const auto newline = message.find('\n');
  if (newline != std::string::npos)
  {
    const auto object = message.find("): ", newline);
    message = object != std::string::npos ? message.substr(object + 3) : message.substr(newline + 1);
  }
  while (!message.empty() && std::isspace(static_cast<unsigned char>(message.back())))
    message.pop_back();
  return message;
}

void CollectError(vtkObject*, unsigned long, void* clientData, void* callData)
{
  auto* errors = static_cast<std::vector<std::string>*>(clientData);
  const std::string message = MessageOf(static_cast<const char*>(callData));
  // The executive's echo of a reader failure adds nothing to the reader's own message.
  if (message.find("returned failure for request") != std::string::npos || message.empty())
    return;
  if (std::find(errors->begin(), errors->end(), message) == errors->end())
    errors->push_back(message);
}

std::string Joined(const std::vector<std::string>& lines)
{
  std::string text;
  for (const auto& line : lines)
    text += (text.empty() ? "" : "\n") + line;
  return text;
}
}

struct vtkISRSceneView::Internals
{
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkISRSceneReader> Reader;
  std::vector<std::string> Errors;
  vtkNew<vtkCallbackCommand> ErrorObserver;
  vtkNew<vtkCallbackCommand> ClippingObserver;
  unsigned long ClippingTag = 0;
  std::string FileName;
  double CacheBudgetMB = 0.0;
  int PrefetchWindow = 2;
  int IOThreads = 2;

  std::vector<vtkSmartPointer<vtkActor>> Actors;
  std::vector<bool> Visible;
  std::vector<bool> ColorMapped;
  std::vector<std::string> AppliedColoring; // per actor: what vtkISRColorMapping::Apply last got
  vtkNew<vtkPolyData> Empty;
  int TimeStep = 0;

  vtkISRColorMaps::Registry Registry;
  std::vector<std::string> ColorMapWarnings;
  std::string Attribute;
  std::string ColorMap = "cool-to-warm";
  std::string Scale = "linear";
  RangeMode Mode = RangeMode::Series;
  std::array<double, 2> ManualRange{ { 0.0, 1.0 } };
  bool HasCutoff = false;
  std::array<double, 2> Cutoff{ { -1e300, 1e300 } };
  vtkNew<vtkScalarBarActor> ScalarBar;
  bool ScalarBarWanted = true;
  std::string ScalarBarKey;

  vtkNew<vtkISRSSAOPass> SSAO;
  vtkNew<vtkISRShadowCubePass> ShadowCube;
  bool UseSSAO = false;
  bool UseShadowCube = false;
  bool PassesDirty = true;

  const vtkISRScene* Scene() const { return this->Reader ? this->Reader->GetScene() : nullptr; }

  std::array<double, 6> SeriesBounds() const
  {
    std::array<double, 6> bounds{ { -1, 1, -1, 1, -1, 1 } };
    if (this->Reader)
      this->Reader->GetSeriesBounds(bounds.data());
    return bounds;
  }

  /// The series bounds grown to hold the shadow cube's walls: near and far planes never cut them.
  std::array<double, 6> ClippingBounds() const
  {
    return this->GrownBounds(this->UseShadowCube ? 0.05 : 0.02);
  }

  /// The series bounds plus the shadow cube's padding (when it is on) plus `extra`, as fractions
  /// of the diagonal.
  std::array<double, 6> GrownBounds(double extra) const
  {
    auto bounds = this->SeriesBounds();
    double diagonal = 0;
    for (int i = 0; i < 3; ++i)
      diagonal += (bounds[2 * i + 1] - bounds[2 * i]) * (bounds[2 * i + 1] - bounds[2 * i]);
    const double margin =
      ((this->UseShadowCube ? this->ShadowCube->GetPadding() : 0.0) + extra) * std::sqrt(diagonal);
    for (int i = 0; i < 3; ++i)
    {
      bounds[2 * i] -= margin;
      bounds[2 * i + 1] += margin;
    }
    return bounds;
  }

  static void ResetClipping(vtkObject*, unsigned long, void* clientData, void*)
  {
    auto* self = static_cast<Internals*>(clientData);
    if (self->Renderer && self->Reader)
    {
      auto bounds = self->ClippingBounds();
      self->Renderer->ResetCameraClippingRange(bounds.data());
    }
  }

  std::array<double, 2> ColorRange() const
  {
    std::array<double, 2> range{ { 0.0, 1.0 } };
    if (this->Attribute.empty() || !this->Reader)
      return range;
    if (this->Mode == RangeMode::Manual)
      return this->ManualRange;
    bool known = this->Mode == RangeMode::Current &&
                 this->Reader->GetTimeStepRange(this->Attribute.c_str(), range.data());
    if (!known)
      known = this->Reader->GetSeriesRange(this->Attribute.c_str(), range.data());
    if (!known || !(range[0] < range[1]))
      range = { { range[0], range[0] + 1.0 } };
    return range;
  }

  vtkISRColorMapping::Settings ColorSettings() const
  {
    vtkISRColorMapping::Settings settings;
    settings.Attribute = this->Attribute;
    settings.ColorMap = *this->Registry.FindColorMap(this->ColorMap);
    settings.Scale = *this->Registry.FindScale(this->Scale);
    settings.Range = this->ColorRange();
    settings.Cutoff = this->HasCutoff ? this->Cutoff : std::array<double, 2>{ { -1e300, 1e300 } };
    return settings;
  }

  void UpdateSelections()
  {
    const vtkISRScene* scene = this->Scene();
    vtkDataArraySelection* elements = this->Reader->GetElementSelection();
    for (std::size_t e = 0; e < scene->Elements.size(); ++e)
    {
      const char* name = scene->Elements[e].Name.c_str();
      if (elements->ArrayIsEnabled(name) != static_cast<int>(this->Visible[e]))
        this->Visible[e] ? elements->EnableArray(name) : elements->DisableArray(name);
    }
    vtkDataArraySelection* attributes = this->Reader->GetAttributeSelection();
    for (const auto& attribute : scene->Attributes)
    {
      const bool wanted = attribute.Name == this->Attribute;
      const char* name = attribute.Name.c_str();
      if (attributes->ArrayIsEnabled(name) != static_cast<int>(wanted))
        wanted ? attributes->EnableArray(name) : attributes->DisableArray(name);
    }
  }

  void UpdateActors()
  {
    const vtkISRScene* scene = this->Scene();
    vtkPartitionedDataSetCollection* output = this->Reader->GetOutput();
    const auto settings = this->ColorSettings();
    const std::string coloring = settings.Attribute + "|" + this->ColorMap + "|" + this->Scale;
    const int attribute = this->Attribute.empty() ? -1 : scene->FindAttribute(this->Attribute);
    bool anyMapped = false;
    unsigned int block = 0;
    for (std::size_t e = 0; e < this->Actors.size(); ++e)
    {
      vtkActor* actor = this->Actors[e];
      vtkPolyData* data = nullptr;
      if (this->Visible[e] && output && block < output->GetNumberOfPartitionedDataSets())
      {
        vtkPartitionedDataSet* partitions = output->GetPartitionedDataSet(block++);
        if (partitions && partitions->GetNumberOfPartitions() > 0)
          data = vtkPolyData::SafeDownCast(partitions->GetPartition(0));
      }
      auto* mapper = vtkPolyDataMapper::SafeDownCast(actor->GetMapper());
      if (mapper->GetInput() != (data ? data : this->Empty.Get()))
        mapper->SetInputData(data ? data : this->Empty.Get());
      actor->SetVisibility(data != nullptr && data->GetNumberOfCells() > 0);

      const bool mapped = attribute >= 0 && this->ColorMapped[e] &&
                          scene->ElementHasAttribute(static_cast<int>(e), attribute) && data &&
                          data->GetPointData()->GetArray(this->Attribute.c_str());
      const std::string key = mapped ? coloring : std::string();
      if (key != this->AppliedColoring[e])
      {
        auto applied = settings;
        applied.Enabled = mapped;
        vtkISRColorMapping::Apply(actor, applied);
        this->AppliedColoring[e] = key;
      }
      else if (mapped)
      {
        vtkISRColorMapping::SetRange(actor, settings.Range[0], settings.Range[1]);
        vtkISRColorMapping::SetCutoff(actor, settings.Cutoff[0], settings.Cutoff[1]);
      }
      anyMapped = anyMapped || (mapped && actor->GetVisibility());
    }

    const bool bar = anyMapped && this->ScalarBarWanted;
    this->ScalarBar->SetVisibility(bar);
    const std::string barKey =
      coloring + "|" + std::to_string(settings.Range[0]) + "|" + std::to_string(settings.Range[1]);
    if (bar && barKey != this->ScalarBarKey)
    {
      this->ScalarBar->SetLookupTable(vtkISRColorMapping::MakeLookupTable(settings));
      const auto& unit = scene->Attributes[attribute].Unit;
      this->ScalarBar->SetTitle((this->Attribute + (unit.empty() ? "" : " (" + unit + ")")).c_str());
      this->ScalarBarKey = barKey;
    }
  }

  void UpdatePasses()
  {
    if (!this->Renderer)
      return;
    auto bounds = this->SeriesBounds();
    this->ShadowCube->SetBounds(bounds.data());
    if (!this->PassesDirty)
      return;
    if (!this->UseSSAO && !this->UseShadowCube)
      this->Renderer->SetPass(nullptr);
    else
      this->Renderer->SetPass(vtkISRRenderSteps::Make(
        this->UseShadowCube ? this->ShadowCube.Get() : nullptr, this->UseSSAO ? this->SSAO.Get() : nullptr));
    this->PassesDirty = false;
  }

  void Detach()
  {
    for (auto& actor : this->Actors)
      if (this->Renderer)
        this->Renderer->RemoveActor(actor);
    this->Actors.clear();
  }
};

vtkISRSceneView::vtkISRSceneView()
  : Internal(new Internals)
{
  this->Internal->Registry.LoadDirectory(
    vtkISRColorMaps::Registry::UserDirectory(), this->Internal->ColorMapWarnings);
  this->Internal->ErrorObserver->SetCallback(CollectError);
  this->Internal->ErrorObserver->SetClientData(&this->Internal->Errors);
  this->Internal->ClippingObserver->SetCallback(Internals::ResetClipping);
  this->Internal->ClippingObserver->SetClientData(this->Internal.get());
  // Stronger than the pass's defaults: stent struts and neointima folds are small against the
  // scene, and at the defaults their occlusion is within a few grey levels.
  this->Internal->SSAO->SetRelativeRadius(0.05);
  this->Internal->SSAO->SetIntensity(2.0);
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
    in.Renderer->RemoveObserver(in.ClippingTag);
    in.Renderer->SetPass(nullptr);
  }
  in.Renderer = renderer;
  if (renderer)
  {
    renderer->AddActor2D(in.ScalarBar);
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
  std::vector<std::string> errors;
  vtkNew<vtkCallbackCommand> observer;
  observer->SetCallback(CollectError);
  observer->SetClientData(&errors);
  auto reader = vtkSmartPointer<vtkISRSceneReader>::New();
  reader->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, observer);
  reader->SetFileName(path.c_str());
  reader->SetCacheBudgetMB(in.CacheBudgetMB);
  reader->SetPrefetchWindow(in.PrefetchWindow);
  reader->SetIOThreads(in.IOThreads);
  reader->UpdateInformation();
  const vtkISRScene* scene = reader->GetScene();
  if (!errors.empty() || !scene)
    throw std::runtime_error(errors.empty() ? path + ": cannot open the scene" : Joined(errors));
  // The first step of every element shows that the meshes are there and readable; a scene whose
  // first picture would be broken is refused while the previous one is still shown.
  reader->GetAttributeSelection()->DisableAllArrays();
  reader->UpdateTimeStep(scene->TimeSteps.front().Time);
  if (!errors.empty())
    throw std::runtime_error(Joined(errors));

  reader->RemoveObserver(observer);
  reader->GetExecutive()->RemoveObserver(observer);
  reader->AddObserver(vtkCommand::ErrorEvent, in.ErrorObserver);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, in.ErrorObserver);
  in.Detach();
  in.Reader = reader;
  in.FileName = path;
  in.Errors.clear();
  in.TimeStep = 0;
  const std::size_t count = scene->Elements.size();
  in.Visible.assign(count, true);
  in.ColorMapped.assign(count, true);
  in.AppliedColoring.assign(count, std::string());
  in.ScalarBarKey.clear();
  if (!in.Attribute.empty() && scene->FindAttribute(in.Attribute) < 0)
    in.Attribute.clear();
  for (std::size_t e = 0; e < count; ++e)
  {
    const auto& element = scene->Elements[e];
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->ScalarVisibilityOff();
    mapper->SetInputData(in.Empty);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(element.Color[0], element.Color[1], element.Color[2]);
    actor->GetProperty()->SetSpecular(element.Specular);
    actor->GetProperty()->SetSpecularPower(element.SpecularPower);
    in.Actors.push_back(actor);
    if (in.Renderer)
      in.Renderer->AddActor(actor);
  }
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
    if (!in.AppliedColoring[e].empty())
      vtkISRColorMapping::SetCutoff(in.Actors[e], low, high);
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
  // With the shadow cube the walls are part of the picture: the fit includes them.
  vtkISRCameraViews::Default(in.Renderer, in.SeriesBounds(), in.GrownBounds(0.0), azimuth, elevation, zoom);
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

void vtkISRSceneView::Apply(const vtkISRViewOptions& options)
{
  if (!options.Variant.empty())
    this->SetVariant(options.Variant);
  this->SetTimeStep(options.TimeStep);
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
  this->SetSSAO(options.SSAO);
  this->SetShadowCube(options.ShadowCube);
  vtkISRSSAOPass* ssao = this->GetSSAOPass();
  ssao->SetRadius(options.SSAORadius);
  ssao->SetKernelSize(options.SSAOKernelSize);
  ssao->SetIntensity(options.SSAOIntensity);
  ssao->SetBlurRadius(options.SSAOBlur);
  this->GetShadowCubePass()->SetDepthResolution(options.ShadowResolution);
  if (options.HasCamera)
    this->SetCameraView(options.Camera[0], options.Camera[1], options.Camera[2]);
  else
    this->ResetCamera();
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
  in.UpdatePasses();
}

const std::vector<std::string>& vtkISRSceneView::GetErrors() const
{
  return this->Internal->Errors;
}

void vtkISRSceneView::ClearErrors()
{
  this->Internal->Errors.clear();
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
  os << indent << "SSAO: " << in.UseSSAO << ", ShadowCube: " << in.UseShadowCube << "\n";
}
