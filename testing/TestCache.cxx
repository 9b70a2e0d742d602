// vtkISRCache and vtkISRPrefetchPlan: LRU, budget, pins, LIFO service, cancellation, errors,
// and a multi-threaded stress test (run under ThreadSanitizer by ./test.sh --tsan).
#include "isrTestUtilities.h"

#include "vtkISRBinWriter.h"
#include "vtkISRCache.h"
#include "vtkISRPrefetchPlan.h"

#include <gtest/gtest.h>

#include <atomic>
#include <mutex>
#include <random>
#include <thread>

using isrTest::ScratchDirectory;

namespace
{
constexpr std::uint64_t ValuesPerFile = 4096; // 16 KiB of values + the header
constexpr std::uint64_t FileBytes = 256 + ValuesPerFile * 4;

/// Attribute files whose values all equal their index, so a test can check what it got.
std::vector<vtkISRCache::Request> MakeFiles(const ScratchDirectory& dir, int count)
{
  std::vector<vtkISRCache::Request> requests;
  for (int i = 0; i < count; ++i)
  {
    const std::vector<float> values(ValuesPerFile, static_cast<float>(i));
    const std::string path = dir / ("step" + std::to_string(i) + ".bin");
    vtkISRBinWriter::WriteAttribute(path, "a", values.data(), values.size());
    vtkISRCache::Request request;
    request.Id.TimeStep = i;
    request.Id.What = vtkISRCache::Kind::Attribute;
    request.Id.Attribute = 0;
    request.Path = path;
    requests.push_back(request);
  }
  return requests;
}

vtkISRCache::Options Budget(std::uint64_t files, int threads = 1, std::uint64_t throttle = 0)
{
  vtkISRCache::Options options;
  options.BudgetBytes = files * FileBytes;
  options.Threads = threads;
  options.ThrottleBytesPerSecond = throttle;
  return options;
}

/// Waits (without a time limit that could make the test flaky) until the IO thread works on a load.
void WaitUntilLoading(const vtkISRCache& cache)
{
  while (cache.GetStatistics().LoadsInFlight == 0)
    std::this_thread::yield();
}

/// Records completion order from IO-thread callbacks.
struct Recorder
{
  std::mutex Mutex;
  std::vector<int> Order;
  vtkISRCache::Callback Make()
  {
    return [this](const vtkISRCache::Key& key, bool ok)
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Order.push_back(ok ? key.TimeStep : -1 - key.TimeStep);
    };
  }
};
}

TEST(Cache, GetLoadsAndHits)
{
  ScratchDirectory dir;
  const auto files = MakeFiles(dir, 3);
  vtkISRCache cache(Budget(10));
  {
    auto pin = cache.Get(files[1]);
    ASSERT_TRUE(pin);
    EXPECT_EQ(pin.GetFile()->GetValues()[7], 1.0f);
  }
  auto again = cache.Get(files[1]);
  const auto stats = cache.GetStatistics();
  EXPECT_EQ(stats.Misses, 1u);
  EXPECT_EQ(stats.Hits, 1u);
  EXPECT_EQ(stats.Loads, 1u);
  EXPECT_EQ(stats.BytesRead, FileBytes);
  EXPECT_EQ(stats.ResidentBytes, FileBytes);
  EXPECT_EQ(stats.PinnedBytes, FileBytes);
  again.Reset();
  EXPECT_EQ(cache.GetStatistics().PinnedBytes, 0u);
}

