// vtkISRShadowCubePass: shadow discs measured against the orthographic projection, re-baking,
// composition with SSAO, and baseline images of the demo from three directions.
#include "isrRenderTestUtilities.h"
#include "isrTestUtilities.h"

#include "vtkISRColorMapping.h"
#include "vtkISRColorMaps.h"
#include "vtkISRDemoScene.h"
#include "vtkISRRenderSteps.h"
#include "vtkISRSSAOPass.h"
#include "vtkISRSceneReader.h"

#include "vtkISRShadowCubePass.h"
#include "vtkLight.h"

#include "vtkCameraPass.h"
#include "vtkFloatArray.h"
#include "vtkHardwareSelector.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkRenderState.h"
#include "vtkRenderStepsPass.h"
#include "vtkScalarsToColors.h"
#include "vtkSelection.h"
#include "vtkSelectionNode.h"
#include "vtkSphereSource.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtk_glew.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

using isrRenderTest::Scene;

namespace
{
constexpr double Pi = 3.14159265358979323846;

struct Disc
{
  double X = 0, Y = 0, Radius = 0;
  int Pixels = 0;
};

/// A parallel camera from the corner the walls leave open, framing the cube [-3, 3]^3.
void LookFromTheOpenCorner(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(10, 8, 9);
  camera->SetViewUp(0, 0, 1);
  camera->ParallelProjectionOn();
  camera->SetParallelScale(5.2);
  renderer->ResetCameraClippingRange(-4, 4, -4, 4, -4, 4);
}

/// The cube [-3, 3]^3 seen from its open corner, no padding, no shadow yet (strength 0).
vtkSmartPointer<vtkISRShadowCubePass> CubeSeenFromTheOpenCorner(Scene& scene)
{
  LookFromTheOpenCorner(scene.Renderer);
  auto cube = vtkSmartPointer<vtkISRShadowCubePass>::New();
  const double bounds[6] = { -3, 3, -3, 3, -3, 3 };
  cube->SetBounds(bounds);
  cube->SetPadding(0.0);
  cube->SetShadowStrength(0.0);
  scene.Renderer->SetPass(vtkISRRenderSteps::Make(cube));
  return cube;
}

/// Pixels whose brightness drops by more than half the shadow's full effect.
std::vector<bool> ShadowMask(
  const std::vector<unsigned char>& lit, const std::vector<unsigned char>& shadowed)
{
  std::vector<bool> mask(lit.size() / 3);
  for (std::size_t i = 0; i < mask.size(); ++i)
  {
    const int a = lit[3 * i] + lit[3 * i + 1] + lit[3 * i + 2];
    const int b = shadowed[3 * i] + shadowed[3 * i + 1] + shadowed[3 * i + 2];
    mask[i] = a - b > 3 * 40;
  }
  return mask;
}

/// The expected ellipse of a circle on a wall, as the polygon of its projected boundary.
Disc ExpectedDisc(Scene& scene, int axis, double wall, const double centre[3], double radius)
{
  const int u = (axis + 1) % 3, v = (axis + 2) % 3;
  double area = 0;
  int cx, cy;
  double p[3] = { centre[0], centre[1], centre[2] };
  p[axis] = wall;
  scene.ToDisplay(p[0], p[1], p[2], cx, cy);
  std::vector<std::pair<double, double>> polygon;
  for (int k = 0; k < 360; ++k)
  {
    double q[3] = { p[0], p[1], p[2] };
    q[u] += radius * std::cos(2 * Pi * k / 360);
    q[v] += radius * std::sin(2 * Pi * k / 360);
    scene.Renderer->SetWorldPoint(q[0], q[1], q[2], 1.0);
    scene.Renderer->WorldToDisplay();
    polygon.emplace_back(scene.Renderer->GetDisplayPoint()[0], scene.Renderer->GetDisplayPoint()[1]);
  }
  for (std::size_t k = 0; k < polygon.size(); ++k)
  {
    const auto& a = polygon[k];
    const auto& b = polygon[(k + 1) % polygon.size()];
    area += a.first * b.second - b.first * a.second;
  }
  Disc disc;
  disc.X = cx;
  disc.Y = cy;
  disc.Radius = std::sqrt(std::abs(area) / 2 / Pi);
  return disc;
}
}

