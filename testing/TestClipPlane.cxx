// vtkISRClipPlane (the --clip rule) and vtkISRSurfaceTopology (which surfaces a cut can cap).
#include "isrTubeFixture.h"

#include "vtkISRClipPlane.h"
#include "vtkISRSurfaceTopology.h"

#include "vtkCylinderSource.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkReverseSense.h"
#include "vtkSphereSource.h"
#include "vtkTriangleFilter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
vtkSmartPointer<vtkPolyData> Reversed(vtkPolyData* surface)
{
  vtkNew<vtkReverseSense> reverse;
  reverse->SetInputData(surface);
  reverse->ReverseCellsOn();
  reverse->Update();
  return reverse->GetOutput();
}

/// An open cylinder side (no ends) of radius `radius`, z in [0, 4], wound outwards.
vtkSmartPointer<vtkPolyData> OpenCylinder(double radius)
{
  vtkNew<vtkCylinderSource> cylinder; // along y, centred
  cylinder->SetRadius(radius);
  cylinder->SetHeight(4.0);
  cylinder->SetResolution(48);
  cylinder->CappingOff();
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(cylinder->GetOutputPort());
  triangles->Update();
  return triangles->GetOutput();
}
}

TEST(ClipPlane, ReadsAnOriginAndANormalAndFormatsThemBack)
{
  vtkISRClipPlane plane;
  ASSERT_EQ(vtkISRClipPlane::Parse("1,2.5,-3,0,0,2", plane), "");
  EXPECT_EQ(plane.Origin, (std::array<double, 3>{ { 1, 2.5, -3 } }));
  EXPECT_EQ(plane.Normal, (std::array<double, 3>{ { 0, 0, 2 } }));
  vtkISRClipPlane again;
  ASSERT_EQ(vtkISRClipPlane::Parse(plane.Format(), again), "");
  EXPECT_EQ(again, plane);
  const auto equation = plane.Equation(); // normalised
  EXPECT_DOUBLE_EQ(equation[2], 1.0);
  EXPECT_DOUBLE_EQ(equation[3], 3.0);
}

TEST(ClipPlane, RefusesAZeroOrNonFiniteNormalAndMalformedText)
{
  vtkISRClipPlane plane;
  EXPECT_NE(vtkISRClipPlane::Parse("0,0,0,0,0,0", plane).find("must not be zero"), std::string::npos);
  EXPECT_NE(vtkISRClipPlane::Parse("0,0,0,nan,0,1", plane).find("finite"), std::string::npos);
  EXPECT_NE(vtkISRClipPlane::Parse("inf,0,0,0,0,1", plane).find("origin"), std::string::npos);
  EXPECT_NE(vtkISRClipPlane::Parse("0,0,0,0,1", plane).find("six numbers"), std::string::npos);
  EXPECT_NE(vtkISRClipPlane::Parse("0,0,0,0,1,x", plane).find("\"x\""), std::string::npos);
  EXPECT_NE(vtkISRClipPlane::Parse("0,0,0,0,1,1,", plane).find("six numbers"), std::string::npos);
  EXPECT_EQ(plane, vtkISRClipPlane()); // unchanged by every refusal
}

TEST(ClipPlane, NormalsOfAnyFiniteSizeAreUsable)
{
  vtkISRClipPlane tiny{ { { 0, 0, 0 } }, { { 0, 1e-300, 0 } } };
  vtkISRClipPlane huge{ { { 0, 0, 0 } }, { { 1e300, 1e300, 0 } } };
  EXPECT_EQ(tiny.Problem(), "");
  EXPECT_DOUBLE_EQ(tiny.Equation()[1], 1.0);
  EXPECT_NEAR(huge.Equation()[0], std::sqrt(0.5), 1e-15);
}

TEST(ClipPlane, KeepsAllOfABoxOnlyWhenTheWholeBoxIsOnItsKeptSide)
{
  const double box[6] = { 1000, 1001, -1, 1, -1, 1 };
  EXPECT_TRUE((vtkISRClipPlane{ { { 999, 0, 0 } }, { { 1, 0, 0 } } }.KeepsAll(box)));
  EXPECT_FALSE((vtkISRClipPlane{ { { 1000.5, 0, 0 } }, { { 1, 0, 0 } } }.KeepsAll(box)));
  EXPECT_FALSE((vtkISRClipPlane{ { { 999, 0, 0 } }, { { -1, 0, 0 } } }.KeepsAll(box)));
}

