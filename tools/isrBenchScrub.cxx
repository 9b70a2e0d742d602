// `isr bench scrub`: frame times while the camera turns and the time step advances every N
// frames, with the GPU residency pool and upload spreading on and off (plain VTK: the new step's
// data set on one mapper per element), on the demo scenes at 1280x720.
#include "isrBench.h"

#include "vtkISRDemoScene.h"
#include "vtkISRGPUFrameTimes.h"
#include "vtkISRHeapPolicy.h"
#include "vtkISRResidencyPool.h"
#include "vtkISRResidentMapper.h"
#include "vtkISRSceneReader.h"
#include "vtkISRSceneView.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace
{
using Clock = std::chrono::steady_clock;

double Ms(Clock::time_point since)
{
  return std::chrono::duration<double, std::milli>(Clock::now() - since).count();
}

double Percentile(std::vector<double> values, double p)
{
  if (values.empty())
    return 0.0;
  std::sort(values.begin(), values.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * values.size()));
  return values[std::min(values.size() - 1, rank == 0 ? 0 : rank - 1)];
}

struct Run
{
  std::vector<double> FrameMs;
  int FramesToFullRes = 0;           ///< worst over the step changes: 1 = the first frame shows it
  double UploadMsMax = 0;            ///< the pool's own work in one frame (buffer builds)
  std::vector<double> BudgetMB;      ///< the pool's budget per frame
  double GPUp50Ms = 0, GPUp99Ms = 0; ///< timer-query time of the renderer's frames (0: none)
  int FullFrames = 0;                ///< frames that showed the current step in full
};

struct Stage
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkISRSceneView> View;
  vtkISRGPUFrameTimes GPU{ 100000 };
  double Azimuth = 0;
  int Direction = 1;

  double Frame()
  {
    this->Azimuth += 0.5;
    this->View->SetCameraView(this->Azimuth, 15.0, 1.0);
    const auto start = Clock::now();
    this->View->Update();
    this->Window->Render();
    this->Window->WaitForCompletion();
    return Ms(start);
  }

  /// Steps forward, turning back at either end (a user scrubbing back and forth).
  void Advance()
  {
    const int steps = this->View->GetNumberOfTimeSteps();
    int next = this->View->GetTimeStep() + this->Direction;
    if (next < 0 || next >= steps)
    {
      this->Direction = -this->Direction;
      next = this->View->GetTimeStep() + this->Direction;
    }
    this->View->SetTimeStep(next);
  }

  Run Scrub(bool pool, int every, int frames)
  {
    this->View->SetGPUPool(pool);
    this->View->SetTimeStep(0);
    this->Direction = 1;
    // Warm-up, as in steady playing: shaders compiled, the caches filled, and the process's heap
    // grown to what a window of steps takes (its first pass faults every page in fresh).
    const int warmUp = std::min(12, this->View->GetNumberOfTimeSteps()) * every + 4;
    for (int f = 0; f < warmUp; ++f)
    {
      if (f % every == 0)
        this->Advance();
      this->Frame();
    }
    Run run;
    this->GPU.Clear();
    int sinceChange = 0;
    bool waiting = false;
    for (int f = 0; f < frames; ++f)
    {
      if (f % every == 0)
      {
        this->Advance();
        sinceChange = 0;
        waiting = true;
      }
      run.FrameMs.push_back(this->Frame());
      ++sinceChange;
      if (pool)
      {
        vtkISRResidencyPool* residency = this->View->GetResidencyPool();
        run.UploadMsMax = std::max(run.UploadMsMax, residency->GetLastFrameMilliseconds());
        run.BudgetMB.push_back(residency->GetEffectiveFrameBudgetBytes() / 1048576.0);
      }
      run.FullFrames += this->View->IsShownInFull() ? 1 : 0;
      if (waiting && this->View->IsShownInFull())
      {
        run.FramesToFullRes = std::max(run.FramesToFullRes, sinceChange);
        waiting = false;
      }
    }
    if (waiting)
      run.FramesToFullRes = std::max(run.FramesToFullRes, frames); // never shown in full
    run.GPUp50Ms = this->GPU.GetTimes().GetPercentile(50);
    run.GPUp99Ms = this->GPU.GetTimes().GetPercentile(99);
    return run;
  }
};

