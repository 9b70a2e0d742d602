// Clip planes and caps on vtkISRCutoffMapper (vtkISRClipShader): the cap of a cut through a
// closed tube has the cross-section's area, the same at any scale and place; a plane that misses
// the model changes no pixel; a moved plane costs no upload.
#include "isrRenderTestUtilities.h"
#include "isrTestUtilities.h"
#include "isrTubeFixture.h"

#include "vtkISRCapMask.h"
#include "vtkISRClipPlane.h"
#include "vtkISRCutoffMapper.h"
#include "vtkISRRenderSteps.h"
#include "vtkISRSSAOPass.h"
#include "vtkISRShadowCubePass.h"
#include "vtkISRSurfaceTopology.h"

#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkCutter.h"
#include "vtkPlane.h"
#include "vtkPolygon.h"
#include "vtkRenderStepsPass.h"
#include "vtkSphereSource.h"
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
  vtkNew<vtkISRCapMask> Mask; // as the scene view sets it: caps at the plane's depth

  explicit CapView(vtkPolyData* tube)
  {
    this->Mask->SetRenderer(this->Frame.Renderer);
    this->Mapper->SetCapMask(this->Mask, 0);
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

// A cap at the plane (the mask applies) is the flat cut face, open towards the viewer: SSAO leaves
// its colour everywhere but on a rim along its edges, where the depth steps to the surfaces seen
// through the cut and the occlusion's blur and upsampling reach across the step. In either mode
// and at any resolution of the occlusion. The oblique view of the tube's inside puts the far side of
// the lumen behind part of the cap, drawn before it: its normal must not stay in the G-buffer under
// the cap (the opaque pass blends).
TEST(ClipCaps, SSAOLeavesTheCapUnoccludedButForARimAtItsEdges)
{
  constexpr int Rim = 3; // pixels
  auto tube = ThickTube(1.0, { { 0, 0, 0 } });
  const auto plane = MiddlePlane(1.0, { { 0, 0, 0 } });
  CapView view(tube);
  view.Mapper->SetClipPlanes({ plane });
  view.LookAt(plane, 1.25);
  const auto plain = view.Frame.Pixels();
  auto full = [](const std::vector<unsigned char>& rgb, int x, int y)
  {
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * Side + x);
    return rgb[i] >= 250 && rgb[i + 1] <= 5 && rgb[i + 2] <= 5;
  };
  auto interior = [&](int x, int y)
  {
    for (int dy = -Rim; dy <= Rim; ++dy)
      for (int dx = -Rim; dx <= Rim; ++dx)
        if (x + dx < 0 || y + dy < 0 || x + dx >= Side || y + dy >= Side || !full(plain, x + dx, y + dy))
          return false;
    return true;
  };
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
    int cap = 0, kept = 0, rim = 0, rimKept = 0;
    for (int y = 0; y < Side; ++y)
      for (int x = 0; x < Side; ++x)
      {
        if (!full(plain, x, y))
          continue;
        const bool inside = interior(x, y);
        (inside ? cap : rim) += 1;
        (inside ? kept : rimKept) += full(occluded, x, y);
      }
    ASSERT_GT(cap, 10000);
    EXPECT_EQ(kept, cap) << kept << " of " << cap
                         << " cap pixels away from its edges kept their colour (mode " << mode
                         << ", resolution " << resolution << ")";
    EXPECT_GT(rimKept, rim / 2) << "most of the rim is unoccluded too";
    view.Frame.Renderer->SetPass(nullptr);
  }
}

namespace
{
/// The tube cut as in CapView, and a closed sphere wholly on the kept side of the plane, mostly in
/// the wall (radially 0.5 to 0.9 of the wall's 0.6 to 1): a ray through the cut face meets the
/// sphere's front before the wall's far side; its part in the lumen is seen through the lumen.
struct NeighbourView : CapView
{
  vtkNew<vtkISRCutoffMapper> SphereMapper;
  vtkNew<vtkActor> Sphere;