TEST(Cache, LoadsFindTheArrayRangesWhenAsked)
{
  // A mesh large enough for Open() to check its floats on a second thread (from 4 MiB), loaded by
  // the IO threads: the ranges written there are read here after the load (ThreadSanitizer).
  ScratchDirectory dir;
  const std::uint64_t vertices = 200000;
  std::vector<float> positions(3 * vertices), normals(3 * vertices, 0.0f);
  for (std::uint64_t i = 0; i < vertices; ++i)
  {
    positions[3 * i] = static_cast<float>(i % 1000) - 500.0f;
    positions[3 * i + 1] = static_cast<float>(i / 1000);
    positions[3 * i + 2] = 1.0f;
    normals[3 * i + 2] = 1.0f;
  }
  isrTest::WriteTriplesMesh(dir / "mesh.bin", positions, normals);
  vtkISRCache::Request request;
  request.Id.What = vtkISRCache::Kind::Mesh;
  request.Path = dir / "mesh.bin";
  for (const bool ranges : { true, false })
  {
    vtkISRCache::Options options = Budget(1000, 2);
    options.ComputeRanges = ranges;
    vtkISRCache cache(options);
    cache.Prefetch({ request });
    auto pin = cache.Get(request);
    ASSERT_TRUE(pin);
    const auto& found = pin.GetFile()->GetRanges(vtkISRBinFormat::SlotPositions);
    ASSERT_EQ(found.Known, ranges);
    if (!ranges)
      continue;
    EXPECT_EQ(found.Component[0][0], -500.0);
    EXPECT_EQ(found.Component[0][1], 499.0);
    EXPECT_EQ(found.Component[1][1], static_cast<double>((vertices - 1) / 1000));
    EXPECT_EQ(found.Component[2][0], 1.0);
    EXPECT_EQ(pin.GetFile()->GetRanges(vtkISRBinFormat::SlotNormals).Magnitude[1], 1.0);
  }
}

TEST(Cache, EvictsLeastRecentlyUsedWithinBudget)
{
  ScratchDirectory dir;
  const auto files = MakeFiles(dir, 6);
  vtkISRCache cache(Budget(3));
  for (int i : { 0, 1, 2 })
    cache.Get(files[i]);
  cache.Get(files[0]); // 0 becomes the most recent: 1 is now the least recent
  cache.Get(files[3]);
  EXPECT_TRUE(cache.IsResident(files[0].Id));
  EXPECT_FALSE(cache.IsResident(files[1].Id));
  EXPECT_TRUE(cache.IsResident(files[2].Id));
  EXPECT_TRUE(cache.IsResident(files[3].Id));
  cache.Get(files[4]);
  EXPECT_FALSE(cache.IsResident(files[2].Id));
  const auto stats = cache.GetStatistics();
  EXPECT_EQ(stats.Evictions, 2u);
  EXPECT_LE(stats.PeakResidentBytes, 3 * FileBytes);
  EXPECT_EQ(stats.PeakOverBudgetBytes, 0u);
}

TEST(Cache, PinnedEntriesSurviveEviction)
{
  ScratchDirectory dir;
  const auto files = MakeFiles(dir, 8);
  vtkISRCache cache(Budget(2));
  auto pinned = cache.Get(files[0]);
  for (int i = 1; i < 8; ++i)
    cache.Get(files[i]);
  EXPECT_TRUE(cache.IsResident(files[0].Id));
  EXPECT_EQ(pinned.GetFile()->GetValues()[0], 0.0f);
  const auto stats = cache.GetStatistics();
  EXPECT_LE(stats.PeakResidentBytes, stats.BudgetBytes + FileBytes);
  EXPECT_EQ(stats.PeakOverBudgetBytes, 0u);
  // More pins than the budget holds: resident grows past the budget only by the pinned set.
  std::vector<vtkISRCache::Pin> pins;
  for (int i = 1; i < 5; ++i)
    pins.push_back(cache.Get(files[i]));
  const auto over = cache.GetStatistics();
  EXPECT_EQ(over.ResidentBytes, 5 * FileBytes);
  EXPECT_LE(over.ResidentBytes, over.BudgetBytes + over.PinnedBytes);
  pins.clear();
  pinned.Reset();
  cache.SetBudgetBytes(2 * FileBytes);
  EXPECT_LE(cache.GetStatistics().ResidentBytes, 2 * FileBytes);
}

