// isr-viewer's command line: headless screenshots against baselines, and bad arguments and scenes.
#include "isrDemoSceneSuite.h"
#include "isrTestUtilities.h"

#include "vtkISRDemoScene.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

namespace
{
namespace fs = std::filesystem;

struct ImageDifference
{
  bool SameSize = false;
  double MeanAbsolute = 1e9;    ///< per channel, 0..255
  double FractionAbove24 = 1.0; ///< pixels whose largest channel difference exceeds 24
  double FractionAbove8 = 1.0;
  double FractionNonWhite = 0.0;
};

ImageDifference Compare(const std::string& actualPath, const std::string& expectedPath)
{
  ImageDifference result;
  vtkNew<vtkPNGReader> actual, expected;
  actual->SetFileName(actualPath.c_str());
  expected->SetFileName(expectedPath.c_str());
  actual->Update();
  if (!fs::exists(expectedPath))
    return result;
  expected->Update();
  int* a = actual->GetOutput()->GetDimensions();
  int* b = expected->GetOutput()->GetDimensions();
  if (a[0] != b[0] || a[1] != b[1])
    return result;
  result.SameSize = true;
  vtkDataArray* x = actual->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* y = expected->GetOutput()->GetPointData()->GetScalars();
  const vtkIdType n = x->GetNumberOfTuples();
  double sum = 0;
  vtkIdType above = 0, above8 = 0, nonWhite = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    double largest = 0;
    bool white = true;
    for (int c = 0; c < 3; ++c)
    {
      const double d = std::abs(x->GetComponent(i, c) - y->GetComponent(i, c));
      sum += d;
      largest = std::max(largest, d);
      white = white && x->GetComponent(i, c) > 250;
    }
    above += largest > 24 ? 1 : 0;
    above8 += largest > 8 ? 1 : 0;
    nonWhite += white ? 0 : 1;
  }
  result.MeanAbsolute = sum / (3.0 * n);
  result.FractionAbove24 = static_cast<double>(above) / n;
  result.FractionAbove8 = static_cast<double>(above8) / n;
  result.FractionNonWhite = static_cast<double>(nonWhite) / n;
  return result;
}

class ViewerCli : public isrTest::DemoSceneSuite<3>
{
protected:
  static isrTest::CommandResult Viewer(
    const std::vector<std::string>& arguments, const std::string& environment = "")
  {
    return isrTest::RunProgram(ISR_VIEWER_EXECUTABLE, arguments, environment);
  }

  /**
   * Renders `arguments` at 480x270 and compares with testing/baselines/NAME.png. Threshold: the
   * picture is deterministic on one GL implementation, so mean channel difference below 1.5 and
   * fewer than 0.5% of the pixels off by more than 24. A missing baseline fails and leaves the
   * image in Testing/Temporary to be looked at.
   */
  static void ExpectBaseline(const std::string& name, std::vector<std::string> arguments)
  {
    const std::string temporary = std::string(ISR_BINARY_DIR) + "/Testing/Temporary";
    fs::create_directories(temporary);
    const std::string output = temporary + "/" + name + ".png";
    arguments.insert(arguments.begin(), Scene);
    for (const char* extra : { "--size", "480x270", "--screenshot" })
      arguments.push_back(extra);
    arguments.push_back(output);
    const auto run = Viewer(arguments);
    ASSERT_EQ(run.ExitCode, 0) << run.Output;
    const std::string baseline = std::string(ISR_BASELINE_DIR) + "/" + name + ".png";
    ASSERT_TRUE(fs::exists(baseline)) << "no baseline: look at " << output << " and copy it to " << baseline;
    const auto difference = Compare(output, baseline);
    ASSERT_TRUE(difference.SameSize) << output;
    EXPECT_LT(difference.MeanAbsolute, 1.5) << name;
    EXPECT_LT(difference.FractionAbove24, 0.005) << name;
  }
};

}

TEST_F(ViewerCli, PlainScreenshotMatchesBaseline)
{
  ExpectBaseline("viewer_plain", {});
}

