// `isr bench soak`: random time step, variant, element and attribute changes on a demo scene with a
// small cache budget, through the same vtkISRSceneView the app uses; memory must stay inside the
// budget and not grow, and nothing may fail.
#include "isrBench.h"

#include "vtkISRCache.h"
#include "vtkISRDemoScene.h"
#include "vtkISRHeapPolicy.h"
#include "vtkISRMappedFile.h"
#include "vtkISRRandom.h"
#include "vtkISRResidencyPool.h"
#include "vtkISRScene.h"
#include "vtkISRSceneReader.h"
#include "vtkISRSceneView.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <fstream>
#include <malloc.h>
#include <stdexcept>
#include <string>

namespace
{
/// Resident set size in bytes (VmRSS), 0 when unknown.
double ResidentSetBytes()
{
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("VmRSS:", 0) == 0)
      return 1024.0 * std::stod(line.substr(6));
  return 0.0;
}

/// What the process uses, at one moment: RSS and, of it, what malloc has handed out (ours and
/// every library's, Mesa's included); the rest is code, Mesa's JIT and GL mappings, and freed
/// heap memory the heap policy keeps.
struct MemorySample
{
  double Rss = 0;
  double HeapInUse = 0;
  double HeapHeld = 0;   ///< obtained from the system by malloc, in use or free
  double BufferPool = 0; ///< of HeapInUse: the file buffers kept for reuse (vtkISRMappedFile)
  static MemorySample Now()
  {
    MemorySample sample;
    sample.BufferPool = static_cast<double>(vtkISRMappedFile::GetBufferPoolFreeBytes());
    sample.Rss = ResidentSetBytes();
    const struct mallinfo2 info = mallinfo2();
    sample.HeapInUse = static_cast<double>(info.uordblks + info.hblkhd);
    sample.HeapHeld = static_cast<double>(info.arena + info.hblkhd);
    return sample;
  }
};

/// The per-field medians of the samples taken between two fractions of the run: memory in use
/// goes up and down with what the cache and the pool hold at that moment (tens of MB), so single
/// samples would measure that, not growth.
MemorySample Median(const std::vector<std::pair<double, MemorySample>>& samples, double from, double to)
{
  std::vector<double> fields[4];
  for (const auto& [at, sample] : samples)
    if (at >= from && at <= to)
    {
      fields[0].push_back(sample.Rss);
      fields[1].push_back(sample.HeapInUse);
      fields[2].push_back(sample.HeapHeld);
      fields[3].push_back(sample.BufferPool);
    }
  double medians[4] = {};
  for (int f = 0; f < 4; ++f)
    if (!fields[f].empty())
    {
      std::nth_element(fields[f].begin(), fields[f].begin() + fields[f].size() / 2, fields[f].end());
      medians[f] = fields[f][fields[f].size() / 2];
    }
  MemorySample median;
  median.Rss = medians[0];
  median.HeapInUse = medians[1];
  median.HeapHeld = medians[2];
  median.BufferPool = medians[3];
  return median;
}

double GrowthPercent(double from, double to)
{
  return from > 0 ? 100.0 * (to - from) / from : 0.0;
}
}