/// What the first frame of a new mesh costs, by part, on the largest element of the last step:
/// VTK's stock mapper (build, upload and first draw in one frame) against vtkISRResidentMapper
/// (its build ahead of the frame, then its first draw). Each measured on a copy of the data that
/// no mapper has seen (VTK shares buffers of the same arrays between mappers).
void Breakdown(const isrBenchContext& context, const std::string& suite, Stage& stage)
{
  vtkISRSceneView* view = stage.View;
  view->SetGPUPool(false);
  view->SetTimeStep(view->GetNumberOfTimeSteps() - 1);
  view->Update();
  auto* output = view->GetReader()->GetOutput();
  vtkPolyData* largest = nullptr;
  for (unsigned int i = 0; i < output->GetNumberOfPartitionedDataSets(); ++i)
  {
    auto* data = vtkPolyData::SafeDownCast(output->GetPartitionedDataSet(i)->GetPartition(0));
    if (data && (!largest || data->GetNumberOfCells() > largest->GetNumberOfCells()))
      largest = data;
  }
  if (!largest)
    return;
  for (int e = 0; e < view->GetNumberOfElements(); ++e)
    view->GetElementActor(e)->SetVisibility(false);
  auto render = [&]
  {
    const auto start = Clock::now();
    stage.Window->Render();
    stage.Window->WaitForCompletion();
    return Ms(start);
  };
  render();
  const double megabytes =
    (largest->GetNumberOfPoints() * 24.0 + largest->GetNumberOfCells() * 12.0) / (1024.0 * 1024.0);
  context.Report(suite, "breakdown_mesh_mb", megabytes, "MB");

  for (const bool resident : { false, true })
  {
    vtkNew<vtkPolyData> copy;
    copy->DeepCopy(largest);
    vtkSmartPointer<vtkPolyDataMapper> mapper;
    if (resident)
      mapper = vtkSmartPointer<vtkISRResidentMapper>::New();
    else
      mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputData(copy);
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    stage.Renderer->AddActor(actor);
    double build = 0;
    if (resident)
    {
      actor->SetVisibility(false);
      render();
      stage.Window->MakeCurrent();
      const auto start = Clock::now();
      vtkISRResidentMapper::SafeDownCast(mapper)->PrepareBuffers(stage.Renderer, actor);
      stage.Window->WaitForCompletion();
      build = Ms(start);
      actor->SetVisibility(true);
    }
    const double first = render();
    std::vector<double> later;
    for (int i = 0; i < 3; ++i)
      later.push_back(render());
    std::sort(later.begin(), later.end());
    const std::string tag = resident ? "breakdown_isr_" : "breakdown_vtk_";
    if (resident)
    {
      context.Report(suite, tag + "build_ms", build, "ms");
      context.Report(suite, tag + "build_ms_per_mb", build / megabytes, "ms/MB");
      context.Report(suite, tag + "first_draw_extra_ms", first - later[1], "ms");
    }
    else
    {
      context.Report(suite, tag + "first_frame_extra_ms", first - later[1], "ms");
      context.Report(suite, tag + "first_frame_extra_ms_per_mb", (first - later[1]) / megabytes, "ms/MB");
    }
    stage.Renderer->RemoveActor(actor);
  }
}
}