TEST(ShadowCubePass, DiscsMatchTheOrthographicProjections)
{
  Scene scene(512, 512);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(96);
  sphere->SetPhiResolution(96);
  sphere->Update();
  vtkActor* ball = scene.Add(sphere->GetOutput());
  const double centre[3] = { 1.0, -0.5, 0.5 };
  ball->SetPosition(centre[0], centre[1], centre[2]);
  LookFromTheOpenCorner(scene.Renderer);

  vtkNew<vtkISRShadowCubePass> cube;
  const double bounds[6] = { -3, 3, -3, 3, -3, 3 };
  cube->SetBounds(bounds);
  cube->SetPadding(0.0);
  cube->SetDepthResolution(512);
  scene.Renderer->SetPass(vtkISRRenderSteps::Make(cube));
  cube->SetShadowStrength(0.0);
  const auto lit = scene.Pixels();
  cube->SetShadowStrength(1.0);
  const auto shadowed = scene.Pixels();
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
  const auto mask = ShadowMask(lit, shadowed);

  // The camera looks from +x+y+z: the walls at x, y, z = -3 face away from it.
  Disc expected[3];
  for (int axis = 0; axis < 3; ++axis)
    expected[axis] = ExpectedDisc(scene, axis, -3.0, centre, 1.0);
  Disc measured[3];
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x)
    {
      if (!mask[static_cast<std::size_t>(y) * 512 + x])
        continue;
      int nearest = 0;
      double best = 1e30;
      for (int axis = 0; axis < 3; ++axis)
      {
        const double d = std::hypot(x - expected[axis].X, y - expected[axis].Y);
        if (d < best)
        {
          best = d;
          nearest = axis;
        }
      }
      measured[nearest].X += x;
      measured[nearest].Y += y;
      ++measured[nearest].Pixels;
    }
  for (int axis = 0; axis < 3; ++axis)
  {
    ASSERT_GT(measured[axis].Pixels, 100) << "no shadow on the wall of axis " << axis;
    const double mx = measured[axis].X / measured[axis].Pixels, my = measured[axis].Y / measured[axis].Pixels;
    const double radius = std::sqrt(measured[axis].Pixels / Pi);
    EXPECT_NEAR(mx, expected[axis].X, 2.0) << "axis " << axis;
    EXPECT_NEAR(my, expected[axis].Y, 2.0) << "axis " << axis;
    EXPECT_NEAR(radius, expected[axis].Radius, 2.0) << "axis " << axis;
  }
  // A wall point outside every projection keeps its colour.
  int fx, fy;
  scene.ToDisplay(-3.0, 2.0, -2.0, fx, fy);
  EXPECT_FALSE(mask[static_cast<std::size_t>(fy) * 512 + fx]);
  EXPECT_GT(isrRenderTest::MeanRatio(shadowed, lit, 512, fx, fy), 0.99);

  // Rotating the camera does not re-bake; moving the sphere does.
  const int bakes = cube->GetBakeCount();
  scene.Renderer->GetActiveCamera()->Azimuth(10);
  scene.Window->Render();
  EXPECT_EQ(cube->GetBakeCount(), bakes);
  ball->SetPosition(0.5, 0.5, 0.5);
  scene.Window->Render();
  EXPECT_EQ(cube->GetBakeCount(), bakes + 1);
}

TEST(ShadowCubePass, ComposesWithSSAOInEitherOrder)
{
  for (const bool cubeOutside : { true, false })
  {
    Scene scene(320, 320);
    vtkNew<vtkSphereSource> sphere;
    sphere->Update();
    scene.Add(sphere->GetOutput());
    vtkCamera* camera = scene.Renderer->GetActiveCamera();
    camera->SetPosition(3, 2.5, 2.8);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
    vtkNew<vtkISRShadowCubePass> cube;
    cube->SetShadowStrength(1.0);
    vtkNew<vtkISRSSAOPass> ssao;
    scene.Renderer->SetPass(
      cubeOutside ? vtkISRRenderSteps::Make(ssao, cube) : vtkISRRenderSteps::Make(cube, ssao));
    scene.Renderer->ResetCamera();
    const auto pixels = scene.Pixels();
    EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
    // The shadow of the sphere on the floor wall (z minimum) is there, under the sphere.
    const auto box = cube->GetBox();
    int x, y;
    scene.ToDisplay(0, 0, box[4], x, y);
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * 320 + x);
    EXPECT_LT(pixels[i] + pixels[i + 1] + pixels[i + 2], 3 * 200)
      << (cubeOutside ? "cube outside" : "SSAO outside");
    EXPECT_EQ(cube->GetBakeCount() >= 1, true);
  }
}

