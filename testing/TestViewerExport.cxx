// isr-viewer --movie and --frames: what a user exports from the command line, read back.
#include "isrDemoSceneSuite.h"
#include "isrTestUtilities.h"

#include "vtkISRDemoScene.h"
#include "vtkISRMovieInfo.h"
#include "vtkISRSceneReader.h"
#include "vtkISRSceneView.h"

#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

namespace
{
namespace fs = std::filesystem;

vtkSmartPointer<vtkImageData> ReadPNG(const std::string& path)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  return reader->GetOutput();
}

/// Mean absolute difference per channel (0..255) of two images of one size; 1e9 otherwise.
double MeanDifference(vtkImageData* a, vtkImageData* b)
{
  if (a->GetDimensions()[0] != b->GetDimensions()[0] || a->GetDimensions()[1] != b->GetDimensions()[1])
    return 1e9;
  vtkDataArray* x = a->GetPointData()->GetScalars();
  vtkDataArray* y = b->GetPointData()->GetScalars();
  double sum = 0;
  for (vtkIdType i = 0; i < x->GetNumberOfTuples(); ++i)
    for (int c = 0; c < 3; ++c)
      sum += std::abs(x->GetComponent(i, c) - y->GetComponent(i, c));
  return sum / (3.0 * x->GetNumberOfTuples());
}

class ViewerExport : public isrTest::DemoSceneSuite<4>
{
protected:
  void SetUp() override
  {
    Out = Scratch->Path + "/" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(Out);
  }

  static isrTest::CommandResult Viewer(std::vector<std::string> arguments)
  {
    arguments.insert(arguments.begin(), Scene);
    return isrTest::RunProgram(ISR_VIEWER_EXECUTABLE, arguments);
  }

  std::string Out;
};

}

// Each exported frame is the picture --screenshot draws of its step, and the frames change with
// the time step (the neointima grows).
TEST_F(ViewerExport, AFrameSeriesHasOneImagePerStepEachTheScreenshotOfItsStep)
{
  const std::vector<std::string> view = { "--size", "240x136", "--variant", "clipped", "--ssao" };
  std::vector<std::string> arguments = view;
  arguments.insert(arguments.end(), { "--frames", Out + "/frame_%03d.png" });
  const auto run = Viewer(arguments);
  ASSERT_EQ(run.ExitCode, 0) << run.Output;
  EXPECT_NE(run.Output.find("frame 4/4"), std::string::npos) << run.Output;
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(Out))
    ++files;
  EXPECT_EQ(files, 4u);
  for (int k = 0; k < 4; ++k)
  {
    const auto frame = ReadPNG(Out + "/frame_00" + std::to_string(k) + ".png");
    ASSERT_EQ(frame->GetDimensions()[0], 240);
    ASSERT_EQ(frame->GetDimensions()[1], 136);
    std::vector<std::string> shot = view;
    shot.insert(shot.end(), { "--timestep", std::to_string(k), "--screenshot", Out + "/shot.png" });
    ASSERT_EQ(Viewer(shot).ExitCode, 0);
    EXPECT_LT(MeanDifference(frame, ReadPNG(Out + "/shot.png")), 0.5) << "frame " << k;
    if (k > 0)
    {
      const auto previous = ReadPNG(Out + "/frame_00" + std::to_string(k - 1) + ".png");
      EXPECT_GT(MeanDifference(frame, previous), 0.5) << "frames " << k - 1 << " and " << k;
    }
  }
}

TEST_F(ViewerExport, AMovieDecodesToOneFramePerChosenStepAtTheSizeAndRate)
{
  for (const char* name : { "/run.mp4", "/run.avi", "/run.ogv" })
  {
    const std::string movie = Out + name;
    const auto run = Viewer({ "--size", "160x90", "--timesteps", "1:", "--fps", "5", "--movie", movie });
    ASSERT_EQ(run.ExitCode, 0) << run.Output;
    const vtkISRMovieInfo info = vtkISRMovieInfo::Read(movie);
    EXPECT_EQ(info.Error, "") << name;
    EXPECT_EQ(info.Frames, 3) << name << ": steps 1, 2 and 3";
    EXPECT_EQ(info.Width, 160) << name;
    EXPECT_EQ(info.Height, 90) << name;
    EXPECT_NEAR(info.FramesPerSecond, 5.0, 0.01) << name;
  }
}

