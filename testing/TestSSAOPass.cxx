// vtkISRSSAOPass: measured occlusion on synthetic scenes, robustness, and baseline images.
#include "isrRenderTestUtilities.h"
#include "isrTestShapes.h"
#include "isrTestUtilities.h"

#include "vtkISRDemoScene.h"
#include "vtkISRRenderSteps.h"
#include "vtkISRSSAOPass.h"
#include "vtkISRSceneReader.h"

#include "vtkAppendPolyData.h"
#include "vtkCameraPass.h"
#include "vtkCompositeDataSet.h"
#include "vtkDefaultPass.h"
#include "vtkHardwareSelector.h"
#include "vtkInformation.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkRenderStepsPass.h"
#include "vtkSelection.h"
#include "vtkSelectionNode.h"
#include "vtkSphereSource.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <gtest/gtest.h>

using isrRenderTest::MeanRatio;
using isrRenderTest::Scene;

namespace
{
/// A floor (z = 0) and a wall (x = 0) meeting in a crease along y, seen from the open side.
vtkSmartPointer<vtkPolyData> MakeCrease(bool withNormals = true)
{
  vtkNew<vtkPlaneSource> floor;
  floor->SetOrigin(0, -4, 0);
  floor->SetPoint1(8, -4, 0);
  floor->SetPoint2(0, 4, 0);
  floor->SetResolution(64, 64);
  vtkNew<vtkPlaneSource> wall;
  wall->SetOrigin(0, -4, 0);
  wall->SetPoint1(0, 4, 0);
  wall->SetPoint2(0, -4, 8);
  wall->SetResolution(64, 64);
  vtkNew<vtkAppendPolyData> both;
  both->AddInputConnection(floor->GetOutputPort());
  both->AddInputConnection(wall->GetOutputPort());
  both->Update();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->DeepCopy(both->GetOutput());
  if (!withNormals)
    data->GetPointData()->SetNormals(nullptr);
  return data;
}

void LookAtCrease(vtkRenderer* renderer)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(2, 0, 1);
  camera->SetPosition(9, -3, 6);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCameraClippingRange();
}

struct CreaseMeasure
{
  double NearCrease, OpenPlane, Mean;
};

/// AO factors on the floor next to the crease and far from it, and over the whole image.
CreaseMeasure MeasureCrease(Scene& scene, vtkISRSSAOPass* pass)
{
  int* size = scene.Window->GetSize();
  scene.Renderer->SetPass(nullptr);
  const auto without = scene.Pixels();
  scene.Renderer->SetPass(vtkISRRenderSteps::Make(pass));
  const auto with = scene.Pixels();
  int nx, ny, ox, oy;
  scene.ToDisplay(0.08, 0.0, 0.0, nx, ny);
  scene.ToDisplay(2.5, 0.0, 0.0, ox, oy);
  double sum = 0;
  int n = 0;
  for (int y = 0; y < size[1]; ++y)
    for (int x = 0; x < size[0]; ++x, ++n)
      sum += isrRenderTest::Ratio(with, without, size[0], x, y);
  return { MeanRatio(with, without, size[0], nx, ny), MeanRatio(with, without, size[0], ox, oy), sum / n };
}
}

TEST(SSAOPass, KernelIsAHemisphereAwayFromTheTangentPlane)
{
  const auto kernel = vtkISRSSAOPass::GenerateKernel(64);
  ASSERT_EQ(kernel.size(), 64u * 3);
  for (int i = 0; i < 64; ++i)
  {
    const double x = kernel[3 * i], y = kernel[3 * i + 1], z = kernel[3 * i + 2];
    const double length = std::sqrt(x * x + y * y + z * z);
    const double expected = 0.1 + 0.9 * (i / 64.0) * (i / 64.0);
    EXPECT_NEAR(length, expected, 1e-6);
    EXPECT_GT(z / length, std::cos(85.5 * 3.14159265358979 / 180.0))
      << i; // at most 85 degrees from the normal
  }
  EXPECT_EQ(kernel, vtkISRSSAOPass::GenerateKernel(64)); // deterministic
  const auto noise = vtkISRSSAOPass::GenerateNoise();
  ASSERT_EQ(noise.size(), 16u * 3);
  for (int i = 0; i < 16; ++i)
  {
    EXPECT_NEAR(noise[3 * i] * noise[3 * i] + noise[3 * i + 1] * noise[3 * i + 1], 1.0, 1e-6);
    EXPECT_EQ(noise[3 * i + 2], 0.0f);
  }
}