int isrBenchSoak(const isrBenchContext& context)
{
  const std::string suite = "soak";
  const int changes = context.Changes > 0 ? context.Changes : 10000;
  // A frame every so many changes: the mappers and the GPU see the data, at a cost that keeps
  // 10,000 changes within minutes on a software renderer.
  const int renderEvery = 10;
  const int steps = 20;
  const std::string path = isrBenchDemo(context, steps, "medium", true);
  // About three time steps of one variant with its attributes: most changes evict.
  const vtkISRScene scene = vtkISRScene::Load(path);
  const double stepBytes = isrBenchStepBytes(scene, 0, steps - 1);
  const double budgetMB = 3.0 * stepBytes / (1024 * 1024);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(640, 360);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkISRSceneView> view;
  view->SetRenderer(renderer);
  view->SetReaderSettings(budgetMB, 2, 2);
  // As in isr-viewer: every change also goes through the residency pool, with its heap policy.
  view->SetGPUPool(context.Pool);
  if (context.Pool)
    vtkISRHeapPolicy::KeepFreedMemory();
  view->Open(path);
  std::shared_ptr<vtkISRCache> cache = view->GetReader()->GetCache();

  vtkISRRandom random{ 0x50A4 };
  auto below = [&](int n) { return static_cast<int>(random.Next() % static_cast<std::uint64_t>(n)); };
  const std::vector<std::string> variants = view->GetVariants();
  const std::vector<std::string> attributes = view->GetAttributes();
  const int elements = view->GetNumberOfElements();
  std::size_t errors = 0;
  double peakRatio = 0.0, poolPeakBytes = 0.0, poolPeakRatio = 0.0;
  // About 200 samples over the run, each with the fraction of the changes made.
  std::vector<std::pair<double, MemorySample>> samples;
  const int sampleEvery = std::max(1, changes / 200);
  for (int change = 0; change < changes; ++change)
  {
    const int kind = below(100);
    if (kind < 45)
      view->SetTimeStep(below(steps)); // a jump on the slider
    else if (kind < 70)
      view->SetTimeStep(std::min(steps - 1, view->GetTimeStep() + 1)); // playing
    else if (kind < 80)
      view->SetVariant(variants[below(static_cast<int>(variants.size()))]);
    else if (kind < 92)
    {
      const int element = below(elements);
      view->SetElementVisible(element, !view->GetElementVisible(element));
    }
    else
    {
      const int choice = below(static_cast<int>(attributes.size()) + 1);
      view->SetAttribute(choice == static_cast<int>(attributes.size()) ? std::string() : attributes[choice]);
    }
    try
    {
      view->Update();
      if (change % renderEvery == 0)
        window->Render();
    }
    catch (const std::exception&)
    {
      ++errors;
    }
    errors += view->GetErrors().size() + view->GetResidencyPool()->GetErrors().size();
    view->ClearErrors();
    view->GetResidencyPool()->ClearErrors();
    const auto stats = cache->GetStatistics();
    peakRatio = std::max(peakRatio,
      static_cast<double>(stats.ResidentBytes) / static_cast<double>(stats.BudgetBytes + stats.PinnedBytes));
    // isr-viewer returns the heap's free memory after two seconds without a frame; a user
    // makes such a pause now and then (here every 1000 changes).
    if (context.Pool && (change + 1) % 1000 == 0)
      vtkISRHeapPolicy::ReturnFreedMemory();
    const vtkISRUploadScheduler& scheduler = view->GetResidencyPool()->GetScheduler();
    poolPeakBytes = std::max(poolPeakBytes, static_cast<double>(scheduler.GetResidentBytes()));
    if (scheduler.GetCapacity() > 0)
      poolPeakRatio = std::max(poolPeakRatio,
        static_cast<double>(scheduler.GetResidentBytes()) / static_cast<double>(scheduler.GetCapacity()));
    if ((change + 1) % sampleEvery == 0)
      samples.emplace_back(static_cast<double>(change + 1) / changes, MemorySample::Now());
  }
  const auto stats = cache->GetStatistics();
  // The cache tracks the exact peak between samples too.
  if (stats.PeakOverBudgetBytes > 0)
    peakRatio = std::max(peakRatio, 1.0 + static_cast<double>(stats.PeakOverBudgetBytes) / stats.BudgetBytes);
  // Medians of the samples after 1-5 % (the scene open, its first frames done), 10-20 %
  // (warmed up), 45-55 % and the last 10 % of the changes.
  const MemorySample early = Median(samples, 0.01, 0.05), warm = Median(samples, 0.1, 0.2),
                     half = Median(samples, 0.45, 0.55), end = Median(samples, 0.9, 1.0);
  const double MB = 1024.0 * 1024.0;
  context.Report(suite, "changes", changes, "changes");
  context.Report(suite, "errors", static_cast<double>(errors + stats.LoadErrors), "errors");
  context.Report(suite, "budget_mb", budgetMB, "MB");
  context.Report(suite, "loads", static_cast<double>(stats.Loads), "files");
  context.Report(suite, "evictions", static_cast<double>(stats.Evictions), "entries");
  context.Report(suite, "peak_resident_over_budget", peakRatio, "ratio");
  context.Report(suite, "gpu_pool", context.Pool ? 1 : 0, "on");
  context.Report(suite, "pool_gpu_peak_mb", poolPeakBytes / MB, "MB");
  context.Report(suite, "pool_gpu_peak_over_capacity", poolPeakRatio, "ratio");
  context.Report(suite, "rss_after_1pct_mb", early.Rss / MB, "MB");
  context.Report(suite, "rss_after_warmup_mb", warm.Rss / MB, "MB");
  context.Report(suite, "rss_end_mb", end.Rss / MB, "MB");
  // From 1 % of the changes to the end, and from 10 % (late: flat is the goal) and 50 %.
  context.Report(suite, "rss_growth_pct", GrowthPercent(early.Rss, end.Rss), "%");
  context.Report(suite, "rss_growth_pct_late", GrowthPercent(warm.Rss, end.Rss), "%");
  context.Report(suite, "rss_growth_pct_second_half", GrowthPercent(half.Rss, end.Rss), "%");
  // Where the late growth is: malloc'ed and in use, held by malloc but free, or outside malloc.
  context.Report(suite, "heap_in_use_growth_mb_late", (end.HeapInUse - warm.HeapInUse) / MB, "MB");
  context.Report(suite, "buffer_pool_growth_mb_late", (end.BufferPool - warm.BufferPool) / MB, "MB");
  context.Report(suite, "buffer_pool_end_mb", end.BufferPool / MB, "MB");
  context.Report(suite, "heap_free_growth_mb_late",
    ((end.HeapHeld - end.HeapInUse) - (warm.HeapHeld - warm.HeapInUse)) / MB, "MB");
  context.Report(
    suite, "non_heap_growth_mb_late", ((end.Rss - end.HeapHeld) - (warm.Rss - warm.HeapHeld)) / MB, "MB");
  return errors == 0 ? 0 : 1;
}