TEST_F(ViewerCli, ClippedVariantMatchesBaseline)
{
  ExpectBaseline("viewer_clipped", { "--variant", "clipped", "--step", "-1" });
}

TEST_F(ViewerCli, SSAOMatchesBaseline)
{
  ExpectBaseline(
    "viewer_ssao", { "--variant", "clipped", "--step", "-1", "--ssao", "--camera", "25,20,1.2" });
}

TEST_F(ViewerCli, ShadowCubeMatchesBaseline)
{
  ExpectBaseline("viewer_shadowcube",
    { "--variant", "clipped", "--timestep", "1", "--shadow-cube", "--camera", "35,25,1" });
}

TEST_F(ViewerCli, SSAOWithTheShadowCubeFromTheFrontMatchesBaseline)
{
  // The default view, perpendicular to the clip plane, sees the side walls at grazing angles:
  // there the walls once wrote no SSAO normal and came out blotched black. Shadows per element.
  ExpectBaseline("viewer_ssao_shadowcube_front",
    { "--variant", "clipped", "--step", "-1", "--ssao", "--shadow-cube", "--shadow-element-colors" });
}

TEST_F(ViewerCli, ColourMappingWithCutoffsMatchesBaseline)
{
  ExpectBaseline(
    "viewer_colormap_cutoff", { "--variant", "clipped", "--step", "-1", "--attribute", "wss", "--colormap",
                                "viridis", "--scale", "log", "--cutoff", "0.5,3" });
}

TEST_F(ViewerCli, OptionsChangeThePicture)
{
  // Each option the baselines rely on must change the image: otherwise a baseline could pass
  // while the option is ignored.
  const std::string temporary = Scratch->Path;
  auto shot = [&](std::vector<std::string> arguments, const std::string& name)
  {
    const std::string output = temporary + "/" + name + ".png";
    arguments.insert(arguments.begin(), Scene);
    for (const std::string& extra : { std::string("--variant"), std::string("clipped"), std::string("--size"),
           std::string("320x180"), std::string("--screenshot"), output })
      arguments.push_back(extra);
    const auto run = Viewer(arguments);
    EXPECT_EQ(run.ExitCode, 0) << run.Output;
    return output;
  };
  const std::string base = shot({ "--step", "-1" }, "base");
  EXPECT_GT(Compare(base, base).FractionNonWhite, 0.2) << "the scene should fill the frame";
  for (const auto& [name, arguments] :
    std::vector<std::pair<std::string, std::vector<std::string>>>{ { "ssao", { "--step", "-1", "--ssao" } },
      { "cube", { "--step", "-1", "--shadow-cube" } }, { "wss", { "--step", "-1", "--attribute", "wss" } },
      { "step", { "--timestep", "0" } }, { "camera", { "--step", "-1", "--camera", "90,0,1" } },
      { "opacity", { "--step", "-1", "--opacity", "wall=0.3" } },
      { "clip", { "--step", "-1", "--clip", "0,0,8,0,0,1" } },
      { "caps", { "--step", "-1", "--clip", "0,0,8,0,0.3,1", "--caps=false" } } })
  {
    const auto difference = Compare(shot(arguments, name), base);
    EXPECT_GT(difference.FractionAbove8, 0.01) << "--" << name << " did not change the picture";
  }
}

TEST_F(ViewerCli, BuiltInDemoSceneIsGeneratedOnFirstUse)
{
  const std::string cache = Scratch->Path + "/cache";
  const std::string output = Scratch->Path + "/builtin.png";
  const auto run = Viewer({ "--size", "160x90", "--screenshot", output }, "XDG_CACHE_HOME='" + cache + "'");
  ASSERT_EQ(run.ExitCode, 0) << run.Output;
  EXPECT_TRUE(fs::exists(cache + "/isr-viewer/demo/scene.isr"));
  ImageDifference self = Compare(output, output);
  EXPECT_GT(self.FractionNonWhite, 0.1);
}

