// vtkISRVesselSections and vtkISRVesselQuantities, and `isr stats`: checked on a narrowed tube
// with a stent whose answers are known, placed along other axes, at scales 1e-4 to 1e4 and far
// from the origin.
#include "isrTestUtilities.h"
#include "isrVesselFixture.h"

#include "vtkISRBinFile.h"
#include "vtkISRCache.h"
#include "vtkISRScene.h"
#include "vtkISRVesselQuantities.h"
#include "vtkISRVesselSections.h"
#include "vtkISRZeroCopy.h"

#include "vtkCellArray.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
using isrVessel::Placement;
using isrVessel::Shape;

Placement Tilted(double scale)
{
  Placement where;
  const double n = std::sqrt(1.0 + 4.0 + 4.0);
  where.Axis = { { 1 / n, -2 / n, 2 / n } };
  where.Scale = scale;
  // Far from the origin: 50 vessel lengths away, in another direction than the axis.
  where.Offset = { { 600 * scale, 250 * scale, -300 * scale } };
  return where;
}

vtkISRVesselQuantities::Result Measure(const std::string& scenePath, int sections = 200)
{
  const vtkISRScene scene = vtkISRScene::Load(scenePath);
  vtkISRCache cache;
  std::vector<std::string> errors;
  vtkISRVesselQuantities::Query query;
  query.Sections = sections;
  auto result = vtkISRVesselQuantities::Compute(cache, scene, query, errors);
  EXPECT_TRUE(errors.empty()) << errors.front();
  return result;
}

/// Every quantity of a narrowed tube within 1 % of its known value, wherever it is placed.
void ExpectKnownAnswers(const Shape& shape, const Placement& where,
  const vtkISRVesselQuantities::Result& result, std::size_t index = 0)
{
  ASSERT_LT(index, result.Steps.size());
  const vtkISRVesselQuantities::Step& step = result.Steps[index];
  const double s = where.Scale;
  SCOPED_TRACE("scale " + std::to_string(s));
  EXPECT_NEAR(step.LumenVolume, shape.LumenVolume() * s * s * s, 0.01 * shape.LumenVolume() * s * s * s);
  const double narrowest = shape.PolygonArea(shape.R0 - shape.Depth) * s * s;
  EXPECT_NEAR(step.MinimumArea, narrowest, 0.01 * narrowest);
  // Where: within one slab (the length / 200) of the narrowing's centre.
  const auto centre = where.Map(0, 0, shape.Centre);
  const double position =
    centre[0] * result.Axis[0] + centre[1] * result.Axis[1] + centre[2] * result.Axis[2];
  EXPECT_NEAR(step.MinimumAreaPosition, position, shape.Length / 200 * s);
  const double reference = shape.PolygonArea(shape.R0) * s * s;
  EXPECT_NEAR(step.ReferenceArea, reference, 0.01 * reference);
  const double stenosis = 100 * (1 - std::pow((shape.R0 - shape.Depth) / shape.R0, 2));
  EXPECT_NEAR(step.AreaStenosisPercent, stenosis, 0.01 * stenosis);
  const double neointima = shape.NeointimaVolume() * s * s * s;
  EXPECT_NEAR(step.NeointimaVolume, neointima, 0.01 * neointima);
}
}

TEST(VesselQuantities, ANarrowedTubeGivesItsVolumeNarrowestSectionStenosisAndNeointimaWithinOnePercent)
{
  isrTest::ScratchDirectory scratch;
  const Shape shape;
  const Placement where;
  const auto result = Measure(isrVessel::WriteScene(scratch / "v", shape, where, {}));
  ASSERT_EQ(result.Steps.size(), 1u);
  EXPECT_EQ(result.AxisSource, "scene");
  ExpectKnownAnswers(shape, where, result);
  // The narrowing is 51 % of the area: the numbers are not those of an unnarrowed tube.
  EXPECT_GT(result.Steps[0].AreaStenosisPercent, 50);
}

TEST(VesselQuantities, TheSameVesselMovedTiltedAndScaledFrom1eMinus4To1e4GivesTheSameNumbersInItsUnits)
{
  const Shape shape;
  for (const double scale : { 1e-4, 1.0, 1e4 })
  {
    isrTest::ScratchDirectory scratch;
    const Placement where = Tilted(scale);
    const auto result = Measure(isrVessel::WriteScene(scratch / "v", shape, where, {}));
    ASSERT_EQ(result.Steps.size(), 1u);
    ExpectKnownAnswers(shape, where, result);
  }
}

