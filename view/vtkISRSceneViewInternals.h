/**
 * The state of a vtkISRSceneView (private: included by its implementation files only). The
 * per-frame logic that needs all of it lives here too: selections for the reader, the element
 * actors and their colour mapping, the GPU pool's content and styling, the passes.
 */
#ifndef vtkISRSceneViewInternals_h
#define vtkISRSceneViewInternals_h

#include "vtkISRSceneView.h"

#include "vtkISRCameraViews.h"
#include "vtkISRCapMask.h"
#include "vtkISRColorMapping.h"
#include "vtkISRCutoffLayersPass.h"
#include "vtkISRCutoffMapper.h"
#include "vtkISRErrorCollector.h"
#include "vtkISRRenderSteps.h"
#include "vtkISRResidencyPool.h"
#include "vtkISRSSAOPass.h"
#include "vtkISRScene.h"
#include "vtkISRSceneReader.h"
#include "vtkISRShadowCubePass.h"
#include "vtkISRSurfaceTopology.h"
#include "vtkISRViewOptions.h"

#include "vtkActor.h"
#include "vtkBoundingBox.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataArraySelection.h"
#include "vtkExecutive.h"
#include "vtkISRColorRange.h"
#include "vtkISRScalarBarCutoff.h"
#include "vtkISRViewAnnotations.h"
#include "vtkLookupTable.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkTextProperty.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>

/// What an element's colour mapping was last applied with (vtkISRColorMapping::Apply). While it
/// stays the same, a frame only sets the range and cutoff uniforms.
struct vtkISRAppliedColoring
{
  bool Mapped = false;
  std::string Attribute, ColorMap, Scale;
  bool operator==(const vtkISRAppliedColoring& o) const
  {
    return Mapped == o.Mapped && Attribute == o.Attribute && ColorMap == o.ColorMap && Scale == o.Scale;
  }
  bool operator!=(const vtkISRAppliedColoring& o) const { return !(*this == o); }
};

/// What the scalar bar was configured for: a new range (compared exactly, at any scale) or
/// colouring configures it again.
struct vtkISRScalarBarState
{
  vtkISRAppliedColoring Coloring;
  std::array<double, 2> Range;
  bool Constant;
  bool operator==(const vtkISRScalarBarState& o) const
  {
    return Coloring == o.Coloring && Range == o.Range && Constant == o.Constant;
  }
};

/// What the GPU pool's pieces were last styled with.
struct vtkISRPoolStyle
{
  std::vector<vtkISRAppliedColoring> Coloring;
  std::vector<double> Opacity;
  bool operator==(const vtkISRPoolStyle& o) const { return Coloring == o.Coloring && Opacity == o.Opacity; }
};

struct vtkISRSceneView::Internals
{
  vtkSmartPointer<vtkRenderer> Renderer;
  vtkSmartPointer<vtkISRSceneReader> Reader;
  vtkISRErrorCollector Errors; // after Reader: forgets it before it goes
  vtkNew<vtkCallbackCommand> ClippingObserver;
  unsigned long ClippingTag = 0;
  std::string FileName;
  double CacheBudgetMB = 0.0;
  int PrefetchWindow = 2;
  int IOThreads = 2;

  std::vector<vtkSmartPointer<vtkActor>> Actors;
  std::vector<bool> Visible;
  std::vector<bool> ColorMapped;
  std::vector<double> Opacity; // per element, in [0, 1]
  std::vector<vtkISRClipPlane> ClipPlanes;
  std::vector<unsigned int> ClipMask; // per element: bit i, plane i clips it
  bool ClipCaps = true;
  vtkNew<vtkISRCapMask> CapMask; // puts the caps at the plane's depth, for the view's camera
  std::vector<vtkISRSurfaceTopology::Closure> Closed; // per element, with the other shown elements
  std::string ClosedFor;            // the variant and shown elements Closed was found for ("": not yet)
  bool PeelingTranslucency = false; // the passes peel translucent elements (UpdatePasses)
  std::vector<vtkISRAppliedColoring> AppliedColoring; // per actor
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
  vtkNew<vtkISRScalarBarCutoff> BarCutoff; // drawn after the bar
  bool ScalarBarWanted = true;
  vtkISRViewAnnotations Annotations;

