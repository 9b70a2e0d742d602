// The residency pool's decisions without OpenGL: budget per frame, priorities, cancellation, LRU.
#include "vtkISRUploadBudget.h"
#include "vtkISRUploadScheduler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

namespace
{
using Scheduler = vtkISRUploadScheduler;
constexpr std::uint64_t MB = 1 << 20;

std::vector<Scheduler::Piece> Pieces(int count, std::uint64_t bytes)
{
  std::vector<Scheduler::Piece> pieces;
  for (int i = 0; i < count; ++i)
    pieces.push_back({ i % 2, i / 2, bytes });
  return pieces;
}

std::uint64_t BytesOf(const std::vector<Scheduler::PieceId>& plan, std::uint64_t pieceBytes)
{
  return plan.size() * pieceBytes;
}

/// Plans and uploads frames until nothing is planned; returns the number of frames.
int UploadAll(Scheduler& scheduler, int urgent = -1)
{
  int frames = 0;
  for (auto plan = scheduler.Plan(urgent); !plan.empty(); plan = scheduler.Plan(urgent), ++frames)
    for (const auto& id : plan)
      scheduler.MarkUploaded(id);
  return frames;
}
}

TEST(UploadScheduler, EveryFrameStaysWithinTheBudget)
{
  Scheduler scheduler;
  scheduler.SetFrameBudget(5 * MB / 2);
  scheduler.SetWanted({ 4, 5, 3 });
  for (const int step : { 4, 5, 3 })
    ASSERT_TRUE(scheduler.Offer(step, Pieces(4, MB)));
  std::vector<int> order;
  int frames = 0;
  for (auto plan = scheduler.Plan(); !plan.empty(); plan = scheduler.Plan(), ++frames)
  {
    EXPECT_LE(BytesOf(plan, MB), 5 * MB / 2);
    EXPECT_EQ(plan.size(), 2u) << "two 1 MB pieces fit in 2.5 MB, three do not";
    for (const auto& id : plan)
    {
      scheduler.MarkUploaded(id);
      if (order.empty() || order.back() != id.TimeStep)
        order.push_back(id.TimeStep);
    }
  }
  EXPECT_EQ(frames, 6); // 12 pieces, two per frame
  EXPECT_EQ(order, (std::vector<int>{ 4, 5, 3 })) << "steps in the order they are wanted";
  for (const int step : { 3, 4, 5 })
    EXPECT_TRUE(scheduler.IsResident(step));
  EXPECT_EQ(scheduler.GetResidentBytes(), 12 * MB);
  EXPECT_EQ(scheduler.GetStatistics().CompletedSteps, 3u);
}

TEST(UploadScheduler, APieceLargerThanTheBudgetGoesAlone)
{
  Scheduler scheduler;
  scheduler.SetFrameBudget(MB);
  scheduler.SetWanted({ 0 });
  scheduler.Offer(0, Pieces(2, 3 * MB));
  EXPECT_EQ(scheduler.Plan().size(), 1u);
}

TEST(UploadScheduler, TheUrgentStepGoesWholeAndFirst)
{
  Scheduler scheduler;
  scheduler.SetFrameBudget(MB);
  scheduler.SetWanted({ 7, 8 });
  scheduler.Offer(8, Pieces(2, MB));
  scheduler.Offer(7, Pieces(6, MB));
  const auto plan = scheduler.Plan(7);
  ASSERT_EQ(plan.size(), 6u) << "shown now with nothing to stand in for it: the whole step";
  for (const auto& id : plan)
    EXPECT_EQ(id.TimeStep, 7);
}

TEST(UploadScheduler, AStartedStepIsFinishedBeforeAnotherStarts)
{
  Scheduler scheduler;
  scheduler.SetFrameBudget(2 * MB);
  scheduler.SetWanted({ 1, 2 });
  scheduler.Offer(1, Pieces(4, MB));
  scheduler.Offer(2, Pieces(4, MB));
  for (const auto& id : scheduler.Plan())
    scheduler.MarkUploaded(id);
  EXPECT_EQ(scheduler.GetState(1), Scheduler::State::Uploading);
  // Step 2 becomes the most wanted, but step 1 is half on the GPU: finishing it is worth more.
  scheduler.SetWanted({ 2, 1 });
  const auto plan = scheduler.Plan();
  ASSERT_EQ(plan.size(), 2u);
  EXPECT_EQ(plan[0].TimeStep, 1);
  EXPECT_EQ(plan[1].TimeStep, 1);
}