TEST(VesselQuantities, WithoutAnAxisInTheSceneTheLumensPrincipalAxisIsUsed)
{
  isrTest::ScratchDirectory scratch;
  const Shape shape;
  const Placement where = Tilted(1.0);
  isrVessel::SceneOptions options;
  options.WriteAxis = false;
  const auto result = Measure(isrVessel::WriteScene(scratch / "v", shape, where, options));
  EXPECT_EQ(result.AxisSource, "lumen principal axis");
  const double alignment = std::fabs(
    result.Axis[0] * where.Axis[0] + result.Axis[1] * where.Axis[1] + result.Axis[2] * where.Axis[2]);
  EXPECT_GT(alignment, 1 - 1e-6);
  ExpectKnownAnswers(shape, where, result);
}

TEST(VesselQuantities, AClosedLumenCastHasTheVolumeOfTheOpenTube)
{
  isrTest::ScratchDirectory scratch;
  const Shape shape;
  isrVessel::SceneOptions options;
  options.Closed = true;
  const auto result = Measure(isrVessel::WriteScene(scratch / "v", shape, Placement(), options));
  EXPECT_NEAR(result.Steps[0].LumenVolume, shape.LumenVolume(), 0.01 * shape.LumenVolume());
}

TEST(VesselQuantities, AnOpenSectionHasNoAreaAndAHalfLumenNoVolume)
{
  isrTest::ScratchDirectory scratch;
  isrVessel::SceneOptions options;
  options.Half = true;
  const auto result = Measure(isrVessel::WriteScene(scratch / "v", Shape(), Placement(), options));
  const auto& step = result.Steps[0];
  for (const auto& section : step.Sections.List)
    EXPECT_TRUE(std::isnan(section.Area));
  EXPECT_TRUE(std::isnan(step.LumenVolume));
  EXPECT_TRUE(std::isnan(step.MinimumArea));
  EXPECT_TRUE(std::isnan(step.NeointimaVolume));
}

TEST(VesselQuantities, WithoutAStentThereIsNoReferenceStenosisOrNeointima)
{
  isrTest::ScratchDirectory scratch;
  const Shape shape;
  isrVessel::SceneOptions options;
  options.Stent = false;
  const auto result = Measure(isrVessel::WriteScene(scratch / "v", shape, Placement(), options));
  const auto& step = result.Steps[0];
  EXPECT_NEAR(step.LumenVolume, shape.LumenVolume(), 0.01 * shape.LumenVolume());
  const double narrowest = shape.PolygonArea(shape.R0 - shape.Depth);
  EXPECT_NEAR(step.MinimumArea, narrowest, 0.01 * narrowest);
  EXPECT_TRUE(std::isnan(step.ReferenceArea));
  EXPECT_TRUE(std::isnan(step.AreaStenosisPercent));
  EXPECT_TRUE(std::isnan(step.NeointimaVolume));
}

TEST(VesselQuantities, AnIslandInsideTheLumenIsSubtractedFromItsSections)
{
  // A lumen of radius 1 around a rod of radius 0.4 (a strut along the vessel, its surface facing
  // the lumen): every section is the ring between them.
  Shape shape;
  shape.Depth = 0;
  const Placement where = Tilted(1.0);
  vtkISRMeshBuffer lumen = isrVessel::Tube(
    shape, where, [&](double) { return shape.R0; }, 0, 12, 60, true);
  lumen.Append(isrVessel::Tube(
    shape, where, [&](double) { return 0.4; }, 0, 12, 60, false));
  isrTest::ScratchDirectory scratch;
  vtkISRBinWriter::WriteMesh(scratch / "lumen.bin", lumen.View());
  const auto surface = vtkISRZeroCopy::MakePolyData(vtkISRBinFile::Open(scratch / "lumen.bin"));
  const auto sections = vtkISRVesselSections::Cut(surface, where.Axis, 20);
  const double ring = shape.PolygonArea(shape.R0) - shape.PolygonArea(0.4);
  for (const auto& section : sections.List)
  {
    EXPECT_EQ(section.Loops, 2);
    EXPECT_NEAR(section.Area, ring, 1e-3 * ring);
  }
  // A surface flat across the axis has no sections (and no division by its zero extent).
  vtkISRMeshBuffer flat;
  flat.AddVertex(0, 0, 5);
  flat.AddVertex(1, 0, 5);
  flat.AddVertex(1, 1, 5);
  flat.AddVertex(0, 1, 5);
  flat.AddQuad(0, 1, 2, 3);
  flat.ComputeNormals();
  vtkISRBinWriter::WriteMesh(scratch / "flat.bin", flat.View());
  const auto square = vtkISRZeroCopy::MakePolyData(vtkISRBinFile::Open(scratch / "flat.bin"));
  EXPECT_TRUE(vtkISRVesselSections::Cut(square, { { 0, 0, 1 } }, 20).List.empty());
  // Huge but finite axis components are a direction.
  const auto big = vtkISRVesselSections::Normalized({ { 1e200, 1e200, 0 } });
  EXPECT_NEAR(big[0], std::sqrt(0.5), 1e-12);
}

