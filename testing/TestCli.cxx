// The `isr` command line: exit codes, JSON output and messages, as a user meets them.
#include "isrTestUtilities.h"

#include "vtkISRJson.h"
#include "vtkISRScene.h"
#include "vtkISRSceneVerify.h"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

using isrTest::RunIsr;
using isrTest::ScratchDirectory;

TEST(Cli, DemoThenVerifyThenInfo)
{
  ScratchDirectory dir;
  const auto demo = RunIsr({ "demo", dir / "scene", "--timesteps", "2", "--seed", "3" });
  ASSERT_EQ(demo.ExitCode, 0) << demo.Output;
  const auto verify = RunIsr({ "verify", dir / "scene/scene.isr" });
  EXPECT_EQ(verify.ExitCode, 0) << verify.Output;
  EXPECT_NE(verify.Output.find("0 problems"), std::string::npos) << verify.Output;

  const auto info = RunIsr({ "info", dir / "scene/scene.isr" });
  ASSERT_EQ(info.ExitCode, 0) << info.Output;
  vtkISRJson json;
  std::string error;
  ASSERT_TRUE(vtkISRJson::Parse(info.Output, json, error)) << error << "\n" << info.Output;
  EXPECT_EQ(json.Find("format")->AsString(), "isr-scene");
  EXPECT_EQ(json.Find("timesteps")->Find("count")->AsNumber(), 2);
  EXPECT_TRUE(json.Find("cached_limits")->AsBool());

  const auto bin = RunIsr({ "info", dir / "scene/full/lumen/lumen_0001.wss.bin" });
  ASSERT_EQ(bin.ExitCode, 0) << bin.Output;
  ASSERT_TRUE(vtkISRJson::Parse(bin.Output, json, error)) << error;
  EXPECT_EQ(json.Find("kind")->AsString(), "attribute");
  EXPECT_EQ(json.Find("attribute")->AsString(), "wss");
}

TEST(Cli, VerifyListsProblemsAndFails)
{
  ScratchDirectory dir;
  ASSERT_EQ(RunIsr({ "demo", dir / "scene", "--timesteps", "1" }).ExitCode, 0);
  const std::string broken = dir / "scene/clipped/stent/stent_0000.bin";
  std::filesystem::resize_file(broken, 1000);
  const auto verify = RunIsr({ "verify", dir / "scene/scene.isr" });
  EXPECT_EQ(verify.ExitCode, 1);
  EXPECT_NE(verify.Output.find(broken), std::string::npos) << verify.Output;
  EXPECT_NE(verify.Output.find("1 problem"), std::string::npos) << verify.Output;
  // The summary on stdout, the problems on stderr.
  std::string out;
  if (std::FILE* pipe =
        ::popen(("'" + std::string(ISR_EXECUTABLE) + "' verify '" + dir / "scene/scene.isr" + "' 2>/dev/null")
                  .c_str(),
          "r"))
  {
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof(buffer), pipe)) > 0;)
      out.append(buffer, n);
    ::pclose(pipe);
  }
  EXPECT_NE(out.find("1 problem"), std::string::npos) << out;
  EXPECT_EQ(out.find(broken), std::string::npos) << "a problem on stdout: " << out;
}