TEST_F(ViewerCli, BadArgumentsFailWithAClearMessage)
{
  const std::string out = Scratch->Path + "/never.png";
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
    { { "--bogus" }, "unknown option \"--bogus\"" },
    { { "--size", "10x10" }, "--size: \"10x10\"" },
    { { "--size", "wide" }, "--size: \"wide\"" },
    { { "--cutoff", "5" }, "--cutoff: \"5\"" },
    { { "--cutoff", "3,1" }, "--cutoff: \"3,1\"" },
    { { "--camera", "1,2" }, "--camera: \"1,2\"" },
    { { "--timestep" }, "--timestep needs a value" },
    { { "--timestep", "two" }, "--timestep: \"two\"" },
    { { "--range-mode", "auto" }, "--range-mode: \"auto\"" },
    // The demo's three steps have the indices 0, 1 and 2.
    { { Scene, "--timestep", "20", "--screenshot", out },
      "--timestep 20: the scene has no time step of that index (its indices: 0, 1, 2; --step K chooses by "
      "position)" },
    { { Scene, "--timestep", "-1", "--screenshot", out }, "--timestep: \"-1\" is not a time step index" },
    { { Scene, "--step", "3", "--screenshot", out },
      "--step 3: the scene has 3 time steps (0 to 2, or -3 to -1 from the end)" },
    { { Scene, "--step", "-4", "--screenshot", out }, "--step -4: the scene has 3 time steps" },
    { { Scene, "--timestep", "1", "--step", "1", "--screenshot", out }, "give one" },
    { { Scene, Scene }, "unexpected argument" },
    { { Scene, "--attribute", "nope", "--screenshot", out }, "no attribute \"nope\"" },
    { { Scene, "--variant", "nope", "--screenshot", out }, "no variant \"nope\"" },
    { { Scene, "--colormap", "nope", "--screenshot", out }, "no colormap \"nope\"" },
    { { Scene, "--scale", "nope", "--screenshot", out }, "no colour scale \"nope\"" },
    { { Scene, "--cutoff", "1,2", "--screenshot", out }, "--cutoff needs --attribute" },
    { { Scene, "--opacity", "vessel=0.3", "--screenshot", out },
      "--opacity: the scene has no element \"vessel\" (its elements: stent, lumen, wall)" },
    { { "--opacity", "wall=2" }, "--opacity: \"wall=2\"" },
    { { "--clip", "0,0,0,0,0,0" }, "--clip \"0,0,0,0,0,0\": the normal must not be zero" },
    { { "--clip", "0,0,0,nan,0,1" }, "--clip \"0,0,0,nan,0,1\": the normal must be finite" },
    { { "--clip", "0,0,1" }, "--clip \"0,0,1\": six numbers OX,OY,OZ,NX,NY,NZ" },
    { { "--clip", "0,0,0,0,0,1", "--clip", "0,0,0,0,0,1", "--clip", "0,0,0,0,0,1", "--clip", "0,0,0,0,0,1",
        "--clip", "0,0,0,0,0,1", "--clip", "0,0,0,0,0,1", "--clip", "0,0,0,1,0,0" },
      "--clip \"0,0,0,1,0,0\": at most 6 clip planes" },
    { { Scene, "--clip", "0,0,8,1,0,0", "--unclipped", "vessel", "--screenshot", out },
      "--unclipped: the scene has no element \"vessel\" (its elements: stent, lumen, wall)" },
    { { "/nonexistent/scene.isr", "--screenshot", out }, "/nonexistent/scene.isr" },
    { { Scene, "--screenshot", "/nonexistent-folder/x.png" }, "/nonexistent-folder" },
    { { Scene, "--screenshot", Scratch->Path + "/never.bmp" },
      Scratch->Path + "/never.bmp: unknown image extension \".bmp\" (.png, .jpg or .jpeg)" },
    { { Scene, "--screenshot", Scratch->Path + "/never" }, Scratch->Path + "/never: no extension" },
  };
  for (const auto& [arguments, expected] : cases)
  {
    const std::string joined = ExpectRefused(Viewer(arguments), arguments, expected);
    for (const char* name : { "/never.png", "/never.bmp", "/never" })
      EXPECT_FALSE(fs::exists(Scratch->Path + name)) << joined;
  }
}