TEST(SSAOPass, CreaseIsDarkerThanTheOpenPlane)
{
  Scene scene;
  scene.Add(MakeCrease());
  LookAtCrease(scene.Renderer);
  vtkNew<vtkISRSSAOPass> pass;
  pass->SetRadius(0.5);
  pass->SetKernelSize(32);
  const CreaseMeasure m = MeasureCrease(scene, pass);
  EXPECT_LT(m.NearCrease, 0.9) << "no occlusion in the crease";
  EXPECT_GT(m.OpenPlane, 0.97) << "the open plane is occluded";
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
}

// Benchmarks read the stage times (isr bench ssao); by default nothing waits for the GPU.
TEST(SSAOPass, StageTimesAreMeasuredOnlyWhenAskedFor)
{
  Scene scene;
  scene.Add(MakeCrease());
  LookAtCrease(scene.Renderer);
  vtkNew<vtkISRSSAOPass> pass;
  scene.Renderer->SetPass(vtkISRRenderSteps::Make(pass));
  scene.Window->Render();
  EXPECT_FALSE(pass->GetMeasureStages());
  const vtkISRSSAOPass::StageTimes off = pass->GetLastStageTimes();
  for (const double ms : { off.GBuffer, off.Occlusion, off.Blur, off.Composite })
    EXPECT_EQ(ms, 0.0);
  pass->SetMeasureStages(true);
  scene.Window->Render();
  const vtkISRSSAOPass::StageTimes on = pass->GetLastStageTimes();
  for (const double ms : { on.GBuffer, on.Occlusion, on.Blur, on.Composite })
    EXPECT_GT(ms, 0.0);
}

TEST(SSAOPass, LargerRadiusOccludesMore)
{
  Scene scene;
  scene.Add(MakeCrease());
  LookAtCrease(scene.Renderer);
  vtkNew<vtkISRSSAOPass> pass;
  double previous = 1.0;
  for (const double radius : { 0.25, 0.5, 1.0 })
  {
    pass->SetRadius(radius);
    const CreaseMeasure m = MeasureCrease(scene, pass);
    EXPECT_LT(m.Mean, previous - 0.0005) << "radius " << radius;
    previous = m.Mean;
  }
  // Parameters are uniforms: none of that compiled a new occlusion shader.
  EXPECT_EQ(pass->GetShaderBuilds(), 1);
  pass->SetBias(0.1);
  pass->SetIntensity(2.0);
  pass->SetBlurRadius(1);
  scene.Window->Render();
  EXPECT_EQ(pass->GetShaderBuilds(), 1);
  pass->SetKernelSize(16);
  scene.Window->Render();
  EXPECT_EQ(pass->GetShaderBuilds(), 2);
}

TEST(SSAOPass, NoHaloAroundAnIsolatedSphere)
{
  // A sphere far in front of a plane: the range check keeps the plane around it unoccluded.
  Scene scene;
  vtkNew<vtkSphereSource> sphere;
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(64);
  scene.Add(sphere->GetOutput());
  sphere->Update();
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-20, -20, -15);
  plane->SetPoint1(20, -20, -15);
  plane->SetPoint2(-20, 20, -15);
  plane->Update();
  scene.Add(plane->GetOutput());
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 8);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30);
  scene.Renderer->ResetCameraClippingRange();
  vtkNew<vtkISRSSAOPass> pass;
  pass->SetRadius(0.5);
  scene.Renderer->SetPass(nullptr);
  const auto without = scene.Pixels();
  scene.Renderer->SetPass(vtkISRRenderSteps::Make(pass));
  const auto with = scene.Pixels();
  int* size = scene.Window->GetSize();
  int cx, cy, ex, ey;
  scene.ToDisplay(0, 0, 0, cx, cy);
  scene.ToDisplay(1, 0, 0, ex, ey);
  const int silhouette = ex - cx; // pixels from the centre to the sphere's rim (approximately)
  double darkest = 1.0;
  for (int k = 0; k < 16; ++k)
  {
    const double angle = 2 * 3.14159265358979 * k / 16;
    const int x = cx + static_cast<int>((silhouette + 8) * std::cos(angle));
    const int y = cy + static_cast<int>((silhouette + 8) * std::sin(angle));
    darkest = std::min(darkest, MeanRatio(with, without, size[0], x, y, 1));
  }
  EXPECT_GT(darkest, 0.97) << "a dark halo around the sphere";
}

