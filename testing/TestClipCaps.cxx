// Clip planes and caps on vtkISRCutoffMapper (vtkISRClipShader): the cap of a cut through a
// closed tube has the cross-section's area, the same at any scale and place; a plane that misses
// the model changes no pixel; a moved plane costs no upload.
#include "isrRenderTestUtilities.h"
#include "isrTestUtilities.h"
#include "isrTubeFixture.h"

#include "vtkISRClipPlane.h"
#include "vtkISRCutoffMapper.h"
#include "vtkISRRenderSteps.h"
#include "vtkISRSSAOPass.h"
#include "vtkISRSurfaceTopology.h"

#include "vtkCamera.h"
#include "vtkCutter.h"
#include "vtkPlane.h"
#include "vtkPolygon.h"
#include "vtkRenderStepsPass.h"
#include "vtkStripper.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using isrRenderTest::Scene;

namespace
{
constexpr int Side = 600;
constexpr double TiltDegrees = 30.0;

vtkSmartPointer<vtkPolyData> ThickTube(double scale, const std::array<double, 3>& offset)
{
  return isrTest::ThickTube(0.6, 1.0, 4.0, 96, scale, offset);
}

/// The plane through the tube's middle, tilted about x (so the tube's far end, seen through the
/// cut, is not lit like the cap).
vtkISRClipPlane MiddlePlane(double scale, const std::array<double, 3>& offset)
{
  const double tilt = vtkMath::RadiansFromDegrees(TiltDegrees);
  return { { { offset[0], offset[1], offset[2] + 2 * scale } }, { { 0, std::sin(tilt), std::cos(tilt) } } };
}

/// The area of the cross-section from VTK's cutter: the outer loop less the inner one.
double CutterArea(vtkPolyData* tube, const vtkISRClipPlane& plane)
{
  vtkNew<vtkPlane> implicit;
  implicit->SetOrigin(plane.Origin.data());
  implicit->SetNormal(plane.Normal.data());
  vtkNew<vtkCutter> cutter;
  cutter->SetInputData(tube);
  cutter->SetCutFunction(implicit);
  vtkNew<vtkStripper> loops;
  loops->SetInputConnection(cutter->GetOutputPort());
  loops->JoinContiguousSegmentsOn();
  loops->Update();
  vtkPolyData* lines = loops->GetOutput();
  std::vector<double> areas;
  for (vtkIdType c = 0; c < lines->GetNumberOfCells(); ++c)
  {
    vtkIdType count;
    const vtkIdType* ids;
    lines->GetCellPoints(c, count, ids);
    std::vector<vtkIdType> loop(ids, ids + count);
    if (loop.size() > 1 && loop.front() == loop.back())
      loop.pop_back();
    double normal[3];
    areas.push_back(
      vtkPolygon::ComputeArea(lines->GetPoints(), static_cast<int>(loop.size()), loop.data(), normal));
  }
  EXPECT_EQ(areas.size(), 2u) << "an outer and an inner loop";
  std::sort(areas.begin(), areas.end());
  return areas.size() == 2 ? areas[1] - areas[0] : 0.0;
}

struct CapView
{
  Scene Frame{ Side, Side };
  vtkNew<vtkISRCutoffMapper> Mapper;
  vtkNew<vtkActor> Actor;

  explicit CapView(vtkPolyData* tube)
  {
    this->Mapper->SetInputData(tube);
    this->Mapper->ScalarVisibilityOff();
    this->Actor->SetMapper(this->Mapper);
    // Lit only by the diffuse headlight: a face towards the camera is exactly the colour.
    this->Actor->GetProperty()->SetColor(1, 0, 0);
    this->Actor->GetProperty()->SetAmbient(0);
    this->Actor->GetProperty()->SetDiffuse(1);
    this->Actor->GetProperty()->SetSpecular(0);
    this->Frame.Renderer->AddActor(this->Actor);
    const auto closure = vtkISRSurfaceTopology::ClosedTogether({ tube });
    this->Mapper->SetCapClipped(closure[0].Closed);
    this->Mapper->SetCapFrontFaces(closure[0].Inverted);
  }

