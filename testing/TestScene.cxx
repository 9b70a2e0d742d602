// The scene model: loading, validation, path rules, patterns, limits, round trips.
#include "isrTestUtilities.h"

#include "vtkISRScene.h"

#include <gtest/gtest.h>

#include <fstream>

using isrTest::ScratchDirectory;

namespace
{
const char* MinimalScene = R"({
  "format": "isr-scene",
  "version": 1,
  "name": "test",
  "variants": ["full", "clipped"],
  "elements": [{"name": "stent", "color": [0.5, 0.5, 0.6], "specular": 0.8}, "lumen"],
  "timesteps": [{"index": 0, "time": 0.0}, {"index": 10, "time": 2.5}],
  "attributes": [{"name": "wss", "unit": "Pa", "range": [0.1, 4.0], "elements": ["lumen"]}],
  "files": {"mesh": "{variant}/{element}_{timestep:04}.bin", "proxy": "{variant}/{element}_{timestep:04}.proxy.bin"}
})";

std::string WriteScene(
  const ScratchDirectory& dir, const std::string& text, const std::string& name = "scene.isr")
{
  const std::string path = dir / name;
  std::ofstream(path) << text;
  return path;
}

std::string Replace(std::string text, const std::string& from, const std::string& to)
{
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string LoadError(const std::string& path, bool allowOutside = false)
{
  try
  {
    vtkISRScene::LoadOptions options;
    options.AllowOutsidePaths = allowOutside;
    vtkISRScene::Load(path, options);
  }
  catch (const std::exception& e)
  {
    return e.what();
  }
  return std::string();
}
}

TEST(Scene, LoadsAndResolvesPaths)
{
  ScratchDirectory dir;
  const vtkISRScene scene = vtkISRScene::Load(WriteScene(dir, MinimalScene));
  ASSERT_EQ(scene.Variants.size(), 2u);
  ASSERT_EQ(scene.Elements.size(), 2u);
  EXPECT_EQ(scene.Elements[0].Specular, 0.8);
  EXPECT_EQ(scene.Elements[1].Name, "lumen");
  EXPECT_EQ(scene.TimeSteps[1].Index, 10);
  EXPECT_EQ(scene.TimeSteps[1].Time, 2.5);
  EXPECT_EQ(scene.MeshPath(1, 0, 1), dir.Path + "/clipped/stent_0010.bin");
  EXPECT_EQ(scene.ProxyPath(0, 1, 0), dir.Path + "/full/lumen_0000.proxy.bin");
  EXPECT_EQ(
    vtkISRScene::AttributePath(scene.MeshPath(0, 1, 1), "wss"), dir.Path + "/full/lumen_0010.wss.bin");
  EXPECT_TRUE(scene.ElementHasAttribute(1, 0));
  EXPECT_FALSE(scene.ElementHasAttribute(0, 0));
  EXPECT_FALSE(scene.HasCachedLimits());
  EXPECT_EQ(scene.FindVariant("clipped"), 1);
  EXPECT_EQ(scene.FindElement("wall"), -1);
}

TEST(Scene, AFolderOpensItsSceneFileOrSaysItHasNone)
{
  ScratchDirectory dir;
  WriteScene(dir, MinimalScene);
  const vtkISRScene scene = vtkISRScene::Load(dir.Path);
  EXPECT_EQ(scene.MeshPath(1, 0, 1), dir.Path + "/clipped/stent_0010.bin");
  std::filesystem::create_directories(dir / "empty");
  try
  {
    vtkISRScene::Load(dir / "empty");
    FAIL() << "a folder without a scene file loaded";
  }
  catch (const std::exception& e)
  {
    EXPECT_EQ(std::string(e.what()), dir / "empty" + ": is a folder with no scene file (scene.isr) in it");
  }
}