TEST(UploadScheduler, AStaleUploadIsCancelledAndNeverCompleted)
{
  Scheduler scheduler;
  scheduler.SetFrameBudget(MB);
  scheduler.SetWanted({ 0, 1 });
  scheduler.Offer(0, Pieces(1, MB));
  scheduler.Offer(1, Pieces(3, MB));
  UploadAll(scheduler); // nothing is left over, so plan step by step below
  EXPECT_TRUE(scheduler.IsResident(1));

  scheduler.SetWanted({ 10, 11 });
  scheduler.Offer(10, Pieces(1, MB));
  scheduler.Offer(11, Pieces(3, MB));
  for (int frame = 0; frame < 2; ++frame)
    for (const auto& id : scheduler.Plan())
      scheduler.MarkUploaded(id);
  ASSERT_EQ(scheduler.GetState(11), Scheduler::State::Uploading);
  scheduler.TakeReleases();

  // The user jumped away: step 11 is no longer wanted while one of its pieces is on the GPU.
  scheduler.SetWanted({ 20 });
  EXPECT_EQ(scheduler.GetState(11), Scheduler::State::Unknown);
  const auto released = scheduler.TakeReleases();
  ASSERT_EQ(released.size(), 1u);
  EXPECT_EQ(released[0].TimeStep, 11);
  EXPECT_EQ(scheduler.GetStatistics().CancelledSteps, 1u);
  // A late completion of the cancelled upload changes nothing.
  scheduler.MarkUploaded({ 11, 1, 0 });
  EXPECT_EQ(scheduler.GetState(11), Scheduler::State::Unknown);
  EXPECT_TRUE(scheduler.Plan().empty());
  // Resident steps are not cancelled by going out of the wanted set: they wait for reuse.
  EXPECT_TRUE(scheduler.IsResident(1));
  EXPECT_TRUE(scheduler.IsResident(10));
}

TEST(UploadScheduler, AStepWhoseCpuDataWasEvictedIsCancelled)
{
  Scheduler scheduler;
  scheduler.SetFrameBudget(MB);
  scheduler.SetWanted({ 3, 4 });
  scheduler.Offer(3, Pieces(1, MB));
  scheduler.Offer(4, Pieces(2, MB));
  for (const auto& id : scheduler.Plan())
    scheduler.MarkUploaded(id);
  ASSERT_TRUE(scheduler.IsResident(3));
  ASSERT_EQ(scheduler.GetState(4), Scheduler::State::Pending);
  scheduler.Cancel(4);
  scheduler.Cancel(3); // complete buffers do not need their CPU data any more
  EXPECT_EQ(scheduler.GetState(4), Scheduler::State::Unknown);
  EXPECT_TRUE(scheduler.IsResident(3));
  EXPECT_EQ(scheduler.GetStatistics().CancelledSteps, 1u);
  EXPECT_TRUE(scheduler.Plan().empty()) << "a cancelled step is not uploaded";
  // Offered again once its data is back in memory, it uploads.
  EXPECT_TRUE(scheduler.Offer(4, Pieces(2, MB)));
  EXPECT_EQ(scheduler.Plan().size(), 1u);
}

TEST(UploadScheduler, AResidentStepWhoseFilesChangedIsForgottenAndUploadedAgain)
{
  Scheduler scheduler;
  scheduler.SetWanted({ 3, 4 });
  scheduler.Offer(3, Pieces(2, MB));
  scheduler.Offer(4, Pieces(2, MB));
  UploadAll(scheduler);
  ASSERT_TRUE(scheduler.IsResident(3));
  scheduler.TakeReleases();
  scheduler.Forget(3);
  EXPECT_EQ(scheduler.GetState(3), Scheduler::State::Unknown);
  EXPECT_TRUE(scheduler.IsResident(4));
  EXPECT_EQ(scheduler.GetResidentBytes(), 2 * MB);
  const auto releases = scheduler.TakeReleases();
  ASSERT_EQ(releases.size(), 2u) << "every buffer of the old data is released";
  EXPECT_TRUE(std::all_of(releases.begin(), releases.end(), [](const auto& id) { return id.TimeStep == 3; }));
  EXPECT_EQ(scheduler.GetStatistics().ForgottenSteps, 1u);
  scheduler.Forget(7); // unknown: nothing happens
  EXPECT_EQ(scheduler.GetStatistics().ForgottenSteps, 1u);
  EXPECT_TRUE(scheduler.Offer(3, Pieces(2, MB)));
  EXPECT_EQ(UploadAll(scheduler), 1);
  EXPECT_TRUE(scheduler.IsResident(3));
}