TEST(Cache, ServesRequestsLastInFirstOut)
{
  ScratchDirectory dir;
  const auto files = MakeFiles(dir, 5);
  // One IO thread and a slow disk: the first load is still running while the others queue.
  vtkISRCache cache(Budget(10, 1, FileBytes * 10));
  Recorder recorder;
  EXPECT_FALSE(cache.TryGet(files[0], recorder.Make()));
  WaitUntilLoading(cache);
  for (int i = 1; i < 5; ++i)
    EXPECT_FALSE(cache.TryGet(files[i], recorder.Make()));
  cache.WaitIdle();
  EXPECT_EQ(recorder.Order, (std::vector<int>{ 0, 4, 3, 2, 1 }));
  for (int i = 0; i < 5; ++i)
    EXPECT_TRUE(cache.TryGet(files[i]));
}

TEST(Cache, StalePrefetchesAreCancelledBeforeTheyStart)
{
  ScratchDirectory dir;
  const auto files = MakeFiles(dir, 6);
  vtkISRCache cache(Budget(10, 1, FileBytes * 10));
  cache.Prefetch({ files[0], files[1], files[2], files[3] });
  WaitUntilLoading(cache);                // file 0 is loading
  cache.Prefetch({ files[3], files[5] }); // the user moved on
  cache.WaitIdle();
  EXPECT_TRUE(cache.IsResident(files[0].Id));
  EXPECT_FALSE(cache.IsResident(files[1].Id));
  EXPECT_FALSE(cache.IsResident(files[2].Id));
  EXPECT_TRUE(cache.IsResident(files[3].Id));
  EXPECT_TRUE(cache.IsResident(files[5].Id));
  EXPECT_EQ(cache.GetStatistics().CancelledPrefetches, 2u);
  // A blocking request jumps ahead of prefetches and counts them as hits once used.
  cache.Get(files[3]);
  EXPECT_EQ(cache.GetStatistics().PrefetchHits, 1u);
}

TEST(Cache, PrefetchNeverEvictsPinnedDataOrExceedsTheBudget)
{
  ScratchDirectory dir;
  const auto files = MakeFiles(dir, 6);
  vtkISRCache cache(Budget(2));
  auto a = cache.Get(files[0]);
  auto b = cache.Get(files[1]);
  cache.Prefetch({ files[2], files[3] });
  cache.WaitIdle();
  EXPECT_FALSE(cache.IsResident(files[2].Id));
  EXPECT_EQ(cache.GetStatistics().SkippedPrefetches, 2u);
  EXPECT_EQ(cache.GetStatistics().PeakOverBudgetBytes, 0u);
  // A blocking request still gets its data.
  auto c = cache.Get(files[2]);
  EXPECT_EQ(c.GetFile()->GetValues()[0], 2.0f);
}

TEST(Cache, LoadErrorsNameTheFileAndLeaveTheCacheUsable)
{
  ScratchDirectory dir;
  auto files = MakeFiles(dir, 2);
  vtkISRCache::Request missing = files[0];
  missing.Id.TimeStep = 99;
  missing.Path = dir / "missing.bin";
  try
  {
    vtkISRCache cache(Budget(4));
    EXPECT_THROW(cache.Get(missing), std::runtime_error);
    std::filesystem::resize_file(files[1].Path, 100);
    try
    {
      cache.Get(files[1]);
      FAIL() << "loaded a truncated file";
    }
    catch (const std::runtime_error& e)
    {
      EXPECT_NE(std::string(e.what()).find(files[1].Path), std::string::npos) << e.what();
    }
    Recorder recorder;
    cache.TryGet(missing, recorder.Make());
    cache.WaitIdle();
    EXPECT_EQ(recorder.Order, std::vector<int>{ -100 });
    EXPECT_EQ(cache.Get(files[0]).GetFile()->GetValues()[0], 0.0f);
    EXPECT_EQ(cache.GetStatistics().LoadErrors, 3u);
  }
  catch (const std::exception& e)
  {
    FAIL() << e.what();
  }
}

TEST(Cache, DestructionReleasesWaitersAndKeepsPinsValid)
{
  ScratchDirectory dir;
  const auto files = MakeFiles(dir, 4);
  vtkISRCache::Pin survivor;
  {
    vtkISRCache cache(Budget(10, 1, FileBytes * 5));
    survivor = cache.Get(files[0]);
    cache.Prefetch({ files[1], files[2], files[3] });
  } // queued loads are dropped, the running one finishes, threads join
  ASSERT_TRUE(survivor);
  EXPECT_EQ(survivor.GetFile()->GetValues()[100], 0.0f);
}

