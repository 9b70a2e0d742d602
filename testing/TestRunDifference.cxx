// vtkISRStepPairing and vtkISRRunDifference: two runs on one timeline, and what changed between
// them on A's surface (#28), checked on the narrowed tube of isrVesselFixture.h.
#include "isrTestUtilities.h"
#include "isrVesselFixture.h"

#include "vtkISRBinFile.h"
#include "vtkISRCache.h"
#include "vtkISRElementFiles.h"
#include "vtkISRRunDifference.h"
#include "vtkISRScene.h"
#include "vtkISRStepPairing.h"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

namespace
{
using isrVessel::Placement;
using isrVessel::Shape;

/// The lumen of a scene's first step with its attribute "z", pinned in `cache`.
vtkISRElementFiles Lumen(vtkISRCache& cache, const vtkISRScene& scene)
{
  vtkISRElementFiles::Selection selection;
  selection.Element = scene.FindElement("lumen");
  selection.Attributes = { scene.FindAttribute("z") };
  std::vector<std::string> errors;
  auto files = vtkISRElementFiles::Pin(cache, scene, selection, vtkISRElementFiles::Mode::Load, errors);
  EXPECT_TRUE(errors.empty() && files);
  return files;
}

struct Runs
{
  isrTest::ScratchDirectory Scratch;
  vtkISRScene A, B;
  vtkISRCache Cache;
  vtkISRElementFiles LumenA, LumenB;

  Runs(const Shape& a, const Shape& b, const Placement& where)
  {
    this->A = vtkISRScene::Load(isrVessel::WriteScene(this->Scratch / "a", a, where, {}));
    this->B = vtkISRScene::Load(isrVessel::WriteScene(this->Scratch / "b", b, where, {}));
    this->LumenA = Lumen(this->Cache, this->A);
    this->LumenB = Lumen(this->Cache, this->B);
  }
  std::vector<float> Distance() const
  {
    return vtkISRRunDifference::SignedDistance(*this->LumenA.GetMesh(), this->LumenB.GetMesh());
  }
  std::vector<float> AttributeDifference() const
  {
    return vtkISRRunDifference::Attribute(*this->LumenA.GetMesh(),
      this->LumenA.GetAttributeFiles()[0]->GetValues(), this->LumenB.GetMesh(),
      this->LumenB.GetAttributeFiles()[0]->GetValues());
  }
};

/// Every value of `values` is B's offset from A across the axis, `offset`, seen along A's normal
/// at that vertex (the distance of B's surface there; d where the wall is parallel to the axis),
/// signed by the normal (the lumen's face its axis), up to `tolerance`.
void ExpectOffset(
  const Runs& runs, const std::vector<float>& values, double offset, double tolerance, const Placement& where)
{
  const vtkISRBinFile& mesh = *runs.LumenA.GetMesh();
  ASSERT_EQ(values.size(), mesh.GetVertexCount());
  double worst = 0;
  for (std::uint64_t v = 0; v < mesh.GetVertexCount(); ++v)
  {
    // Outward across the axis at the vertex, as a unit vector.
    double radial[3], along = 0, length = 0, facing = 0;
    for (int i = 0; i < 3; ++i)
      radial[i] = mesh.GetPositions()[3 * v + i] - where.Offset[i];
    for (int i = 0; i < 3; ++i)
      along += radial[i] * where.Axis[i];
    for (int i = 0; i < 3; ++i)
      length += std::pow(radial[i] - along * where.Axis[i], 2);
    for (int i = 0; i < 3; ++i)
      facing += (radial[i] - along * where.Axis[i]) / std::sqrt(length) * mesh.GetNormals()[3 * v + i];
    worst = std::max(worst, std::fabs(values[v] - offset * facing));
  }
  EXPECT_LE(worst, tolerance);
}
}

TEST(StepPairing, RunsWithDifferentOutputIntervalsPairByPhysicalTimeAndSayWhichStepIsOnlyNearest)
{
  const auto pairs = vtkISRStepPairing::Align({ 0, 24, 48, 72 }, { 0, 12, 24, 36, 48, 60, 72 });
  ASSERT_EQ(pairs.size(), 7u);
  const int expectedA[] = { 0, 0, 1, 1, 2, 2, 3 }; // 12 is as near 0 as 24: the earlier
  for (int k = 0; k < 7; ++k)
  {
    EXPECT_DOUBLE_EQ(pairs[k].Time, 12.0 * k);
    EXPECT_EQ(pairs[k].StepB, k);
    EXPECT_TRUE(pairs[k].AtTimeB);
    EXPECT_EQ(pairs[k].StepA, expectedA[k]) << "at " << pairs[k].Time;
    EXPECT_EQ(pairs[k].AtTimeA, k % 2 == 0) << "at " << pairs[k].Time;
  }
}