TEST(VesselQuantities, AttributeStatisticsAreWeightedByAreaNotByVertexCount)
{
  // The lumen's attribute is each vertex's position along the vessel: on a tube of one radius,
  // by area, the mean is the middle and the percentiles are the fractions of the length. The
  // first half is meshed 8 times finer: counted by vertices the mean would move towards it.
  Shape shape;
  shape.Depth = 0;
  vtkISRMeshBuffer fine = isrVessel::Tube(
    shape, Placement(), [&](double) { return shape.R0; }, 0, 6, 960, true);
  vtkISRMeshBuffer coarse = isrVessel::Tube(
    shape, Placement(), [&](double) { return shape.R0; }, 6, 12, 120, true);
  fine.Append(coarse);
  isrTest::ScratchDirectory scratch;
  vtkISRBinWriter::WriteMesh(scratch / "m.bin", fine.View());
  const std::vector<float> values = isrVessel::AlongValues(fine, Placement());
  const auto mesh = vtkISRBinFile::Open(scratch / "m.bin");
  const auto surface = vtkISRZeroCopy::MakePolyData(mesh);
  const auto statistics = vtkISRVesselQuantities::Statistics(surface, values.data());
  EXPECT_NEAR(statistics.Mean, 6.0, 0.01);
  EXPECT_NEAR(statistics.P05, 0.6, 0.05);
  EXPECT_NEAR(statistics.P50, 6.0, 0.05);
  EXPECT_NEAR(statistics.P95, 11.4, 0.05);
}

TEST(VesselQuantities, EveryStepIsMeasuredAndTheNarrowingGrowsOverTime)
{
  isrTest::ScratchDirectory scratch;
  Shape shape;
  isrVessel::SceneOptions options;
  options.TimeSteps = 3;
  const auto result = Measure(isrVessel::WriteScene(scratch / "v", shape, Placement(), options));
  ASSERT_EQ(result.Steps.size(), 3u);
  for (int t = 0; t < 3; ++t)
  {
    Shape at = shape;
    at.Depth = shape.Depth * (t + 1) / 3;
    ExpectKnownAnswers(at, Placement(), result, t);
  }
}

TEST(VesselQuantities, IsrStatsWritesOneCsvRowAStepAndRefusesBadArgumentsNamingThem)
{
  isrTest::ScratchDirectory scratch;
  isrVessel::SceneOptions options;
  options.TimeSteps = 2;
  const std::string scene = isrVessel::WriteScene(scratch / "v", Shape(), Placement(), options);
  const auto csv = isrTest::RunIsr({ "stats", scene, "--csv" });
  ASSERT_EQ(csv.ExitCode, 0) << csv.Output;
  std::istringstream lines(csv.Output);
  std::string header, first, second, extra;
  std::getline(lines, header);
  std::getline(lines, first);
  std::getline(lines, second);
  EXPECT_FALSE(std::getline(lines, extra) && !extra.empty());
  EXPECT_EQ(header,
    "index,time,lumen_volume,minimum_area,minimum_area_position,reference_area,"
    "area_stenosis_percent,neointima_volume,lumen.z.mean,lumen.z.p05,lumen.z.p50,lumen.z.p95");
  EXPECT_EQ(first.substr(0, 5), "0,0,3");
  EXPECT_EQ(second.substr(0, 6), "1,10,3");

  const auto table = isrTest::RunIsr({ "stats", scene, "--profile", scratch / "profile.csv" });
  ASSERT_EQ(table.ExitCode, 0) << table.Output;
  EXPECT_NE(table.Output.find("(scene)"), std::string::npos) << table.Output;
  const auto profile = isrTest::ReadBytes(scratch / "profile.csv");
  EXPECT_EQ(std::count(profile.begin(), profile.end(), '\n'), 1 + 2 * 200);

  const auto badAxis = isrTest::RunIsr({ "stats", scene, "--axis", "0,0" });
  EXPECT_EQ(badAxis.ExitCode, 1);
  EXPECT_NE(badAxis.Output.find("option --axis: \"0,0\" is not three numbers"), std::string::npos)
    << badAxis.Output;
  const auto zeroAxis = isrTest::RunIsr({ "stats", scene, "--axis", "0,0,0" });
  EXPECT_NE(zeroAxis.Output.find("a direction cannot be zero"), std::string::npos) << zeroAxis.Output;
  const auto badAttribute = isrTest::RunIsr({ "stats", scene, "--attribute", "wss" });
  EXPECT_EQ(badAttribute.ExitCode, 1);
  EXPECT_NE(badAttribute.Output.find(scene + ": no attribute \"wss\" (it has: z)"), std::string::npos)
    << badAttribute.Output;
}

