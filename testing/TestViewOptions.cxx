// The option table every front end shares, and the frame-time statistics of the overlay.
#include "vtkISRFrameTimes.h"
#include "vtkISRScene.h"
#include "vtkISRViewOptions.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <vector>

namespace
{
std::string Parse(vtkISRViewOptions& options, std::vector<const char*> arguments)
{
  arguments.insert(arguments.begin(), "isr-viewer");
  return options.Parse(static_cast<int>(arguments.size()), arguments.data());
}
}

TEST(ViewOptions, ParsesTheHeadlessCommandLine)
{
  vtkISRViewOptions o;
  ASSERT_EQ(
    Parse(o, { "scene.isr", "--step", "-1", "--variant", "clipped", "--attribute", "wss", "--colormap",
               "viridis", "--scale", "log", "--cutoff", "0.5,3", "--ssao", "--shadow-cube", "--camera",
               "30,-15,1.5", "--size=640x360", "--screenshot", "out.png" }),
    "");
  EXPECT_EQ(o.Scene, "scene.isr");
  EXPECT_TRUE(o.HasStep);
  EXPECT_EQ(o.Step, -1);
  EXPECT_FALSE(o.HasTimeStepIndex);
  EXPECT_EQ(o.Variant, "clipped");
  EXPECT_EQ(o.Attribute, "wss");
  EXPECT_EQ(o.ColorMap, "viridis");
  EXPECT_EQ(o.Scale, "log");
  EXPECT_TRUE(o.HasCutoff);
  EXPECT_EQ(o.Cutoff[0], 0.5);
  EXPECT_EQ(o.Cutoff[1], 3.0);
  EXPECT_TRUE(o.SSAO);
  EXPECT_TRUE(o.ShadowCube);
  EXPECT_TRUE(o.HasCamera);
  EXPECT_EQ(o.Camera[1], -15.0);
  EXPECT_EQ(o.Size[0], 640);
  EXPECT_EQ(o.Size[1], 360);
  EXPECT_EQ(o.Screenshot, "out.png");
}

TEST(ViewOptions, RangeImpliesManualMode)
{
  vtkISRViewOptions o;
  ASSERT_EQ(Parse(o, { "--range", "1,4" }), "");
  EXPECT_EQ(o.RangeMode, "manual");
  EXPECT_TRUE(o.HasRange);
}

TEST(ViewOptions, OpacityIsRepeatablePerElement)
{
  vtkISRViewOptions o;
  ASSERT_EQ(Parse(o, { "--opacity", "wall=0.3", "--opacity=stent=1" }), "");
  ASSERT_EQ(o.Opacities.size(), 2u);
  EXPECT_EQ(o.Opacities[0], (std::pair<std::string, double>{ "wall", 0.3 }));
  EXPECT_EQ(o.Opacities[1], (std::pair<std::string, double>{ "stent", 1.0 }));
  EXPECT_EQ(o.Get("opacity"), "wall=0.3,stent=1"); // the shortest text that reads back
  for (const char* bad : { "wall", "=0.3", "wall=1.5", "wall=-0.1", "wall=x", "wall=nan" })
  {
    vtkISRViewOptions r;
    EXPECT_NE(Parse(r, { "--opacity", bad }).find("--opacity"), std::string::npos) << bad;
  }
}

TEST(ViewOptions, ClipPlanesAreRepeatableAndReadBack)
{
  vtkISRViewOptions o;
  ASSERT_EQ(
    Parse(o, { "--clip", "0,0,8,0,1,0", "--clip=1.5,0,0,-1,0,0", "--unclipped", "stent", "--caps=false" }),
    "");
  ASSERT_EQ(o.ClipPlanes.size(), 2u);
  EXPECT_EQ(o.ClipPlanes[1].Origin[0], 1.5);
  EXPECT_EQ(o.ClipPlanes[1].Normal[0], -1.0);
  EXPECT_EQ(o.Unclipped, std::vector<std::string>{ "stent" });
  EXPECT_FALSE(o.Caps);
  EXPECT_EQ(o.Get("clip"), "0,0,8,0,1,0;1.5,0,0,-1,0,0");
  vtkISRViewOptions defaults;
  EXPECT_TRUE(defaults.Caps);
  EXPECT_TRUE(defaults.ClipPlanes.empty());
}