TEST(ClipPlane, AtMostSixPlanesClipAView)
{
  std::vector<vtkISRClipPlane> planes(6);
  EXPECT_EQ(vtkISRClipPlane::CheckAll(planes), "");
  planes.emplace_back();
  EXPECT_NE(vtkISRClipPlane::CheckAll(planes).find("at most 6"), std::string::npos);
  planes.resize(2);
  planes[1].Normal = { { 0, 0, 0 } };
  EXPECT_NE(vtkISRClipPlane::CheckAll(planes).find("clip plane 2"), std::string::npos);
}

TEST(SurfaceTopology, ASphereAndAThickTubeAreClosedAndWoundOutwards)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->Update();
  auto tube = isrTest::ThickTube();
  const auto closure = vtkISRSurfaceTopology::ClosedTogether({ sphere->GetOutput(), tube });
  EXPECT_TRUE(closure[0].Closed);
  EXPECT_FALSE(closure[0].Inverted);
  EXPECT_TRUE(closure[1].Closed);
  EXPECT_FALSE(closure[1].Inverted);
}

TEST(SurfaceTopology, ASurfaceWoundInwardsIsClosedAndInverted)
{
  const auto closure = vtkISRSurfaceTopology::ClosedTogether({ Reversed(isrTest::ThickTube()) });
  EXPECT_TRUE(closure[0].Closed);
  EXPECT_TRUE(closure[0].Inverted);
}

TEST(SurfaceTopology, AnOpenCylinderIsOpenAndNothingIsNoSurface)
{
  EXPECT_FALSE(vtkISRSurfaceTopology::IsClosed(OpenCylinder(1.0)));
  vtkNew<vtkPolyData> empty;
  EXPECT_FALSE(vtkISRSurfaceTopology::IsClosed(empty));
  const auto closure = vtkISRSurfaceTopology::ClosedTogether({ nullptr, empty });
  EXPECT_FALSE(closure[0].Closed);
  EXPECT_FALSE(closure[1].Closed);
}

TEST(SurfaceTopology, TwoOpenSurfacesThatMeetAtTheirEdgesCloseTogether)
{
  // The tube's wall as two elements, each with its own copy of the points: the outer side with
  // the end rings, and the lumen (the inner side) wound outwards as a lumen drawn alone is.
  auto tube = isrTest::ThickTube();
  vtkNew<vtkPolyData> wall, lumen;
  for (vtkPolyData* part : { wall.Get(), lumen.Get() })
  {
    vtkNew<vtkPoints> points;
    points->DeepCopy(tube->GetPoints());
    part->SetPoints(points);
    part->AllocateEstimate(tube->GetNumberOfPolys(), 3);
  }
  for (vtkIdType c = 0; c < tube->GetNumberOfCells(); ++c)
  {
    vtkIdType count;
    const vtkIdType* ids;
    tube->GetCellPoints(c, count, ids);
    double p[3][3];
    for (int k = 0; k < 3; ++k)
      tube->GetPoint(ids[k], p[k]);
    // The inner side: every corner on the inner radius.
    bool inside = true;
    for (int k = 0; k < 3; ++k)
      inside = inside && std::hypot(p[k][0], p[k][1]) < 0.8;
    const bool endRing = p[0][2] == p[1][2] && p[1][2] == p[2][2];
    (inside && !endRing ? lumen.Get() : wall.Get())->InsertNextCell(VTK_TRIANGLE, count, ids);
  }
  auto lumenOutwards = Reversed(lumen);
  EXPECT_FALSE(vtkISRSurfaceTopology::IsClosed(wall));
  EXPECT_FALSE(vtkISRSurfaceTopology::IsClosed(lumenOutwards));
  const auto pair = vtkISRSurfaceTopology::ClosedTogether({ wall, lumenOutwards });
  EXPECT_TRUE(pair[0].Closed);
  EXPECT_FALSE(pair[0].Inverted);
  EXPECT_TRUE(pair[1].Closed);
  EXPECT_TRUE(pair[1].Inverted);
  EXPECT_EQ(pair[0].Outer, 0); // the wall encloses the tissue and the lumen both
  EXPECT_EQ(pair[1].Outer, 0);
  // With an unrelated closed surface in the set, the pair's answer stays.
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(10, 0, 0);
  sphere->Update();
  const auto three = vtkISRSurfaceTopology::ClosedTogether({ sphere->GetOutput(), wall, lumenOutwards });
  EXPECT_TRUE(three[0].Closed && !three[0].Inverted);
  EXPECT_TRUE(three[1].Closed && !three[1].Inverted);
  EXPECT_TRUE(three[2].Closed && three[2].Inverted);
  EXPECT_EQ(three[0].Outer, 0);
  EXPECT_EQ(three[2].Outer, 1);
}