TEST(StepPairing, TimesThatDifferByRoundingAreOneAndARunThatEndsEarlyShowsItsLastStep)
{
  const auto pairs = vtkISRStepPairing::Align({ 0, 0.1, 0.2 }, { 0, 0.1 + 1e-15, 0.3, 0.4 });
  ASSERT_EQ(pairs.size(), 5u); // 0, 0.1, 0.2, 0.3, 0.4
  EXPECT_TRUE(pairs[1].AtTimeA && pairs[1].AtTimeB);
  EXPECT_EQ(pairs[4].StepA, 2);
  EXPECT_FALSE(pairs[4].AtTimeA);
  EXPECT_EQ(vtkISRStepPairing::Nearest({}, 1.0), -1);
  // Runs of one step each: the same time up to rounding is one time.
  EXPECT_EQ(vtkISRStepPairing::Align({ 24.0 }, { 24.0 + 1e-12 }).size(), 1u);
  EXPECT_EQ(vtkISRStepPairing::Align({}, { 1.0 })[0].StepA, -1);
}

TEST(RunDifference, ARunComparedWithItselfDiffersByZeroEverywhere)
{
  Runs runs{ Shape(), Shape(), Placement() };
  EXPECT_FALSE(runs.LumenA.GetMesh() == runs.LumenB.GetMesh()); // two files, the same numbers
  EXPECT_TRUE(vtkISRRunDifference::SameTopology(*runs.LumenA.GetMesh(), *runs.LumenB.GetMesh()));
  for (const auto& values : { runs.Distance(), runs.AttributeDifference() })
  {
    ASSERT_EQ(values.size(), runs.LumenA.GetMesh()->GetVertexCount());
    EXPECT_EQ(vtkISRRunDifference::LargestMagnitude(values), 0.0);
  }
}

TEST(RunDifference,
  ASurfaceOffsetByDIsAtDistanceDPerVertexWithTheSameMeshAndWithinOnePercentOfTheSpacingWithAnother)
{
  Placement where;
  const double n = std::sqrt(3.0);
  where.Axis = { { 1 / n, -1 / n, 1 / n } };
  where.Offset = { { 40, -25, 60 } };
  Shape a;
  Shape offset = a;
  const double d = 0.005;
  offset.R0 += d; // the narrowing's depth kept: every ring's radius d larger
  {
    Runs same(a, offset, where);
    ASSERT_TRUE(vtkISRRunDifference::SameTopology(*same.LumenA.GetMesh(), *same.LumenB.GetMesh()));
    // The displacement of each vertex: d (float positions far from the origin: 1e-5).
    ExpectOffset(same, same.Distance(), d, 1e-5, where);
  }
  Shape remeshed = offset;
  remeshed.Around = 240;
  remeshed.Along = 200;
  Runs other(a, remeshed, where);
  ASSERT_FALSE(vtkISRRunDifference::SameTopology(*other.LumenA.GetMesh(), *other.LumenB.GetMesh()));
  const double spacing = 2 * M_PI * a.R0 / a.Around;
  ExpectOffset(other, other.Distance(), d, 0.01 * spacing, where);
  // The attribute (z, linear along the vessel) read on B's surface nearest each vertex: the
  // same z within the nearest point's shift along the narrowing's slope.
  EXPECT_LT(vtkISRRunDifference::LargestMagnitude(other.AttributeDifference()), 2e-3);
}