TEST(ViewOptions, RejectsBadValuesNamingTheOption)
{
  for (const auto& [arguments, expected] : std::vector<std::pair<std::vector<const char*>, std::string>>{
         { { "--size", "0x10" }, "--size" }, { { "--cutoff", "nan,1" }, "--cutoff" },
         { { "--camera", "1,2,0" }, "--camera" }, { { "--io-threads", "0" }, "--io-threads" },
         { { "--cache-budget", "-5" }, "--cache-budget" }, { { "--ssao=maybe" }, "--ssao" },
         { { "--timestep", "1e3" }, "--timestep" }, { { "--nope" }, "unknown option" } })
  {
    vtkISRViewOptions o;
    const std::string error = Parse(o, arguments);
    EXPECT_NE(error.find(expected), std::string::npos) << error;
  }
}

TEST(ViewOptions, SettingsRoundTripThroughText)
{
  // What QSettings stores is Format(); reading it back with Set() must give the same option.
  vtkISRViewOptions changed;
  ASSERT_EQ(Parse(changed,
              { "--cache-budget", "512.5", "--prefetch-window", "5", "--io-threads", "3", "--upload-budget",
                "32", "--shadow-resolution", "2048", "--ssao-radius", "0.25", "--ssao-kernel-size", "64",
                "--ssao-intensity", "1.5", "--ssao-blur", "3", "--ssao-mode", "thesis", "--ssao-resolution",
                "0.5", "--ssao", "--shadow-cube", "--shadow-element-colors", "--frame-times",
                "--gpu-pool=false", "--cutoff-layers=false", "--shadow-strength", "0.45", "--shadow-padding",
                "0.3", "--ssao-relative-radius", "0.125", "--fps", "24", "--time-label", "--time-format",
                "day {time:.0f}", "--legend", "bottom" }),
    "");
  std::set<std::string> names;
  int settings = 0;
  for (const auto& option : vtkISRViewOptions::Table())
  {
    EXPECT_TRUE(names.insert(option.Name).second) << "duplicate option " << option.Name;
    if (!option.Setting)
      continue;
    ++settings;
    vtkISRViewOptions restored;
    EXPECT_EQ(restored.Set(option.Name, changed.Get(option.Name)), "") << option.Name;
    EXPECT_EQ(restored.Get(option.Name), changed.Get(option.Name)) << option.Name;
    EXPECT_NE(vtkISRViewOptions().Get(option.Name), changed.Get(option.Name))
      << option.Name << " was not changed";
    EXPECT_NE(vtkISRViewOptions::Usage("isr-viewer").find("--" + option.Name), std::string::npos);
  }
  EXPECT_GE(settings, 10);
}

TEST(FrameTimes, PercentilesAreNearestRank)
{
  vtkISRFrameTimes times(1000);
  EXPECT_EQ(times.GetPercentile(50), 0.0);
  for (int i = 100; i >= 1; --i)
    times.Add(i);
  EXPECT_EQ(times.GetPercentile(50), 50.0);
  EXPECT_EQ(times.GetPercentile(99), 99.0);
  EXPECT_EQ(times.GetPercentile(100), 100.0);
  EXPECT_EQ(times.GetPercentile(0), 1.0);
  EXPECT_EQ(times.GetMaximum(), 100.0);
  EXPECT_EQ(times.GetLast(), 1.0);
}