TEST(SSAOPass, FlatShadingNoNormalsParallelCameraAndResize)
{
  Scene scene;
  vtkActor* actor = scene.Add(MakeCrease(false));
  actor->GetProperty()->SetInterpolationToFlat();
  LookAtCrease(scene.Renderer);
  scene.Renderer->GetActiveCamera()->ParallelProjectionOn();
  scene.Renderer->GetActiveCamera()->SetParallelScale(4.0);
  vtkNew<vtkISRSSAOPass> pass;
  pass->SetRadius(0.5);
  CreaseMeasure m = MeasureCrease(scene, pass);
  EXPECT_LT(m.NearCrease, 0.9);
  EXPECT_GT(m.OpenPlane, 0.97);
  scene.Window->SetSize(320, 480);
  m = MeasureCrease(scene, pass);
  EXPECT_LT(m.NearCrease, 0.9);
  EXPECT_GT(m.OpenPlane, 0.97);
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
  // Everything is released, and the pass renders again afterwards.
  pass->ReleaseGraphicsResources(scene.Window);
  m = MeasureCrease(scene, pass);
  EXPECT_LT(m.NearCrease, 0.9);
}

TEST(SSAOPass, TranslucentPropsAreNotOccluded)
{
  Scene scene;
  vtkActor* actor = scene.Add(MakeCrease());
  actor->GetProperty()->SetOpacity(0.5);
  LookAtCrease(scene.Renderer);
  vtkNew<vtkISRSSAOPass> pass;
  pass->SetRadius(0.5);
  const CreaseMeasure m = MeasureCrease(scene, pass);
  EXPECT_GT(m.NearCrease, 0.98);
  EXPECT_GT(m.Mean, 0.99);
}

TEST(SSAOPass, HardwareSelectionRendersIds)
{
  Scene scene;
  vtkActor* actor = scene.Add(MakeCrease());
  LookAtCrease(scene.Renderer);
  vtkNew<vtkISRSSAOPass> pass;
  scene.Renderer->SetPass(vtkISRRenderSteps::Make(pass));
  scene.Window->Render();
  vtkNew<vtkHardwareSelector> selector;
  selector->SetRenderer(scene.Renderer);
  selector->SetArea(150, 100, 250, 200);
  selector->SetFieldAssociation(vtkDataObject::FIELD_ASSOCIATION_CELLS);
  vtkSmartPointer<vtkSelection> selection = vtk::TakeSmartPointer(selector->Select());
  ASSERT_EQ(selection->GetNumberOfNodes(), 1u);
  EXPECT_EQ(selection->GetNode(0)->GetProperties()->Get(vtkSelectionNode::PROP()), actor);
  EXPECT_GT(selection->GetNode(0)->GetSelectionList()->GetNumberOfTuples(), 10);
}

class SSAOImages : public ::testing::Test
{
protected:
  void SetUp() override
  {
    isrRenderTest::AddClippedDemo(this->View, this->Reader, this->Directory / "demo");
    // Perpendicular to the cut, as a user inspects the clipped vessel.
    vtkCamera* camera = this->View.Renderer->GetActiveCamera();
    camera->SetFocalPoint(0, 0, 8);
    camera->SetPosition(0, -20, 8);
    camera->SetViewUp(1, 0, 0);
    camera->SetViewAngle(30);
    this->View.Renderer->ResetCameraClippingRange();
    // Stronger than the defaults, so the effect covers enough pixels to be measured.
    this->Pass->SetRelativeRadius(0.05);
    this->Pass->SetIntensity(2.0);
  }

  isrTest::ScratchDirectory Directory;
  vtkNew<vtkISRSceneReader> Reader;
  vtkNew<vtkISRSSAOPass> Pass;
  Scene View{ 480, 320 };
};

// Two checks per image. vtkTesting at threshold 0.05 (its vtkImageDifference error). And, because
// that metric ignores per-pixel differences below a large colour threshold, a strict one: mean
// absolute difference <= 0.25 per channel (0..255) and at most 0.05 % of pixels off by more than
// 24 (llvmpipe is deterministic: 0 here; the margin allows for other Mesa builds). The plain frame
// is shown to miss the SSAO baseline by several times that margin, so the effect cannot vanish
// unnoticed.
void ExpectMatches(vtkRenderWindow* window, const std::string& name)
{
  EXPECT_EQ(isrRenderTest::CompareWithBaseline(window, name, 0.05), vtkTesting::PASSED) << name;
  const auto difference = isrRenderTest::CompareStrict(window, name);
  EXPECT_LE(difference.MeanAbsolute, 0.25) << name;
  EXPECT_LE(difference.FractionAbove24, 0.0005) << name;
}