namespace
{
/// A lit sphere at the origin in the cube, seen from a corner; the floor wall's pixel under it.
struct FloorScene
{
  Scene View{ 320, 320 };
  vtkNew<vtkSphereSource> Sphere;
  vtkActor* Ball = nullptr;
  vtkNew<vtkISRShadowCubePass> Cube;

  FloorScene()
  {
    this->Sphere->Update();
    this->Ball = this->View.Add(this->Sphere->GetOutput());
    vtkCamera* camera = this->View.Renderer->GetActiveCamera();
    camera->SetPosition(3, 2.5, 2.8);
    camera->SetFocalPoint(0, 0, 0);
    camera->SetViewUp(0, 0, 1);
    const double bounds[6] = { -2, 2, -2, 2, -2, 2 };
    this->Cube->SetBounds(bounds);
    this->Cube->SetShadowStrength(1.0);
    this->View.Renderer->SetPass(vtkISRRenderSteps::Make(this->Cube));
    const double view[6] = { -2.5, 2.5, -2.5, 2.5, -2.5, 2.5 };
    this->View.Renderer->ResetCamera(view);
  }
  /// The sum of the pixel's channels (-1: the point is not on the screen).
  int FloorUnderTheBall()
  {
    const auto pixels = this->View.Pixels();
    int x, y;
    this->View.ToDisplay(0, 0, this->Cube->GetBox()[4], x, y);
    if (x < 0 || y < 0 || x >= 320 || y >= 320)
      return -1;
    const std::size_t i = 3 * (static_cast<std::size_t>(y) * 320 + x);
    return pixels[i] + pixels[i + 1] + pixels[i + 2];
  }
};
}

namespace
{
/// Turns the depth test off, then renders its delegate: the state ParaView's frames start in.
class DepthTestOffPass : public vtkRenderPass
{
public:
  static DepthTestOffPass* New();
  vtkTypeMacro(DepthTestOffPass, vtkRenderPass);
  vtkSmartPointer<vtkRenderPass> Delegate;
  void Render(const vtkRenderState* s) override
  {
    static_cast<vtkOpenGLRenderWindow*>(s->GetRenderer()->GetRenderWindow())
      ->GetState()
      ->vtkglDisable(GL_DEPTH_TEST);
    this->Delegate->Render(s);
    this->NumberOfRenderedProps = this->Delegate->GetNumberOfRenderedProps();
  }
};
vtkStandardNewMacro(DepthTestOffPass);
}

TEST(ShadowCubePass, BakesWithTheDepthTestOffAtTheStartOfAFrame)
{
  // ParaView starts its frames with the depth test off (after its overlays): a bake that
  // inherited it wrote no depth, and every map after the first frame was empty.
  FloorScene scene;
  const int shadowed = scene.FloorUnderTheBall();
  scene.Cube->SetShadowStrength(0.0);
  const int lit = scene.FloorUnderTheBall();
  ASSERT_LT(shadowed, lit - 60) << "no shadow to begin with";
  scene.Cube->SetShadowStrength(1.0);
  vtkNew<DepthTestOffPass> depthTestOff;
  depthTestOff->Delegate = vtkISRRenderSteps::MakeWithoutCamera(scene.Cube);
  vtkNew<vtkCameraPass> camera;
  camera->SetDelegatePass(depthTestOff);
  scene.View.Renderer->SetPass(camera);
  const int bakes = scene.Cube->GetBakeCount();
  scene.Ball->SetPosition(0.01, 0, 0); // re-bake
  const int rebaked = scene.FloorUnderTheBall();
  EXPECT_EQ(scene.Cube->GetBakeCount(), bakes + 1);
  EXPECT_NEAR(rebaked, shadowed, 30);
}

TEST(ShadowCubePass, ReBakesForShapeChangesOnly)
{
  FloorScene scene;
  scene.FloorUnderTheBall();
  int bakes = scene.Cube->GetBakeCount();
  // What ParaView does on every render: its mapper and lookup table modified, nothing moved.
  scene.Ball->GetMapper()->Modified();
  scene.Ball->GetMapper()->GetLookupTable()->Modified();
  scene.FloorUnderTheBall();
  EXPECT_EQ(scene.Cube->GetBakeCount(), bakes);
  // New data, a cutoff (fragments discarded in the bake too), a transform: each re-bakes.
  scene.Sphere->SetThetaResolution(12);
  scene.Sphere->Update();
  scene.FloorUnderTheBall();
  EXPECT_EQ(scene.Cube->GetBakeCount(), ++bakes);
  vtkISRColorMapping::SetCutoff(scene.Ball, -1.0, 1.0);
  scene.FloorUnderTheBall();
  EXPECT_EQ(scene.Cube->GetBakeCount(), ++bakes);
  scene.Ball->SetScale(0.5);
  scene.FloorUnderTheBall();
  EXPECT_EQ(scene.Cube->GetBakeCount(), ++bakes);
}

