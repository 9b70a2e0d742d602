// `isr bench soak`: random time step, variant, element and attribute changes on a demo scene with a
// small cache budget, through the same vtkISRSceneView the app uses; memory must stay inside the
// budget and not grow, and nothing may fail.
#include "isrBench.h"

#include "vtkISRCache.h"
#include "vtkISRDemoScene.h"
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
  view->SetGPUPool(true); // as in isr-viewer: every change also goes through the residency pool
  view->Open(path);
  std::shared_ptr<vtkISRCache> cache = view->GetReader()->GetCache();

  vtkISRRandom random{ 0x50A4 };
  auto below = [&](int n) { return static_cast<int>(random.Next() % static_cast<std::uint64_t>(n)); };
  const std::vector<std::string> variants = view->GetVariants();
  const std::vector<std::string> attributes = view->GetAttributes();
  const int elements = view->GetNumberOfElements();
  std::size_t errors = 0;
  double peakRatio = 0.0, warmRss = 0.0;
  const int warmUp = std::max(1, changes / 10);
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
    if (change + 1 == warmUp)
      warmRss = ResidentSetBytes();
  }
  const auto stats = cache->GetStatistics();
  // The cache tracks the exact peak between samples too.
  if (stats.PeakOverBudgetBytes > 0)
    peakRatio = std::max(peakRatio, 1.0 + static_cast<double>(stats.PeakOverBudgetBytes) / stats.BudgetBytes);
  const double endRss = ResidentSetBytes();
  context.Report(suite, "changes", changes, "changes");
  context.Report(suite, "errors", static_cast<double>(errors + stats.LoadErrors), "errors");
  context.Report(suite, "budget_mb", budgetMB, "MB");
  context.Report(suite, "loads", static_cast<double>(stats.Loads), "files");
  context.Report(suite, "evictions", static_cast<double>(stats.Evictions), "entries");
  context.Report(suite, "peak_resident_over_budget", peakRatio, "ratio");
  context.Report(suite, "rss_after_warmup_mb", warmRss / (1024 * 1024), "MB");
  context.Report(suite, "rss_end_mb", endRss / (1024 * 1024), "MB");
  context.Report(suite, "rss_growth_pct", warmRss > 0 ? 100.0 * (endRss - warmRss) / warmRss : 0.0, "%");
  return errors == 0 ? 0 : 1;
}