TEST_F(SSAOImages, ClippedDemoWithoutAndWithSSAO)
{
  ExpectMatches(this->View.Window, "ssao_demo_plain");
  const auto plainAgainstSSAO = isrRenderTest::CompareStrict(this->View.Window, "ssao_demo");
  EXPECT_GT(plainAgainstSSAO.MeanAbsolute, 1.0) << "SSAO makes no visible difference";
  EXPECT_GT(plainAgainstSSAO.FractionAbove24, 0.002) << "SSAO makes no visible difference";
  this->View.Renderer->SetPass(vtkISRRenderSteps::Make(this->Pass));
  ExpectMatches(this->View.Window, "ssao_demo");
}

TEST_F(SSAOImages, ParallelCameraAndResize)
{
  this->View.Renderer->SetPass(vtkISRRenderSteps::Make(this->Pass));
  this->View.Renderer->GetActiveCamera()->ParallelProjectionOn();
  this->View.Renderer->GetActiveCamera()->SetParallelScale(5.0);
  this->View.Window->Render();
  this->View.Window->SetSize(360, 360);
  ExpectMatches(this->View.Window, "ssao_demo_parallel_resized");
}

namespace
{
/// The inside of a bowl (a hemisphere of radius 1 below z = 0, smooth normals): a smooth
/// concave surface with some occlusion everywhere.
vtkSmartPointer<vtkPolyData> MakeBowl()
{
  constexpr double Pi = 3.14159265358979323846;
  auto bowl = isrTestShapes::Grid(192, 96,
    [](double u, double v) -> isrTestShapes::Point
    {
      const double theta = 0.5 * Pi * std::max(v, 1e-3), phi = 2 * Pi * u;
      return { std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), -std::cos(theta) };
    });
  return isrTestShapes::Placed(bowl, isrTestShapes::Placement{});
}

/**
 * How much the line spectrum of `ao` (a square window of side `n` at (x0, y0), along x or y)
 * peaks at a period of `period` pixels: the mean magnitude of that frequency over the window's
 * lines, over the median magnitude of the frequencies between periods of 2 and n / 16 (the
 * noise floor), and the amplitude of that periodic component (a sinusoid of amplitude A has the
 * mean magnitude A / 4 under the Hann window). Each line loses its mean and is Hann-windowed first.
 */
struct Peak
{
  double OverFloor;
  double Amplitude;
};
Peak SpectralPeak(const std::vector<double>& ao, int width, int x0, int y0, int n, bool alongX, int period)
{
  constexpr double Pi = 3.14159265358979323846;
  std::vector<double> magnitude(n / 2 + 1, 0.0);
  for (int line = 0; line < n; ++line)
  {
    std::vector<double> values(n);
    double mean = 0;
    for (int k = 0; k < n; ++k)
    {
      const int x = alongX ? x0 + k : x0 + line, y = alongX ? y0 + line : y0 + k;
      mean += values[k] = ao[static_cast<std::size_t>(y) * width + x];
    }
    mean /= n;
    for (int f = 1; f <= n / 2; ++f)
    {
      double re = 0, im = 0;
      for (int k = 0; k < n; ++k)
      {
        const double hann = 0.5 - 0.5 * std::cos(2 * Pi * k / (n - 1));
        re += (values[k] - mean) * hann * std::cos(2 * Pi * f * k / n);
        im -= (values[k] - mean) * hann * std::sin(2 * Pi * f * k / n);
      }
      magnitude[f] += std::sqrt(re * re + im * im) / n;
    }
  }
  std::vector<double> floor;
  for (int f = n / 16; f <= n / 2; ++f)
    if (f % (n / 8) > 2 && f % (n / 8) < n / 8 - 2) // away from the harmonics of period 8
      floor.push_back(magnitude[f]);
  std::nth_element(floor.begin(), floor.begin() + floor.size() / 2, floor.end());
  return { magnitude[n / period] / std::max(floor[floor.size() / 2], 1e-12),
    4.0 * magnitude[n / period] / n };
}
}