  /// What the camera's fit leaves free: the legend's strip while an attribute is mapped, the
  /// band of the title and the time label.
  vtkISRCameraViews::FreeArea FreeArea() const
  {
    const int* size = this->Renderer->GetSize();
    return this->Annotations.FreeArea(size[0], size[1], !this->Attribute.empty() && this->ScalarBarWanted);
  }
  std::optional<vtkISRScalarBarState> ScalarBarConfigured; // empty: configure on the next frame
  std::string RangeNote;                                   ///< vtkISRColorRange's note for the range shown
  mutable vtkMTimeType PositiveScanTime = 0;
  mutable std::string PositiveScanAttribute;
  mutable double PositiveScan = 0.0;

  vtkNew<vtkISRResidencyPool> Pool;
  bool UsePool = false;
  int PoolStep = -1;
  int PoolDirection = 0;
  std::optional<vtkISRPoolStyle> PoolStyled; // empty: restyle on the next frame

  vtkNew<vtkISRSSAOPass> SSAO;
  vtkNew<vtkISRShadowCubePass> ShadowCube;
  vtkNew<vtkISRCutoffLayersPass> CutoffLayers;
  bool UseCutoffLayers = true;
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
    const double margin = ((this->UseShadowCube ? this->ShadowCube->GetPadding() : 0.0) + extra) *
                          vtkBoundingBox(bounds.data()).GetDiagonalLength();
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

  /// The colour range (series, step or manual) through vtkISRColorRange's rule.
  vtkISRColorRange::Result ResolvedRange() const
  {
    vtkISRColorRange::Input input;
    input.Attribute = this->Attribute;
    if (this->Attribute.empty() || !this->Reader)
      return vtkISRColorRange::Resolve(input);
    const vtkISRColorMaps::Scale* scale = this->Registry.FindScale(this->Scale);
    input.LogScale = scale && scale->Type == vtkISRColorMaps::ScaleType::Log;
    if (this->Mode == RangeMode::Manual)
    {
      input.Known = true;
      input.Data = this->ManualRange;
    }
    else
    {
      input.Known = this->Mode == RangeMode::Current &&
                    this->Reader->GetTimeStepRange(this->Attribute.c_str(), input.Data.data());
      if (!input.Known)
        input.Known = this->Reader->GetSeriesRange(this->Attribute.c_str(), input.Data.data());
    }
    if (input.LogScale && input.Known && input.Data[0] <= 0)
      input.SmallestPositive = this->SmallestPositive();
    return vtkISRColorRange::Resolve(input);
  }

  std::array<double, 2> ColorRange() const { return this->ResolvedRange().Range; }

  /// Where a log scale can start: the series' smallest positive value when the scene has it and
  /// the range is the series', else the smallest over the data shown now.
  double SmallestPositive() const
  {
    const vtkISRScene* scene = this->Scene();
    const int a = scene ? scene->FindAttribute(this->Attribute) : -1;
    if (a >= 0 && this->Mode != RangeMode::Current && scene->Attributes[a].SmallestPositive > 0)
      return scene->Attributes[a].SmallestPositive;
    vtkPartitionedDataSetCollection* output = this->Reader->GetOutput();
    const vtkMTimeType time = output ? output->GetMTime() : 0;
    if (time == this->PositiveScanTime && this->Attribute == this->PositiveScanAttribute)
      return this->PositiveScan;
    double smallest = 0;
    for (unsigned int b = 0; output && b < output->GetNumberOfPartitionedDataSets(); ++b)
    {
      vtkPartitionedDataSet* partitions = output->GetPartitionedDataSet(b);
      for (unsigned int p = 0; partitions && p < partitions->GetNumberOfPartitions(); ++p)
      {
        auto* data = vtkPolyData::SafeDownCast(partitions->GetPartition(p));
        vtkDataArray* values = data ? data->GetPointData()->GetArray(this->Attribute.c_str()) : nullptr;
        for (vtkIdType i = 0; values && i < values->GetNumberOfTuples(); ++i)
        {
          const double v = values->GetComponent(i, 0);
          if (v > 0 && (smallest == 0 || v < smallest))
            smallest = v;
        }
      }
    }
    this->PositiveScanTime = time;
    this->PositiveScanAttribute = this->Attribute;
    this->PositiveScan = smallest;
    return smallest;
  }