TEST(Scene, SaveLoadRoundTripWithLimits)
{
  ScratchDirectory dir;
  vtkISRScene scene = vtkISRScene::Load(WriteScene(dir, MinimalScene));
  scene.ResetLimits();
  vtkISRScene::Limits limits;
  limits.Bounds = { { -1.5, 1.5, -0.25, 2.0, 0.0, 16.0 } };
  limits.Vertices = 123456;
  limits.Triangles = 246000;
  scene.SetLimits(1, 1, 1, limits);
  scene.Save(dir / "copy.isr");
  const vtkISRScene back = vtkISRScene::Load(dir / "copy.isr");
  ASSERT_TRUE(back.HasCachedLimits());
  EXPECT_EQ(back.GetLimits(1, 1, 1).Vertices, 123456u);
  EXPECT_EQ(back.GetLimits(1, 1, 1).Bounds, limits.Bounds);
  EXPECT_EQ(back.GetLimits(0, 0, 0).Vertices, 0u);
  EXPECT_EQ(back.ToJson().Dump(), scene.ToJson().Dump());
  const auto bounds = back.GetSeriesBounds();
  EXPECT_EQ(bounds[1], 1.5);
  EXPECT_EQ(bounds[5], 16.0);
}

// An element may start hidden (an ISR3D run's lumen); files without the key open everything, and
// a scene that hides nothing writes no key, so files written before it existed read the same.
TEST(Scene, AnElementHiddenWhenTheSceneOpensRoundTrips)
{
  ScratchDirectory dir;
  vtkISRScene scene = vtkISRScene::Load(WriteScene(dir, MinimalScene));
  ASSERT_TRUE(scene.Elements[0].Visible && scene.Elements[1].Visible);
  EXPECT_EQ(scene.ToJson().Dump().find("visible"), std::string::npos);
  scene.Elements[1].Visible = false;
  scene.Save(dir / "hidden.isr");
  const vtkISRScene back = vtkISRScene::Load(dir / "hidden.isr");
  EXPECT_TRUE(back.Elements[0].Visible);
  EXPECT_FALSE(back.Elements[1].Visible);
}

TEST(Scene, TheVesselsAxisIsOptionalAndRoundTrips)
{
  ScratchDirectory dir;
  vtkISRScene scene = vtkISRScene::Load(WriteScene(dir, MinimalScene));
  EXPECT_FALSE(scene.HasAxis());
  EXPECT_EQ(scene.ToJson().Dump().find("axis"), std::string::npos);
  const vtkISRScene given = vtkISRScene::Load(WriteScene(dir,
    Replace(MinimalScene, "\"name\": \"test\",", "\"name\": \"test\", \"axis\": [1, 0, 0.5],"), "axis.isr"));
  ASSERT_TRUE(given.HasAxis());
  EXPECT_EQ(given.Axis, (std::array<double, 3>{ { 1.0, 0.0, 0.5 } }));
  given.Save(dir / "saved.isr");
  EXPECT_EQ(vtkISRScene::Load(dir / "saved.isr").Axis, given.Axis);
}

TEST(Scene, RejectsPathsLeavingTheFolder)
{
  ScratchDirectory dir;
  for (const char* pattern : { "../{element}.bin", "/etc/{element}.bin", "a/../../{element}.bin", "./.." })
  {
    const std::string path =
      WriteScene(dir, Replace(MinimalScene, "{variant}/{element}_{timestep:04}.bin", pattern));
    const std::string error = LoadError(path);
    EXPECT_NE(error.find("leaves the scene's folder"), std::string::npos) << pattern << ": " << error;
    EXPECT_NE(error.find(path), std::string::npos) << error;
  }
  // Allowed with the option, and resolved as written.
  const std::string path =
    WriteScene(dir, Replace(MinimalScene, "{variant}/{element}_{timestep:04}.bin", "../{element}.bin"));
  EXPECT_EQ(LoadError(path, true), "");
  vtkISRScene::LoadOptions options;
  options.AllowOutsidePaths = true;
  EXPECT_EQ(vtkISRScene::Load(path, options).MeshPath(0, 0, 0), dir.Path + "/../stent.bin");
}