TEST(ShadowCubePass, ElementColorsShadowEachPropInItsColour)
{
  // A red sphere above a blue one (z) and a green one beside them (x): on the floor, under the
  // pair, the upper (red: nearer the map's +z side) shows; the green one's shadow is green.
  Scene scene(400, 400);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(0.5);
  sphere->SetThetaResolution(32);
  sphere->SetPhiResolution(32);
  sphere->Update();
  const double placements[3][6] = { { -1, 0, 1, 1, 0, 0 }, { -1, 0, -1, 0, 0, 1 }, { 1, 0, 0, 0, 1, 0 } };
  for (const auto& placement : placements)
  {
    vtkActor* ball = scene.Add(sphere->GetOutput());
    ball->SetPosition(placement[0], placement[1], placement[2]);
    ball->GetProperty()->SetColor(placement[3], placement[4], placement[5]);
  }
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(3, -6, 7); // from above the front: the floor (z minimum) is a far wall
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  vtkNew<vtkISRShadowCubePass> cube;
  const double bounds[6] = { -2, 2, -2, 2, -2, 2 };
  cube->SetBounds(bounds);
  cube->SetPadding(0.0);
  cube->SetShadowStrength(1.0);
  scene.Renderer->SetPass(vtkISRRenderSteps::Make(cube));
  const double view[6] = { -2, 2, -2, 2, -2, 2 };
  scene.Renderer->ResetCamera(view);
  auto colourAt = [&](const std::vector<unsigned char>& pixels, double x, double y)
  {
    int px, py;
    scene.ToDisplay(x, y, -2.0, px, py);
    const std::size_t i = 3 * (static_cast<std::size_t>(py) * 400 + px);
    return std::array<int, 3>{ { pixels[i], pixels[i + 1], pixels[i + 2] } };
  };
  // Floor points under the balls (in view past them) and one outside every shadow.
  const double underPair[2] = { -1.0, 0.0 }, underGreen[2] = { 1.0, 0.0 }, bare[2] = { 0.0, 1.5 };
  const auto mono = scene.Pixels();
  cube->ElementColorsOn();
  const auto coloured = scene.Pixels();
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
  const auto red = colourAt(coloured, underPair[0], underPair[1]);
  EXPECT_GT(red[0], red[1] + 100) << red[0] << " " << red[1] << " " << red[2];
  EXPECT_GT(red[0], red[2] + 100);
  const auto green = colourAt(coloured, underGreen[0], underGreen[1]);
  EXPECT_GT(green[1], green[0] + 100) << green[0] << " " << green[1] << " " << green[2];
  EXPECT_GT(green[1], green[2] + 100);
  // Mono: the same places are grey shadow; a bare floor point is the same in both.
  const auto grey = colourAt(mono, underPair[0], underPair[1]);
  EXPECT_LT(std::abs(grey[0] - grey[2]), 30);
  EXPECT_LT(grey[0], 160);
  EXPECT_EQ(colourAt(mono, bare[0], bare[1]), colourAt(coloured, bare[0], bare[1]));
}

TEST(ShadowCubePass, CutOffPartsCastNoShadow)
{
  // A sphere whose upper half (z > 0) is cut off by the colour mapping's cutoff: the bake renders
  // the same shader, so the shadow on the x wall is the lower half-disc only.
  Scene scene(400, 400);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(64);
  sphere->Update();
  vtkPolyData* data = sphere->GetOutput();
  vtkNew<vtkFloatArray> height;
  height->SetName("height");
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
    height->InsertNextValue(static_cast<float>(data->GetPoint(i)[2]));
  data->GetPointData()->AddArray(height);
  vtkActor* ball = scene.Add(data);
  const vtkISRColorMaps::Registry registry;
  vtkISRColorMapping::Settings settings;
  settings.Attribute = "height";
  settings.ColorMap = *registry.FindColorMap("viridis");
  settings.Scale = *registry.FindScale("linear");
  settings.Range = { { -1, 1 } };
  settings.Cutoff = { { -2, 0 } };
  vtkISRColorMapping::Apply(ball, settings);
  vtkSmartPointer<vtkISRShadowCubePass> cube = CubeSeenFromTheOpenCorner(scene);
  const auto lit = scene.Pixels();
  cube->SetShadowStrength(1.0);
  const auto shadowed = scene.Pixels();
  int x, y;
  scene.ToDisplay(-3.0, 0.0, -0.5, x, y); // under the kept lower half
  EXPECT_LT(isrRenderTest::MeanRatio(shadowed, lit, 400, x, y), 0.7);
  scene.ToDisplay(-3.0, 0.0, 0.5, x, y); // under the cut-off upper half
  EXPECT_GT(isrRenderTest::MeanRatio(shadowed, lit, 400, x, y), 0.98);
}