  vtkISRColorMapping::Settings ColorSettings() const { return this->ColorSettings(this->ColorRange()); }

  /// The settings with a colour range already resolved (UpdateActors resolves it once a frame).
  vtkISRColorMapping::Settings ColorSettings(const std::array<double, 2>& range) const
  {
    vtkISRColorMapping::Settings settings;
    settings.Attribute = this->Attribute;
    settings.ColorMap = *this->Registry.FindColorMap(this->ColorMap);
    settings.Scale = *this->Registry.FindScale(this->Scale);
    settings.Range = range;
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
    const vtkISRColorRange::Result range = this->ResolvedRange();
    const auto settings = this->ColorSettings(range.Range);
    const vtkISRAppliedColoring coloring{ true, settings.Attribute, this->ColorMap, this->Scale };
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
      const vtkISRAppliedColoring key = mapped ? coloring : vtkISRAppliedColoring();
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
    this->RangeNote = anyMapped ? range.Note : std::string();
    const vtkISRScalarBarState barState{ coloring, settings.Range, range.Constant };
    if (!bar)
      return;
    // The title names the attribute, its unit and, unless the time label shows it, the time
    // shown (with the scene's time unit), so a saved picture says what and when it is.
    const auto& unit = scene->Attributes[attribute].Unit;
    char time[64];
    std::snprintf(time, sizeof(time), "t = %.4g", scene->TimeSteps[this->TimeStep].Time);
    const std::string when =
      this->Annotations.GetTimeLabel()
        ? std::string()
        : "\n" + std::string(time) + (scene->TimeUnit.empty() ? "" : " " + scene->TimeUnit);
    // With cutoffs the legend says which values are shown: the bar only shades the rest.
    char shown[96] = "";
    if (this->HasCutoff)
      std::snprintf(shown, sizeof(shown), "\nshown %.4g to %.4g", this->Cutoff[0], this->Cutoff[1]);
    // A long name keeps its unit on a line of its own: the bar's title is centred over the bar
    // and would run past the view's edge (distance_from_b (mm)).
    const bool longName = this->Attribute.size() + unit.size() + 3 > 16;
    const std::string title = this->Attribute + (unit.empty() ? "" : (longName ? "\n(" : " (") + unit + ")") +
                              (range.Constant ? ", constant" : "") + when + shown;
    if (!this->ScalarBarConfigured || !(*this->ScalarBarConfigured == barState))
    {
      vtkISRColorMapping::ConfigureScalarBar(this->ScalarBar, settings, title, range.Constant);
      this->ScalarBarConfigured = barState;
    }
    // The annotations put the title on the bar or, for a horizontal legend, above it.
    this->Annotations.SetLegendTitle(title);
    this->BarCutoff->SetMapping(settings.Scale, settings.Range, settings.Cutoff);
  }