TEST(
  RunDifference, IsrCompareWritesARowACommonTimeWithEachRunsNearestStepAndRefusesUnknownNamesNamingTheScene)
{
  isrTest::ScratchDirectory scratch;
  Shape a, b = a;
  b.R0 += 0.01;
  isrVessel::SceneOptions twoSteps, threeSteps;
  twoSteps.TimeSteps = 2;   // times 0 and 10
  threeSteps.TimeSteps = 3; // 0, 10 and 20
  const std::string sceneA = isrVessel::WriteScene(scratch / "a", a, Placement(), twoSteps);
  const std::string sceneB = isrVessel::WriteScene(scratch / "b", b, Placement(), threeSteps);
  const auto run = isrTest::RunIsr({ "compare", sceneA, sceneB, "--element", "lumen" });
  ASSERT_EQ(run.ExitCode, 0) << run.Output;
  std::istringstream lines(run.Output);
  std::string header, row;
  std::getline(lines, header);
  EXPECT_EQ(header,
    "time,index_a,index_b,at_time_a,at_time_b,same_mesh,vertices,mean,minimum,maximum,mean_magnitude");
  std::vector<std::string> rows;
  while (std::getline(lines, row))
    rows.push_back(row);
  ASSERT_EQ(rows.size(), 3u) << run.Output;
  // At 20 A shows its last step (10), and says it is only the nearest.
  const std::string vertices = std::to_string((a.Along + 1) * a.Around);
  EXPECT_EQ(rows[2].substr(0, 13 + vertices.size()), "20,1,2,0,1,1," + vertices);
  // There both show the full narrowing (a run's last step narrows by the whole depth): B lies
  // 0.01 outside A, against the lumen's inward normals.
  std::istringstream cells(rows[2]);
  std::vector<std::string> cell;
  for (std::string c; std::getline(cells, c, ',');)
    cell.push_back(c);
  ASSERT_EQ(cell.size(), 11u);
  // (A little less where the wall narrows: the distance is along the tilted normal, cos 0.988.)
  EXPECT_NEAR(std::stod(cell[7]), -0.01, 2e-4);
  EXPECT_NEAR(std::stod(cell[8]), -0.01, 1e-5); // the minimum: where the wall is straight
  EXPECT_NEAR(std::stod(cell[10]), 0.01, 2e-4);

  const auto unknown = isrTest::RunIsr({ "compare", sceneA, sceneB, "--element", "wall" });
  EXPECT_EQ(unknown.ExitCode, 1);
  EXPECT_NE(unknown.Output.find(sceneA + ": no element \"wall\" (it has: lumen, stent)"), std::string::npos)
    << unknown.Output;
}

TEST(RunDifference, IsrCompareWritesADifferenceSceneOfAWithTheDistanceAsASymmetricAttribute)
{
  isrTest::ScratchDirectory scratch;
  Shape a, b = a;
  b.R0 += 0.01;
  isrVessel::SceneOptions twoSteps;
  twoSteps.TimeSteps = 2;
  const std::string sceneA = isrVessel::WriteScene(scratch / "a", a, Placement(), twoSteps);
  const std::string sceneB = isrVessel::WriteScene(scratch / "b", b, Placement(), twoSteps);
  const std::string out = scratch / "difference";
  const auto run = isrTest::RunIsr({ "compare", sceneA, sceneB, "--element", "lumen", "--scene", out });
  ASSERT_EQ(run.ExitCode, 0) << run.Output;
  const vtkISRScene difference = vtkISRScene::Load(out);
  ASSERT_EQ(difference.TimeSteps.size(), 2u);
  const int attribute = difference.FindAttribute("distance_from_b");
  ASSERT_GE(attribute, 0);
  EXPECT_EQ(difference.Attributes[attribute].Unit, "mm");
  const auto& range = difference.Attributes[attribute].Range;
  EXPECT_TRUE(difference.Attributes[attribute].HasRange);
  EXPECT_DOUBLE_EQ(range[0], -range[1]);
  EXPECT_NEAR(range[1], 0.01, 1e-5);
  // Every step: A's lumen with B's distance at each vertex (against the inward normals: -0.01),
  // and A's own attribute beside it.
  vtkISRCache cache;
  for (int t = 0; t < 2; ++t)
  {
    vtkISRElementFiles::Selection selection;
    selection.Element = difference.FindElement("lumen");
    selection.TimeStep = t;
    selection.Attributes = { attribute, difference.FindAttribute("z") };
    std::vector<std::string> errors;
    const auto files =
      vtkISRElementFiles::Pin(cache, difference, selection, vtkISRElementFiles::Mode::Load, errors);
    ASSERT_TRUE(files && errors.empty());
    ASSERT_EQ(files.GetAttributeFiles().size(), 2u);
    const float* values = files.GetAttributeFiles()[0]->GetValues();
    for (std::uint64_t v = 0; v < files.GetMesh()->GetVertexCount(); v += 97)
      ASSERT_NEAR(values[v], -0.01, 1.5e-4) << "step " << t << ", vertex " << v; // cos 0.988 at most
  }
  EXPECT_EQ(isrTest::RunIsr({ "verify", out }).ExitCode, 0);
  const auto again = isrTest::RunIsr({ "compare", sceneA, sceneB, "--element", "lumen", "--scene", out });
  EXPECT_EQ(again.ExitCode, 1);
  EXPECT_NE(again.Output.find(out + ": not empty"), std::string::npos) << again.Output;
}