TEST(Cli, BadInputGivesAClearErrorAndNonZeroExit)
{
  ScratchDirectory dir;
  const std::string garbage = dir / "garbage.bin";
  isrTest::WriteBytes(garbage, std::vector<char>(300, 'x'));
  const auto info = RunIsr({ "info", garbage });
  EXPECT_EQ(info.ExitCode, 1);
  EXPECT_NE(info.Output.find(garbage + ": magic"), std::string::npos) << info.Output;

  const std::string badJson = dir / "bad.isr";
  isrTest::WriteBytes(badJson, { '{', '"', 'a' });
  const auto scene = RunIsr({ "verify", badJson });
  EXPECT_EQ(scene.ExitCode, 1);
  EXPECT_NE(scene.Output.find(badJson + ": invalid JSON"), std::string::npos) << scene.Output;

  EXPECT_EQ(RunIsr({ "info", dir / "missing.isr" }).ExitCode, 1);
  EXPECT_EQ(RunIsr({ "frobnicate" }).ExitCode, 2);
  const auto option = RunIsr({ "demo", dir / "x", "--sise", "small" });
  EXPECT_NE(option.ExitCode, 0);
  EXPECT_NE(option.Output.find("not expected"), std::string::npos) << option.Output;
  EXPECT_NE(option.Output.find("--sise"), std::string::npos) << option.Output;
  EXPECT_NE(option.Output.find("isr demo --help shows the usage"), std::string::npos) << option.Output;
  const auto value = RunIsr({ "demo", dir / "x", "--timesteps", "zero" });
  EXPECT_NE(value.ExitCode, 0);
  EXPECT_NE(value.Output.find("--timesteps"), std::string::npos) << value.Output;
  EXPECT_NE(RunIsr({ "demo", dir / "x", "--size", "huge" }).ExitCode, 0);
  EXPECT_NE(RunIsr({ "bench", "nosuchsuite" }).ExitCode, 0);
}

TEST(Cli, ColormapsListAndExportParaViewPresets)
{
  ScratchDirectory dir;
  const auto result = RunIsr({ "colormaps", "--export-paraview", dir / "presets.json" });
  ASSERT_EQ(result.ExitCode, 0) << result.Output;
  EXPECT_NE(result.Output.find("cool-to-warm"), std::string::npos);
  EXPECT_NE(result.Output.find("symlog"), std::string::npos);
  vtkISRJson presets;
  std::string error;
  std::ifstream in(dir / "presets.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_TRUE(vtkISRJson::Parse(text, presets, error)) << error;
  bool viridis = false;
  for (const auto& preset : presets.Elements())
    viridis = viridis || preset.Find("Name")->AsString() == "ISR viridis";
  EXPECT_TRUE(viridis);
  isrTest::WriteBytes(dir / "bad.json", { '{' });
  const auto bad = RunIsr({ "colormaps", "--load", dir / "bad.json" });
  EXPECT_EQ(bad.ExitCode, 1);
  EXPECT_NE(bad.Output.find(dir / "bad.json"), std::string::npos) << bad.Output;
}

TEST(Cli, DemoRefusesAFolderInUseUnlessForcedAndThenLeavesNoStaleFiles)
{
  ScratchDirectory dir;
  const std::string folder = dir / "scene";
  ASSERT_EQ(RunIsr({ "demo", folder, "--timesteps", "3" }).ExitCode, 0);
  const std::string third = folder + "/full/lumen/lumen_0002.bin";
  ASSERT_TRUE(std::filesystem::exists(third));
  isrTest::WriteBytes(folder + "/notes.txt", { 'k', 'e', 'e', 'p' });

  const auto refused = RunIsr({ "demo", folder, "--timesteps", "2" });
  EXPECT_EQ(refused.ExitCode, 1);
  EXPECT_NE(refused.Output.find(folder + " already holds a scene: --force"), std::string::npos)
    << refused.Output;
  EXPECT_EQ(vtkISRScene::Load(folder + "/scene.isr").TimeSteps.size(), 3u)
    << "a refused demo changed the scene";

  std::filesystem::create_directories(dir / "other");
  isrTest::WriteBytes(dir / "other/a.txt", { 'a' });
  const auto notEmpty = RunIsr({ "demo", dir / "other" });
  EXPECT_EQ(notEmpty.ExitCode, 1);
  EXPECT_NE(notEmpty.Output.find("is not an empty folder"), std::string::npos) << notEmpty.Output;

  const auto forced = RunIsr({ "demo", folder, "--timesteps", "2", "--force" });
  ASSERT_EQ(forced.ExitCode, 0) << forced.Output;
  EXPECT_EQ(vtkISRScene::Load(folder + "/scene.isr").TimeSteps.size(), 2u);
  EXPECT_FALSE(std::filesystem::exists(third)) << "a file of the old scene stayed";
  EXPECT_TRUE(std::filesystem::exists(folder + "/notes.txt")) << "a file the demo did not write was removed";
  EXPECT_TRUE(vtkISRSceneVerify::Verify(vtkISRScene::Load(folder + "/scene.isr")).Problems.empty());
}