int isrBenchScrub(const isrBenchContext& context)
{
  vtkISRHeapPolicy::KeepFreedMemory(); // as isr-viewer runs

  const std::string suite = "scrub";
  std::vector<isrPlotSeries> curves;
  std::vector<std::string> sizes{ "medium", "large" };
  if (!context.Size.empty())
    sizes = { context.Size };
  for (const auto& size : sizes)
  {
    isrBenchContext sized = context;
    sized.Size = size;
    const bool large = size == "large";
    const std::string path = isrBenchDemo(sized, large ? 12 : 24, "medium", true);
    const std::string prefix = size + "_";
    Stage stage;
    stage.Window->SetOffScreenRendering(1);
    stage.Window->SetMultiSamples(0);
    stage.Window->SetSize(1280, 720);
    stage.Renderer->SetBackground(1, 1, 1);
    stage.Window->AddRenderer(stage.Renderer);
    stage.View->SetRenderer(stage.Renderer);
    stage.GPU.Attach(stage.Renderer);
    stage.View->SetReaderSettings(0.0, 2, 2);
    stage.View->Open(path);
    stage.View->SetVariant("full");
    stage.View->SetAttribute("wss");
    stage.View->SetScalarBarVisible(false);

    const int frames = std::max(40, (large ? 12 : 20) * context.Repeats);
    for (const int every : { 10, 1 })
    {
      const Run off = stage.Scrub(false, every, frames);
      const Run on = stage.Scrub(true, every, frames);
      const std::string n = "_n" + std::to_string(every);
      for (const auto& [name, run] : { std::make_pair(std::string("pool_on"), &on), { "pool_off", &off } })
      {
        const double p50 = Percentile(run->FrameMs, 50);
        const std::string tag = prefix + name + n;
        context.Report(suite, tag + "_p50_ms", p50, "ms");
        context.Report(suite, tag + "_p95_ms", Percentile(run->FrameMs, 95), "ms");
        context.Report(suite, tag + "_p99_ms", Percentile(run->FrameMs, 99), "ms");
        context.Report(suite, tag + "_max_ms", Percentile(run->FrameMs, 100), "ms");
        context.Report(suite, tag + "_p99_over_p50", Percentile(run->FrameMs, 99) / p50, "ratio");
        context.Report(suite, tag + "_max_over_p50", Percentile(run->FrameMs, 100) / p50, "ratio");
        if (run->GPUp50Ms > 0)
        {
          context.Report(suite, tag + "_gpu_p50_ms", run->GPUp50Ms, "ms");
          context.Report(suite, tag + "_gpu_p99_ms", run->GPUp99Ms, "ms");
        }
      }
      if (every == 10)
      {
        const bool first = &size == &sizes.front();
        isrPlotSeries poolOn{ size + ", pool on", on.FrameMs, { 31, 119, 180 }, !first };
        isrPlotSeries poolOff{ size + ", pool off (plain VTK)", off.FrameMs, { 214, 39, 40 }, !first };
        curves.push_back(poolOn);
        curves.push_back(poolOff);
      }
      context.Report(suite, prefix + "frames_to_full_res" + n, on.FramesToFullRes, "frames");
      context.Report(suite, prefix + "full_res_fraction" + n, on.FullFrames / double(frames), "ratio");
      context.Report(suite, prefix + "pool_work_max_ms" + n, on.UploadMsMax, "ms");
      context.Report(suite, prefix + "upload_budget_p50_mb" + n, Percentile(on.BudgetMB, 50), "MB");
      if (every == 10 && &size == &sizes.front())
      {
        // The headline figures: N = 10, pool on, on the first scene size.
        const double p50 = Percentile(on.FrameMs, 50);
        context.Report(suite, "p50_ms", p50, "ms");
        context.Report(suite, "p95_ms", Percentile(on.FrameMs, 95), "ms");
        context.Report(suite, "p99_ms", Percentile(on.FrameMs, 99), "ms");
        context.Report(suite, "max_ms", Percentile(on.FrameMs, 100), "ms");
        context.Report(suite, "p99_over_p50", Percentile(on.FrameMs, 99) / p50, "ratio");
        context.Report(suite, "max_over_p50", Percentile(on.FrameMs, 100) / p50, "ratio");
        context.Report(
          suite, "p99_over_p50_pool_off", Percentile(off.FrameMs, 99) / Percentile(off.FrameMs, 50), "ratio");
        context.Report(suite, "frames_to_full_res", on.FramesToFullRes, "frames");
      }
    }
    Breakdown(sized, suite, stage);
    stage.GPU.Detach();
  }
  if (!context.ImageDirectory.empty())
    isrWritePercentilePlot(context.ImageDirectory + "/scrub.png",
      "isr bench scrub: 1280x720, camera turning, a new time step every 10 frames", curves);
  return 0;
}
