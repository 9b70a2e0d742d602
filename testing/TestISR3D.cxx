// ISR3D runs through `isr convert`: recognised by their files, times from the run's .ymmsl, agent
// types as elements with tissue surfaces, at any scale and place, and bad runs named.
#include "isrISR3DFixture.h"
#include "isrTestUtilities.h"

#include "vtkISRBinFile.h"
#include "vtkISRScene.h"

#include "vtkDataArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkXMLPolyDataReader.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>

using isrTest::Agent;
using isrTest::RunIsr;
using isrTest::ScratchDirectory;
using isrTest::WriteOutput;
using isrTest::WriteYmmsl;
namespace fs = std::filesystem;

namespace
{
/// Surface area and the vertices' distances from `centre` of one element's mesh.
struct Measured
{
  double Area = 0, MinDistance = 1e300, MaxDistance = 0;
  int InwardNormals = 0;   ///< vertices whose normal points towards the centre
  int InwardTriangles = 0; ///< triangles wound clockwise seen from outside
};

Measured Measure(const std::string& meshPath, const double centre[3])
{
  const auto mesh = vtkISRBinFile::Open(meshPath);
  const float* p = mesh->GetPositions();
  const float* n = mesh->GetNormals();
  const std::uint32_t* index = mesh->GetIndices();
  Measured m;
  for (std::uint64_t v = 0; v < mesh->GetVertexCount(); ++v)
  {
    double d[3], length = 0, dot = 0;
    for (int c = 0; c < 3; ++c)
    {
      d[c] = p[3 * v + c] - centre[c];
      length += d[c] * d[c];
      dot += d[c] * n[3 * v + c];
    }
    length = std::sqrt(length);
    m.MinDistance = std::min(m.MinDistance, length);
    m.MaxDistance = std::max(m.MaxDistance, length);
    m.InwardNormals += dot > 0 ? 0 : 1;
  }
  for (std::uint64_t t = 0; t < mesh->GetTriangleCount(); ++t)
  {
    const float* a = p + 3 * index[3 * t];
    const float* b = p + 3 * index[3 * t + 1];
    const float* c = p + 3 * index[3 * t + 2];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] },
                 w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double x = u[1] * w[2] - u[2] * w[1], y = u[2] * w[0] - u[0] * w[2], z = u[0] * w[1] - u[1] * w[0];
    m.Area += 0.5 * std::sqrt(x * x + y * y + z * z);
    const double out = x * (a[0] - centre[0]) + y * (a[1] - centre[1]) + z * (a[2] - centre[2]);
    m.InwardTriangles += out < 0 ? 1 : 0;
  }
  return m;
}
}

TEST(ISR3D, ASyntheticRunBecomesAScenePerAgentTypeInHours)
{
  ScratchDirectory folder;
  const std::string run = folder / "run", out = folder / "scene";
  ASSERT_EQ(RunIsr({ "demo", "--isr3d", run, "--timesteps", "3" }).ExitCode, 0);
  ASSERT_TRUE(fs::exists(run + "/vessel_000480.vtp"));
  const auto convert = RunIsr({ "convert", run, "-o", out });
  ASSERT_EQ(convert.ExitCode, 0) << convert.Output;
  EXPECT_NE(convert.Output.find("smc.dt = 1 h (" + run + "/input_stage4.ymmsl)"), std::string::npos)
    << convert.Output;
  const vtkISRScene scene = vtkISRScene::Load(out + "/scene.isr");
  std::vector<std::string> elements;
  for (const auto& element : scene.Elements)
    elements.push_back(element.Name);
  // Smooth muscle cells inside the IEL are the neointima, the others the media.
  EXPECT_EQ(elements,
    (std::vector<std::string>{ "media", "neointima", "iel", "stent", "eel", "endothelium", "lumen" }));
  EXPECT_EQ(scene.TimeSteps[1].Index, 240) << "a step's index is its iteration";
  EXPECT_EQ(scene.Variants, (std::vector<std::string>{ "full", "clipped" }));
  ASSERT_EQ(scene.TimeSteps.size(), 3u);
  EXPECT_EQ(scene.TimeSteps[1].Time, 240.0);
  EXPECT_EQ(scene.TimeSteps[2].Time, 480.0);
  EXPECT_EQ(scene.TimeUnit, "h");
  EXPECT_EQ(scene.LengthUnit, "mm");
  const int wss = scene.FindAttribute("wssMax");
  ASSERT_GE(wss, 0);
  EXPECT_TRUE(scene.ElementHasAttribute(scene.FindElement("endothelium"), wss));
  EXPECT_LT(scene.FindAttribute("typeId"), 0) << "the type is the element, not an attribute";
  // The endothelium's shear stress comes from its agents (the generator's 1.2 (R / r)^3).
  EXPECT_GT(scene.Attributes[wss].Range[1], 1.2);
  // The neointima grows: the lumen (the endothelium's surface) narrows from step to step.
  const int endothelium = scene.FindElement("endothelium");
  auto innerRadius = [&](int t)
  {
    const auto mesh = vtkISRBinFile::Open(scene.MeshPath(0, endothelium, t));
    double smallest = 1e300;
    for (std::uint64_t v = 0; v < mesh->GetVertexCount(); ++v)
      smallest = std::min<double>(
        smallest, std::hypot(mesh->GetPositions()[3 * v + 1], mesh->GetPositions()[3 * v + 2]));
    return smallest;
  };
  EXPECT_LT(innerRadius(2), innerRadius(0) - 0.05);
  const auto verify = RunIsr({ "verify", out + "/scene.isr" });
  EXPECT_EQ(verify.ExitCode, 0) << verify.Output;
}

