// `isr bench ssao`: frame time without ambient occlusion, with vtkISRSSAOPass and with VTK's own
// vtkSSAOPass, at 1280x720 in one window, on the demo scene; the overhead at two mesh sizes.
#include "isrBench.h"

#include "vtkISRDemoScene.h"
#include "vtkISRRenderSteps.h"
#include "vtkISRSSAOPass.h"
#include "vtkISRSceneReader.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <chrono>
#include <functional>
#include <stdexcept>

std::vector<isrBenchSurface> isrBenchClippedVessel(const std::string& scene)
{
  vtkNew<vtkISRSceneReader> reader;
  reader->SetFileName(scene.c_str());
  reader->SetVariant("clipped");
  reader->PrefetchOff();
  reader->UpdateInformation();
  reader->GetOutputInformation(0)->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), 1e9);
  reader->Update();
  const double colors[3][3] = { { 0.72, 0.73, 0.78 }, { 0.86, 0.42, 0.40 }, { 0.93, 0.80, 0.68 } };
  std::vector<isrBenchSurface> surfaces;
  auto* output = reader->GetOutput();
  for (unsigned int i = 0; i < output->GetNumberOfPartitionedDataSets(); ++i)
  {
    isrBenchSurface surface;
    surface.Mesh = vtkPolyData::SafeDownCast(output->GetPartitionedDataSet(i)->GetPartition(0));
    std::copy(colors[i % 3], colors[i % 3] + 3, surface.Color.begin());
    surfaces.push_back(surface);
  }
  return surfaces;
}

void isrBenchClippedVesselView(vtkCamera* camera)
{
  camera->SetFocalPoint(0, 0, 8);
  camera->SetPosition(0, -20, 8);
  camera->SetViewUp(1, 0, 0);
  camera->SetViewAngle(30);
}

namespace
{
constexpr int KernelSize = 32;

struct Viewer
{
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkISRSSAOPass> Pass;
};

void Load(Viewer& viewer, const std::string& scene)
{
  for (const isrBenchSurface& surface : isrBenchClippedVessel(scene))
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(surface.Mesh);
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(surface.Color[0], surface.Color[1], surface.Color[2]);
    viewer.Renderer->AddActor(actor);
  }
  viewer.Renderer->SetBackground(1, 1, 1);
  isrBenchClippedVesselView(viewer.Renderer->GetActiveCamera());
  viewer.Renderer->ResetCameraClippingRange();
  viewer.Pass->SetKernelSize(KernelSize);
}

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

