// isr-viewer --compare B.isr: the scene (A) and run B side by side, each in half of the image's
// width, as a --screenshot or, over the time of both runs, a --movie or --frames.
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
#include <iostream>
#include <memory>
#include <stdexcept>

namespace
{
using isrHeadless::OffscreenView;

/// The two runs' views. Each shows the step a StepPair names, titled by its run ("A", "B", and a
/// note when the step is only the nearest to the pair's time), with one colour range (both runs'
/// joined, so that a colour means one value in both halves) and A's camera.
class SideBySide
{
public:
  explicit SideBySide(const vtkISRViewOptions& options)
    : Options(options)
    , Half{ { std::max(1, options.Size[0] / 2), options.Size[1] } }
    , A(options, options.Scene.empty() ? isrHeadless::DemoScene() : options.Scene, this->Half, false)
  {
    // --step and --timestep name A's steps: B's comes from A's time.
    vtkISRViewOptions optionsB = options;
    optionsB.HasStep = optionsB.HasTimeStepIndex = false;
    try
    {
      this->B = std::make_unique<OffscreenView>(optionsB, options.Compare, this->Half, false);
    }
    catch (const std::exception& e)
    {
      throw std::runtime_error("--compare " + options.Compare + ": " + e.what());
    }
    this->RangeModeA = this->A.View->GetRangeMode();
    this->RangeModeB = this->B->View->GetRangeMode();
  }

  vtkISRSceneView* ViewA() { return this->A.View; }
  vtkISRSceneView* ViewB() { return this->B->View; }
  int Width() const { return 2 * this->Half[0]; }

  /// Shows the pair's steps; throws the reader's errors (each names its file).
  void Show(const vtkISRStepPairing::StepPair& pair)
  {
    this->ShowRun(this->A, pair.StepA, pair.AtTimeA, "A");
    this->ShowRun(*this->B, pair.StepB, pair.AtTimeB, "B");
    this->JoinColourRanges();
  }

  /// Both halves joined left to right, B drawn with A's camera.
  vtkSmartPointer<vtkImageData> Capture()
  {
    this->B->Renderer->GetActiveCamera()->DeepCopy(this->A.Renderer->GetActiveCamera());
    this->B->Renderer->ResetCameraClippingRange();
    vtkNew<vtkImageAppend> joined;
    joined->SetAppendAxis(0);
    for (OffscreenView* run : { &this->A, this->B.get() })
    {
      run->Window->Render();
      joined->AddInputData(vtkISRScreenshot::Capture(run->Window, this->Options.Transparent));
    }
    joined->Update();
    return joined->GetOutput();
  }

private:
  void ShowRun(OffscreenView& run, int step, bool atTime, const char* name)
  {
    run.View->SetTimeStep(step);
    const vtkISRScene& scene = *run.View->GetScene();
    std::string title = this->Options.Title.empty()
                          ? (scene.Name.empty() ? std::string(name) : scene.Name + " (" + name + ")")
                          : this->Options.Title + " (" + name + ")";
    if (!atTime)
    {
      char note[96];
      std::snprintf(note, sizeof(note), ", nearest step: t = %g", run.View->GetTime(step));
      title += note + (scene.TimeUnit.empty() ? std::string() : " " + scene.TimeUnit);
    }
    run.View->SetTitle(title);
  }

  /// Each run's own range at its step (its range mode as the options set it), then both joined.
  void JoinColourRanges()
  {
    this->A.View->SetRangeMode(this->RangeModeA);
    this->B->View->SetRangeMode(this->RangeModeB);
    this->A.Update();
    this->B->Update();
    if (this->A.View->GetAttribute().empty() || this->B->View->GetAttribute().empty())
      return;
    const auto ra = this->A.View->GetColorRange(), rb = this->B->View->GetColorRange();
    const double low = std::min(ra[0], rb[0]), high = std::max(ra[1], rb[1]);
    for (OffscreenView* run : { &this->A, this->B.get() })
    {
      run->View->SetRangeMode(vtkISRSceneView::RangeMode::Manual);
      run->View->SetManualRange(low, high);
      run->Update();
    }
  }

  const vtkISRViewOptions& Options;
  const std::array<int, 2> Half;
  OffscreenView A;
  std::unique_ptr<OffscreenView> B;
  vtkISRSceneView::RangeMode RangeModeA = vtkISRSceneView::RangeMode::Series;
  vtkISRSceneView::RangeMode RangeModeB = vtkISRSceneView::RangeMode::Series;
};
}

int isrHeadless::CompareScreenshot(const vtkISRViewOptions& options)
{
  SideBySide runs(options);
  // A at the step the options chose; B at its step nearest A's time.
  vtkISRStepPairing::StepPair pair;
  pair.StepA = runs.ViewA()->GetTimeStep();
  pair.AtTimeA = true;
  pair.Time = runs.ViewA()->GetTime(pair.StepA);
  pair.StepB = vtkISRStepPairing::Nearest(runs.ViewB()->GetScene()->GetTimes(), pair.Time);
  const double shown = runs.ViewB()->GetTime(pair.StepB);
  pair.AtTimeB = std::fabs(shown - pair.Time) <= 1e-9 * std::max(1.0, std::fabs(pair.Time));
  runs.Show(pair);
  if (!vtkISRScreenshot::WriteImage(runs.Capture(), options.Screenshot))
    throw std::runtime_error(options.Screenshot + ": cannot write the image");
  return 0;
}

int isrHeadless::CompareAnimation(const vtkISRViewOptions& options)
{
  if (options.Orbit != 0.0)
    throw std::runtime_error("--compare: --orbit is not supported with two runs yet");
  if (options.TimeSteps.HasFirst || options.TimeSteps.HasLast || options.TimeSteps.Stride != 1)
    throw std::runtime_error("--compare: --timesteps is not supported with two runs yet (every time of "
                             "either run is a frame)");
  SideBySide runs(options);
  const auto pairs =
    vtkISRStepPairing::Align(runs.ViewA()->GetScene()->GetTimes(), runs.ViewB()->GetScene()->GetTimes());
  vtkISRFrameOutput::Settings settings = OutputSettings(options);
  settings.Width = runs.Width(); // two halves of an odd width are one pixel narrower
  if (settings.Width != options.Size[0])
    throw std::runtime_error("--compare: --size needs an even width for a movie or frames (two halves)");
  auto output = vtkISRFrameOutput::Open(settings);
  ProgressLine progress(settings.Path);
  for (std::size_t frame = 0; frame < pairs.size(); ++frame)
  {
    runs.Show(pairs[frame]);
    output->Add(runs.Capture());
    progress(static_cast<int>(frame + 1), static_cast<int>(pairs.size()));
  }
  output->Commit();
  std::cerr << "isr-viewer: " << settings.Path << ": " << pairs.size() << " frames, both runs' times\n";
  return 0;
}