TEST(ISR3D, OneAgentIsASphereOfTheScaledRadiusAtAnyScaleAndPlace)
{
  // The default grid (a spacing of 0.75 radii) and a finer one, with the area each achieves.
  const std::vector<std::pair<const char*, double>> grids{ { "0.75", 0.10 }, { "0.5", 0.05 } };
  for (const double scale : { 1e-3, 1.0, 1e3 })
    for (const auto& [spacing, tolerance] : grids)
    {
      SCOPED_TRACE(std::to_string(scale) + " spacing " + spacing);
      ScratchDirectory folder;
      const double centre[3] = { 40 * scale, -25 * scale, 7 * scale }, r = 0.015 * scale;
      const std::string run = folder / "run";
      fs::create_directories(run);
      WriteOutput(run + "/one_000000.vtp", { { centre[0], centre[1], centre[2], r, 6, 0.0 } });
      const auto convert =
        RunIsr({ "convert", run, "-o", folder / "scene", "--dt", "2", "--agent-spacing", spacing });
      ASSERT_EQ(convert.ExitCode, 0) << convert.Output;
      const vtkISRScene scene = vtkISRScene::Load(folder / "scene/scene.isr");
      ASSERT_EQ(scene.Elements.size(), 1u);
      EXPECT_EQ(scene.Elements[0].Name, "stent");
      const Measured m = Measure(scene.MeshPath(0, 0, 0), centre);
      const double expected = 1.5 * r; // --agent-scale 1.5
      EXPECT_NEAR(m.MinDistance, expected, 0.1 * expected);
      EXPECT_NEAR(m.MaxDistance, expected, 0.1 * expected);
      const double sphere = 4 * 3.14159265358979 * expected * expected;
      EXPECT_NEAR(m.Area, sphere, tolerance * sphere);
      EXPECT_EQ(m.InwardNormals, 0);
      EXPECT_EQ(m.InwardTriangles, 0);
    }
}

TEST(ISR3D, TheTimeStepComesFromDtWhenTheRunHasNoYmmsl)
{
  ScratchDirectory folder;
  const std::string run = folder / "run";
  fs::create_directories(run);
  for (const char* name : { "/a_000000.vtp", "/a_000010.vtp" })
    WriteOutput(run + name, { { 0, 0, 0, 0.015, 4, 1.0 }, { 0.02, 0, 0, 0.015, 4, 2.0 } });
  const auto missing = RunIsr({ "convert", run, "-o", folder / "x" });
  EXPECT_EQ(missing.ExitCode, 1);
  EXPECT_NE(missing.Output.find("give --dt HOURS"), std::string::npos) << missing.Output;
  ASSERT_EQ(RunIsr({ "convert", run, "-o", folder / "y", "--dt", "0.5" }).ExitCode, 0);
  const vtkISRScene scene = vtkISRScene::Load(folder / "y/scene.isr");
  ASSERT_EQ(scene.TimeSteps.size(), 2u);
  EXPECT_EQ(scene.TimeSteps[1].Time, 5.0); // iteration 10 at 0.5 h
  WriteYmmsl(run, 2.0);
  ASSERT_EQ(RunIsr({ "convert", run, "-o", folder / "z" }).ExitCode, 0);
  EXPECT_EQ(vtkISRScene::Load(folder / "z/scene.isr").TimeSteps[1].Time, 20.0);
}

