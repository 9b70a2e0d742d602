// The analyses as isr-viewer runs them: point histories and the vessel's quantities on worker
// threads through the reader's cache while the window's thread reads and prefetches steps of the
// same scene (run under ThreadSanitizer by test.sh).
#include "isrTestUtilities.h"

#include "vtkISRCache.h"
#include "vtkISRDemoScene.h"
#include "vtkISRPointHistory.h"
#include "vtkISRScene.h"
#include "vtkISRSceneRequests.h"
#include "vtkISRVesselQuantities.h"

#include <gtest/gtest.h>

#include <thread>

TEST(AnalysisThreads, HistoriesAndQuantitiesOnWorkersShareTheCacheWithAReaderAndAgreeWithASerialRun)
{
  isrTest::ScratchDirectory scratch;
  vtkISRDemoScene::Options options;
  options.TimeSteps = 6;
  options.Threads = 2;
  const vtkISRScene scene = vtkISRScene::Load(vtkISRDemoScene::Generate(scratch / "demo", options));
  vtkISRPointHistory::Query history;
  history.Point = { { 0.0, 1.2, 8.0 } };
  history.Attribute = scene.FindAttribute("wss");
  history.Elements = vtkISRPointHistory::ElementsWith(scene, history.Attribute);
  vtkISRVesselQuantities::Query quantities;
  quantities.Sections = 40;

  // The serial answers, each on a cache of its own.
  std::vector<std::string> errors;
  vtkISRCache alone;
  const auto expectedHistory = vtkISRPointHistory::Compute(alone, scene, history, errors);
  const auto expectedQuantities = vtkISRVesselQuantities::Compute(alone, scene, quantities, errors);
  ASSERT_TRUE(errors.empty());

  // A small budget, so that the threads' loads evict each other's steps.
  vtkISRCache shared;
  shared.SetBudgetBytes(8u << 20);
  std::vector<vtkISRPointHistory::Row> rows[2];
  vtkISRVesselQuantities::Result result;
  std::vector<std::string> threadErrors[3];
  std::thread pins[2];
  for (int p = 0; p < 2; ++p)
    pins[p] =
      std::thread([&, p] { rows[p] = vtkISRPointHistory::Compute(shared, scene, history, threadErrors[p]); });
  std::thread measure(
    [&] { result = vtkISRVesselQuantities::Compute(shared, scene, quantities, threadErrors[2]); });
  // The window's thread meanwhile: the reader playing the series twice, prefetching ahead.
  const int steps = static_cast<int>(scene.TimeSteps.size());
  for (int frame = 0; frame < 2 * steps; ++frame)
  {
    const int t = frame % steps;
    for (const auto& request : vtkISRSceneRequests::ForElement(scene, 0, 1, t, false, {}))
      shared.Get(request);
    shared.Prefetch(vtkISRSceneRequests::ForElement(scene, 0, 1, (t + 1) % steps, false, {}));
  }
  for (auto& pin : pins)
    pin.join();
  measure.join();
  for (const auto& e : threadErrors)
    EXPECT_TRUE(e.empty()) << e.front();
  for (const auto& own : rows)
  {
    ASSERT_EQ(own.size(), expectedHistory.size());
    for (std::size_t t = 0; t < own.size(); ++t)
      EXPECT_EQ(own[t].Value, expectedHistory[t].Value) << "step " << t;
  }
  ASSERT_EQ(result.Steps.size(), expectedQuantities.Steps.size());
  for (std::size_t t = 0; t < result.Steps.size(); ++t)
  {
    EXPECT_EQ(result.Steps[t].LumenVolume, expectedQuantities.Steps[t].LumenVolume) << "step " << t;
    EXPECT_EQ(result.Steps[t].NeointimaVolume, expectedQuantities.Steps[t].NeointimaVolume) << "step " << t;
  }
}
