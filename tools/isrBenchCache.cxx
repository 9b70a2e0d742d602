// `isr bench cache`: opening a 1000-step scene, and stepping through time with and without prefetch
// on a simulated 200 MB/s disk.
#include "isrBench.h"

#include "vtkISRCache.h"
#include "vtkISRDemoScene.h"
#include "vtkISRMappedFile.h"
#include "vtkISRScene.h"
#include "vtkISRSceneReader.h"

#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace
{
using Clock = std::chrono::steady_clock;

/// A scene file of `steps` time steps and four elements with cached limits and no mesh files:
/// opening it must not need them.
std::string WriteLargeSceneFile(const std::string& directory, int steps)
{
  vtkISRScene scene;
  scene.Name = "1000 steps";
  scene.Variants = { "full", "clipped" };
  for (const char* name : { "stent", "lumen", "media", "adventitia" })
    scene.Elements.push_back({ name, { { 0.8, 0.8, 0.8 } }, 0.3, 30.0 });
  for (int t = 0; t < steps; ++t)
    scene.TimeSteps.push_back({ t, 0.5 * t });
  vtkISRScene::Attribute wss;
  wss.Name = "wss";
  wss.HasRange = true;
  wss.Range = { { 0.1, 8.0 } };
  scene.Attributes = { wss };
  scene.MeshPattern = "{variant}/{element}/{element}_{timestep:04}.bin";
  scene.ProxyPattern = "{variant}/{element}/{element}_{timestep:04}.proxy.bin";
  scene.ResetLimits();
  for (int v = 0; v < 2; ++v)
    for (int e = 0; e < 4; ++e)
      for (int t = 0; t < steps; ++t)
      {
        vtkISRScene::Limits limits;
        limits.Bounds = { { -2.0 - 0.001 * t, 2.0, -2.0, 2.0, 0.0, 16.0 + e } };
        limits.Vertices = 100000 + 7 * t;
        limits.Triangles = 200000 + 13 * t;
        scene.SetLimits(v, e, t, limits);
      }
  const std::string path = directory + "/steps1000.isr";
  scene.Save(path);
  return path;
}

struct SteppingResult
{
  double MedianStepMs = 0;
  double HitRate = 0;
  double PeakOverBudget = 0;
};

SteppingResult StepThrough(const std::string& scenePath, bool prefetch, double budgetMB, double throttleMB)
{
  const vtkISRScene scene = vtkISRScene::Load(scenePath);
  vtkNew<vtkISRSceneReader> reader;
  reader->SetFileName(scenePath.c_str());
  reader->SetPrefetch(prefetch);
  reader->SetCacheBudgetMB(budgetMB);
  reader->SetThrottleMBPerSecond(throttleMB);
  reader->UpdateInformation();
  std::vector<double> stepMs;
  std::shared_ptr<vtkISRCache> cache;
  for (int t = 0; t < static_cast<int>(scene.TimeSteps.size()); ++t)
  {
    const auto start = Clock::now();
    reader->UpdateInformation();
    reader->GetOutputInformation(0)->Set(
      vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), scene.TimeSteps[t].Time);
    reader->Update();
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
    if (t == 0)
    {
      cache = reader->GetCache();
      cache->ResetStatistics(); // the first step is a cold start either way
    }
    else
      stepMs.push_back(ms);
    // One step per 200 ms, as a user playing the series.
    std::this_thread::sleep_until(start + std::chrono::milliseconds(200));
  }
  const auto stats = cache->GetStatistics();
  SteppingResult result;
  std::sort(stepMs.begin(), stepMs.end());
  result.MedianStepMs = stepMs[stepMs.size() / 2];
  const double requests = static_cast<double>(stats.Hits + stats.Misses);
  result.HitRate = requests > 0 ? static_cast<double>(stats.PrefetchHits) / requests : 0.0;
  result.PeakOverBudget =
    static_cast<double>(stats.PeakResidentBytes) / static_cast<double>(stats.BudgetBytes);
  return result;
}
}

int isrBenchCache(const isrBenchContext& context)
{
  const std::string suite = "cache";
  const std::string bigScene = WriteLargeSceneFile(context.WorkDirectory, 1000);
  std::uint64_t opened = 0;
  const double openMs = isrMedianMs(context.Repeats,
    [&]()
    {
      const std::uint64_t before = vtkISRMappedFile::GetOpenCount();
      vtkNew<vtkISRSceneReader> reader;
      reader->SetFileName(bigScene.c_str());
      reader->UpdateInformation();
      if (reader->GetOutputInformation(0)->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()) != 1000)
        throw std::runtime_error(bigScene + ": the reader did not report 1000 time steps");
      opened = vtkISRMappedFile::GetOpenCount() - before;
    });
  context.Report(suite, "open_ms_1000_steps", openMs, "ms");
  context.Report(suite, "mesh_files_opened_on_open", static_cast<double>(opened), "files");

  const std::string scenePath = isrBenchDemo(context, 16, "medium", true);
  // A budget of about six time steps of the full variant: eviction happens, the window still fits.
  const vtkISRScene scene = vtkISRScene::Load(scenePath);
  const double stepBytes = isrBenchStepBytes(scene, 0, 0);
  const double budgetMB = 6.5 * stepBytes / (1024 * 1024);
  const double throttleMB = 200.0;
  const SteppingResult with = StepThrough(scenePath, true, budgetMB, throttleMB);
  const SteppingResult without = StepThrough(scenePath, false, budgetMB, throttleMB);
  context.Report(suite, "step_mb", stepBytes / (1024 * 1024), "MB");
  context.Report(suite, "step_ms_prefetch", with.MedianStepMs, "ms");
  context.Report(suite, "step_ms_no_prefetch", without.MedianStepMs, "ms");
  context.Report(suite, "prefetch_speedup", without.MedianStepMs / std::max(with.MedianStepMs, 1e-3), "x");
  context.Report(suite, "prefetch_hit_rate", with.HitRate, "ratio");
  context.Report(
    suite, "peak_resident_over_budget", std::max(with.PeakOverBudget, without.PeakOverBudget), "ratio");
  return 0;
}