TEST(ISR3D, ATypeAbsentAtAStepHasAnEmptyMeshThere)
{
  ScratchDirectory folder;
  const std::string run = folder / "run";
  fs::create_directories(run);
  WriteYmmsl(run, 1.0);
  WriteOutput(run + "/v_000000.vtp", { { 0, 0, 0, 0.015, 4, 0.0 } });
  WriteOutput(run + "/v_000001.vtp", { { 0, 0, 0, 0.015, 4, 0.0 }, { 0.1, 0, 0, 0.015, 8, 3.0 } });
  const auto convert = RunIsr({ "convert", run, "-o", folder / "scene" });
  ASSERT_EQ(convert.ExitCode, 0) << convert.Output;
  const vtkISRScene scene = vtkISRScene::Load(folder / "scene/scene.isr");
  const int endothelium = scene.FindElement("endothelium");
  ASSERT_GE(endothelium, 0);
  EXPECT_EQ(vtkISRBinFile::Open(scene.MeshPath(0, endothelium, 0))->GetVertexCount(), 0u);
  EXPECT_GT(vtkISRBinFile::Open(scene.MeshPath(0, endothelium, 1))->GetVertexCount(), 0u);
  EXPECT_EQ(RunIsr({ "verify", folder / "scene/scene.isr" }).ExitCode, 0);
}

// ISR3D writes NaN for a quantity an agent's type does not have (getScalarByName): the stent's
// age. Such a scalar is the attribute of the elements that have it; NaN at only some agents of a
// type is still refused, naming the attribute.
TEST(ISR3D, AScalarThatIsNaNForAWholeTypeIsNotThatElementsAttribute)
{
  ScratchDirectory folder;
  const std::string run = folder / "run";
  fs::create_directories(run);
  WriteYmmsl(run, 1.0);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  WriteOutput(run + "/v_000000.vtp",
    { { 0, 0, 0, 0.015, 4, 1.0, 12.0 }, { 0.02, 0, 0, 0.015, 4, 1.0, 14.0 },
      { 0.1, 0, 0, 0.015, 6, 2.0, nan }, { 0.12, 0, 0, 0.015, 6, 2.0, nan } },
    true, "age");
  const auto convert = RunIsr({ "convert", run, "-o", folder / "scene" });
  ASSERT_EQ(convert.ExitCode, 0) << convert.Output;
  const vtkISRScene scene = vtkISRScene::Load(folder / "scene/scene.isr");
  const int age = scene.FindAttribute("age"), wss = scene.FindAttribute("wssMax");
  ASSERT_GE(age, 0);
  EXPECT_TRUE(scene.ElementHasAttribute(scene.FindElement("media"), age));
  EXPECT_FALSE(scene.ElementHasAttribute(scene.FindElement("stent"), age));
  EXPECT_TRUE(scene.ElementHasAttribute(scene.FindElement("stent"), wss));
  EXPECT_EQ(scene.Attributes[age].Range[0], 12.0);
  EXPECT_EQ(scene.Attributes[age].Range[1], 14.0);
  EXPECT_EQ(RunIsr({ "verify", folder / "scene/scene.isr" }).ExitCode, 0);

  WriteOutput(run + "/v_000000.vtp", { { 0, 0, 0, 0.015, 4, 1.0, 12.0 }, { 0.02, 0, 0, 0.015, 4, 1.0, nan } },
    true, "age");
  const auto partial = RunIsr({ "convert", run, "-o", folder / "partial" });
  EXPECT_NE(partial.ExitCode, 0);
  EXPECT_NE(partial.Output.find("attribute \"age\" has"), std::string::npos) << partial.Output;
  EXPECT_NE(partial.Output.find("--nan VALUE replaces them"), std::string::npos) << partial.Output;
}

TEST(ISR3D, BadRunsAreNamedWithWhatIsWrong)
{
  ScratchDirectory folder;
  const std::string run = folder / "run";
  fs::create_directories(run);
  WriteYmmsl(run, 1.0);
  WriteOutput(run + "/v_000000.vtp", { { 0, 0, 0, 0.015, 4, 0.0 } }, /*withType=*/false);
  auto result = RunIsr({ "convert", run, "-o", folder / "a" });
  EXPECT_EQ(result.ExitCode, 1);
  EXPECT_NE(result.Output.find(run + "/v_000000.vtp: no point array \"typeId\""), std::string::npos)
    << result.Output;

  WriteOutput(run + "/v_000000.vtp", { { 0, 0, 0, -1.0, 4, 0.0 } });
  result = RunIsr({ "convert", run, "-o", folder / "b" });
  EXPECT_EQ(result.ExitCode, 1);
  EXPECT_NE(result.Output.find("agent 0 has a radius that is not a positive number"), std::string::npos)
    << result.Output;

  std::ofstream(run + "/v_000001.vtp") << "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOf";
  WriteOutput(run + "/v_000000.vtp", { { 0, 0, 0, 0.015, 4, 0.0 } });
  result = RunIsr({ "convert", run, "-o", folder / "c" });
  // A truncated output (as the one a running simulation is writing) is left out, the others convert.
  EXPECT_EQ(result.ExitCode, 1);
  EXPECT_NE(result.Output.find(run + "/v_000001.vtp: cannot read"), std::string::npos) << result.Output;
  EXPECT_NE(result.Output.find("(iteration 1): left out"), std::string::npos) << result.Output;
  ASSERT_TRUE(fs::exists(folder / "c/scene.isr"));
  EXPECT_EQ(vtkISRScene::Load(folder / "c/scene.isr").TimeSteps.size(), 1u);
  EXPECT_EQ(RunIsr({ "verify", folder / "c/scene.isr" }).ExitCode, 0);

  fs::remove(run + "/v_000001.vtp");
  WriteOutput(run + "/w_000000.vtp", { { 0, 0, 0, 0.015, 4, 0.0 } });
  result = RunIsr({ "convert", run, "-o", folder / "d" });
  EXPECT_EQ(result.ExitCode, 1);
  EXPECT_NE(result.Output.find("holds the output of several runs (v, w)"), std::string::npos)
    << result.Output;
}

