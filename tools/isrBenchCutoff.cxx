// `isr bench cutoff`: from a cutoff change to the next finished frame, with the shader cutoff
// versus vtkThreshold + re-render (what a ParaView user does today), on the demo's lumen.
#include "isrBench.h"

#include "vtkISRCameraViews.h"
#include "vtkISRColorMapping.h"
#include "vtkISRColorMaps.h"
#include "vtkISRCutoffLayersPass.h"
#include "vtkISRCutoffMapper.h"
#include "vtkISRDemoScene.h"
#include "vtkISRRenderSteps.h"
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
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkThreshold.h"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <stdexcept>

namespace
{
double Ms(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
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
  // The app's first view of the scene: the vessel side on, fitted to the window.
  vtkISRCameraViews::Box bounds;
  lumen->GetBounds(bounds.data());
  // --view axis: VTK's ResetCamera, looking down the vessel (the earlier sessions' view, where
  // the lumen needs more layers than the default MaximumLayers).
  if (context.View == "axis")
    renderer->ResetCamera();
  else
    vtkISRCameraViews::Default(renderer, bounds, bounds, 0.0, 0.0, 1.0);
  renderer->ResetCameraClippingRange(bounds.data());
  frame();
  // Three ways to draw a cutoff change, each over the same sweep: the app's (the mapper culls,
  // the layers pass composites), the culling mapper alone (the app with SSAO or shadows) and
  // the per-fragment discard alone. A user drags a cutoff on a time step shown for a while:
  // the mapper's orders are built before the sweep (BuildAfterDraws frames), and the layers are
  // captured over the first frames of the drag (one layer a frame), reported apart
  // (`capture_frames`, `capture_frame_ms`: mean, `capture_frame_ms_max`).
  vtkNew<vtkISRCutoffLayersPass> layers;
  vtkNew<vtkRenderStepsPass> plainSteps;
  const vtkSmartPointer<vtkRenderStepsPass> layeredSteps = vtkISRRenderSteps::Make(layers);
  enum Mode
  {
    Layers,
    CulledOnly,
    DiscardOnly
  };
  struct Result
  {
    double Ms[3], CaptureMs, CaptureMaxMs, DrawnFraction, ComposedFraction, ThresholdMs;
    int Layers, CaptureFrames, CompositeDifference;
  };
  std::vector<Result> results(std::size(sweeps));
  for (std::size_t k = 0; k < std::size(sweeps); ++k)
  {
    for (const Mode mode : { DiscardOnly, CulledOnly, Layers })
    {
      cutoffMapper->SetCullCutOffTriangles(mode != DiscardOnly);
      renderer->SetPass(mode == Layers ? static_cast<vtkRenderPass*>(layeredSteps) : plainSteps);
      vtkISRColorMapping::SetCutoff(actor, cutoffAt(sweeps[k], 0)[0], cutoffAt(sweeps[k], 0)[1]);
      // As after a camera move: the layers of an earlier sweep are not reused.
      renderer->GetActiveCamera()->Modified();
      for (int i = 0; i < cutoffMapper->GetBuildAfterDraws(); ++i)
        frame();
      if (mode == Layers)
      {
        // The drag starts with small moves until the layers are captured.
        std::vector<double> capture;
        const auto from = cutoffAt(sweeps[k], 0);
        while (!layers->GetLastFrameComposited() && capture.size() < 64)
        {
          const auto start = std::chrono::steady_clock::now();
          vtkISRColorMapping::SetCutoff(actor, from[0], from[1] + 1e-3 * (capture.size() + 1) * (high - low));
          window->Render();
          window->WaitForCompletion();
          capture.push_back(Ms(start));
        }
        results[k].CaptureFrames = static_cast<int>(capture.size());
        results[k].CaptureMs = std::accumulate(capture.begin(), capture.end(), 0.0) / capture.size();
        results[k].CaptureMaxMs = *std::max_element(capture.begin(), capture.end());
        results[k].Layers = layers->GetCapturedLayers();
      }
      std::vector<double> times;
      double drawn = 0;
      int composed = 0;
      for (int i = 1; i <= frames; ++i)
      {
        const auto cutoff = cutoffAt(sweeps[k], i);
        const auto start = std::chrono::steady_clock::now();
        vtkISRColorMapping::SetCutoff(actor, cutoff[0], cutoff[1]);
        window->Render();
        window->WaitForCompletion();
        times.push_back(Ms(start));
        drawn += static_cast<double>(cutoffMapper->GetLastDrawnTriangles());
        composed += layers->GetLastFrameComposited() ? 1 : 0;
      }
      results[k].Ms[mode] = isrMedian(times);
      if (mode == Layers)
      {
        // The last composited frame against the same cutoff drawn without the layers.
        const std::vector<unsigned char> composited = isrBenchPixels(window);
        renderer->SetPass(plainSteps);
        window->Render();
        const std::vector<unsigned char> drawn = isrBenchPixels(window);
        int worst = 0;
        for (std::size_t i = 0; i < drawn.size(); ++i)
          worst = std::max(worst, std::abs(composited[i] - drawn[i]));
        results[k].CompositeDifference = worst;
      }
      if (mode == CulledOnly)
        results[k].DrawnFraction =
          drawn / static_cast<double>(times.size()) / static_cast<double>(lumen->GetNumberOfPolys());
      if (mode == Layers)
        results[k].ComposedFraction = composed / static_cast<double>(times.size());
    }
  }
  renderer->SetPass(plainSteps);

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
    for (int i = 1; i <= frames; ++i)
    {
      const auto cutoff = cutoffAt(sweeps[k], i);
      const auto start = std::chrono::steady_clock::now();
      threshold->SetLowerThreshold(cutoff[0]);
      threshold->SetUpperThreshold(cutoff[1]);
      window->Render();
      window->WaitForCompletion();
      times.push_back(Ms(start));
    }
    results[k].ThresholdMs = isrMedian(times);
  }

  isrBenchCutoffSceneView(context, path, frames);
  context.Report(suite, "frame_ms_unchanged", isrMedian(still), "ms");
  for (std::size_t k = 0; k < std::size(sweeps); ++k)
  {
    const std::string suffix = sweeps[k].Suffix;
    const Result& r = results[k];
    context.Report(suite, "cutoff_ms" + suffix, r.Ms[Layers], "ms");
    context.Report(suite, "captured_layers" + suffix, r.Layers, "");
    context.Report(suite, "capture_frames" + suffix, r.CaptureFrames, "");
    context.Report(suite, "capture_frame_ms" + suffix, r.CaptureMs, "ms");
    context.Report(suite, "capture_frame_ms_max" + suffix, r.CaptureMaxMs, "ms");
    context.Report(suite, "composited_fraction" + suffix, r.ComposedFraction, "");
    context.Report(suite, "composite_max_difference" + suffix, r.CompositeDifference, "1/255");
    context.Report(suite, "cutoff_ms_culled_only" + suffix, r.Ms[CulledOnly], "ms");
    context.Report(suite, "cutoff_ms_discard_only" + suffix, r.Ms[DiscardOnly], "ms");
    context.Report(suite, "drawn_triangles_fraction" + suffix, r.DrawnFraction, "");
    context.Report(suite, "threshold_ms" + suffix, r.ThresholdMs, "ms");
    context.Report(suite, "speedup_vs_threshold" + suffix, r.ThresholdMs / r.Ms[Layers], "x");
    context.Report(suite, "speedup_vs_threshold_culled_only" + suffix, r.ThresholdMs / r.Ms[CulledOnly], "x");
  }
  return 0;
}
