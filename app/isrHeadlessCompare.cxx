// isr-viewer --compare B.isr --screenshot OUT: the scene (A) and run B side by side in one image.
#include "isrHeadless.h"

#include "vtkISRScene.h"
#include "vtkISRSceneView.h"
#include "vtkISRScreenshot.h"
#include "vtkISRStepPairing.h"
#include "vtkISRViewOptions.h"

#include "vtkCamera.h"
#include "vtkImageAppend.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace
{
/// One run's half of the image: an offscreen window of half the width with its own view.
struct Half
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkISRSceneView> View;

  Half(const vtkISRViewOptions& options, const std::string& scene)
  {
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0);
    this->Window->SetAlphaBitPlanes(options.Transparent ? 1 : 0);
    this->Window->SetSize(std::max(1, options.Size[0] / 2), options.Size[1]);
    this->Renderer->SetBackground(1.0, 1.0, 1.0);
    this->Renderer->SetBackgroundAlpha(options.Transparent ? 0.0 : 1.0);
    this->Window->AddRenderer(this->Renderer);
    this->View->SetRenderer(this->Renderer);
    this->View->SetReaderSettings(options.CacheBudgetMB, 0, options.IOThreads);
    for (const auto& file : options.ColorMapFiles)
      this->View->LoadColorMapFile(file);
    this->View->Open(scene);
    this->View->Apply(options);
  }

  std::vector<double> Times() const
  {
    std::vector<double> times;
    for (const auto& step : this->View->GetScene()->TimeSteps)
      times.push_back(step.Time);
    return times;
  }

  void Update()
  {
    this->View->Update();
    if (this->View->GetErrors().empty())
      return;
    std::string text;
    for (const auto& error : this->View->GetErrors())
      text += (text.empty() ? "" : "\n") + error;
    throw std::runtime_error(text);
  }
};

std::string Title(const std::string& given, const vtkISRScene& scene, const char* run)
{
  if (!given.empty())
    return given + " (" + run + ")";
  return (scene.Name.empty() ? std::string(run) : scene.Name + " (" + run + ")");
}
}

int isrHeadless::CompareScreenshot(const vtkISRViewOptions& options)
{
  Half a(options, options.Scene.empty() ? DemoScene() : options.Scene);
  // B's step comes from A's time below: --step and --timestep name A's steps.
  vtkISRViewOptions optionsB = options;
  optionsB.HasStep = optionsB.HasTimeStepIndex = false;
  std::unique_ptr<Half> opened;
  try
  {
    opened = std::make_unique<Half>(optionsB, options.Compare);
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error("--compare " + options.Compare + ": " + e.what());
  }
  Half& b = *opened;
  // One time: B's step nearest A's, said in B's title when it is not at A's time.
  const double time = a.View->GetTime(a.View->GetTimeStep());
  b.View->SetTimeStep(vtkISRStepPairing::Nearest(b.Times(), time));
  const double shown = b.View->GetTime(b.View->GetTimeStep());
  a.View->SetTitle(Title(options.Title, *a.View->GetScene(), "A"));
  std::string titleB = Title(options.Title, *b.View->GetScene(), "B");
  if (std::fabs(shown - time) > 1e-9 * std::max(1.0, std::fabs(time)))
  {
    char note[96];
    std::snprintf(note, sizeof(note), ", nearest step: t = %g", shown);
    const std::string& unit = b.View->GetScene()->TimeUnit;
    titleB += note + (unit.empty() ? std::string() : " " + unit);
  }
  b.View->SetTitle(titleB);
  a.Update();
  b.Update();
  // One colour range: both runs' ranges joined, so a colour means the same value in both.
  if (!a.View->GetAttribute().empty() && !b.View->GetAttribute().empty())
  {
    const auto ra = a.View->GetColorRange(), rb = b.View->GetColorRange();
    const double low = std::min(ra[0], rb[0]), high = std::max(ra[1], rb[1]);
    for (Half* half : { &a, &b })
    {
      half->View->SetRangeMode(vtkISRSceneView::RangeMode::Manual);
      half->View->SetManualRange(low, high);
      half->Update();
    }
  }
  // One camera: A's, as fitted to A (and --camera).
  b.Renderer->GetActiveCamera()->DeepCopy(a.Renderer->GetActiveCamera());
  b.Renderer->ResetCameraClippingRange();
  vtkNew<vtkImageAppend> joined;
  joined->SetAppendAxis(0);
  for (Half* half : { &a, &b })
  {
    half->Window->Render();
    joined->AddInputData(vtkISRScreenshot::Capture(half->Window, options.Transparent));
  }
  joined->Update();
  if (!vtkISRScreenshot::WriteImage(joined->GetOutput(), options.Screenshot))
    throw std::runtime_error(options.Screenshot + ": cannot write the image");
  return 0;
}