TEST(UploadScheduler, LeastRecentlyDrawnUnwantedStepsMakeRoom)
{
  Scheduler scheduler;
  scheduler.SetCapacity(3 * MB);
  auto show = [&](int step)
  {
    scheduler.SetWanted({ step });
    scheduler.Offer(step, Pieces(1, MB));
    UploadAll(scheduler);
    scheduler.Touch(step);
  };
  show(0);
  show(1);
  show(2);
  show(0); // drawn again: now step 1 is the least recently drawn
  EXPECT_EQ(scheduler.GetStatistics().ReusedSteps, 1u);
  EXPECT_EQ(scheduler.GetStatistics().UploadedPieces, 3u) << "step 0 was still resident";
  show(3);
  EXPECT_FALSE(scheduler.IsResident(1));
  EXPECT_TRUE(scheduler.IsResident(0));
  EXPECT_TRUE(scheduler.IsResident(2));
  EXPECT_TRUE(scheduler.IsResident(3));
  EXPECT_EQ(scheduler.GetStatistics().EvictedSteps, 1u);
  const auto released = scheduler.TakeReleases();
  ASSERT_EQ(released.size(), 1u);
  EXPECT_EQ(released[0].TimeStep, 1);
  EXPECT_LE(scheduler.GetResidentBytes(), 3 * MB);
}

TEST(UploadScheduler, WantedStepsAreNotEvictedForLessWantedOnes)
{
  Scheduler scheduler;
  scheduler.SetCapacity(2 * MB);
  scheduler.SetWanted({ 5, 6, 7 });
  for (const int step : { 5, 6, 7 })
    scheduler.Offer(step, Pieces(1, MB));
  UploadAll(scheduler);
  EXPECT_TRUE(scheduler.IsResident(5));
  EXPECT_TRUE(scheduler.IsResident(6));
  EXPECT_EQ(scheduler.GetState(7), Scheduler::State::Pending) << "fewer neighbours when memory is short";
  EXPECT_EQ(scheduler.GetStatistics().EvictedSteps, 0u);
  // The urgent step is shown now: it goes even when nothing can be evicted.
  EXPECT_EQ(scheduler.Plan(7).size(), 1u);
}

TEST(UploadScheduler, OffersOfUnwantedOrKnownStepsAreRefused)
{
  Scheduler scheduler;
  scheduler.SetWanted({ 1 });
  EXPECT_FALSE(scheduler.Offer(2, Pieces(1, MB)));
  EXPECT_TRUE(scheduler.Offer(1, Pieces(1, MB)));
  EXPECT_FALSE(scheduler.Offer(1, Pieces(1, MB)));
  EXPECT_EQ(scheduler.GetStepBytes(1), MB);
  EXPECT_EQ(scheduler.GetStepBytes(2), 0u);
}

TEST(UploadScheduler, ResetReleasesEveryUploadedPiece)
{
  Scheduler scheduler;
  scheduler.SetWanted({ 0, 1 });
  scheduler.Offer(0, Pieces(2, MB));
  scheduler.Offer(1, Pieces(2, MB));
  UploadAll(scheduler);
  scheduler.TakeReleases();
  scheduler.Reset();
  EXPECT_EQ(scheduler.TakeReleases().size(), 4u);
  EXPECT_EQ(scheduler.GetResidentBytes(), 0u);
  EXPECT_TRUE(scheduler.GetKnownSteps().empty());
}

TEST(UploadBudget, SpreadsAStepOverTheFramesBetweenStepChanges)
{
  vtkISRUploadBudget budget;
  constexpr std::uint64_t step = 60 * MB;
  EXPECT_EQ(budget.Budget(step, MB, 1000 * MB, 0.3), 10 * MB) << "10 frames a step before any change";
  for (int change = 0; change < 20; ++change)
  {
    for (int frame = 0; frame < 5; ++frame)
      budget.AddFrame(0.0, 40.0, 0);
    budget.StepChanged();
  }
  EXPECT_NEAR(budget.GetFramesPerStep(), 5.0, 1e-6);
  EXPECT_EQ(budget.Budget(step, MB, 1000 * MB, 0.3), 20 * MB) << "a step in 60 % of 5 frames";
  EXPECT_EQ(budget.Budget(step, MB, 8 * MB, 0.3), 8 * MB) << "the cap";
  EXPECT_EQ(budget.Budget(MB / 10, MB, 8 * MB, 0.3), MB) << "the minimum";
}

TEST(UploadBudget, UploadsAddAtMostTheirShareOfAnOrdinaryFrame)
{
  vtkISRUploadBudget budget;
  for (int frame = 0; frame < 15; ++frame)
    budget.AddFrame(0.1, 40.0, 0);
  EXPECT_DOUBLE_EQ(budget.GetOrdinaryFrameMs(), 40.0);
  // 4 MiB made a frame 8 ms longer: 2 ms per MiB, so 30 % of 40 ms buys 6 MiB.
  budget.AddFrame(3.0, 45.0, 4 * MB);
  EXPECT_NEAR(budget.GetMsPerMiB(), 2.0, 1e-9);
  EXPECT_EQ(budget.Budget(1000 * MB, MB, 1000 * MB, 0.3), 6 * MB);
  budget.Clear();
  EXPECT_EQ(budget.GetOrdinaryFrameMs(), 0.0);
}