  /// The planes that clip element `e`, and its caps, on the mapper of `actor`.
  void ApplyClipping(int e, vtkActor* actor) const
  {
    auto* mapper = vtkISRCutoffMapper::SafeDownCast(actor->GetMapper());
    if (!mapper)
      return;
    std::vector<vtkISRClipPlane> planes;
    for (std::size_t i = 0; i < this->ClipPlanes.size(); ++i)
      if (this->ClipMask[e] & (1u << i))
        planes.push_back(this->ClipPlanes[i]);
    mapper->SetClipPlanes(planes);
    const bool known = e < static_cast<int>(this->Closed.size());
    mapper->SetCapClipped(this->ClipCaps && known && this->Closed[e].Closed);
    mapper->SetCapFrontFaces(known && this->Closed[e].Inverted);
    // A cut through surfaces that close one volume together (the wall with the lumen) is one
    // material: the colour of the one enclosing the others, which also names the group.
    const int outer = known ? this->Closed[e].Outer : -1;
    mapper->SetCapMask(this->CapMask, outer >= 0 ? outer : e);
    std::array<double, 3> color;
    this->Actors[outer >= 0 ? outer : e]->GetProperty()->GetColor(color.data());
    mapper->SetCapColor(color);
  }

  /// Which elements bound a volume (vtkISRSurfaceTopology::ClosedTogether over the shown
  /// elements' meshes of the step shown), found when caps are first needed for a variant and set of
  /// shown elements: the meshes of a series change in shape, not in how they close.
  void UpdateClosedElements()
  {
    if (this->ClipPlanes.empty() || !this->ClipCaps || !this->Reader)
      return;
    std::string key = this->Reader->GetVariant() ? this->Reader->GetVariant() : "";
    key += ':';
    for (bool visible : this->Visible)
      key += visible ? '1' : '0';
    if (key == this->ClosedFor)
      return;
    std::vector<vtkPolyData*> surfaces;
    for (std::size_t e = 0; e < this->Actors.size(); ++e)
    {
      auto* data = vtkPolyData::SafeDownCast(this->Actors[e]->GetMapper()->GetInput());
      surfaces.push_back(this->Visible[e] && data && data->GetNumberOfPolys() > 0 ? data : nullptr);
    }
    if (std::none_of(surfaces.begin(), surfaces.end(), [](vtkPolyData* s) { return s != nullptr; }))
      return; // nothing read yet: decide at a later frame
    this->Closed = vtkISRSurfaceTopology::ClosedTogether(surfaces);
    this->ClosedFor = key;
    this->ApplyClippingEverywhere();
  }

  /// Every actor of every element (the element's and the pool's) clipped as set.
  void ApplyClippingEverywhere()
  {
    for (std::size_t e = 0; e < this->Actors.size(); ++e)
    {
      const int element = static_cast<int>(e);
      this->ApplyClipping(element, this->Actors[e]);
      this->Pool->ForEachActor(element, [&](vtkActor* actor) { this->ApplyClipping(element, actor); });
    }
  }

  /// A pool piece of element `e` looks like the element's actor (its material and colouring).
  void StylePiece(int e, vtkActor* piece)
  {
    this->ApplyClipping(e, piece);
    vtkProperty* from = this->Actors[e]->GetProperty();
    piece->GetProperty()->SetColor(from->GetColor());
    piece->GetProperty()->SetSpecular(from->GetSpecular());
    piece->GetProperty()->SetSpecularPower(from->GetSpecularPower());
    piece->GetProperty()->SetOpacity(from->GetOpacity());
    auto settings = this->ColorSettings();
    settings.Enabled = this->AppliedColoring[e].Mapped;
    vtkISRColorMapping::Apply(piece, settings);
  }

