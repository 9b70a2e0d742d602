// `isr bench shadowcube`: frame time with and without the shadow cube while the camera moves
// (no re-bake) and when the time step changes (re-bake), on the demo scene at 1280x720.
#include "isrBench.h"

#include "vtkISRDemoScene.h"
#include "vtkISRRenderSteps.h"
#include "vtkISRScene.h"
#include "vtkISRSceneReader.h"
#include "vtkISRShadowCubePass.h"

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
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

namespace
{
struct Stage
{
  vtkNew<vtkISRSceneReader> Reader;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkRenderWindow> Window;
  std::vector<vtkSmartPointer<vtkPolyDataMapper>> Mappers;
  int Steps = 0;

  void ShowStep(int step)
  {
    const auto* scene = this->Reader->GetScene();
    this->Reader->GetOutputInformation(0)->Set(
      vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), scene->TimeSteps[step % this->Steps].Time);
    this->Reader->Update();
    auto* output = this->Reader->GetOutput();
    for (unsigned int i = 0; i < output->GetNumberOfPartitionedDataSets() && i < this->Mappers.size(); ++i)
      this->Mappers[i]->SetInputData(
        vtkPolyData::SafeDownCast(output->GetPartitionedDataSet(i)->GetPartition(0)));
  }
};

double FrameMs(vtkRenderWindow* window)
{
  const auto start = std::chrono::steady_clock::now();
  window->Render();
  window->WaitForCompletion();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}
}

int isrBenchShadowCube(const isrBenchContext& context)
{
  const std::string suite = "shadowcube";
  vtkISRDemoScene::Options options;
  options.TimeSteps = 8;
  options.Proxies = false;
  if (!vtkISRDemoScene::ParseSize(context.Size.empty() ? "medium" : context.Size, options.MeshSize))
    throw std::runtime_error("--size: \"" + context.Size + "\" is not small, medium or large");
  const std::string path = vtkISRDemoScene::Generate(context.WorkDirectory + "/demo", options);

  Stage stage;
  stage.Steps = options.TimeSteps;
  stage.Reader->SetFileName(path.c_str());
  stage.Reader->SetVariant("clipped");
  stage.Reader->UpdateInformation();
  const double colors[3][3] = { { 0.72, 0.73, 0.78 }, { 0.86, 0.42, 0.40 }, { 0.93, 0.80, 0.68 } };
  for (int i = 0; i < 3; ++i)
  {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(colors[i][0], colors[i][1], colors[i][2]);
    stage.Renderer->AddActor(actor);
    stage.Mappers.push_back(mapper);
  }
  stage.ShowStep(0);
  stage.Renderer->SetBackground(1, 1, 1);
  stage.Window->SetOffScreenRendering(1);
  stage.Window->SetMultiSamples(0);
  stage.Window->SetSize(1280, 720);
  stage.Window->AddRenderer(stage.Renderer);
  vtkCamera* camera = stage.Renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 8);
  camera->SetPosition(-14, -20, 20);
  camera->SetViewUp(0, 0, 1);
  stage.Renderer->ResetCamera();
  camera->Zoom(0.8);

  vtkNew<vtkISRShadowCubePass> cube;
  double bounds[6];
  if (stage.Reader->GetSeriesBounds(bounds))
    cube->SetBounds(bounds);
  auto withCube = vtkISRRenderSteps::Make(cube);
  auto plain = vtkISRRenderSteps::Make();
  const int frames = std::max(7, context.Repeats * 2);

  // Camera moves, the two modes alternating frame by frame (the cube pass tags no props, so
  // switching costs nothing), ratios of neighbouring frames: drifts of a shared machine cancel.
  std::vector<double> plainMs, cubeMs, ratios;
  stage.Renderer->SetPass(withCube);
  FrameMs(stage.Window); // bake and build shaders
  stage.Renderer->SetPass(plain);
  FrameMs(stage.Window);
  for (int i = 0; i < 6 * frames; ++i)
  {
    camera->Azimuth(0.5);
    stage.Renderer->ResetCameraClippingRange();
    stage.Renderer->SetPass(plain);
    const double a = FrameMs(stage.Window);
    stage.Renderer->SetPass(withCube);
    const double b = FrameMs(stage.Window);
    plainMs.push_back(a);
    cubeMs.push_back(b);
    ratios.push_back(b / a);
  }
  const int bakesBefore = cube->GetBakeCount();
  // Time step changes: new geometry every frame, so every frame re-bakes (and uploads).
  std::vector<double> stepPlainMs, stepCubeMs;
  for (const bool useCube : { false, true })
  {
    stage.Renderer->SetPass(
      useCube ? static_cast<vtkRenderPass*>(withCube) : static_cast<vtkRenderPass*>(plain));
    for (int i = 0; i < frames; ++i)
    {
      stage.ShowStep(i + 1);
      (useCube ? stepCubeMs : stepPlainMs).push_back(FrameMs(stage.Window));
    }
  }
  const int rebakes = cube->GetBakeCount() - bakesBefore;
  // The same with each element's shadow in its colour: one depth render per element and axis.
  std::vector<double> stepElementMs;
  cube->ElementColorsOn();
  stage.Renderer->SetPass(withCube);
  for (int i = 0; i < frames; ++i)
  {
    stage.ShowStep(i + 1);
    stepElementMs.push_back(FrameMs(stage.Window));
  }

  if (!context.ImageDirectory.empty())
  {
    stage.Renderer->SetPass(withCube);
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(stage.Window);
    grab->ShouldRerenderOff();
    grab->ReadFrontBufferOff();
    stage.Window->Render();
    grab->Update();
    vtkNew<vtkPNGWriter> writer;
    writer->SetFileName((context.ImageDirectory + "/shadowcube_elements.png").c_str());
    writer->SetInputConnection(grab->GetOutputPort());
    writer->Write();
    cube->ElementColorsOff();
    stage.Window->Render();
    grab->Modified();
    grab->Update();
    writer->SetFileName((context.ImageDirectory + "/shadowcube.png").c_str());
    writer->Write();
  }
  cube->ElementColorsOff();

  const double camPlain = Median(plainMs), camCube = Median(cubeMs);
  const double stepPlain = Median(stepPlainMs), stepCube = Median(stepCubeMs);
  context.Report(suite, "frame_ms_plain", camPlain, "ms");
  context.Report(suite, "frame_ms_camera_move", camCube, "ms");
  context.Report(suite, "overhead_ratio_camera_move", Median(ratios), "x");
  context.Report(suite, "bakes_while_camera_moved", static_cast<double>(bakesBefore), "bakes");
  context.Report(suite, "frame_ms_step_plain", stepPlain, "ms");
  context.Report(suite, "frame_ms_with_rebake", stepCube, "ms");
  context.Report(suite, "bake_ms", stepCube - stepPlain, "ms");
  context.Report(suite, "rebakes_per_step", static_cast<double>(rebakes) / frames, "bakes");
  context.Report(suite, "bake_ms_element_colors", Median(stepElementMs) - stepPlain, "ms");
  return 0;
}
