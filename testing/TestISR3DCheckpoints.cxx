// ISR3D's checkpoints (`stage4.<base>_<iteration>.dat`, a line an agent) through `isr convert`:
// the same tissue surfaces as the run's .vtp outputs, every field an attribute of the types that
// have it, and a checkpoint that is not what ISR3D writes named with its line.
#include "isrTestUtilities.h"

#include "vtkISRScene.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

using isrTest::RunIsr;
using isrTest::ScratchDirectory;
namespace fs = std::filesystem;

namespace
{
void CopyMatching(const fs::path& from, const fs::path& to, const std::string& ending)
{
  fs::create_directories(to);
  for (const auto& entry : fs::directory_iterator(from))
  {
    const std::string name = entry.path().filename().string();
    if (name.size() >= ending.size() && name.compare(name.size() - ending.size(), ending.size(), ending) == 0)
      fs::copy_file(entry.path(), to / name);
  }
}

bool Carries(const vtkISRScene& scene, const char* element, const char* attribute)
{
  const int e = scene.FindElement(element), a = scene.FindAttribute(attribute);
  return e >= 0 && a >= 0 && scene.ElementHasAttribute(e, a);
}
}

TEST(ISR3DCheckpoints, ARunsCheckpointsGiveTheSurfacesOfItsOutputsWithEveryFieldAnAttribute)
{
  ScratchDirectory folder;
  const fs::path run = folder / "run", checkpoints = folder / "checkpoints";
  ASSERT_EQ(RunIsr({ "demo", "--isr3d", run, "--timesteps", "2", "--checkpoints" }).ExitCode, 0);
  ASSERT_TRUE(fs::exists(run / "stage4.vessel_nb_000240.dat")) << "the generator writes neighbour lists too";
  CopyMatching(run, checkpoints, ".dat");
  CopyMatching(run, checkpoints, ".ymmsl");
  const auto fromCheckpoints = RunIsr({ "convert", checkpoints, "-o", folder / "a" });
  ASSERT_EQ(fromCheckpoints.ExitCode, 0) << fromCheckpoints.Output;
  EXPECT_NE(fromCheckpoints.Output.find("2 checkpoints, iterations 0 to 240"), std::string::npos)
    << fromCheckpoints.Output;
  // A folder with both: the outputs, which carry the run's vtp scalars, and a word on the rest.
  const auto fromOutputs = RunIsr({ "convert", run, "-o", folder / "b" });
  ASSERT_EQ(fromOutputs.ExitCode, 0) << fromOutputs.Output;
  EXPECT_NE(
    fromOutputs.Output.find("the run's 2 checkpoints (.dat) beside its outputs are left"), std::string::npos)
    << fromOutputs.Output;

  const vtkISRScene a = vtkISRScene::Load(folder / "a/scene.isr");
  const vtkISRScene b = vtkISRScene::Load(folder / "b/scene.isr");
  ASSERT_EQ(a.Elements.size(), b.Elements.size());
  ASSERT_EQ(a.TimeSteps.size(), 2u);
  EXPECT_EQ(a.TimeSteps[1].Time, b.TimeSteps[1].Time);
  // The outputs print positions as floats, the checkpoints at 8 digits: the surfaces agree to a
  // fraction of a percent.
  for (int v = 0; v < 2; ++v)
    for (int e = 0; e < static_cast<int>(a.Elements.size()); ++e)
      for (int t = 0; t < 2; ++t)
      {
        ASSERT_EQ(a.Elements[e].Name, b.Elements[e].Name);
        const double mine = a.GetLimits(v, e, t).Triangles, theirs = b.GetLimits(v, e, t).Triangles;
        EXPECT_NEAR(mine, theirs, 0.002 * theirs) << a.Elements[e].Name << " at step " << t;
        for (int k = 0; k < 6; ++k)
          EXPECT_NEAR(a.GetLimits(v, e, t).Bounds[k], b.GetLimits(v, e, t).Bounds[k], 1e-3);
      }
  // Each type's own fields (smc3D.h, endo3D.h, cellBase3D.h, obstacle3D.h print them).
  EXPECT_TRUE(Carries(a, "media", "selectedForNOFlag"));
  EXPECT_FALSE(Carries(a, "endothelium", "selectedForNOFlag"));
  EXPECT_TRUE(Carries(a, "endothelium", "age"));
  EXPECT_FALSE(Carries(a, "iel", "age"));
  EXPECT_TRUE(Carries(a, "iel", "neoDist"));
  EXPECT_FALSE(Carries(a, "stent", "neoDist"));
  for (const char* everywhere : { "wssMax", "wssOsi", "drugConc", "radius", "pos0_0" })
    EXPECT_TRUE(Carries(a, "stent", everywhere) && Carries(a, "media", everywhere)) << everywhere;
  const double wss = b.Attributes[b.FindAttribute("wssMax")].Range[1];
  EXPECT_NEAR(a.Attributes[a.FindAttribute("wssMax")].Range[1], wss, 1e-6 * wss);
  EXPECT_EQ(RunIsr({ "verify", folder / "a/scene.isr" }).ExitCode, 0);

  // Converted from checkpoints, the scene takes more checkpoints, not the outputs.
  fs::copy_file(run / "vessel_000000.vtp", checkpoints / "vessel_000000.vtp");
  const auto switched = RunIsr({ "convert", checkpoints, "-o", folder / "a" });
  EXPECT_NE(switched.ExitCode, 0);
  EXPECT_NE(switched.Output.find("was converted from the run's checkpoints (.dat), these are its outputs"),
    std::string::npos)
    << switched.Output;
}