TEST(ShadowCubePass, TranslucentPropsCastAShadowAsLightAsTheyAreTranslucent)
{
  // A sphere in front of the x wall: its shadow's darkness against the opaque sphere's. Each
  // translucent layer over a texel lets (1 - opacity) through, so a closed surface of opacity a
  // covers 1 - (1 - a)^2 (two layers); opacity 0 casts nothing.
  Scene scene(400, 400);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(48);
  sphere->Update();
  vtkActor* ball = scene.Add(sphere->GetOutput(), 0.9, 0.2, 0.2);
  vtkSmartPointer<vtkISRShadowCubePass> cube = CubeSeenFromTheOpenCorner(scene);
  const auto lit = scene.Pixels();
  cube->SetShadowStrength(1.0);
  int x, y;
  scene.ToDisplay(-3.0, 0.0, 0.0, x, y); // the middle of the sphere's shadow on the x wall
  auto darkening = [&]() { return 1.0 - isrRenderTest::MeanRatio(scene.Pixels(), lit, 400, x, y); };
  const double opaque = darkening();
  ASSERT_GT(opaque, 0.2);
  for (const double opacity : { 0.5, 0.2 })
  {
    ball->GetProperty()->SetOpacity(opacity);
    const double expected = 1.0 - (1.0 - opacity) * (1.0 - opacity);
    EXPECT_NEAR(darkening() / opaque, expected, 0.06) << "opacity " << opacity;
  }
  ball->GetProperty()->SetOpacity(0.0);
  EXPECT_LT(darkening() / opaque, 0.02) << "an invisible prop casts a shadow";
  // In element colours too: lighter, and still the prop's colour.
  cube->ElementColorsOn();
  ball->GetProperty()->SetOpacity(1.0);
  const auto solid = scene.Pixels();
  ball->GetProperty()->SetOpacity(0.5);
  const auto light = scene.Pixels();
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * 400 + x);
  EXPECT_GT(light[i] + light[i + 1] + light[i + 2], solid[i] + solid[i + 1] + solid[i + 2] + 30);
  EXPECT_GT(light[i], light[i + 1] + 20) << "the shadow lost the prop's colour";
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
}

TEST(ShadowCubePass, HardwareSelectionAndResize)
{
  Scene scene(300, 300);
  vtkNew<vtkSphereSource> sphere;
  sphere->Update();
  vtkActor* ball = scene.Add(sphere->GetOutput());
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(3, 2.5, 2.8);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  vtkNew<vtkISRShadowCubePass> cube;
  scene.Renderer->SetPass(vtkISRRenderSteps::Make(cube));
  scene.Renderer->ResetCamera();
  scene.Window->Render();
  vtkNew<vtkHardwareSelector> selector;
  selector->SetRenderer(scene.Renderer);
  selector->SetArea(140, 140, 160, 160);
  selector->SetFieldAssociation(vtkDataObject::FIELD_ASSOCIATION_CELLS);
  vtkSmartPointer<vtkSelection> selection = vtk::TakeSmartPointer(selector->Select());
  ASSERT_EQ(selection->GetNumberOfNodes(), 1u);
  EXPECT_EQ(selection->GetNode(0)->GetProperties()->Get(vtkSelectionNode::PROP()), ball);
  // A resize neither re-bakes (the maps do not depend on the window) nor breaks the walls.
  const int bakes = cube->GetBakeCount();
  scene.Window->SetSize(420, 260);
  const auto pixels = scene.Pixels();
  EXPECT_EQ(cube->GetBakeCount(), bakes);
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
  const auto box = cube->GetBox();
  int x, y;
  scene.ToDisplay(0, 0, box[4], x, y);
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * 420 + x);
  EXPECT_LT(pixels[i] + pixels[i + 1] + pixels[i + 2], 3 * 200)
    << "no shadow under the sphere after the resize";
}