  /// Looks at `plane` from its cut side along its normal, `halfHeight` world units above and below.
  void LookAt(const vtkISRClipPlane& plane, double halfHeight)
  {
    vtkCamera* camera = this->Frame.Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(plane.Origin.data());
    const auto n = plane.Equation();
    camera->SetPosition(plane.Origin[0] - 10 * halfHeight * n[0], plane.Origin[1] - 10 * halfHeight * n[1],
      plane.Origin[2] - 10 * halfHeight * n[2]);
    camera->SetViewUp(1, 0, 0);
    camera->SetParallelScale(halfHeight);
    this->Frame.Renderer->ResetCameraClippingRange();
  }

  /// Pixels of the full material colour: faces towards the camera (the cap, when there is one).
  static int FacingPixels(const std::vector<unsigned char>& rgb)
  {
    int count = 0;
    for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
      count += rgb[i] >= 250 && rgb[i + 1] <= 5 && rgb[i + 2] <= 5;
    return count;
  }
};

double CapAreaFromPixels(double scale, const std::array<double, 3>& offset)
{
  auto tube = ThickTube(scale, offset);
  const auto plane = MiddlePlane(scale, offset);
  CapView view(tube);
  view.Mapper->SetClipPlanes({ plane });
  view.LookAt(plane, 1.25 * scale);
  const auto pixels = view.Frame.Pixels();
  EXPECT_TRUE(view.Mapper->GetLastDrawCapped());
  const double pixelSide = 2 * 1.25 * scale / Side;
  return CapView::FacingPixels(pixels) * pixelSide * pixelSide;
}
}

TEST(ClipCaps, TheCapOfATubeHasTheAreaOfItsCrossSection)
{
  auto tube = ThickTube(1.0, { { 0, 0, 0 } });
  const double expected = CutterArea(tube, MiddlePlane(1.0, { { 0, 0, 0 } }));
  ASSERT_GT(expected, 2.0); // pi (1 - 0.36) / cos(30 degrees) for a round tube
  EXPECT_NEAR(CapAreaFromPixels(1.0, { { 0, 0, 0 } }) / expected, 1.0, 0.01);
}

TEST(ClipCaps, TheCapIsTheSameAtAnyScaleAndPlace)
{
  const double unit = CapAreaFromPixels(1.0, { { 0, 0, 0 } });
  for (const double scale : { 1e-4, 1e-2, 1e2, 1e4 })
  {
    const std::array<double, 3> offset{ { 300 * scale, -700 * scale, 1000 * scale } };
    EXPECT_NEAR(CapAreaFromPixels(scale, offset) / (scale * scale) / unit, 1.0, 0.005) << "scale " << scale;
  }
}

TEST(ClipCaps, WithoutCapsTheCutShowsNoFaceTowardsTheCamera)
{
  auto tube = ThickTube(1.0, { { 0, 0, 0 } });
  const auto plane = MiddlePlane(1.0, { { 0, 0, 0 } });
  CapView view(tube);
  view.Mapper->SetClipPlanes({ plane });
  view.Mapper->SetCapClipped(false);
  view.LookAt(plane, 1.25);
  EXPECT_LT(CapView::FacingPixels(view.Frame.Pixels()), 50);
  EXPECT_FALSE(view.Mapper->GetLastDrawCapped());
}

TEST(ClipCaps, APlaneThatMissesTheModelChangesNoPixel)
{
  auto tube = ThickTube(1.0, { { 0, 0, 0 } });
  CapView view(tube);
  view.LookAt(MiddlePlane(1.0, { { 0, 0, 0 } }), 2.5);
  const auto whole = view.Frame.Pixels();
  view.Mapper->SetClipPlanes({ vtkISRClipPlane{ { { 0, 0, -1 } }, { { 0, 0, 1 } } } });
  const auto clipped = view.Frame.Pixels();
  int differ = 0, most = 0;
  for (std::size_t i = 0; i < whole.size(); ++i)
  {
    differ += whole[i] != clipped[i];
    most = std::max(most, std::abs(int(whole[i]) - int(clipped[i])));
  }
  EXPECT_EQ(differ, 0) << "largest difference " << most;
}

