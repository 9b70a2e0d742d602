// isr-viewer --compare B --screenshot: two runs side by side in one image, B at its step nearest
// A's time, with A's camera (#28).
#include "isrDemoSceneSuite.h"
#include "isrTestUtilities.h"

#include "vtkISRDemoScene.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
struct Image
{
  int Width = 0, Height = 0;
  vtkSmartPointer<vtkDataArray> Pixels;
  double At(int x, int y, int c) const { return this->Pixels->GetComponent(y * this->Width + x, c); }
};

Image Load(const std::string& path)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  Image image;
  image.Width = reader->GetOutput()->GetDimensions()[0];
  image.Height = reader->GetOutput()->GetDimensions()[1];
  image.Pixels = reader->GetOutput()->GetPointData()->GetScalars();
  return image;
}

/// The fraction of pixels of `a` from column `ax` and of `b` from column `bx`, `width` wide and
/// `rows` high from the bottom (default: all), whose largest channel difference exceeds 24.
double Differing(const Image& a, int ax, const Image& b, int bx, int width, int rows = -1)
{
  if (a.Height != b.Height || !a.Pixels || !b.Pixels)
    return 1.0;
  rows = rows < 0 ? a.Height : rows;
  long differing = 0;
  for (int y = 0; y < rows; ++y)
    for (int x = 0; x < width; ++x)
    {
      double largest = 0;
      for (int c = 0; c < 3; ++c)
        largest = std::max(largest, std::fabs(a.At(ax + x, y, c) - b.At(bx + x, y, c)));
      differing += largest > 24 ? 1 : 0;
    }
  return static_cast<double>(differing) / (static_cast<double>(width) * rows);
}

class ViewerCompare : public isrTest::DemoSceneSuite<3>
{
protected:
  static isrTest::CommandResult Viewer(std::vector<std::string> arguments)
  {
    return isrTest::RunProgram(ISR_VIEWER_EXECUTABLE, arguments, "");
  }
  /// A screenshot of `scene` with `arguments`, 320x240 (or 640x240 for a comparison).
  static std::string Shot(
    const std::string& scene, std::vector<std::string> arguments, const std::string& name)
  {
    const std::string output = Scratch->Path + "/" + name + ".png";
    const bool compare = std::find(arguments.begin(), arguments.end(), "--compare") != arguments.end();
    arguments.insert(arguments.begin(), scene);
    for (const std::string& extra : { std::string("--attribute"), std::string("wss"), std::string("--ssao"),
           std::string("--camera"), std::string("40,20,1.2"), std::string("--size"),
           std::string(compare ? "640x240" : "320x240"), std::string("--screenshot"), output })
      arguments.push_back(extra);
    const auto run = Viewer(arguments);
    EXPECT_EQ(run.ExitCode, 0) << run.Output;
    return output;
  }
};
}

TEST_F(ViewerCompare, ARunBesideItselfIsTwiceTheSingleViewAtTheCameraAsked)
{
  const Image both = Load(Shot(Scene, { "--compare", Scene, "--step", "1", "--title", "run" }, "itself"));
  ASSERT_EQ(both.Width, 640);
  // Each half is what a single view shows with that half's title; the camera (--camera, not
  // B's default) and the colours are the same in both.
  const Image a = Load(Shot(Scene, { "--step", "1", "--title", "run (A)" }, "single-a"));
  const Image b = Load(Shot(Scene, { "--step", "1", "--title", "run (B)" }, "single-b"));
  EXPECT_LT(Differing(both, 0, a, 0, 320), 0.002);
  EXPECT_LT(Differing(both, 320, b, 0, 320), 0.002);
  // Below the titles (which differ by a letter) the halves are the same.
  EXPECT_LT(Differing(both, 0, both, 320, 320, 200), 0.002);
  // And a single view at another step is not that picture: the test sees the model.
  const Image other = Load(Shot(Scene, { "--step", "0", "--title", "run (A)" }, "single-other"));
  EXPECT_GT(Differing(both, 0, other, 0, 320), 0.01);
}

TEST_F(ViewerCompare, ARunWrittenTwiceAsOftenShowsItsStepAtTheSameTime)
{
  // The suite's demo has 3 steps (0, 90, 180 days); B writes 5 (0, 45, ..., 180).
  vtkISRDemoScene::Options options;
  options.TimeSteps = 5;
  options.Threads = 2;
  const std::string twice = vtkISRDemoScene::Generate(Scratch->Path + "/twice", options);
  const Image both = Load(Shot(Scene, { "--compare", twice, "--step", "1", "--title", "run" }, "twice"));
  const Image b = Load(Shot(twice, { "--step", "2", "--title", "run (B)" }, "twice-b"));
  EXPECT_LT(Differing(both, 320, b, 0, 320), 0.002);
  const Image notThat = Load(Shot(twice, { "--step", "0", "--title", "run (B)" }, "twice-b0"));
  EXPECT_GT(Differing(both, 320, notThat, 0, 320), 0.005);
  // The other way round, at a step B does not have (3 of 5, 135 days): B shows its nearest, 90
  // days (as near as 180: the earlier); --step names A's steps only.
  const Image back = Load(Shot(twice, { "--compare", Scene, "--step", "3", "--title", "run" }, "back"));
  const Image nearest =
    Load(Shot(Scene, { "--step", "1", "--title", "run (B), nearest step: t = 90 days" }, "back-b"));
  EXPECT_LT(Differing(back, 320, nearest, 0, 320), 0.002);
}

