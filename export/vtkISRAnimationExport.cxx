#include "vtkISRAnimationExport.h"

#include "vtkISRFrameOutput.h"
#include "vtkISRResidencyPool.h"
#include "vtkISRSceneView.h"
#include "vtkISRScreenshot.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <limits>

namespace
{
/// The reader's errors as one message ("" when there are none).
std::string ReaderErrors(vtkISRSceneView* view)
{
  std::string text;
  for (const auto& error : view->GetErrors())
    text += (text.empty() ? "" : "\n") + error;
  return text;
}

/// Renders until the view shows its time step in full; false when it does not within the limit.
bool RenderInFull(vtkISRSceneView* view, vtkRenderWindow* window, int& renders)
{
  for (int render = 0; render < vtkISRAnimationExport::MaximumRendersPerFrame; ++render)
  {
    view->Update();
    window->Render();
    ++renders;
    if (view->IsShownInFull())
      return true;
  }
  return false;
}

using Clock = std::chrono::steady_clock;
double Milliseconds(Clock::time_point from, Clock::time_point to)
{
  return std::chrono::duration<double, std::milli>(to - from).count();
}

/// Lifts the GPU pool's per-frame upload budget for the export and restores it afterwards: the
/// budget spreads uploads so that a user never sees a frame stutter, but no exported frame is
/// seen being drawn, and a step uploaded whole in its frame costs one render instead of a proxy
/// frame and then the full one.
class UnlimitedUploads
{
public:
  explicit UnlimitedUploads(vtkISRResidencyPool* pool)
    : Pool(pool)
    , Budget(pool->GetFrameBudgetBytes())
    , Fraction(pool->GetUploadFraction())
  {
    pool->SetUploadFraction(0.0);                      // a fixed budget, not one shrunk to the frame time
    pool->SetFrameBudgetBytes(std::uint64_t(1) << 40); // 1 TiB: any step at once
  }
  ~UnlimitedUploads()
  {
    this->Pool->SetFrameBudgetBytes(this->Budget);
    this->Pool->SetUploadFraction(this->Fraction);
  }

private:
  vtkISRResidencyPool* Pool;
  std::uint64_t Budget;
  double Fraction;
};

/// Restores the camera it was made with when it goes out of scope.
class CameraKeeper
{
public:
  explicit CameraKeeper(vtkISRSceneView* view)
    : View(view)
    , Camera(view->GetRenderer()->GetActiveCamera())
  {
    this->Saved->DeepCopy(this->Camera);
  }
  ~CameraKeeper() { this->Camera->DeepCopy(this->Saved); }
  /// The saved camera turned by `azimuth` degrees (turns do not accumulate rounding errors).
  void Turn(double azimuth)
  {
    this->Camera->DeepCopy(this->Saved);
    this->View->OrbitCamera(azimuth);
  }

private:
  vtkISRSceneView* View;
  vtkCamera* Camera;
  vtkNew<vtkCamera> Saved;
};
}

std::string vtkISRAnimationExport::Timing::Summary() const
{
  const double n = std::max(this->Frames - 1, 1);
  char text[200];
  std::snprintf(text, sizeof(text),
    "%d frames: the first %.0f ms, then render %.1f ms, read-back %.1f ms, write %.1f ms a frame "
    "(%.2f renders)",
    this->Frames, this->FirstFrameMs, this->RenderMs / n, this->ReadBackMs / n, this->WriteMs / n,
    this->Renders / n);
  return text;
}

std::string vtkISRAnimationExport::Run(vtkISRSceneView* view, vtkRenderWindow* window,
  const std::vector<vtkISRAnimationPlan::Frame>& frames, vtkISRFrameOutput& output, bool transparent,
  const Progress& progress, Timing* timing)
{
  Timing local;
  Timing& spent = timing ? *timing : local;
  spent = Timing();
  try
  {
    CameraKeeper camera(view);
    UnlimitedUploads uploads(view->GetResidencyPool());
    const int total = static_cast<int>(frames.size());
    for (int k = 0; k < total; ++k)
    {
      view->SetTimeStep(frames[k].TimeStep);
      camera.Turn(frames[k].Azimuth);
      const auto start = Clock::now();
      int renders = 0;
      const bool full = RenderInFull(view, window, renders);
      const auto rendered = Clock::now();
      if (const std::string errors = ReaderErrors(view); !errors.empty())
        return errors;
      if (!full)
        return "time step " + std::to_string(frames[k].TimeStep) + " was not shown in full after " +
               std::to_string(MaximumRendersPerFrame) +
               " renders (is the GPU pool's upload budget too small?)";
      const auto image = vtkISRScreenshot::Capture(window, transparent);
      const auto readBack = Clock::now();
      output.Add(image);
      const auto written = Clock::now();
      if (spent.Frames++ == 0)
        spent.FirstFrameMs = Milliseconds(start, written);
      else
      {
        spent.Renders += renders;
        spent.RenderMs += Milliseconds(start, rendered);
        spent.ReadBackMs += Milliseconds(rendered, readBack);
        spent.WriteMs += Milliseconds(readBack, written);
      }
      if (progress && !progress(k + 1, total))
        return "cancelled";
    }
    return "";
  }
  catch (const std::exception& error)
  {
    return error.what();
  }
}