TEST(Cache, ManyThreadsRandomRequests)
{
  ScratchDirectory dir;
  const auto files = MakeFiles(dir, 24);
  vtkISRCache cache(Budget(6, 2));
  std::atomic<int> wrong{ 0 }, failures{ 0 };
  auto client = [&](unsigned seed)
  {
    std::mt19937 random(seed);
    std::vector<vtkISRCache::Pin> held;
    for (int i = 0; i < 2000; ++i)
    {
      const int pick = static_cast<int>(random() % files.size());
      try
      {
        switch (random() % 5)
        {
          case 0:
          case 1:
          {
            auto pin = cache.Get(files[pick]);
            if (pin.GetFile()->GetValues()[ValuesPerFile - 1] != static_cast<float>(pick))
              ++wrong;
            if (held.size() < 2)
              held.push_back(std::move(pin));
            break;
          }
          case 2:
            cache.TryGet(files[pick], [](const vtkISRCache::Key&, bool) {});
            break;
          case 3:
            cache.Prefetch(
              { files[pick], files[(pick + 1) % files.size()], files[(pick + 2) % files.size()] });
            break;
          default:
            if (!held.empty())
              held.erase(held.begin());
            break;
        }
      }
      catch (const std::exception&)
      {
        ++failures;
      }
    }
  };
  std::vector<std::thread> clients;
  for (unsigned t = 0; t < 4; ++t)
    clients.emplace_back(client, 1234 + t);
  for (auto& thread : clients)
    thread.join();
  cache.WaitIdle();
  const auto stats = cache.GetStatistics();
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(stats.PeakOverBudgetBytes, 0u);
  EXPECT_LE(stats.ResidentBytes, stats.BudgetBytes);
  EXPECT_EQ(stats.PinnedBytes, 0u);
  EXPECT_GT(stats.Hits, 0u);
  EXPECT_GT(stats.Evictions, 0u);
}

TEST(PrefetchPlan, WindowAndDirection)
{
  const std::uint64_t step = 100;
  // Plenty of room: the default window of 2 on each side.
  EXPECT_EQ(vtkISRPrefetchPlan::Plan(5, 0, 20, 2, step, 10000), (std::vector<int>{ 6, 4, 7, 3 }));
  // Playing forward: the next steps first, half the window behind.
  EXPECT_EQ(vtkISRPrefetchPlan::Plan(5, 1, 20, 2, step, 10000), (std::vector<int>{ 6, 7, 4 }));
  EXPECT_EQ(vtkISRPrefetchPlan::Plan(5, -1, 20, 4, step, 10000), (std::vector<int>{ 4, 3, 2, 1, 6, 7 }));
  // Clamped at the ends of the series.
  EXPECT_EQ(vtkISRPrefetchPlan::Plan(0, 1, 3, 2, step, 10000), (std::vector<int>{ 1, 2 }));
  EXPECT_EQ(vtkISRPrefetchPlan::Plan(19, 1, 20, 2, step, 10000), (std::vector<int>{ 18 }));
}

TEST(PrefetchPlan, ShrinksWhenFewerThanFiveStepsFit)
{
  EXPECT_EQ(vtkISRPrefetchPlan::EffectiveWindow(2, 100, 500), 2);
  EXPECT_EQ(vtkISRPrefetchPlan::EffectiveWindow(2, 100, 499), 1);
  EXPECT_EQ(vtkISRPrefetchPlan::EffectiveWindow(2, 100, 300), 1);
  EXPECT_EQ(vtkISRPrefetchPlan::EffectiveWindow(2, 100, 299), 0);
  EXPECT_EQ(vtkISRPrefetchPlan::EffectiveWindow(2, 100, 50), 0);
  EXPECT_EQ(vtkISRPrefetchPlan::EffectiveWindow(6, 100, 1000), 4);
  EXPECT_TRUE(vtkISRPrefetchPlan::Plan(5, 1, 20, 2, 100, 250).empty());
}