// The 4x4 noise tile must not show as a grid on smooth surfaces at the default settings: the
// spectrum of the occlusion of a smooth bowl has no peak at periods of 2, 4 or 8 pixels (the
// tile at half and at full resolution) above 3 times the noise floor, along either axis, unless
// its amplitude is below one level of an 8-bit picture (then the grid cannot show: a smooth
// estimate has a low floor, and the tile's last trace is where its bands change level).
TEST(SSAOPass, NoiseTileLeavesNoGridOnSmoothSurfaces)
{
  Scene scene(512, 512);
  scene.Add(MakeBowl());
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, -0.5);
  camera->SetPosition(0, 0, 2.5);
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(30);
  scene.Renderer->ResetCameraClippingRange();
  vtkNew<vtkISRSSAOPass> pass;
  pass->SetIntensity(2.0); // as the front ends use it
  pass->SetRadius(1.0);    // the bowl's radius: partial occlusion over its whole inside
  scene.Renderer->SetPass(nullptr);
  const auto without = scene.Pixels();
  scene.Renderer->SetPass(vtkISRRenderSteps::Make(pass));
  const auto with = scene.Pixels();
  std::vector<double> ao(512 * 512);
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x)
      ao[static_cast<std::size_t>(y) * 512 + x] = isrRenderTest::Ratio(with, without, 512, x, y);
  // A window on the bowl's side wall, where the occlusion is partial.
  const int n = 128, x0 = 256 - n / 2, y0 = 256 + 40;
  double mean = 0;
  for (int y = y0; y < y0 + n; ++y)
    for (int x = x0; x < x0 + n; ++x)
      mean += ao[static_cast<std::size_t>(y) * 512 + x] / (n * n);
  EXPECT_LT(mean, 0.97) << "no occlusion in the window: nothing to measure";
  for (const bool alongX : { true, false })
    for (const int period : { 2, 4, 8 })
    {
      const Peak peak = SpectralPeak(ao, 512, x0, y0, n, alongX, period);
      std::cerr << "period " << period << (alongX ? " along x" : " along y") << ": " << peak.OverFloor
                << " times the noise floor, amplitude " << peak.Amplitude << "\n";
      EXPECT_TRUE(peak.OverFloor < 3.0 || peak.Amplitude < 1.0 / 255)
        << "period " << period << (alongX ? " along x" : " along y");
    }
}

// ParaView's arrangement (the pass after compositing, its delegate a camera pass that clears
// the target with the background at alpha 0) and the opaque slot: on dark, mid-grey and white
// backgrounds, over frames that rotate the model, every pixel outside the model keeps the
// background colour (no accumulation, no trail of earlier frames).
TEST(SSAOPass, BackgroundStaysTheBackgroundOverManyFrames)
{
  for (const bool afterCompositing : { true, false })
    for (const double grey : { 0.0, 0.1, 0.32, 0.5, 1.0 })
    {
      Scene scene(200, 150);
      scene.Renderer->SetBackground(grey, grey, 0.9 * grey);
      scene.Add(MakeCrease());
      LookAtCrease(scene.Renderer);
      scene.Renderer->GetActiveCamera()->Dolly(0.4);
      vtkNew<vtkISRSSAOPass> pass;
      pass->SetRadius(0.5);
      if (afterCompositing)
      {
        vtkNew<vtkCameraPass> camera;
        vtkNew<vtkDefaultPass> scenePass;
        camera->SetDelegatePass(scenePass);
        pass->SetDelegatePass(camera);
        pass->NormalsFromDepthOn();
        scene.Renderer->SetPass(pass);
      }
      else
        scene.Renderer->SetPass(vtkISRRenderSteps::Make(pass));
      const unsigned char expected[3] = { static_cast<unsigned char>(std::lround(255 * grey)),
        static_cast<unsigned char>(std::lround(255 * grey)),
        static_cast<unsigned char>(std::lround(255 * 0.9 * grey)) };
      for (int frame = 0; frame < 6; ++frame)
      {
        scene.Renderer->GetActiveCamera()->Azimuth(20);
        scene.Renderer->ResetCameraClippingRange();
        const auto pixels = scene.Pixels();
        std::vector<float> depth(200 * 150);
        scene.Window->GetZbufferData(0, 0, 199, 149, depth.data());
        std::size_t wrong = 0, background = 0;
        for (std::size_t i = 0; i < depth.size(); ++i)
          if (depth[i] >= 1.0f)
          {
            ++background;
            for (int c = 0; c < 3; ++c)
              wrong += std::abs(int(pixels[3 * i + c]) - int(expected[c])) > 1 ? 1 : 0;
          }
        ASSERT_GT(background, 1000u);
        EXPECT_EQ(wrong, 0u) << (afterCompositing ? "after compositing" : "opaque slot") << ", background "
                             << grey << ", frame " << frame;
      }
    }
}
