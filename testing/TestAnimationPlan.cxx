// vtkISRAnimationPlan: which time steps and camera turns an animation export draws.
#include "vtkISRAnimationPlan.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace
{
using vtkISRAnimationPlan::Frames;
using vtkISRAnimationPlan::ParseRange;
using vtkISRAnimationPlan::Range;

Range Parsed(const std::string& text)
{
  Range range;
  const std::string error = ParseRange(text, range);
  EXPECT_EQ(error, "") << text;
  return range;
}

std::vector<int> Steps(const std::vector<vtkISRAnimationPlan::Frame>& frames)
{
  std::vector<int> steps;
  for (const auto& frame : frames)
    steps.push_back(frame.TimeStep);
  return steps;
}

// ISR3D-like indices: not positions, with gaps.
const std::vector<long long> Indices = { 0, 500, 1000, 1500, 2000, 2500 };
}

TEST(AnimationPlan, WithoutARangeEveryStepIsDrawnInOrder)
{
  EXPECT_EQ(Steps(Frames(Indices, Range(), 0.0)), (std::vector<int>{ 0, 1, 2, 3, 4, 5 }));
}

TEST(AnimationPlan, FirstAndLastAreTheScenesOwnIndicesAndIncluded)
{
  EXPECT_EQ(Steps(Frames(Indices, Parsed("500:2000"), 0.0)), (std::vector<int>{ 1, 2, 3, 4 }));
  EXPECT_EQ(Steps(Frames(Indices, Parsed("1000:1000"), 0.0)), (std::vector<int>{ 2 }));
}

TEST(AnimationPlan, AnEmptyEndIsTheFirstOrTheLastStep)
{
  EXPECT_EQ(Steps(Frames(Indices, Parsed(":1000"), 0.0)), (std::vector<int>{ 0, 1, 2 }));
  EXPECT_EQ(Steps(Frames(Indices, Parsed("1500:"), 0.0)), (std::vector<int>{ 3, 4, 5 }));
  EXPECT_EQ(Steps(Frames(Indices, Parsed(":"), 0.0)).size(), 6u);
}

TEST(AnimationPlan, AStrideTakesEveryNthStepFromFirstAndLastOnlyWhenItLandsOnIt)
{
  EXPECT_EQ(Steps(Frames(Indices, Parsed("0:2500:2"), 0.0)), (std::vector<int>{ 0, 2, 4 }));
  EXPECT_EQ(Steps(Frames(Indices, Parsed("500::2"), 0.0)), (std::vector<int>{ 1, 3, 5 }));
  EXPECT_EQ(Steps(Frames(Indices, Parsed("::10"), 0.0)), (std::vector<int>{ 0 }));
}

TEST(AnimationPlan, AnOrbitTurnsByEqualStepsAndLoopsWithoutARepeatedFrame)
{
  const auto frames = Frames(Indices, Range(), 360.0);
  ASSERT_EQ(frames.size(), 6u);
  for (std::size_t k = 0; k < frames.size(); ++k)
    EXPECT_DOUBLE_EQ(frames[k].Azimuth, 60.0 * k);
  EXPECT_DOUBLE_EQ(Frames(Indices, Parsed("0:0"), 90.0)[0].Azimuth, 0.0);
  EXPECT_DOUBLE_EQ(Frames(Indices, Range(), -120.0)[3].Azimuth, -60.0);
}

TEST(AnimationPlan, BadSyntaxIsRefusedSayingWhatIsWrong)
{
  const std::vector<std::pair<std::string, std::string>> cases = { { "5", "a colon is missing" },
    { "a:5", "FIRST is not an integer" }, { "0:b", "LAST is not an integer" },
    { "0:5:0", "STEP is not an integer >= 1" }, { "0:5:-2", "STEP is not an integer >= 1" },
    { "0:5:x", "STEP is not an integer >= 1" }, { "9:3", "FIRST 9 comes after LAST 3" } };
  for (const auto& [text, expected] : cases)
  {
    Range range;
    range.Stride = 7;
    const std::string error = ParseRange(text, range);
    EXPECT_NE(error.find(expected), std::string::npos) << text << ": " << error;
    EXPECT_NE(error.find("--timesteps"), std::string::npos) << error;
    EXPECT_EQ(range.Stride, 7) << "a refused range leaves the old one: " << text;
  }
}

TEST(AnimationPlan, AnEndThatIsNotAStepOfTheSceneIsRefusedListingItsSteps)
{
  try
  {
    Frames(Indices, Parsed("700:2000"), 0.0);
    FAIL() << "no error";
  }
  catch (const std::runtime_error& error)
  {
    EXPECT_STREQ(error.what(),
      "--timesteps: FIRST 700 is not a time step of the scene (its steps: 0, 500, 1000, 1500, 2000, 2500)");
  }
  EXPECT_THROW(Frames(Indices, Parsed(":3000"), 0.0), std::runtime_error);
  EXPECT_THROW(Frames({}, Range(), 0.0), std::runtime_error);
}

TEST(AnimationPlan, FormatReadsBackAsTheSameRange)
{
  for (const char* text : { "500:2000:1", ":1000:3", "1500::2", "::1" })
    EXPECT_EQ(vtkISRAnimationPlan::FormatRange(Parsed(text)), text);
}