  NeighbourView(vtkPolyData* tube, bool masked)
    : CapView(tube)
  {
    vtkNew<vtkSphereSource> source;
    source->SetCenter(0.7, 0.0, 2.6);
    source->SetRadius(0.2);
    source->SetThetaResolution(48);
    source->SetPhiResolution(48);
    source->Update();
    this->SphereMapper->SetInputData(source->GetOutput());
    this->Sphere->SetMapper(this->SphereMapper);
    this->Sphere->GetProperty()->SetColor(0, 1, 0);
    this->Sphere->GetProperty()->SetAmbient(0);
    this->Sphere->GetProperty()->SetDiffuse(1);
    this->Sphere->GetProperty()->SetSpecular(0);
    this->Frame.Renderer->AddActor(this->Sphere);
    this->SphereMapper->SetCapClipped(true);
    const auto plane = MiddlePlane(1.0, { { 0, 0, 0 } });
    this->Mapper->SetClipPlanes({ plane });
    this->SphereMapper->SetClipPlanes({ plane });
    this->Mapper->SetCapMask(masked ? this->Mask.GetPointer() : nullptr, 0);
    this->SphereMapper->SetCapMask(masked ? this->Mask.GetPointer() : nullptr, 1);
    this->LookAt(plane, 1.25);
  }

  static int GreenPixels(const std::vector<unsigned char>& rgb)
  {
    int count = 0;
    for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
      count += rgb[i + 1] > rgb[i] + 40;
    return count;
  }
};
}

// A cut is a solid cut: a surface that reaches into the cut volume behind the plane (ISR3D's
// overlapping tissues) stays behind the cap, which the mask puts at the plane's depth. Without the
// mask the cap is at the depth of the wall's far face and the sphere shows through it.
TEST(ClipCaps, ASurfaceReachingIntoTheCutVolumeStaysBehindTheCap)
{
  auto tube = ThickTube(1.0, { { 0, 0, 0 } });
  for (const bool parallel : { true, false })
  {
    // The perspective camera is the parallel one's, with the view angle that frames the same.
    auto project = [parallel](CapView& view)
    {
      vtkCamera* camera = view.Frame.Renderer->GetActiveCamera();
      camera->SetParallelProjection(parallel);
      camera->SetViewAngle(2 * vtkMath::DegreesFromRadians(std::atan(1.25 / camera->GetDistance())));
      view.Frame.Renderer->ResetCameraClippingRange();
    };
    CapView alone(tube);
    alone.Mapper->SetClipPlanes({ MiddlePlane(1.0, { { 0, 0, 0 } }) });
    alone.LookAt(MiddlePlane(1.0, { { 0, 0, 0 } }), 1.25);
    project(alone);
    const auto capOnly = alone.Frame.Pixels();
    const int capAlone = CapView::FacingPixels(capOnly);
    ASSERT_GT(capAlone, 10000);
    // Cap pixels of the tube alone that are not the cap's colour with the sphere there.
    auto coveredCap = [&](const std::vector<unsigned char>& rgb)
    {
      int covered = 0;
      for (std::size_t i = 0; i + 2 < rgb.size(); i += 3)
        covered += CapView::FacingPixels({ capOnly[i], capOnly[i + 1], capOnly[i + 2] }) == 1 &&
                   CapView::FacingPixels({ rgb[i], rgb[i + 1], rgb[i + 2] }) == 0;
      return covered;
    };

    NeighbourView masked(tube, true);
    project(masked);
    const auto solid = masked.Frame.Pixels();
    EXPECT_EQ(coveredCap(solid), 0) << (parallel ? "parallel" : "perspective");
    EXPECT_EQ(CapView::FacingPixels(solid), capAlone) << (parallel ? "parallel" : "perspective");
    EXPECT_GE(masked.Mask->GetBuildCount(), 1);

    NeighbourView unmasked(tube, false);
    project(unmasked);
    EXPECT_GT(coveredCap(unmasked.Frame.Pixels()), 1000) << "the scene tests nothing";
  }
}

// Where the ray at the plane is outside the wall (in the lumen), the sphere's side in the lumen is
// seen as usual: the mask hides only what lies inside the cut volume.
TEST(ClipCaps, TheMaskLeavesWhatIsOutsideTheCutVolumeVisible)
{
  auto tube = ThickTube(1.0, { { 0, 0, 0 } });
  NeighbourView masked(tube, true);
  masked.Mapper->SetClipPlanes({});
  masked.SphereMapper->SetClipPlanes({});
  const int wholeGreen = NeighbourView::GreenPixels(masked.Frame.Pixels());
  EXPECT_EQ(wholeGreen, 0) << "uncut, the tube hides the sphere";
  const auto plane = MiddlePlane(1.0, { { 0, 0, 0 } });
  masked.Mapper->SetClipPlanes({ plane });
  masked.SphereMapper->SetClipPlanes({ plane });
  EXPECT_GT(NeighbourView::GreenPixels(masked.Frame.Pixels()), 100);
}