  void UpdatePool()
  {
    const vtkISRScene* scene = this->Scene();
    vtkISRResidencyPool::Content content;
    content.Variant =
      std::max(0, scene->FindVariant(this->Reader->GetVariant() ? this->Reader->GetVariant() : ""));
    for (std::size_t e = 0; e < this->Visible.size(); ++e)
      if (this->Visible[e])
        content.Elements.push_back(static_cast<int>(e));
    if (!this->Attribute.empty())
      content.Attributes.push_back(scene->FindAttribute(this->Attribute));
    this->Pool->SetContent(content);
    if (this->PoolStep >= 0 && this->PoolStep != this->TimeStep)
      this->PoolDirection = this->TimeStep > this->PoolStep ? 1 : -1;
    this->PoolStep = this->TimeStep;
    this->Pool->SetCurrent(this->TimeStep, this->PoolDirection);
    const vtkISRPoolStyle style{ this->AppliedColoring, this->Opacity };
    if (!this->PoolStyled || !(*this->PoolStyled == style))
    {
      this->Pool->Restyle();
      this->PoolStyled = style;
    }
    const auto settings = this->ColorSettings();
    for (std::size_t e = 0; e < this->Actors.size(); ++e)
      if (this->AppliedColoring[e].Mapped)
        this->Pool->ForEachActor(static_cast<int>(e),
          [&](vtkActor* actor)
          {
            vtkISRColorMapping::SetRange(actor, settings.Range[0], settings.Range[1]);
            vtkISRColorMapping::SetCutoff(actor, settings.Cutoff[0], settings.Cutoff[1]);
          });
  }

  /// The element actors draw (pool off) or only hold the elements' settings (pool on).
  void AttachActors()
  {
    for (auto& actor : this->Actors)
      if (this->Renderer)
        this->UsePool ? this->Renderer->RemoveActor(actor) : this->Renderer->AddActor(actor);
  }

  void UpdatePasses()
  {
    if (!this->Renderer)
      return;
    // Both passes size themselves from the whole series' bounds: the same radius and box at every
    // step, and no pool piece parked at the origin while it uploads counts as part of the model.
    auto bounds = this->SeriesBounds();
    this->ShadowCube->SetBounds(bounds.data());
    this->SSAO->SetBounds(bounds.data());
    // Translucent elements need order-independent transparency (dual depth peeling); without
    // them the peeling's full-screen copies would cost every frame for nothing.
    bool translucent = false;
    for (std::size_t e = 0; e < this->Opacity.size(); ++e)
      translucent = translucent || (this->Visible[e] && this->Opacity[e] < 1.0);
    this->PassesDirty = this->PassesDirty || translucent != this->PeelingTranslucency;
    if (!this->PassesDirty)
      return;
    this->PeelingTranslucency = translucent;
    this->Renderer->SetUseDepthPeeling(translucent); // VTK's own peeling when no pass is set
    // The layers hold what the props draw, not the G-buffers of SSAO and the shadow cube.
    const bool layers = this->UseCutoffLayers && !this->UseSSAO && !this->UseShadowCube;
    if (vtkRenderWindow* window = layers ? nullptr : this->Renderer->GetRenderWindow())
    {
      // Its layers take 16 bytes a pixel and layer (in the window's context).
      window->MakeCurrent();
      this->CutoffLayers->ReleaseGraphicsResources(window);
    }
    if (!this->UseSSAO && !this->UseShadowCube)
      this->Renderer->SetPass(
        layers ? vtkISRRenderSteps::Make(this->CutoffLayers, nullptr, translucent) : nullptr);
    else
      this->Renderer->SetPass(vtkISRRenderSteps::Make(this->UseShadowCube ? this->ShadowCube.Get() : nullptr,
        this->UseSSAO ? this->SSAO.Get() : nullptr, translucent));
    this->PassesDirty = false;
  }

  void Detach()
  {
    for (auto& actor : this->Actors)
      if (this->Renderer)
        this->Renderer->RemoveActor(actor);
    this->Actors.clear();
    this->Pool->SetScene(nullptr, nullptr, nullptr);
  }

  void ConnectPool()
  {
    auto bounds = this->SeriesBounds();
    const bool on = this->UsePool && this->Reader;
    this->Pool->SetScene(
      on ? this->Scene() : nullptr, on ? this->Reader->GetCache() : nullptr, bounds.data());
    if (this->Reader)
      this->Reader->SetPrefetchProxies(this->UsePool);
    this->PoolStep = -1;
    this->PoolDirection = 0;
    this->PoolStyled.reset();
  }
};

#endif
