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

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <stdexcept>

namespace
{
std::string Title(const std::string& given, const vtkISRScene& scene, const char* run)
{
  if (!given.empty())
    return given + " (" + run + ")";
  return (scene.Name.empty() ? std::string(run) : scene.Name + " (" + run + ")");
}
}

int isrHeadless::CompareScreenshot(const vtkISRViewOptions& options)
{
  // Each run in half of the image's width.
  const std::array<int, 2> half{ { std::max(1, options.Size[0] / 2), options.Size[1] } };
  OffscreenView a(options, options.Scene.empty() ? DemoScene() : options.Scene, half, false);
  // B's step comes from A's time below: --step and --timestep name A's steps.
  vtkISRViewOptions optionsB = options;
  optionsB.HasStep = optionsB.HasTimeStepIndex = false;
  std::unique_ptr<OffscreenView> opened;
  try
  {
    opened = std::make_unique<OffscreenView>(optionsB, options.Compare, half, false);
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error("--compare " + options.Compare + ": " + e.what());
  }
  OffscreenView& b = *opened;
  // One time: B's step nearest A's, said in B's title when it is not at A's time.
  const double time = a.View->GetTime(a.View->GetTimeStep());
  b.View->SetTimeStep(vtkISRStepPairing::Nearest(b.View->GetScene()->GetTimes(), time));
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
    for (OffscreenView* run : { &a, &b })
    {
      run->View->SetRangeMode(vtkISRSceneView::RangeMode::Manual);
      run->View->SetManualRange(low, high);
      run->Update();
    }
  }
  // One camera: A's, as fitted to A (and --camera).
  b.Renderer->GetActiveCamera()->DeepCopy(a.Renderer->GetActiveCamera());
  b.Renderer->ResetCameraClippingRange();
  vtkNew<vtkImageAppend> joined;
  joined->SetAppendAxis(0);
  for (OffscreenView* run : { &a, &b })
  {
    run->Window->Render();
    joined->AddInputData(vtkISRScreenshot::Capture(run->Window, options.Transparent));
  }
  joined->Update();
  if (!vtkISRScreenshot::WriteImage(joined->GetOutput(), options.Screenshot))
    throw std::runtime_error(options.Screenshot + ": cannot write the image");
  return 0;
}