TEST(ISR3DCheckpoints, ACheckpointNotAsISR3DWritesItIsNamedWithItsLineAndTheOthersConvert)
{
  ScratchDirectory folder;
  const fs::path run = folder / "run";
  fs::create_directories(run);
  std::ofstream(run / "input_stage4.ymmsl") << "settings:\n  smc.dt: 1\n";
  const std::string smc =
    "4 \t0 \t0 \t0 \t0 \t0 \t0 \t0.015 \t0 \t0 \t1.5 \t0.1 \t3 \t0 \t0 \t0 \t0 \t0 \t\n";
  const std::string stent = "6 \t0.1 \t0 \t0 \t0.1 \t0 \t0 \t0.015 \t0 \t0 \tnan \t\n";
  std::ofstream(run / "stage4.v_000000.dat") << smc << stent;
  std::ofstream(run / "stage4.v_000001.dat") << smc << smc.substr(0, 40);        // cut off while written
  std::ofstream(run / "stage4.v_000002.dat") << smc << "2 \t0 \t0 \t0.015 \t\n"; // a 2D type
  std::ofstream(run / "stage4.v_000003.dat") << smc << "4 \t0 \tzero \t0 \t\n";
  std::ofstream(run / "stage4.v_000004.dat") << "\n";
  std::ofstream(run / "stage4.v_000005.dat") << smc << "1e300 \t0 \t0 \t0 \t\n"; // no int
  const auto result = RunIsr({ "convert", run, "-o", folder / "scene" });
  EXPECT_EQ(result.ExitCode, 1) << result.Output;
  const std::string prefix = (run / "stage4.v_00000").string();
  for (const std::string& message :
    { prefix +
        "1.dat: line 2: an agent of type 4 has 12 numbers, ISR3D writes 18 (a checkpoint cut off while "
        "written?) (iteration 1): left out",
      prefix + "2.dat: line 2: agent type 2 is not one of ISR3D's 3D types (4 to 9)",
      prefix + "3.dat: line 2: \"zero\" is not a number", prefix + "4.dat: no agents",
      prefix + "5.dat: line 2: agent type 1e+300 is not one of ISR3D's 3D types" })
    EXPECT_NE(result.Output.find(message), std::string::npos) << message << "\n" << result.Output;
  const vtkISRScene scene = vtkISRScene::Load(folder / "scene/scene.isr");
  ASSERT_EQ(scene.TimeSteps.size(), 1u);
  // The stent's wssMax is NaN (ISR3D prints NaN as it is): not the stent's attribute.
  EXPECT_TRUE(Carries(scene, "media", "wssMax"));
  EXPECT_FALSE(Carries(scene, "stent", "wssMax"));
}