// The mask is built once per render for the view's camera, shared by the SSAO pass's G-buffer;
// the shadow cube's bakes (their own cameras) draw the caps without it.
TEST(ClipCaps, TheMaskIsBuiltOncePerRenderAndSharedByThePasses)
{
  auto tube = ThickTube(1.0, { { 0, 0, 0 } });
  const auto plane = MiddlePlane(1.0, { { 0, 0, 0 } });
  CapView view(tube);
  view.Mapper->SetClipPlanes({ plane });
  view.LookAt(plane, 1.25);
  vtkNew<vtkISRSSAOPass> ssao;
  vtkNew<vtkISRShadowCubePass> cube;
  double bounds[6];
  tube->GetBounds(bounds);
  ssao->SetBounds(bounds);
  cube->SetBounds(bounds);
  view.Frame.Renderer->SetPass(vtkISRRenderSteps::Make(cube, ssao));
  view.Frame.Pixels();
  const int first = view.Mask->GetBuildCount();
  EXPECT_EQ(first, 1);
  // A moved plane bakes the shadows again: still one build a render.
  auto moved = plane;
  moved.Origin[2] += 0.1;
  view.Mapper->SetClipPlanes({ moved });
  for (int i = 0; i < 3; ++i)
    view.Frame.Pixels();
  EXPECT_EQ(view.Mask->GetBuildCount() - first, 3);
}

namespace
{
/// The tube as two surfaces that close its volume only together: the wall (outer side and end
/// rings) and the lumen's side.
std::pair<vtkSmartPointer<vtkPolyData>, vtkSmartPointer<vtkPolyData>> SplitTube(vtkPolyData* tube)
{
  auto part = [tube]
  {
    auto surface = vtkSmartPointer<vtkPolyData>::New();
    surface->SetPoints(tube->GetPoints());
    surface->SetPolys(vtkSmartPointer<vtkCellArray>::New());
    return surface;
  };
  auto wall = part(), lumen = part();
  for (vtkIdType c = 0; c < tube->GetNumberOfCells(); ++c)
  {
    vtkIdType count;
    const vtkIdType* ids;
    tube->GetCellPoints(c, count, ids);
    bool inside = true, endRing = true;
    double first[3];
    tube->GetPoint(ids[0], first);
    for (vtkIdType k = 0; k < count; ++k)
    {
      double p[3];
      tube->GetPoint(ids[k], p);
      inside = inside && std::hypot(p[0], p[1]) < 0.8;
      endRing = endRing && p[2] == first[2];
    }
    (inside && !endRing ? lumen : wall)->GetPolys()->InsertNextCell(count, ids);
  }
  return { wall, lumen };
}
}