// The extension chooses the format (case-insensitive): a .jpg is a JPEG, a .PNG a PNG.
TEST_F(ViewerCli, ScreenshotFormatFollowsTheExtension)
{
  auto magic = [](const std::string& path)
  {
    std::ifstream in(path, std::ios::binary);
    std::string bytes(4, '\0');
    in.read(bytes.data(), 4);
    return bytes;
  };
  for (const auto& [name, expected] : std::vector<std::pair<std::string, std::string>>{
         { "shot.jpg", "\xFF\xD8\xFF" }, { "shot.JPEG", "\xFF\xD8\xFF" }, { "shot.PNG", "\x89PNG" } })
  {
    const std::string output = Scratch->Path + "/" + name;
    const auto run = Viewer({ Scene, "--size", "160x90", "--screenshot", output });
    ASSERT_EQ(run.ExitCode, 0) << run.Output;
    EXPECT_EQ(magic(output).substr(0, expected.size()), expected) << name;
  }
}

TEST_F(ViewerCli, CorruptSceneFailsNamingTheFile)
{
  const std::string copy = Scratch->Path + "/corrupt";
  fs::copy(Scratch->Path + "/demo", copy, fs::copy_options::recursive);
  const std::string mesh = copy + "/full/lumen/lumen_0000.bin";
  ASSERT_TRUE(fs::exists(mesh));
  fs::resize_file(mesh, fs::file_size(mesh) / 2);
  const std::string out = Scratch->Path + "/corrupt.png";
  const auto run = Viewer({ copy + "/scene.isr", "--screenshot", out });
  EXPECT_EQ(run.ExitCode, 1) << run.Output;
  EXPECT_NE(run.Output.find("lumen_0000.bin"), std::string::npos) << run.Output;
  EXPECT_FALSE(fs::exists(out));

  // A broken step later in the series: the frame of that step is refused, not drawn without it.
  fs::copy_file(
    Scratch->Path + "/demo/full/lumen/lumen_0000.bin", mesh, fs::copy_options::overwrite_existing);
  const std::string later = copy + "/full/wall/wall_0002.bin";
  fs::resize_file(later, 300);
  const auto lastStep = Viewer({ copy + "/scene.isr", "--timestep", "2", "--screenshot", out });
  EXPECT_EQ(lastStep.ExitCode, 1) << lastStep.Output;
  EXPECT_NE(lastStep.Output.find("wall_0002.bin"), std::string::npos) << lastStep.Output;
  const auto firstStep = Viewer({ copy + "/scene.isr", "--timestep", "0", "--screenshot", out });
  EXPECT_EQ(firstStep.ExitCode, 0) << firstStep.Output;
}

TEST_F(ViewerCli, AFolderOpensItsSceneFileOrSaysItHasNone)
{
  const std::string out = Scratch->Path + "/folder.png";
  const auto run = Viewer({ Scratch->Path + "/demo", "--size", "160x90", "--screenshot", out });
  EXPECT_EQ(run.ExitCode, 0) << run.Output;
  EXPECT_TRUE(fs::exists(out));
  const auto empty = Viewer({ Scratch->Path, "--screenshot", out + ".none.png" });
  EXPECT_EQ(empty.ExitCode, 1) << empty.Output;
  EXPECT_NE(empty.Output.find(Scratch->Path + ": is a folder with no scene file (scene.isr) in it"),
    std::string::npos)
    << empty.Output;
}