TEST(Scene, RejectsInvalidContentNamingTheField)
{
  ScratchDirectory dir;
  const std::vector<std::pair<std::string, std::string>> cases = {
    { Replace(MinimalScene, "\"isr-scene\"", "\"other\""), "format" },
    { Replace(MinimalScene, "\"version\": 1", "\"version\": 2"), "version" },
    { Replace(MinimalScene, "\"time\": 2.5", "\"time\": 0.0"), "times must increase" },
    { Replace(MinimalScene, "\"clipped\"", "\"full\""), "appears twice" },
    { Replace(MinimalScene, "\"lumen\"]", "\"..\"]"), "not a valid name" },
    { Replace(MinimalScene, "\"lumen\"]", "\"a/b\"]"), "not allowed in names" },
    { Replace(MinimalScene, "{timestep:04}.bin\", \"proxy", "{step}.bin\", \"proxy"), "unknown placeholder" },
    { Replace(MinimalScene, "[0.5, 0.5, 0.6]", "[0.5, 2.0, 0.6]"), "color" },
    { Replace(MinimalScene, "\"specular\": 0.8}", "\"specular\": 0.8, \"visible\": 0}"),
      "elements[0].visible: expected true or false" },
    { Replace(MinimalScene, "\"name\": \"test\",", "\"name\": \"test\", \"axis\": [0, 0, 0],"),
      "axis: a direction cannot be zero" },
    { Replace(MinimalScene, "\"name\": \"test\",", "\"name\": \"test\", \"axis\": [1, 0],"),
      "axis: expected three components" },
    { Replace(MinimalScene, "\"name\": \"test\",", "\"name\": \"test\", \"axis\": [1, 0, \"z\"],"),
      "axis: expected a number" },
    { Replace(MinimalScene, "[0.1, 4.0]", "[4.0, 0.1]"), "range" },
    { Replace(MinimalScene, "\"elements\": [\"lumen\"]", "\"elements\": [\"wall\"]"), "not an element" },
    { Replace(MinimalScene, "\"variants\": [\"full\", \"clipped\"]", "\"variants\": []"), "at least one" },
    { Replace(MinimalScene, "\"index\": 10", "\"index\": -1"), "non-negative integer" },
    { Replace(MinimalScene, "\"index\": 10", "\"index\": 1.5"), "non-negative integer" },
    { Replace(MinimalScene, "\"index\": 10", "\"index\": 1e20"),
      "timesteps[1].index: 1e+20 is above the largest index or count, 9007199254740992 (2^53)" },
    { Replace(MinimalScene, "\"name\": \"test\",", "\"name\": 5,"), "expected a string" },
    { "[1, 2]", "must be a JSON object" },
    { "{\"format\": \"isr-scene\",", "invalid JSON" },
  };
  for (const auto& [text, field] : cases)
  {
    const std::string path = WriteScene(dir, text);
    const std::string error = LoadError(path);
    EXPECT_NE(error.find(field), std::string::npos) << "expected '" << field << "' in: " << error;
    EXPECT_EQ(error.rfind(path, 0), 0u) << error;
  }
}

TEST(Scene, RejectsLimitsOfTheWrongShape)
{
  ScratchDirectory dir;
  std::string text = MinimalScene;
  text.replace(text.rfind('}'), 1,
    R"(, "limits": {"full": {"stent": [{"bounds": [0,1,0,1,0,1], "vertices": 3, "triangles": 1}],
       "lumen": []}, "clipped": {}}})");
  const std::string error = LoadError(WriteScene(dir, text));
  EXPECT_NE(error.find("limits.full.stent: 1 entries for 2 time steps"), std::string::npos) << error;
}

TEST(Scene, MissingFileIsNamed)
{
  const std::string error = LoadError("/nonexistent/scene.isr");
  EXPECT_NE(error.find("/nonexistent/scene.isr: cannot open"), std::string::npos) << error;
}

TEST(Scene, ExpandsTimestepWidths)
{
  ScratchDirectory dir;
  vtkISRScene scene = vtkISRScene::Load(WriteScene(dir, MinimalScene));
  EXPECT_EQ(scene.ExpandPattern("{timestep}", 0, 0, 1), "10");
  EXPECT_EQ(scene.ExpandPattern("t{timestep:06}", 0, 0, 1), "t000010");
  EXPECT_EQ(scene.ExpandPattern("{variant}-{element}", 1, 1, 0), "clipped-lumen");
}