/// Renders 3 frames (they build shaders and upload buffers), then `frames` more whose times in
/// ms go to `measured`, while the camera turns; each frame waited for to completion.
void TurnAndRender(
  vtkRenderWindow* window, vtkRenderer* renderer, int frames, const std::function<void(double)>& measured)
{
  for (int i = 0; i < frames + 3; ++i)
  {
    renderer->GetActiveCamera()->Azimuth(0.5);
    renderer->ResetCameraClippingRange();
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    window->WaitForCompletion();
    if (i >= 3)
      measured(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
}

/// Median time of `frames` frames while the camera turns.
double MedianFrameMs(vtkRenderWindow* window, vtkRenderer* renderer, int frames)
{
  std::vector<double> times;
  TurnAndRender(window, renderer, frames, [&](double ms) { times.push_back(ms); });
  return Median(times);
}

enum class Mode
{
  Plain,
  ISR,
  VTK
};

void Use(Viewer& viewer, Mode mode)
{
  viewer.Renderer->SetPass(nullptr);
  viewer.Renderer->SetUseSSAO(false);
  if (mode == Mode::ISR)
    viewer.Renderer->SetPass(vtkISRRenderSteps::Make(viewer.Pass));
  if (mode == Mode::VTK)
  {
    viewer.Renderer->SetUseSSAO(true);
    viewer.Renderer->SetSSAOKernelSize(KernelSize);
    viewer.Renderer->SetSSAORadius(
      viewer.Pass->GetEffectiveRadius() > 0 ? viewer.Pass->GetEffectiveRadius() : 0.5);
    viewer.Renderer->SetSSAOBias(viewer.Pass->GetBias() * viewer.Renderer->GetSSAORadius());
    viewer.Renderer->SetSSAOBlur(true);
  }
}

void Screenshot(vtkRenderWindow* window, const std::string& path)
{
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ShouldRerenderOff();
  grab->ReadFrontBufferOff();
  window->Render();
  grab->Update();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
}

struct Overheads
{
  double Plain, ISR, VTK;
  vtkISRSSAOPass::StageTimes Stages; ///< medians, with the GPU drained around each stage
};

/// Median time of each stage of our pass over `frames` frames (stage timing on, then off again).
vtkISRSSAOPass::StageTimes MedianStageMs(vtkRenderWindow* window, Viewer& viewer, int frames)
{
  Use(viewer, Mode::ISR);
  viewer.Pass->SetMeasureStages(true);
  std::vector<double> gBuffer, occlusion, blur, composite;
  TurnAndRender(window, viewer.Renderer, frames,
    [&](double)
    {
      const vtkISRSSAOPass::StageTimes& t = viewer.Pass->GetLastStageTimes();
      gBuffer.push_back(t.GBuffer);
      occlusion.push_back(t.Occlusion);
      blur.push_back(t.Blur);
      composite.push_back(t.Composite);
    });
  viewer.Pass->SetMeasureStages(false);
  return { Median(gBuffer), Median(occlusion), Median(blur), Median(composite) };
}

Overheads Measure(const std::string& scene, int frames, const std::string& images)
{
  Viewer viewer;
  Load(viewer, scene);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(1280, 720);
  window->AddRenderer(viewer.Renderer);
  // Interleaved rounds: slow drifts of a shared machine hit every mode alike.
  std::vector<double> plain, ours, theirs;
  for (int round = 0; round < 3; ++round)
  {
    Use(viewer, Mode::Plain);
    plain.push_back(MedianFrameMs(window, viewer.Renderer, frames));
    Use(viewer, Mode::ISR);
    ours.push_back(MedianFrameMs(window, viewer.Renderer, frames));
    Use(viewer, Mode::VTK);
    theirs.push_back(MedianFrameMs(window, viewer.Renderer, frames));
  }
  const vtkISRSSAOPass::StageTimes stages = MedianStageMs(window, viewer, frames);
  if (!images.empty())
  {
    Use(viewer, Mode::Plain);
    Screenshot(window, images + "/ssao_off.png");
    Use(viewer, Mode::ISR);
    Screenshot(window, images + "/ssao_on.png");
  }
  return { Median(plain), Median(ours), Median(theirs), stages };
}
}

int isrBenchSSAO(const isrBenchContext& context)
{
  const std::string suite = "ssao";
  auto generate = [&](vtkISRDemoScene::Size size, const char* name)
  {
    vtkISRDemoScene::Options options;
    options.TimeSteps = 1;
    options.Proxies = false;
    options.MeshSize = size;
    return vtkISRDemoScene::Generate(context.WorkDirectory + "/" + name, options);
  };
  const int frames = std::max(5, context.Repeats * 2);
  vtkISRDemoScene::Size main = vtkISRDemoScene::Size::Medium;
  if (!context.Size.empty() && !vtkISRDemoScene::ParseSize(context.Size, main))
    throw std::runtime_error("--size: \"" + context.Size + "\" is not small, medium or large");
  const Overheads m = Measure(generate(main, "main"), frames, context.ImageDirectory);
  context.Report(suite, "frame_ms_plain", m.Plain, "ms");
  context.Report(suite, "frame_ms_isr", m.ISR, "ms");
  context.Report(suite, "frame_ms_vtk", m.VTK, "ms");
  context.Report(suite, "overhead_ms_isr", m.ISR - m.Plain, "ms");
  context.Report(suite, "overhead_ms_vtk", m.VTK - m.Plain, "ms");
  context.Report(suite, "overhead_ratio_vs_vtk", (m.ISR - m.Plain) / std::max(m.VTK - m.Plain, 1e-3), "x");
  context.Report(suite, "stage_ms_gbuffer", m.Stages.GBuffer, "ms");
  context.Report(suite, "stage_ms_occlusion", m.Stages.Occlusion, "ms");
  context.Report(suite, "stage_ms_blur", m.Stages.Blur, "ms");
  context.Report(suite, "stage_ms_composite", m.Stages.Composite, "ms");

  const Overheads small = Measure(generate(vtkISRDemoScene::Size::Small, "small"), frames, "");
  const Overheads large = Measure(generate(vtkISRDemoScene::Size::Large, "large"), frames, "");
  context.Report(suite, "overhead_ms_isr_small", small.ISR - small.Plain, "ms");
  context.Report(suite, "overhead_ms_isr_large", large.ISR - large.Plain, "ms");
  context.Report(suite, "overhead_growth_large_vs_small",
    (large.ISR - large.Plain) / std::max(small.ISR - small.Plain, 1e-3), "x");
  return 0;
}
