// `isr bench cutoff`, in isr-viewer's view: a cutoff dragged over the clipped variant of the
// demo with every element shown, through vtkISRSceneView as the app draws it (the cutoff
// layers composite the frames; the stent and the wall end the layers where they are in front).
#include "isrBench.h"

#include "vtkISRCutoffLayersPass.h"
#include "vtkISRResidencyPool.h"
#include "vtkISRSceneView.h"

#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <numeric>

std::vector<unsigned char> isrBenchPixels(vtkRenderWindow* window)
{
  vtkNew<vtkUnsignedCharArray> rgb;
  const int* size = window->GetSize();
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, rgb);
  return std::vector<unsigned char>(rgb->GetPointer(0), rgb->GetPointer(0) + rgb->GetNumberOfValues());
}

void isrBenchCutoffSceneView(const isrBenchContext& context, const std::string& path, int frames)
{
  const std::string suite = "cutoff";
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0); // as isr-viewer's window
  window->SetSize(1280, 720);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  window->AddRenderer(renderer);
  vtkNew<vtkISRSceneView> view;
  view->SetRenderer(renderer);
  view->Open(path);
  view->SetVariant("clipped");
  view->SetAttribute("wss");
  view->SetTimeStep(view->GetNumberOfTimeSteps() - 1);
  view->ResetCamera();
  auto render = [&]()
  {
    const auto start = std::chrono::steady_clock::now();
    view->Update();
    window->Render();
    window->WaitForCompletion();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  };
  // The pool uploads the full meshes over a few frames.
  for (int i = 0; i < 200 && (!view->IsShownInFull() || view->GetResidencyPool()->WantsFrame()); ++i)
    render();
  const auto range = view->GetColorRange();
  auto cutoff = [&](double f) { view->SetCutoff(range[0], range[0] + f * (range[1] - range[0])); };
  auto sweep = [&](int i) { return 0.1 + 0.6 * i / frames; };

  // What a cutoff change costs without the layers (the culling mapper alone).
  view->SetCutoffLayers(false);
  std::vector<double> ordinary;
  for (int i = 1; i <= frames; ++i)
  {
    cutoff(sweep(i));
    ordinary.push_back(render());
  }
  view->SetCutoffLayers(true);
  cutoff(sweep(0));
  render();
  render();
  vtkISRCutoffLayersPass* layers = view->GetCutoffLayersPass();
  std::vector<double> capture;
  while (!layers->GetLastFrameComposited() && capture.size() < 64)
  {
    cutoff(sweep(0) + 1e-3 * static_cast<double>(capture.size() + 1));
    capture.push_back(render());
  }
  std::vector<double> composited;
  int composedFrames = 0;
  for (int i = 1; i <= frames; ++i)
  {
    cutoff(sweep(i));
    composited.push_back(render());
    composedFrames += layers->GetLastFrameComposited() ? 1 : 0;
  }
  // The last composited frame against the same cutoff drawn without the layers.
  const std::vector<unsigned char> layered = isrBenchPixels(window);
  if (!context.ImageDirectory.empty())
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window);
    vtkNew<vtkPNGWriter> png;
    png->SetInputConnection(grab->GetOutputPort());
    png->SetFileName((context.ImageDirectory + "/cutoff-app-composited.png").c_str());
    png->Write();
  }
  view->SetCutoffLayers(false);
  render();
  const std::vector<unsigned char> drawn = isrBenchPixels(window);
  int worst = 0;
  for (std::size_t i = 0; i < drawn.size(); ++i)
    worst = std::max(worst, std::abs(layered[i] - drawn[i]));

  const double cutoffMs = isrMedian(composited), ordinaryMs = isrMedian(ordinary);
  context.Report(suite, "cutoff_ms_app", cutoffMs, "ms");
  context.Report(suite, "cutoff_ms_app_without_layers", ordinaryMs, "ms");
  context.Report(suite, "speedup_vs_without_layers_app", ordinaryMs / cutoffMs, "x");
  context.Report(suite, "captured_layers_app", layers->GetCapturedLayers(), "");
  context.Report(suite, "capture_frames_app", static_cast<double>(capture.size()), "");
  context.Report(suite, "capture_frame_ms_app",
    capture.empty() ? 0.0 : std::accumulate(capture.begin(), capture.end(), 0.0) / capture.size(), "ms");
  context.Report(suite, "composited_fraction_app", composedFrames / static_cast<double>(frames), "");
  context.Report(suite, "composite_max_difference_app", worst, "1/255");
}