TEST_F(ViewerCli, HelpListsEveryOption)
{
  const auto run = Viewer({ "--help" });
  EXPECT_EQ(run.ExitCode, 0);
  for (const char* option : { "--timestep", "--variant", "--attribute", "--colormap", "--scale", "--cutoff",
         "--ssao", "--shadow-cube", "--camera", "--size", "--screenshot", "--cache-budget" })
    EXPECT_NE(run.Output.find(option), std::string::npos) << option;
}

TEST_F(ViewerCli, BadInputCorpusFailsWithAClearMessage)
{
  // testing/bad-input (see its generate.py): every scene file with bad JSON or bad references,
  // and every scene folder with one bad data file. isr-viewer must fail naming the file, not
  // crash, hang (ctest's timeout) or write a picture.
  const fs::path corpus = fs::path(ISR_SOURCE_DIR) / "testing/bad-input";
  const std::string out = Scratch->Path + "/bad.png";
  int cases = 0;
  for (const auto& entry : fs::directory_iterator(corpus / "scene"))
  {
    const std::string scene = entry.path().string();
    const auto run = Viewer({ scene, "--size", "64x64", "--screenshot", out });
    EXPECT_EQ(run.ExitCode, 1) << scene << "\n" << run.Output;
    EXPECT_NE(run.Output.find(scene), std::string::npos) << scene << "\n" << run.Output;
    EXPECT_FALSE(fs::exists(out)) << scene;
    ++cases;
  }
  for (const auto& entry : fs::directory_iterator(corpus / "verify"))
  {
    const std::string scene = (entry.path() / "scene.isr").string();
    // Colour by the attribute so that bad attribute files are read too.
    const auto run = Viewer({ scene, "--attribute", "wss", "--size", "64x64", "--screenshot", out });
    EXPECT_EQ(run.ExitCode, 1) << scene << "\n" << run.Output;
    EXPECT_NE(run.Output.find("full/lumen/lumen_0000."), std::string::npos) << scene << "\n" << run.Output;
    EXPECT_FALSE(fs::exists(out)) << scene;
    ++cases;
  }
  EXPECT_GE(cases, 20);
  const auto good =
    Viewer({ (corpus / "good/scene/scene.isr").string(), "--size", "64x64", "--screenshot", out });
  EXPECT_EQ(good.ExitCode, 0) << good.Output;
}

namespace
{
/// A figure of `isr bench --json` output, or -1 (and a failure) when it is missing.
double BenchFigure(const std::string& output, const std::string& metric)
{
  const std::string key = "\"metric\":\"" + metric + "\",\"value\":";
  const auto at = output.find(key);
  EXPECT_NE(at, std::string::npos) << metric << "\n" << output;
  return at == std::string::npos ? -1.0 : std::stod(output.substr(at + key.size()));
}

}

TEST(BenchSoak, ShortSoakStaysInsideTheBudgetWithoutErrors)
{
  // A short version of `isr bench soak` (docs/performance.md has the 10,000-change run): the
  // memory figures are exact, not timings, so they can be asserted.
  const auto run = isrTest::RunIsr({ "bench", "soak", "--json", "--size", "small", "--changes", "300" });
  ASSERT_EQ(run.ExitCode, 0) << run.Output;
  auto figure = [&](const std::string& metric) { return BenchFigure(run.Output, metric); };
  EXPECT_EQ(figure("changes"), 300);
  EXPECT_EQ(figure("errors"), 0);
  EXPECT_GT(figure("evictions"), 0) << "the budget should be small enough to evict";
  const double peak = figure("peak_resident_over_budget");
  EXPECT_GT(peak, 0.3);
  EXPECT_LE(peak, 1.0);
  // The GPU pool on, as isr-viewer runs it, never above its capacity; the file buffers kept for
  // reuse within a quarter of the cache's budget.
  EXPECT_EQ(figure("gpu_pool"), 1);
  EXPECT_GT(figure("pool_gpu_peak_mb"), 0);
  EXPECT_LE(figure("pool_gpu_peak_over_capacity"), 1.0);
  EXPECT_LE(figure("buffer_pool_end_mb"), figure("budget_mb") / 4);
}