TEST(VesselQuantities, ASceneWithoutALumenIsRefusedNamingTheScene)
{
  isrTest::ScratchDirectory scratch;
  const std::string scene = isrVessel::WriteScene(scratch / "v", Shape(), Placement(), {});
  std::string text(isrTest::ReadBytes(scene).data(), isrTest::ReadBytes(scene).size());
  // Rename the lumen element and its files.
  for (std::size_t at; (at = text.find("\"lumen\"")) != std::string::npos;)
    text.replace(at, 7, "\"vessel\"");
  isrTest::WriteBytes(scene, std::vector<char>(text.begin(), text.end()));
  const auto result = isrTest::RunIsr({ "stats", scene });
  EXPECT_EQ(result.ExitCode, 1);
  EXPECT_NE(result.Output.find(scene + ": the scene has no element named \"lumen\""), std::string::npos)
    << result.Output;
}

TEST(VesselQuantities, AConvertedISR3DRunIsMeasuredAlongXItsLumenNarrowingAsItsNeointimaGrows)
{
  // Real-data layout: ISR3D's tissues are closed surfaces (the lumen a cast, the neointima the
  // union of its cells), the run along x, in millimetres.
  isrTest::ScratchDirectory folder;
  const std::string run = folder / "run", out = folder / "scene";
  ASSERT_EQ(isrTest::RunIsr({ "demo", "--isr3d", run, "--timesteps", "3" }).ExitCode, 0);
  const auto convert = isrTest::RunIsr({ "convert", run, "-o", out });
  ASSERT_EQ(convert.ExitCode, 0) << convert.Output;
  const vtkISRScene scene = vtkISRScene::Load(out);
  EXPECT_EQ(scene.Axis, (std::array<double, 3>{ { 1.0, 0.0, 0.0 } }));
  const auto result = Measure(out + "/scene.isr", 100);
  EXPECT_EQ(result.AxisSource, "scene");
  ASSERT_EQ(result.Steps.size(), 3u);
  for (const auto& step : result.Steps)
  {
    EXPECT_GT(step.LumenVolume, 0);
    EXPECT_GT(step.MinimumArea, 0);
    EXPECT_LT(step.MinimumArea, step.ReferenceArea);
    EXPECT_GE(step.NeointimaVolume, 0);
  }
  EXPECT_LT(result.Steps[2].LumenVolume, result.Steps[0].LumenVolume);
  EXPECT_LT(result.Steps[2].MinimumArea, result.Steps[0].MinimumArea);
  EXPECT_GT(result.Steps[2].NeointimaVolume, result.Steps[0].NeointimaVolume);
  EXPECT_GT(result.Steps[2].AreaStenosisPercent, result.Steps[0].AreaStenosisPercent);
  const auto table = isrTest::RunIsr({ "stats", out });
  EXPECT_EQ(table.ExitCode, 0) << table.Output;
  EXPECT_NE(table.Output.find("axis 1,0,0 (scene); volumes in mm^3, areas in mm^2"), std::string::npos)
    << table.Output;
}

TEST(VesselQuantities, APlaneThroughARingOfVerticesOfAMeshInDoublesStillGivesAClosedSection)
{
  // Rings every 0.05 along z, stored exactly in doubles: planes at 6.75 and 8.25 (slab centres
  // of 200 slabs over 12) would run exactly through the vertices of a ring.
  const Shape shape;
  const vtkISRMeshBuffer mesh = isrVessel::Tube(
    shape, Placement(), [&](double z) { return shape.Radius(z); }, 0, shape.Length, shape.Along, true);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int j = 0; j <= shape.Along; ++j)
    for (int i = 0; i < shape.Around; ++i)
    {
      const double z = shape.Length * j / shape.Along, phi = 2 * M_PI * i / shape.Around;
      points->InsertNextPoint(shape.Radius(z) * std::cos(phi), shape.Radius(z) * std::sin(phi), z);
    }
  vtkNew<vtkCellArray> triangles;
  for (std::size_t t = 0; t + 3 <= mesh.Indices.size(); t += 3)
    triangles->InsertNextCell({ mesh.Indices[t], mesh.Indices[t + 1], mesh.Indices[t + 2] });
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(points);
  surface->SetPolys(triangles);
  const auto sections = vtkISRVesselSections::Cut(surface, { { 0, 0, 1 } }, 200);
  ASSERT_EQ(sections.List.size(), 200u);
  for (const auto& section : sections.List)
  {
    const double expected = shape.PolygonArea(shape.Radius(section.Position));
    ASSERT_NEAR(section.Area, expected, 0.01 * expected) << "at " << section.Position;
  }
}