TEST(ISR3D, TheLumenAtMidStentIsWhereTheAgentsAreWithinOneGridSpacingAtEveryStep)
{
  ScratchDirectory folder;
  const std::string run = folder / "run", out = folder / "scene";
  ASSERT_EQ(RunIsr({ "demo", "--isr3d", run, "--timesteps", "3" }).ExitCode, 0);
  // Radius factor 1: the surface is the union of the agents' own spheres.
  const auto convert = RunIsr({ "convert", run, "-o", out, "--agent-scale", "1" });
  ASSERT_EQ(convert.ExitCode, 0) << convert.Output;
  const vtkISRScene scene = vtkISRScene::Load(out + "/scene.isr");
  const int endothelium = scene.FindElement("endothelium");
  for (int t = 0; t < 3; ++t)
  {
    SCOPED_TRACE(t);
    vtkNew<vtkXMLPolyDataReader> reader;
    const std::string file = run + "/vessel_" +
                             std::string(t == 0   ? "000000"
                                         : t == 1 ? "000240"
                                                  : "000480") +
                             ".vtp";
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* agents = reader->GetOutput();
    vtkDataArray* radius = agents->GetPointData()->GetArray("radius");
    vtkDataArray* type = agents->GetPointData()->GetArray("typeId");
    ASSERT_TRUE(radius && type);
    double bounds[6];
    agents->GetBounds(bounds);
    const double middle = (bounds[0] + bounds[1]) / 2, band = 0.03;
    double lumen = 1e300, median = 0;
    for (vtkIdType i = 0; i < agents->GetNumberOfPoints(); ++i)
    {
      median = std::max(median, radius->GetComponent(i, 0)); // the generator's radii are within 10 %
      const double* p = agents->GetPoint(i);
      if (type->GetComponent(i, 0) == 8 && std::abs(p[0] - middle) < band)
        lumen = std::min(lumen, std::hypot(p[1], p[2]) - radius->GetComponent(i, 0));
    }
    const auto mesh = vtkISRBinFile::Open(scene.MeshPath(0, endothelium, t));
    double surface = 1e300;
    for (std::uint64_t v = 0; v < mesh->GetVertexCount(); ++v)
    {
      const float* p = mesh->GetPositions() + 3 * v;
      if (std::abs(p[0] - middle) < band)
        surface = std::min<double>(surface, std::hypot(p[1], p[2]));
    }
    const double spacing = 0.5 * median; // --agent-spacing 0.5 of the median radius, at most
    EXPECT_NEAR(surface, lumen, spacing);
    // The lumen element, the free space's boundary, lies there too.
    const auto cast = vtkISRBinFile::Open(scene.MeshPath(0, scene.FindElement("lumen"), t));
    double castRadius = 1e300;
    for (std::uint64_t v = 0; v < cast->GetVertexCount(); ++v)
    {
      const float* p = cast->GetPositions() + 3 * v;
      if (std::abs(p[0] - middle) < band)
        castRadius = std::min<double>(castRadius, std::hypot(p[1], p[2]));
    }
    EXPECT_NEAR(castRadius, lumen, spacing);
  }
  // The lumen is hidden when the scene opens (its closed cast would hide the vessel's inside),
  // and carries the endothelium's shear stress.
  const int lumenElement = scene.FindElement("lumen");
  ASSERT_GE(lumenElement, 0);
  EXPECT_FALSE(scene.Elements[lumenElement].Visible);
  EXPECT_TRUE(scene.Elements[endothelium].Visible);
  EXPECT_EQ(lumenElement, static_cast<int>(scene.Elements.size()) - 1) << "the lumen comes last";
  EXPECT_TRUE(scene.ElementHasAttribute(lumenElement, scene.FindAttribute("wssMax")));
  // The endothelium's shear stress survives: its range on the surface is the agents'.
  const int wss = scene.FindAttribute("wssMax");
  ASSERT_GE(wss, 0);
  EXPECT_GT(scene.Attributes[wss].Range[1], 1.2);
}