TEST(BenchCutoff, CompositedFramesShowWhatTheDiscardShows)
{
  // `isr bench cutoff` on the small demo: its timings are not asserted, its picture checks
  // (the last composited frame of each drag against the same cutoff drawn without the layers,
  // on the lumen and in isr-viewer's view of the clipped scene) and its frame counts are.
  const auto run = isrTest::RunIsr({ "bench", "cutoff", "--json", "--size", "small" });
  ASSERT_EQ(run.ExitCode, 0) << run.Output;
  auto figure = [&](const std::string& metric) { return BenchFigure(run.Output, metric); };
  for (const std::string suffix : { "", "_low_band", "_app" })
  {
    EXPECT_EQ(figure("composited_fraction" + suffix), 1.0) << suffix;
    const double difference = figure("composite_max_difference" + suffix);
    EXPECT_GE(difference, 0.0) << suffix;
    EXPECT_LE(difference, 1.0) << suffix;
    EXPECT_GE(figure("captured_layers" + suffix), 1.0) << suffix;
    EXPECT_EQ(figure("capture_frames" + suffix), figure("captured_layers" + suffix) + 1) << suffix;
  }
}

TEST_F(ViewerCli, ColormapFilesFromTheCommandLine)
{
  const std::string maps = Scratch->Path + "/maps.json";
  {
    std::ofstream out(maps);
    out << R"({"colormaps": [{"name": "black-red", "points": [[0, 0, 0, 0], [1, 1, 0, 0]]}]})";
  }
  const std::string bad = Scratch->Path + "/bad.json";
  {
    std::ofstream out(bad);
    out << R"({"colormaps": [{"name": "broken", "points": [[0, 0, 0]]}]})";
  }
  auto shot = [&](const std::vector<std::string>& extra, const std::string& name)
  {
    std::vector<std::string> arguments = { Scene, "--variant", "clipped", "--step", "-1", "--attribute",
      "wss", "--size", "160x90", "--screenshot", Scratch->Path + "/" + name + ".png" };
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    return Viewer(arguments);
  };
  const auto mine = shot({ "--colormap-file", maps, "--colormap", "black-red" }, "black-red");
  ASSERT_EQ(mine.ExitCode, 0) << mine.Output;
  ASSERT_EQ(shot({ "--colormap", "viridis" }, "viridis").ExitCode, 0);
  EXPECT_GT(Compare(Scratch->Path + "/black-red.png", Scratch->Path + "/viridis.png").FractionAbove24, 0.05);
  // Without the file the name is unknown; a bad file is refused naming it.
  EXPECT_NE(shot({ "--colormap", "black-red" }, "unknown").ExitCode, 0);
  const auto broken = shot({ "--colormap-file", bad }, "broken");
  EXPECT_EQ(broken.ExitCode, 1);
  EXPECT_NE(broken.Output.find(bad), std::string::npos) << broken.Output;
}

TEST_F(ViewerCli, AConvertedISR3DRunOpensInBothVariantsColouredByShearStress)
{
  const std::string run = Scratch->Path + "/isr3d-run", scene = Scratch->Path + "/isr3d-scene";
  ASSERT_EQ(isrTest::RunIsr({ "demo", "--isr3d", run, "--timesteps", "2" }).ExitCode, 0);
  const auto convert = isrTest::RunIsr({ "convert", run, "-o", scene });
  ASSERT_EQ(convert.ExitCode, 0) << convert.Output;
  for (const char* variant : { "full", "clipped" })
  {
    SCOPED_TRACE(variant);
    const std::string output = Scratch->Path + "/isr3d-" + variant + ".png";
    const auto shot = Viewer({ scene + "/scene.isr", "--variant", variant, "--step", "-1", "--attribute",
      "wssMax", "--size", "320x200", "--screenshot", output });
    ASSERT_EQ(shot.ExitCode, 0) << shot.Output;
    EXPECT_GT(Compare(output, output).FractionNonWhite, 0.2) << "the vessel should fill the frame";
  }
}