// An orbit keeps the distance to the model (no refit per frame, which would zoom in and out):
// frame 0 is the unturned view, and every other frame of a 360-degree orbit of the clipped vessel
// (not symmetric: the cut faces one way) differs from the unturned frame of its step.
TEST_F(ViewerExport, AnOrbitStartsFromTheViewAndTurnsEveryFrame)
{
  const auto plain = Viewer({ "--size", "200x112", "--variant", "clipped", "--frames", Out + "/p_%d.png" });
  ASSERT_EQ(plain.ExitCode, 0) << plain.Output;
  const auto run =
    Viewer({ "--size", "200x112", "--variant", "clipped", "--orbit", "360", "--frames", Out + "/o_%d.png" });
  ASSERT_EQ(run.ExitCode, 0) << run.Output;
  EXPECT_LT(MeanDifference(ReadPNG(Out + "/o_0.png"), ReadPNG(Out + "/p_0.png")), 0.01);
  for (int k = 1; k < 4; ++k)
    EXPECT_GT(MeanDifference(ReadPNG(Out + "/o_" + std::to_string(k) + ".png"),
                ReadPNG(Out + "/p_" + std::to_string(k) + ".png")),
      2.0)
      << "frame " << k;
}

// A figure's size does not depend on a window or a screen: 4096 pixels a side here (8192 is the
// options' limit; docs/performance.md has what it costs).
TEST_F(ViewerExport, AFigureIsAsLargeAsAskedWhateverTheScreen)
{
  const std::string shot = Out + "/large.png";
  const auto run = Viewer({ "--size", "4096x2304", "--variant", "clipped", "--attribute", "wss",
    "--time-label", "--screenshot", shot });
  ASSERT_EQ(run.ExitCode, 0) << run.Output;
  const auto image = ReadPNG(shot);
  EXPECT_EQ(image->GetDimensions()[0], 4096);
  EXPECT_EQ(image->GetDimensions()[1], 2304);
}

TEST_F(ViewerExport, TransparentFramesAreClearOnTheBackgroundAndOpaqueOnTheModel)
{
  for (const bool ssao : { false, true })
  {
    std::vector<std::string> arguments = { "--size", "160x90", "--timesteps", "0:0", "--transparent",
      "--frames", Out + "/t_%d.png" };
    if (ssao)
      arguments.push_back("--ssao");
    const auto run = Viewer(arguments);
    ASSERT_EQ(run.ExitCode, 0) << run.Output;
    const auto frame = ReadPNG(Out + "/t_0.png");
    ASSERT_EQ(frame->GetNumberOfScalarComponents(), 4);
    vtkDataArray* pixels = frame->GetPointData()->GetScalars();
    EXPECT_EQ(pixels->GetComponent(0, 3), 0.0) << "the corner is background";
    EXPECT_EQ(pixels->GetComponent(45 * 160 + 80, 3), 255.0) << "the centre is the vessel";
  }
}

TEST_F(ViewerExport, BadExportArgumentsFailBeforeRenderingNamingTheProblem)
{
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
    { { "--movie", Out + "/m.mkv" }, Out + "/m.mkv: unknown movie extension \".mkv\"" },
    { { "--frames", Out + "/f.png" }, "needs exactly one frame number field" },
    { { "--movie", "/no/such/folder/m.mp4" }, "the folder \"/no/such/folder\" does not exist" },
    { { "--movie", Out + "/m.mp4", "--size", "161x90" }, "a movie needs an even width and height" },
    { { "--movie", Out + "/m.mp4", "--transparent" }, "a movie has no transparency" },
    { { "--movie", Out + "/m.mp4", "--timesteps", "7:9" },
      "FIRST 7 is not a time step of the scene (its steps: 0, 1, 2, 3)" },
    { { "--movie", Out + "/m.mp4", "--timesteps", "2" }, "--timesteps: \"2\" is not FIRST:LAST[:STEP]" },
    { { "--movie", Out + "/m.mp4", "--fps", "0" }, "--fps: \"0\" is not an integer in [1, 240]" },
    { { "--movie", Out + "/m.mp4", "--screenshot", Out + "/s.png" },
      "give one of --screenshot, --movie and --frames" },
    { { "--screenshot", Out + "/s.jpg", "--transparent" }, "JPEG has no transparency" },
  };
  for (const auto& [arguments, expected] : cases)
  {
    const auto run = Viewer(arguments);
    const std::string joined = ExpectRefused(run, arguments, expected);
    EXPECT_EQ(run.Output.find("frame 1/"), std::string::npos) << joined << ": nothing is rendered";
  }
  EXPECT_TRUE(fs::is_empty(Out));
}