TEST_F(ViewerCompare, WhatACompareCannotDoYetOrCannotOpenIsRefusedWithAMessage)
{
  const auto orbit =
    Viewer({ Scene, "--compare", Scene, "--movie", Scratch->Path + "/m.mp4", "--orbit", "90" });
  EXPECT_EQ(orbit.ExitCode, 1);
  EXPECT_NE(orbit.Output.find("--compare: --orbit is not supported with two runs yet"), std::string::npos)
    << orbit.Output;
  EXPECT_FALSE(std::filesystem::exists(Scratch->Path + "/m.mp4"));
  const auto window = Viewer({ Scene, "--compare", Scene });
  EXPECT_EQ(window.ExitCode, 2);
  EXPECT_NE(window.Output.find("--compare shows two runs with --screenshot, --movie or --frames only so far"),
    std::string::npos)
    << window.Output;
  const std::string missing = Scratch->Path + "/nothing-here.isr";
  const auto absent = Viewer({ Scene, "--compare", missing, "--screenshot", Scratch->Path + "/x.png" });
  EXPECT_EQ(absent.ExitCode, 1);
  EXPECT_NE(absent.Output.find(missing), std::string::npos) << absent.Output;
}

TEST_F(ViewerCompare, TheDifferenceSceneOpensColouredByTheDifferenceWithItsLongLegendTitleInsideTheView)
{
  const std::string out = Scratch->Path + "/difference";
  const auto compare = isrTest::RunIsr({ "compare", Scene, Scene, "--element", "lumen", "--scene", out });
  ASSERT_EQ(compare.ExitCode, 0) << compare.Output;
  const std::string shot = Scratch->Path + "/difference.png";
  const auto run =
    Viewer({ out, "--attribute", "distance_from_b", "--size", "480x270", "--screenshot", shot });
  ASSERT_EQ(run.ExitCode, 0) << run.Output;
  const Image image = Load(shot);
  // No ink in the last columns: "distance_from_b (mm)" on one line ran past the right edge.
  int ink = 0;
  for (int y = 0; y < image.Height; ++y)
    for (int x = image.Width - 3; x < image.Width; ++x)
      ink += image.At(x, y, 0) < 200 || image.At(x, y, 1) < 200 || image.At(x, y, 2) < 200 ? 1 : 0;
  EXPECT_EQ(ink, 0);
}

TEST_F(ViewerCompare, AMovieOfTwoRunsHasAFrameAtEveryTimeOfEitherRunEachTheScreenshotThere)
{
  // The suite's demo has 3 steps (0, 90, 180 days); B writes 5 (0, 45, ..., 180): 5 frames.
  vtkISRDemoScene::Options options;
  options.TimeSteps = 5;
  options.Threads = 2;
  const std::string twice = vtkISRDemoScene::Generate(Scratch->Path + "/twice-movie", options);
  const std::string pattern = Scratch->Path + "/frames/frame_%03d.png";
  std::filesystem::create_directories(Scratch->Path + "/frames");
  const auto run = Viewer({ Scene, "--compare", twice, "--attribute", "wss", "--ssao", "--camera",
    "40,20,1.2", "--size", "640x240", "--title", "run", "--frames", pattern });
  ASSERT_EQ(run.ExitCode, 0) << run.Output;
  for (int frame = 0; frame < 5; ++frame)
    EXPECT_TRUE(std::filesystem::exists(Scratch->Path + "/frames/frame_00" + std::to_string(frame) + ".png"))
      << frame;
  EXPECT_FALSE(std::filesystem::exists(Scratch->Path + "/frames/frame_005.png"));
  // Frame 2 (90 days) is A's step 1 beside B's step 2: the screenshot of that comparison.
  const Image frame2 = Load(Scratch->Path + "/frames/frame_002.png");
  const Image shot2 =
    Load(Shot(Scene, { "--compare", twice, "--step", "1", "--title", "run" }, "movie-shot-2"));
  EXPECT_LT(Differing(frame2, 0, shot2, 0, 640), 0.002);
  // Frame 1 (45 days): A has no step there and shows its nearest (0 days, the earlier on a tie),
  // saying so; B shows its step 1.
  const Image frame1 = Load(Scratch->Path + "/frames/frame_001.png");
  const Image a0 =
    Load(Shot(Scene, { "--step", "0", "--title", "run (A), nearest step: t = 0 days" }, "movie-a0"));
  const Image b1 = Load(Shot(twice, { "--step", "1", "--title", "run (B)" }, "movie-b1"));
  EXPECT_LT(Differing(frame1, 0, a0, 0, 320), 0.002);
  EXPECT_LT(Differing(frame1, 320, b1, 0, 320), 0.002);
  // And the frames differ over the series: the neointima grows.
  const Image first = Load(Scratch->Path + "/frames/frame_000.png");
  const Image last = Load(Scratch->Path + "/frames/frame_004.png");
  EXPECT_GT(Differing(first, 320, last, 320, 320, 200), 0.005);
}
