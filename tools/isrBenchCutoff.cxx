// `isr bench cutoff`: from a cutoff change to the next finished frame, with the shader cutoff
// versus vtkThreshold + re-render (what a ParaView user does today), on the demo's lumen.
#include "isrBench.h"

#include "vtkISRColorMapping.h"
#include "vtkISRColorMaps.h"
#include "vtkISRCutoffMapper.h"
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
  // The app's mapper for the shader cutoff: it also skips the triangles a cutoff hides entirely.
  vtkNew<vtkISRCutoffMapper> cutoffMapper;
  cutoffMapper->SetInputData(lumen);
  vtkNew<vtkActor> actor;
  actor->SetMapper(cutoffMapper);
  renderer->AddActor(actor);

  // A user dragging the upper cutoff of a window of low shear stress, [low, low + f (high - low)]:
  // "wide" sweeps f over 0.1 to 0.7 of the series range, "low band" over 0.1 to 0.3 (the issue's
  // case: a small part of the range, where restenosis grows).
  const int frames = std::max(9, context.Repeats * 2);
  struct Sweep
  {
    const char* Suffix;
    double From, To;
  };
  const Sweep sweeps[] = { { "", 0.1, 0.7 }, { "_low_band", 0.1, 0.3 } };
  auto cutoffAt = [&](const Sweep& sweep, int i)
  {
    const double f = sweep.From + (sweep.To - sweep.From) * i / frames;
    return std::array<double, 2>{ { low, low + f * (high - low) } };
  };
  auto frame = [&window]()
  {
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    window->WaitForCompletion();
    return Ms(start);
  };

  // Shader cutoffs: two uniforms per change.
  const vtkISRColorMaps::Registry registry;
  vtkISRColorMapping::Settings settings;
  settings.Attribute = "wss";
  settings.ColorMap = *registry.FindColorMap("cool-to-warm");
  settings.Scale = *registry.FindScale("linear");
  settings.Range = { { low, high } };
  vtkISRColorMapping::Apply(actor, settings);
  renderer->ResetCamera();
  frame();
  // Culled (as the app draws) and with the per-fragment discard alone. A first frame per sweep
  // also builds the culling's sorted index buffers (once per mesh and attribute).
  struct Result
  {
    double CutoffMs, DiscardMs, DrawnFraction, ThresholdMs;
  };
  std::vector<Result> results(std::size(sweeps));
  for (std::size_t k = 0; k < std::size(sweeps); ++k)
  {
    for (const bool cull : { false, true })
    {
      cutoffMapper->SetCullCutOffTriangles(cull);
      vtkISRColorMapping::SetCutoff(actor, cutoffAt(sweeps[k], 0)[0], cutoffAt(sweeps[k], 0)[1]);
      // A user dragging a cutoff on a time step shown for a while: the orders are built.
      for (int i = 0; i < cutoffMapper->GetBuildAfterDraws(); ++i)
        frame();
      std::vector<double> times;
      double drawn = 0;
      for (int i = 0; i < frames; ++i)
      {
        const auto cutoff = cutoffAt(sweeps[k], i);
        const auto start = std::chrono::steady_clock::now();
        vtkISRColorMapping::SetCutoff(actor, cutoff[0], cutoff[1]);
        window->Render();
        window->WaitForCompletion();
        times.push_back(Ms(start));
        drawn += static_cast<double>(cutoffMapper->GetLastDrawnTriangles());
      }
      (cull ? results[k].CutoffMs : results[k].DiscardMs) = Median(times);
      if (cull)
        results[k].DrawnFraction = drawn / frames / static_cast<double>(lumen->GetNumberOfPolys());
    }
  }

  // A frame of the whole colour-mapped surface with nothing changed.
  vtkISRColorMapping::SetCutoff(actor, low, high);
  std::vector<double> still;
  for (int i = 0; i < frames; ++i)
    still.push_back(frame());

  // vtkThreshold: a pipeline execution, a new surface and its upload per change, drawn by VTK's
  // mapper (what a ParaView user does).
  settings.Enabled = false;
  vtkISRColorMapping::Apply(actor, settings);
  vtkNew<vtkPolyDataMapper> mapper;
  actor->SetMapper(mapper);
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
  for (std::size_t k = 0; k < std::size(sweeps); ++k)
  {
    std::vector<double> times;
    for (int i = 0; i < frames; ++i)
    {
      const auto cutoff = cutoffAt(sweeps[k], i);
      const auto start = std::chrono::steady_clock::now();
      threshold->SetLowerThreshold(cutoff[0]);
      threshold->SetUpperThreshold(cutoff[1]);
      window->Render();
      window->WaitForCompletion();
      times.push_back(Ms(start));
    }
    results[k].ThresholdMs = Median(times);
  }

  context.Report(suite, "frame_ms_unchanged", Median(still), "ms");
  for (std::size_t k = 0; k < std::size(sweeps); ++k)
  {
    const std::string suffix = sweeps[k].Suffix;
    context.Report(suite, "cutoff_ms" + suffix, results[k].CutoffMs, "ms");
    context.Report(suite, "cutoff_ms_discard_only" + suffix, results[k].DiscardMs, "ms");
    context.Report(suite, "drawn_triangles_fraction" + suffix, results[k].DrawnFraction, "");
    context.Report(suite, "threshold_ms" + suffix, results[k].ThresholdMs, "ms");
    context.Report(suite, "speedup_vs_threshold" + suffix, results[k].ThresholdMs / results[k].CutoffMs, "x");
  }
  return 0;
}