// A step that cannot be read half-way through: the export fails naming the file and leaves
// neither the movie nor its temporary, nor any frame of a series.
TEST_F(ViewerExport, AStepThatCannotBeReadMidExportLeavesNoFileBehind)
{
  const std::string copy = Out + "/scene";
  fs::copy(fs::path(Scene).parent_path(), copy, fs::copy_options::recursive);
  fs::resize_file(copy + "/full/wall/wall_0002.bin", 300);
  const std::string scene = copy + "/scene.isr";
  for (const std::string& output : { std::string("--movie"), std::string("--frames") })
  {
    const std::string folder = Out + "/out";
    fs::create_directories(folder);
    const std::string name = folder + (output == "--movie" ? "/broken.mp4" : "/broken_%d.png");
    const auto run = isrTest::RunProgram(ISR_VIEWER_EXECUTABLE, { scene, "--size", "160x90", output, name });
    EXPECT_EQ(run.ExitCode, 1) << run.Output;
    EXPECT_NE(run.Output.find("wall_0002.bin"), std::string::npos) << run.Output;
    EXPECT_TRUE(fs::is_empty(folder)) << output;
  }
}

// The turn is about the axis through the model's centre along the view up: the camera keeps its
// distance to the centre and to its focal point, which the fit moved aside for the legend (an
// attribute is mapped here) and which stays aside, and four quarter turns come back to the start.
TEST_F(ViewerExport, OrbitCameraTurnsAboutTheModelsCentreAtTheSameDistance)
{
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(640, 360);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkISRSceneView> view;
  view->SetRenderer(renderer);
  view->Open(Scene);
  view->SetAttribute("wss");
  view->ResetCamera();
  vtkCamera* camera = renderer->GetActiveCamera();
  double bounds[6];
  ASSERT_TRUE(view->GetReader()->GetSeriesBounds(bounds));
  double centre[3];
  for (int i = 0; i < 3; ++i)
    centre[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
  double start[3], focal[3];
  camera->GetPosition(start);
  camera->GetFocalPoint(focal);
  const double distance = camera->GetDistance();
  const double fromCentre = std::sqrt(vtkMath::Distance2BetweenPoints(start, centre));
  const double aside = std::sqrt(vtkMath::Distance2BetweenPoints(focal, centre));
  EXPECT_GT(aside, 1e-3 * distance) << "the fit moves the model aside for the legend";
  double previous[3] = { start[0], start[1], start[2] };
  for (int turn = 1; turn <= 4; ++turn)
  {
    view->OrbitCamera(90.0);
    double position[3], now[3];
    camera->GetPosition(position);
    camera->GetFocalPoint(now);
    EXPECT_NEAR(camera->GetDistance(), distance, 1e-9 * distance) << turn;
    EXPECT_NEAR(std::sqrt(vtkMath::Distance2BetweenPoints(position, centre)), fromCentre, 1e-9 * distance);
    EXPECT_NEAR(std::sqrt(vtkMath::Distance2BetweenPoints(now, centre)), aside, 1e-9 * distance) << turn;
    EXPECT_GT(std::sqrt(vtkMath::Distance2BetweenPoints(position, previous)), distance) << "turn " << turn;
    std::copy(position, position + 3, previous);
  }
  EXPECT_NEAR(std::sqrt(vtkMath::Distance2BetweenPoints(previous, start)), 0.0, 1e-6 * distance);
}
