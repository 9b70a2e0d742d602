// `isr bench cutoff`: from a cutoff change to the next finished frame, with the shader cutoff
// versus vtkThreshold + re-render (what a ParaView user does today), on the demo's lumen.
#include "isrBench.h"

#include "vtkISRColorMapping.h"
#include "vtkISRColorMaps.h"
#include "vtkISRDemoScene.h"
#include "vtkISRScene.h"
#include "vtkISRSceneReader.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArraySelection.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkThreshold.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace
{
double Ms(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}
}

int isrBenchCutoff(const isrBenchContext& context)
{
  const std::string suite = "cutoff";
  vtkISRDemoScene::Options options;
  options.TimeSteps = 2;
  options.Proxies = false;
  if (!vtkISRDemoScene::ParseSize(context.Size.empty() ? "medium" : context.Size, options.MeshSize))
    throw std::runtime_error("--size: \"" + context.Size + "\" is not small, medium or large");
  const std::string path = vtkISRDemoScene::Generate(context.WorkDirectory + "/demo", options);
  vtkNew<vtkISRSceneReader> reader;
  reader->SetFileName(path.c_str());
  reader->UpdateInformation();
  reader->GetElementSelection()->DisableAllArrays();
  reader->GetElementSelection()->EnableArray("lumen");
  reader->GetOutputInformation(0)->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), 1e30);
  reader->Update();
  vtkPolyData* lumen =
    vtkPolyData::SafeDownCast(reader->GetOutput()->GetPartitionedDataSet(0)->GetPartition(0));
  const auto& wss = reader->GetScene()->Attributes[reader->GetScene()->FindAttribute("wss")];
  const double low = wss.Range[0], high = wss.Range[1];

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(1280, 720);
  window->AddRenderer(renderer);
  renderer->SetBackground(1, 1, 1);
  vtkNew<vtkPolyDataMapper> mapper;
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  renderer->AddActor(actor);

  // Cutoffs sweeping a window of low shear stress, as a user dragging the slider.
  const int frames = std::max(9, context.Repeats * 2);
  auto cutoffAt = [&](int i)
  {
    const double f = 0.1 + 0.6 * i / frames;
    return std::array<double, 2>{ { low, low + f * (high - low) } };
  };

  // Shader cutoffs: two uniforms per change.
  const vtkISRColorMaps::Registry registry;
  vtkISRColorMapping::Settings settings;
  settings.Attribute = "wss";
  settings.ColorMap = *registry.FindColorMap("cool-to-warm");
  settings.Scale = *registry.FindScale("linear");
  settings.Range = { { low, high } };
  mapper->SetInputData(lumen);
  vtkISRColorMapping::Apply(actor, settings);
  renderer->ResetCamera();
  window->Render();
  window->WaitForCompletion();
  std::vector<double> shader;
  for (int i = 0; i < frames; ++i)
  {
    const auto start = std::chrono::steady_clock::now();
    const auto cutoff = cutoffAt(i);
    vtkISRColorMapping::SetCutoff(actor, cutoff[0], cutoff[1]);
    window->Render();
    window->WaitForCompletion();
    shader.push_back(Ms(start));
  }

  // The floor: a frame of the same colour-mapped surface with nothing changed.
  std::vector<double> still;
  for (int i = 0; i < frames; ++i)
  {
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    window->WaitForCompletion();
    still.push_back(Ms(start));
  }

  // vtkThreshold: a pipeline execution, a new surface and its upload per change.
  settings.Enabled = false;
  vtkISRColorMapping::Apply(actor, settings);
  vtkNew<vtkThreshold> threshold;
  threshold->SetInputData(lumen);
  threshold->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "wss");
  threshold->SetThresholdFunction(vtkThreshold::THRESHOLD_BETWEEN);
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputConnection(threshold->GetOutputPort());
  mapper->SetInputConnection(surface->GetOutputPort());
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("wss");
  mapper->SetScalarRange(low, high);
  mapper->ScalarVisibilityOn();
  window->Render();
  std::vector<double> filtered;
  for (int i = 0; i < frames; ++i)
  {
    const auto start = std::chrono::steady_clock::now();
    const auto cutoff = cutoffAt(i);
    threshold->SetLowerThreshold(cutoff[0]);
    threshold->SetUpperThreshold(cutoff[1]);
    window->Render();
    window->WaitForCompletion();
    filtered.push_back(Ms(start));
  }
  const double cutoffMs = Median(shader), thresholdMs = Median(filtered);
  context.Report(suite, "frame_ms_unchanged", Median(still), "ms");
  context.Report(suite, "cutoff_ms", cutoffMs, "ms");
  context.Report(suite, "threshold_ms", thresholdMs, "ms");
  context.Report(suite, "speedup_vs_threshold", thresholdMs / cutoffMs, "x");
  return 0;
}