class ShadowCubeImages : public ::testing::Test
{
protected:
  void SetUp() override
  {
    isrRenderTest::AddClippedDemo(this->View, this->Reader, this->Directory / "demo");
    double bounds[6];
    ASSERT_TRUE(this->Reader->GetSeriesBounds(bounds));
    this->Cube->SetBounds(bounds);
    this->View.Renderer->SetPass(vtkISRRenderSteps::Make(this->SSAO, this->Cube));
  }

  void LookFrom(double x, double y, double z)
  {
    vtkCamera* camera = this->View.Renderer->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 8);
    camera->SetPosition(x, y, z);
    camera->SetViewUp(0, 0, 1);
    if (std::abs(x) < 1e-9 && std::abs(y) < 1e-9)
      camera->SetViewUp(0, 1, 0);
    this->View.Renderer->ResetCamera();
    camera->Zoom(0.8); // the box lies outside the props' bounds
  }

  isrTest::ScratchDirectory Directory;
  vtkNew<vtkISRSceneReader> Reader;
  vtkNew<vtkISRSSAOPass> SSAO;
  vtkNew<vtkISRShadowCubePass> Cube;
  Scene View{ 400, 300 };
};

// Thresholds as for the SSAO images (see TestSSAOPass.cxx): vtkTesting at 0.05 and a strict
// pixel comparison.
TEST_F(ShadowCubeImages, DemoFromThreeDirections)
{
  const std::pair<const char*, std::array<double, 3>> views[3] = { { "shadowcube_front",
                                                                     { { -14, -20, 20 } } },
    { "shadowcube_side", { { 24, 6, 14 } } }, { "shadowcube_top", { { 4, -6, 34 } } } };
  for (const auto& view : views)
  {
    this->LookFrom(view.second[0], view.second[1], view.second[2]);
    EXPECT_EQ(isrRenderTest::CompareWithBaseline(this->View.Window, view.first, 0.05), vtkTesting::PASSED)
      << view.first;
    const auto difference = isrRenderTest::CompareStrict(this->View.Window, view.first);
    EXPECT_LE(difference.MeanAbsolute, 0.25) << view.first;
    EXPECT_LE(difference.FractionAbove24, 0.0005) << view.first;
  }
  // The camera moved three times; the maps were baked once (plus once when SSAO first tagged
  // the props, which changes their modification time).
  EXPECT_LE(this->Cube->GetBakeCount(), 2);
}

TEST(ShadowCubePass, BakeLeavesTheLightingOfTheModelAlone)
{
  // Lights that depend on the camera (anything beyond a headlight, such as ParaView's light kit):
  // the bake renders the model with its own cameras, and the model must afterwards be lit for
  // the user's camera again, on the first frame after a bake and on later ones.
  Scene scene(256, 256);
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.5);
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(64);
  sphere->Update();
  scene.Add(sphere->GetOutput());
  LookFromTheOpenCorner(scene.Renderer);
  scene.Renderer->AutomaticLightCreationOff();
  vtkNew<vtkLight> key;
  key->SetLightTypeToCameraLight();
  key->SetPosition(-1.0, 1.0, 1.0); // above left, in the camera's frame
  key->SetFocalPoint(0, 0, 0);
  scene.Renderer->AddLight(key);

  const auto plain = scene.Pixels();
  vtkNew<vtkISRShadowCubePass> cube;
  const double bounds[6] = { -3, 3, -3, 3, -3, 3 };
  cube->SetBounds(bounds);
  scene.Renderer->SetPass(vtkISRRenderSteps::Make(cube));
  const int bakes = cube->GetBakeCount();
  const auto afterBake = scene.Pixels();
  ASSERT_GT(cube->GetBakeCount(), bakes);
  const auto later = scene.Pixels();
  // The sphere's centre and a point towards the key light: same brightness with and without the
  // cube (the walls are behind the sphere there).
  int cx, cy;
  scene.ToDisplay(0, 0, 0, cx, cy);
  for (const auto& frame : { afterBake, later })
  {
    EXPECT_NEAR(isrRenderTest::MeanRatio(frame, plain, 256, cx, cy), 1.0, 0.02);
    EXPECT_NEAR(isrRenderTest::MeanRatio(frame, plain, 256, cx - 25, cy + 25), 1.0, 0.02);
    EXPECT_NEAR(isrRenderTest::MeanRatio(frame, plain, 256, cx + 25, cy - 25), 1.0, 0.02);
  }
}