TEST(ClipCaps, MovingAPlaneUploadsNothingAndChangesTheMapperTimeNot)
{
  auto tube = ThickTube(1.0, { { 0, 0, 0 } });
  CapView view(tube);
  auto plane = MiddlePlane(1.0, { { 0, 0, 0 } });
  view.Mapper->SetClipPlanes({ plane });
  view.LookAt(plane, 2.5);
  const auto first = view.Frame.Pixels();
  const vtkMTimeType mapperTime = view.Mapper->GetMTime();
  const vtkMTimeType clipTime = view.Mapper->GetClipTime();
  plane.Origin[2] = 3.0;
  view.Mapper->SetClipPlanes({ plane });
  const auto moved = view.Frame.Pixels();
  EXPECT_NE(moved, first);
  EXPECT_EQ(view.Mapper->GetMTime(), mapperTime);  // VTK rebuilds the buffers when it changes
  EXPECT_GT(view.Mapper->GetClipTime(), clipTime); // passes that cache a frame see the move
}

TEST(ClipCaps, BadPlanesAreRefusedAndTheOldOnesKept)
{
  vtkNew<vtkISRCutoffMapper> mapper;
  const vtkISRClipPlane good{ { { 0, 0, 0 } }, { { 0, 0, 1 } } };
  mapper->SetClipPlanes({ good });
  vtkISRClipPlane zero = good;
  zero.Normal = { { 0, 0, 0 } };
  vtkISRClipPlane notANumber = good;
  notANumber.Origin[1] = std::nan("");
  EXPECT_NE(isrTest::VtkError(mapper, [&] { mapper->SetClipPlanes({ zero }); }).find("must not be zero"),
    std::string::npos);
  EXPECT_NE(isrTest::VtkError(mapper,
              [&] {
                mapper->SetClipPlanes({ good, notANumber });
              })
              .find("clip plane 2"),
    std::string::npos);
  EXPECT_NE(isrTest::VtkError(mapper, [&] { mapper->SetClipPlanes(std::vector<vtkISRClipPlane>(7, good)); })
              .find("at most 6"),
    std::string::npos);
  ASSERT_EQ(mapper->GetClipPlanes().size(), 1u);
  EXPECT_EQ(mapper->GetClipPlanes()[0], good);
}

// SSAO would read a cap's depth, the surface's behind it, as the cap's: it leaves caps out, so
// every cap pixel keeps its full colour with SSAO on, in either mode and at any resolution of the
// occlusion. The oblique view of the tube's inside puts the far side of the lumen behind part of
// the cap: drawn before the cap, its normal must not stay in the G-buffer under the cap's "no
// normal" (the opaque pass blends), and its occlusion must not be upsampled onto the cap.
TEST(ClipCaps, SSAOLeavesTheCapUnoccluded)
{
  auto tube = ThickTube(1.0, { { 0, 0, 0 } });
  const auto plane = MiddlePlane(1.0, { { 0, 0, 0 } });
  CapView view(tube);
  view.Mapper->SetClipPlanes({ plane });
  view.LookAt(plane, 1.25);
  const auto plain = view.Frame.Pixels();
  auto full = [](const std::vector<unsigned char>& rgb, std::size_t i)
  { return rgb[i] >= 250 && rgb[i + 1] <= 5 && rgb[i + 2] <= 5; };
  for (const auto& [mode, resolution] : { std::pair{ vtkISRSSAOPass::Horizon, 0.75 },
         std::pair{ vtkISRSSAOPass::Horizon, 0.5 }, std::pair{ vtkISRSSAOPass::Thesis, 0.75 } })
  {
    vtkNew<vtkISRSSAOPass> ssao;
    ssao->SetMode(mode);
    ssao->SetResolutionScale(resolution);
    ssao->SetIntensity(4.0);
    double bounds[6];
    tube->GetBounds(bounds);
    ssao->SetBounds(bounds);
    view.Frame.Renderer->SetPass(vtkISRRenderSteps::Make(ssao));
    const auto occluded = view.Frame.Pixels();
    int cap = 0, kept = 0, darkened = 0;
    for (std::size_t i = 0; i + 2 < plain.size(); i += 3)
    {
      if (full(plain, i))
      {
        ++cap;
        kept += full(occluded, i);
      }
      else
        darkened += occluded[i] + 8 < plain[i];
    }
    ASSERT_GT(cap, 10000);
    EXPECT_EQ(kept, cap) << kept << " of " << cap << " cap pixels kept their colour (mode " << mode
                         << ", resolution " << resolution << ")";
    EXPECT_GT(darkened, 50) << "the occlusion of the tube's inside shows (mode " << mode << ")";
  }
}
