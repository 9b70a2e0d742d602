// vtkISRSurfaceProbe and vtkISRPointHistory, and `isr probe`: the nearest surface point is VTK's
// cell locator's, the value there is the triangle's interpolation as drawn, and a point's
// history reads every step from the files.
#include "isrTestUtilities.h"
#include "isrVesselFixture.h"

#include "vtkISRBinFile.h"
#include "vtkISRCache.h"
#include "vtkISRDemoScene.h"
#include "vtkISRPointHistory.h"
#include "vtkISRRandom.h"
#include "vtkISRScene.h"
#include "vtkISRSurfaceProbe.h"
#include "vtkISRZeroCopy.h"

#include "vtkGenericCell.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
using isrVessel::Placement;
using isrVessel::Shape;

struct Mesh
{
  std::shared_ptr<vtkISRBinFile> File;
  vtkSmartPointer<vtkPolyData> Surface;
};

Mesh WriteAndOpen(const std::string& path, const vtkISRMeshBuffer& buffer)
{
  vtkISRBinWriter::WriteMesh(path, buffer.View());
  Mesh mesh;
  mesh.File = vtkISRBinFile::Open(path);
  mesh.Surface = vtkISRZeroCopy::MakePolyData(mesh.File);
  return mesh;
}

vtkISRSurfaceProbe::Sample Nearest(const Mesh& mesh, const std::array<double, 3>& point)
{
  return vtkISRSurfaceProbe::Nearest(
    mesh.File->GetPositions(), mesh.File->GetIndices(), mesh.File->GetTriangleCount(), point);
}
}

TEST(SurfaceProbe, TheNearestPointIsTheOneVTKsStaticCellLocatorFindsAtEveryScaleAndPlace)
{
  isrTest::ScratchDirectory scratch;
  const Shape shape;
  for (const double scale : { 1e-4, 1.0, 1e4 })
  {
    Placement where;
    where.Scale = scale;
    where.Offset = { { 300 * scale, -200 * scale, 500 * scale } };
    const Mesh mesh = WriteAndOpen(scratch / "tube.bin",
      isrVessel::Tube(
        shape, where, [&](double z) { return shape.Radius(z); }, 0, shape.Length, 96, true));
    vtkNew<vtkStaticCellLocator> locator;
    locator->SetDataSet(mesh.Surface);
    locator->BuildLocator();
    vtkISRRandom random{ 7 };
    for (int k = 0; k < 200; ++k)
    {
      // Inside, outside and beyond the ends of the tube.
      const std::array<double, 3> point = where.Map(3 * (random.Uniform(0.0, 1.0) - 0.5),
        3 * (random.Uniform(0.0, 1.0) - 0.5), shape.Length * (1.4 * random.Uniform(0.0, 1.0) - 0.2));
      const auto sample = Nearest(mesh, point);
      ASSERT_TRUE(sample.Found);
      double closest[3], distance2 = 0;
      vtkIdType cell = -1;
      int sub = 0;
      vtkNew<vtkGenericCell> scratchCell;
      locator->FindClosestPoint(point.data(), closest, scratchCell, cell, sub, distance2);
      EXPECT_NEAR(sample.Distance, std::sqrt(distance2), 1e-9 * scale * shape.Length + 1e-6 * sample.Distance)
        << "scale " << scale << ", point " << k;
      double sum = 0;
      for (const double w : sample.Weights)
      {
        EXPECT_GE(w, 0.0);
        sum += w;
      }
      EXPECT_NEAR(sum, 1.0, 1e-12);
    }
  }
}

TEST(SurfaceProbe, TheValueIsTheTrianglesInterpolationSoALinearFieldIsReadExactly)
{
  // The attribute is each vertex's position along the vessel, linear on every triangle: the
  // interpolated value at the nearest point is that point's own position along the vessel.
  isrTest::ScratchDirectory scratch;
  const Shape shape;
  const Placement where;
  const vtkISRMeshBuffer buffer = isrVessel::Tube(
    shape, where, [&](double z) { return shape.Radius(z); }, 0, shape.Length, 60, true);
  const Mesh mesh = WriteAndOpen(scratch / "tube.bin", buffer);
  const std::vector<float> values = isrVessel::AlongValues(buffer, where);
  vtkISRRandom random{ 3 };
  for (int k = 0; k < 100; ++k)
  {
    const std::array<double, 3> point{ { random.Uniform(0.0, 1.0) - 0.5, random.Uniform(0.0, 1.0) - 0.5,
      12 * random.Uniform(0.0, 1.0) } };
    const auto sample = Nearest(mesh, point);
    EXPECT_NEAR(vtkISRSurfaceProbe::Interpolate(values.data(), sample), sample.Position[2], 1e-5);
  }
  // On a vertex, the vertex's own value.
  const std::array<double, 3> vertex{ { buffer.Positions[30], buffer.Positions[31], buffer.Positions[32] } };
  const auto onVertex = Nearest(mesh, vertex);
  EXPECT_NEAR(onVertex.Distance, 0.0, 1e-12);
  EXPECT_NEAR(vtkISRSurfaceProbe::Interpolate(values.data(), onVertex), values[10], 1e-6);
  // A picked triangle gives the point on it.
  const auto onTriangle = vtkISRSurfaceProbe::OnTriangle(
    mesh.File->GetPositions(), mesh.File->GetIndices(), onVertex.Triangle, vertex);
  EXPECT_NEAR(onTriangle.Distance, 0.0, 1e-12);
}