// A translucent surface draws no cap but still bounds its group's volume: the wall and a
// translucent lumen side cut together cap the tissue, never the lumen. (Where the ray leaves the
// tissue only through the translucent surface, out of the lumen's open end, no opaque face is
// behind the cut to draw the cap: the cut shows no cap there.)
TEST(ClipCaps, ATranslucentSurfaceOfAGroupStillBoundsItsCap)
{
  auto tube = ThickTube(1.0, { { 0, 0, 0 } });
  const auto plane = MiddlePlane(1.0, { { 0, 0, 0 } });
  CapView whole(tube);
  whole.Mapper->SetClipPlanes({ plane });
  whole.LookAt(plane, 1.25);
  const auto wholePixels = whole.Frame.Pixels();
  const int capWhole = CapView::FacingPixels(wholePixels);
  ASSERT_GT(capWhole, 10000);

  const auto [wall, lumen] = SplitTube(tube);
  CapView split(wall);
  const auto closure = vtkISRSurfaceTopology::ClosedTogether({ wall, lumen });
  ASSERT_TRUE(closure[0].Closed && closure[1].Closed);
  vtkNew<vtkISRCutoffMapper> lumenMapper;
  lumenMapper->SetInputData(lumen);
  vtkNew<vtkActor> lumenActor;
  lumenActor->SetMapper(lumenMapper);
  lumenActor->GetProperty()->SetColor(1, 0, 0);
  lumenActor->GetProperty()->SetOpacity(0.4);
  split.Frame.Renderer->AddActor(lumenActor);
  split.Mapper->SetCapClipped(true);
  split.Mapper->SetCapFrontFaces(closure[0].Inverted);
  split.Mapper->SetCapMask(split.Mask, closure[0].Outer);
  lumenMapper->SetCapClipped(true);
  lumenMapper->SetCapFrontFaces(closure[1].Inverted);
  lumenMapper->SetCapMask(split.Mask, closure[1].Outer);
  split.Mapper->SetClipPlanes({ plane });
  lumenMapper->SetClipPlanes({ plane });
  split.LookAt(plane, 1.25);
  const auto splitPixels = split.Frame.Pixels();
  int outside = 0;
  for (std::size_t i = 0; i + 2 < splitPixels.size(); i += 3)
    outside += CapView::FacingPixels({ splitPixels[i], splitPixels[i + 1], splitPixels[i + 2] }) == 1 &&
               CapView::FacingPixels({ wholePixels[i], wholePixels[i + 1], wholePixels[i + 2] }) == 0;
  EXPECT_LE(outside, 0.001 * capWhole) << "cap pixels where the whole tube has none (the lumen)";
  EXPECT_GT(CapView::FacingPixels(splitPixels), 0.7 * capWhole);
}

// The cap code writes gl_FragDepth; a fragment that is not a cap keeps the depth VTK gave it, its
// coincident-topology offset included: of two closed boxes with one face in common, the one
// pulled forward by its offset is seen there, the other one without it.
TEST(ClipCaps, SurfacesThatAreNotCutKeepTheirCoincidentTopologyOffset)
{
  const int resolve = vtkMapper::GetResolveCoincidentTopology();
  vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
  for (const bool offset : { false, true })
  {
    Scene frame(200, 200);
    vtkNew<vtkISRCapMask> mask;
    mask->SetRenderer(frame.Renderer);
    vtkNew<vtkCubeSource> large, small;
    large->SetBounds(-1, 1, -1, 1, -1, 0);
    small->SetBounds(-0.5, 0.5, -0.5, 0.5, -0.5, 0);
    const vtkISRClipPlane missing{ { { 0, 0, -5 } }, { { 0, 0, 1 } } }; // keeps both boxes whole
    std::vector<vtkSmartPointer<vtkISRCutoffMapper>> mappers;
    int group = 0;
    for (auto& [source, green] : { std::pair{ large.Get(), 0.0 }, std::pair{ small.Get(), 1.0 } })
    {
      source->Update();
      auto mapper = vtkSmartPointer<vtkISRCutoffMapper>::New();
      mapper->SetInputData(source->GetOutput());
      mapper->SetClipPlanes({ missing });
      mapper->SetCapClipped(true);
      mapper->SetCapMask(mask, group++);
      vtkNew<vtkActor> actor;
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(1 - green, green, 0);
      actor->GetProperty()->SetAmbient(1);
      actor->GetProperty()->SetDiffuse(0);
      frame.Renderer->AddActor(actor);
      mappers.push_back(mapper);
    }
    if (offset)
      mappers[0]->SetRelativeCoincidentTopologyPolygonOffsetParameters(-4, -4);
    vtkCamera* camera = frame.Renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetPosition(0, 0, 10);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 1, 0);
    camera->SetParallelScale(1.5);
    frame.Renderer->ResetCameraClippingRange();
    const auto pixels = frame.Pixels();
    const std::size_t centre = 3 * (100 * 200 + 100);
    EXPECT_TRUE(mappers[0]->GetLastDrawCapped());
    if (offset)
      EXPECT_GT(pixels[centre], 200) << "the large box, pulled forward, is in front";
    else
      EXPECT_GT(pixels[centre + 1], 200) << "at equal depth the box drawn last is seen";
  }
  vtkMapper::SetResolveCoincidentTopology(resolve);
}