TEST(FrameTimes, TheWindowKeepsTheLatestFramesAndIgnoresNonsense)
{
  vtkISRFrameTimes times(4);
  for (double ms : { 100.0, 100.0, 100.0, 100.0, 1.0, 2.0, 3.0, 4.0 })
    times.Add(ms);
  times.Add(std::nan(""));
  times.Add(-5.0);
  EXPECT_EQ(times.GetCount(), 4u);
  EXPECT_EQ(times.GetMaximum(), 4.0);
  EXPECT_EQ(times.GetLast(), 4.0);
  EXPECT_NE(times.Summary().find("p99 4.0"), std::string::npos) << times.Summary();
}

// --timestep is the scene's own index (as in its file names), --step the position.
TEST(ViewOptions, TimestepIsTheScenesIndexAndStepThePosition)
{
  vtkISRScene scene;
  for (int t = 0; t < 20; ++t)
    scene.TimeSteps.push_back({ 10 * t, 0.5 * t });
  vtkISRViewOptions o;
  EXPECT_EQ(o.ResolveTimeStep(scene), 0) << "neither: the first";
  ASSERT_EQ(Parse(o, { "--timestep", "10" }), "");
  EXPECT_EQ(o.ResolveTimeStep(scene), 1) << "index 10 is the second step, not the eleventh";
  vtkISRViewOptions last;
  ASSERT_EQ(Parse(last, { "--step", "-1" }), "");
  EXPECT_EQ(last.ResolveTimeStep(scene), 19);
  vtkISRViewOptions missing;
  ASSERT_EQ(Parse(missing, { "--timestep", "15" }), "");
  try
  {
    missing.ResolveTimeStep(scene);
    FAIL() << "an index the scene does not have";
  }
  catch (const std::exception& e)
  {
    EXPECT_STREQ(e.what(),
      "--timestep 15: the scene has no time step of that index (its indices: 0, 10, ..., 190; "
      "--step K chooses by position)");
  }
  vtkISRViewOptions both;
  EXPECT_NE(Parse(both, { "--timestep", "10", "--step", "2" }).find("give one"), std::string::npos);
}

TEST(ViewOptions, AnOptionGivenTwiceIsAnErrorUnlessItIsRepeatable)
{
  vtkISRViewOptions twice;
  EXPECT_NE(Parse(twice, { "--size", "64x64", "--size=32x32" }).find("--size"), std::string::npos);
  vtkISRViewOptions flags;
  EXPECT_NE(Parse(flags, { "--ssao", "--ssao=false" }).find("--ssao"), std::string::npos);
  vtkISRViewOptions files;
  ASSERT_EQ(Parse(files, { "--colormap-file", "a.json", "--colormap-file=b.json" }), "");
  EXPECT_EQ(files.ColorMapFiles, (std::vector<std::string>{ "a.json", "b.json" }));
}

TEST(ViewOptions, AValueMayStartWithAMinusButNotWithTwo)
{
  vtkISRViewOptions o;
  ASSERT_EQ(Parse(o, { "--camera", "-30,20,1", "--range", "-1e-3,2", "--step", "-2", "s.isr" }), "");
  EXPECT_EQ(o.Camera[0], -30.0);
  EXPECT_EQ(o.Range[0], -1e-3);
  EXPECT_EQ(o.Step, -2);
  EXPECT_EQ(o.Scene, "s.isr");
  vtkISRViewOptions missing;
  EXPECT_EQ(Parse(missing, { "--attribute", "--ssao" }), "--attribute needs a value NAME");
}

TEST(ViewOptions, LeftoversAreNamed)
{
  vtkISRViewOptions unknown;
  EXPECT_EQ(Parse(unknown, { "--nope=3" }), "unknown option \"--nope\" (see --help)");
  vtkISRViewOptions second;
  EXPECT_EQ(Parse(second, { "a.isr", "--ssao", "b.isr" }),
    "unexpected argument \"b.isr\" (a scene was already given: \"a.isr\")");
  vtkISRViewOptions flagValue;
  EXPECT_EQ(Parse(flagValue, { "--ssao", "a.isr" }), "");
  EXPECT_EQ(flagValue.Scene, "a.isr"); // a flag never takes the next argument
}