TEST(SurfaceProbe, ADegenerateTriangleIsItsSidesForAnyPointAround)
{
  // Two coincident vertices, and three on a line: the nearest point is the nearest side's.
  const float coincident[9] = { 0, 0, 0, 0, 0, 0, 1, 0, 0 };
  const float collinear[9] = { 0, 0, 0, 1, 0, 0, 3, 0, 0 };
  const std::uint32_t triangle[3] = { 0, 1, 2 };
  for (const float* positions : { coincident, collinear })
    for (const std::array<double, 3>& point : { std::array<double, 3>{ { 0.5, 1.0, 0.0 } },
           std::array<double, 3>{ { -1.0, 0.0, 2.0 } }, std::array<double, 3>{ { 5.0, -2.0, 0.0 } } })
    {
      const auto sample = vtkISRSurfaceProbe::OnTriangle(positions, triangle, 0, point);
      const double end = positions == coincident ? 1.0 : 3.0;
      const double x = std::clamp(point[0], 0.0, end);
      const double expected =
        std::sqrt(std::pow(point[0] - x, 2) + point[1] * point[1] + point[2] * point[2]);
      EXPECT_NEAR(sample.Distance, expected, 1e-12) << point[0] << " " << point[1] << " " << point[2];
      EXPECT_NEAR(sample.Weights[0] + sample.Weights[1] + sample.Weights[2], 1.0, 1e-12);
    }
}

TEST(SurfaceProbe, AMeshWithoutTrianglesHasNoNearestPointAndNoValue)
{
  const float positions[3] = { 0, 0, 0 };
  const auto sample = vtkISRSurfaceProbe::Nearest(positions, nullptr, 0, { { 1, 2, 3 } });
  EXPECT_FALSE(sample.Found);
  EXPECT_TRUE(std::isnan(vtkISRSurfaceProbe::Interpolate(positions, sample)));
}

TEST(PointHistory, APointsHistoryReadsEveryStepAndFollowsTheSurfaceAsItMoves)
{
  // The narrowing deepens step by step: a point on the axis at the narrowing's centre finds the
  // lumen nearer at each step, at the narrowed radius.
  isrTest::ScratchDirectory scratch;
  const Shape shape;
  isrVessel::SceneOptions options;
  options.TimeSteps = 4;
  const vtkISRScene scene =
    vtkISRScene::Load(isrVessel::WriteScene(scratch / "v", shape, Placement(), options));
  vtkISRCache cache;
  std::vector<std::string> errors;
  vtkISRPointHistory::Query query;
  query.Point = { { 0.0, 0.0, shape.Centre } };
  query.Attribute = scene.FindAttribute("z");
  query.Elements = vtkISRPointHistory::ElementsWith(scene, query.Attribute);
  const auto rows = vtkISRPointHistory::Compute(cache, scene, query, errors);
  EXPECT_TRUE(errors.empty());
  ASSERT_EQ(rows.size(), 4u);
  for (int t = 0; t < 4; ++t)
  {
    ASSERT_TRUE(rows[t].Found);
    EXPECT_EQ(rows[t].Element, scene.FindElement("lumen"));
    const double narrowed = shape.R0 - shape.Depth * (t + 1) / 4;
    EXPECT_NEAR(rows[t].Sample.Distance, narrowed, 1e-3) << "step " << t;
    EXPECT_NEAR(rows[t].Value, shape.Centre, 1e-3);
  }
  // Every element: the stent is nearer from outside the lumen, and has no "z": no value.
  query.Elements.clear();
  query.Point = { { shape.R0 + 0.1, 0.0, shape.Centre } };
  const auto outside = vtkISRPointHistory::Compute(cache, scene, query, errors);
  EXPECT_EQ(outside[0].Element, scene.FindElement("stent"));
  EXPECT_TRUE(std::isnan(outside[0].Value));
}

TEST(PointHistory, AStepWhoseMeshCannotBeReadIsReportedNamingTheFileAndTheOthersAreRead)
{
  isrTest::ScratchDirectory scratch;
  isrVessel::SceneOptions options;
  options.TimeSteps = 3;
  const vtkISRScene scene =
    vtkISRScene::Load(isrVessel::WriteScene(scratch / "v", Shape(), Placement(), options));
  const std::string broken = scene.MeshPath(0, 0, 1);
  isrTest::WriteBytes(broken, { 'n', 'o', 't', ' ', 'a', ' ', 'm', 'e', 's', 'h' });
  vtkISRCache cache;
  std::vector<std::string> errors;
  vtkISRPointHistory::Query query;
  query.Point = { { 0, 0, 6 } };
  query.Elements = { 0 };
  const auto rows = vtkISRPointHistory::Compute(cache, scene, query, errors);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_TRUE(rows[0].Found);
  EXPECT_FALSE(rows[1].Found);
  EXPECT_TRUE(rows[2].Found);
  ASSERT_FALSE(errors.empty());
  EXPECT_NE(errors.front().find(broken), std::string::npos) << errors.front();
}

TEST(PointHistory, AnAttributeFileThatDoesNotFitItsMeshIsNotReadAndIsNamed)
{
  isrTest::ScratchDirectory scratch;
  const vtkISRScene scene = vtkISRScene::Load(isrVessel::WriteScene(scratch / "v", Shape(), Placement(), {}));
  const std::string attribute = vtkISRScene::AttributePath(scene.MeshPath(0, 0, 0), "z");
  const float three[3] = { 1, 2, 3 };
  vtkISRBinWriter::WriteAttribute(attribute, "z", three, 3);
  vtkISRCache cache;
  std::vector<std::string> errors;
  vtkISRPointHistory::Query query;
  query.Point = { { 0, 0, 6 } };
  query.Elements = { 0 };
  query.Attribute = scene.FindAttribute("z");
  const auto rows = vtkISRPointHistory::Compute(cache, scene, query, errors);
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_TRUE(rows[0].Found);
  EXPECT_TRUE(std::isnan(rows[0].Value));
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find(attribute + ": 3 values for the mesh's"), std::string::npos) << errors[0];
  // An element of another scene is refused, not read past the end.
  query.Elements = { 7 };
  EXPECT_THROW(vtkISRPointHistory::Compute(cache, scene, query, errors), std::invalid_argument);
}

TEST(PointHistory, IsrProbePrintsTheDemosWallShearStressAtEveryStepAsCsv)
{
  isrTest::ScratchDirectory scratch;
  vtkISRDemoScene::Options demo;
  demo.TimeSteps = 3;
  demo.Proxies = false;
  const std::string scene = vtkISRDemoScene::Generate(scratch / "demo", demo);
  const auto result = isrTest::RunIsr({ "probe", scene, "--point", "0,1.2,8", "--attribute", "wss" });
  ASSERT_EQ(result.ExitCode, 0) << result.Output;
  std::istringstream lines(result.Output);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "index,time,element,x,y,z,distance,wss");
  int rows = 0;
  while (std::getline(lines, line))
  {
    ++rows;
    EXPECT_EQ(line.find(std::to_string(rows - 1) + ","), 0u) << line;
    EXPECT_NE(line.find(",lumen,"), std::string::npos) << line;
    // The wss of the demo is positive everywhere.
    EXPECT_GT(std::stod(line.substr(line.rfind(',') + 1)), 0.0) << line;
  }
  EXPECT_EQ(rows, 3);

  const auto unknown = isrTest::RunIsr({ "probe", scene, "--point", "0,1.2,8", "--attribute", "pressure" });
  EXPECT_EQ(unknown.ExitCode, 1);
  EXPECT_NE(
    unknown.Output.find(scene + ": no attribute \"pressure\" (it has: wss, thickness)"), std::string::npos)
    << unknown.Output;
  const auto badPoint = isrTest::RunIsr({ "probe", scene, "--point", "0,1.2,nan" });
  EXPECT_NE(
    badPoint.Output.find("option --point: \"0,1.2,nan\" is not three numbers X,Y,Z"), std::string::npos)
    << badPoint.Output;
  const auto badElement = isrTest::RunIsr({ "probe", scene, "--point", "0,0,0", "--element", "media" });
  EXPECT_NE(badElement.Output.find("no element \"media\" (it has: stent, lumen, wall)"), std::string::npos)
    << badElement.Output;
}
