// vtkISRColorMapping on the GPU: colours against the CPU reference, cutoffs measured in pixels
// (with SSAO too), turning it off, and a baseline of the demo's wss with cool-to-warm and log.
#include "isrRenderTestUtilities.h"
#include "isrTestUtilities.h"

#include "vtkISRColorMapping.h"
#include "vtkISRColorMaps.h"
#include "vtkISRRenderSteps.h"
#include "vtkISRSSAOPass.h"
#include "vtkISRSceneReader.h"

#include "vtkFloatArray.h"
#include "vtkLookupTable.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkRenderStepsPass.h"
#include "vtkScalarBarActor.h"

#include <gtest/gtest.h>

using isrRenderTest::Scene;

namespace
{
constexpr int Width = 512, Height = 64;

/// A plane spanning x in [0, 1] filling the window, with the attribute "value" = low + x (high - low).
vtkActor* AddRamp(Scene& scene, double low, double high)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(0, 0, 0);
  plane->SetPoint1(1, 0, 0);
  plane->SetPoint2(0, 0.125, 0);
  plane->SetResolution(256, 1);
  plane->Update();
  vtkPolyData* data = plane->GetOutput();
  vtkNew<vtkFloatArray> values;
  values->SetName("value");
  for (vtkIdType i = 0; i < data->GetNumberOfPoints(); ++i)
    values->InsertNextValue(static_cast<float>(low + data->GetPoint(i)[0] * (high - low)));
  data->GetPointData()->AddArray(values);
  vtkActor* actor = scene.Add(data);
  // Ambient only: the pixel is the mapped colour itself.
  actor->GetProperty()->SetAmbient(1.0);
  actor->GetProperty()->SetDiffuse(0.0);
  actor->GetProperty()->SetSpecular(0.0);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(0.5, 0.0625, 0);
  camera->SetPosition(0.5, 0.0625, 1);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(0.0625);
  scene.Renderer->ResetCameraClippingRange();
  scene.Renderer->SetBackground(1, 0, 1); // a colour no test map produces
  return actor;
}

double ValueAtColumn(int x, double low, double high)
{
  return low + (x + 0.5) / Width * (high - low);
}

bool IsBackground(const std::vector<unsigned char>& pixels, int x, int y)
{
  const std::size_t i = 3 * (static_cast<std::size_t>(y) * Width + x);
  return pixels[i] == 255 && pixels[i + 1] == 0 && pixels[i + 2] == 255;
}
}

TEST(ColorMapping, ColorsMatchTheCPUReference)
{
  const vtkISRColorMaps::Registry registry;
  const std::vector<std::pair<const char*, std::array<double, 2>>> scales = { { "linear", { { 0, 10 } } },
    { "log", { { 0.01, 100 } } }, { "sqrt", { { 0, 4 } } }, { "symlog", { { -5, 5 } } } };
  for (const auto& map : registry.GetColorMaps())
  {
    for (const auto& [scaleName, range] : scales)
    {
      Scene scene(Width, Height);
      vtkActor* actor = AddRamp(scene, range[0], range[1]);
      vtkISRColorMapping::Settings settings;
      settings.Attribute = "value";
      settings.ColorMap = map;
      settings.Scale = *registry.FindScale(scaleName);
      settings.Range = range;
      vtkISRColorMapping::Apply(actor, settings);
      const auto pixels = scene.Pixels();
      int worst = 0;
      for (int x = 2; x < Width - 2; x += 3)
      {
        const double value = ValueAtColumn(x, range[0], range[1]);
        const auto expected = vtkISRColorMaps::Evaluate(
          map, vtkISRColorMaps::ToPosition(settings.Scale, value, range[0], range[1]));
        const std::size_t i = 3 * (static_cast<std::size_t>(Height / 2) * Width + x);
        for (int c = 0; c < 3; ++c)
          worst = std::max(worst, std::abs(pixels[i + c] - static_cast<int>(std::lround(expected[c] * 255))));
      }
      // Within 1/255 of the CPU reference (8-bit texture and framebuffer included).
      EXPECT_LE(worst, 1) << map.Name << " / " << scaleName;
    }
  }
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
}

TEST(ColorMapping, CutoffsEndTheSurfaceWhereTheySay)
{
  const vtkISRColorMaps::Registry registry;
  for (const bool ssao : { false, true })
  {
    Scene scene(Width, Height);
    vtkActor* actor = AddRamp(scene, 0.0, 1.0);
    vtkNew<vtkISRSSAOPass> pass;
    if (ssao)
      scene.Renderer->SetPass(vtkISRRenderSteps::Make(pass));
    vtkISRColorMapping::Settings settings;
    settings.Attribute = "value";
    settings.ColorMap = *registry.FindColorMap("viridis");
    settings.Scale = *registry.FindScale("linear");
    settings.Range = { { 0.0, 1.0 } };
    vtkISRColorMapping::Apply(actor, settings);
    for (const auto& cutoff :
      { std::array<double, 2>{ { 0.3, 0.7 } }, std::array<double, 2>{ { 0.05, 0.5 } } })
    {
      // Only uniforms change: no pipeline, no new shader.
      vtkISRColorMapping::SetCutoff(actor, cutoff[0], cutoff[1]);
      const auto pixels = scene.Pixels();
      int first = -1, last = -1;
      for (int x = 0; x < Width; ++x)
      {
        if (!IsBackground(pixels, x, Height / 2))
        {
          if (first < 0)
            first = x;
          last = x;
        }
      }
      EXPECT_NEAR(first, cutoff[0] * Width, 1.0) << (ssao ? "with SSAO" : "plain");
      EXPECT_NEAR(last + 1, cutoff[1] * Width, 1.0) << (ssao ? "with SSAO" : "plain");
    }
  }
}

TEST(ColorMapping, OffRestoresTheMaterialColour)
{
  const vtkISRColorMaps::Registry registry;
  Scene scene(Width, Height);
  vtkActor* actor = AddRamp(scene, 0.0, 1.0);
  actor->GetProperty()->SetColor(0.2, 0.4, 0.6);
  vtkISRColorMapping::Settings settings;
  settings.Attribute = "value";
  settings.ColorMap = *registry.FindColorMap("grayscale");
  settings.Scale = *registry.FindScale("linear");
  settings.Cutoff = { { 0.5, 1.0 } };
  vtkISRColorMapping::Apply(actor, settings);
  scene.Pixels();
  settings.Enabled = false;
  vtkISRColorMapping::Apply(actor, settings);
  const auto pixels = scene.Pixels();
  const std::size_t i = 3 * (static_cast<std::size_t>(Height / 2) * Width + 100); // was cut off
  EXPECT_NEAR(pixels[i], 0.2 * 255, 1.5);
  EXPECT_NEAR(pixels[i + 1], 0.4 * 255, 1.5);
  EXPECT_NEAR(pixels[i + 2], 0.6 * 255, 1.5);
}

TEST(ColorMapping, LogScalarBarTableFollowsDecades)
{
  const vtkISRColorMaps::Registry registry;
  vtkISRColorMapping::Settings settings;
  settings.ColorMap = *registry.FindColorMap("cool-to-warm");
  settings.Scale = *registry.FindScale("log");
  settings.Range = { { 0.01, 100 } };
  auto table = vtkISRColorMapping::MakeLookupTable(settings);
  EXPECT_EQ(table->GetScale(), VTK_SCALE_LOG10);
  double rgb[3];
  table->GetColor(1.0, rgb); // the middle decade: the middle of the map
  const auto middle = vtkISRColorMaps::Evaluate(settings.ColorMap, 0.5);
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(rgb[c], middle[c], 0.01);
  settings.Attribute = "wss";
  auto bar = vtkISRColorMapping::MakeScalarBar(settings);
  ASSERT_NE(bar->GetLookupTable(), nullptr);
  EXPECT_STREQ(bar->GetTitle(), "wss");
  EXPECT_EQ(vtkLookupTable::SafeDownCast(bar->GetLookupTable())->GetScale(), VTK_SCALE_LOG10);
}

TEST(ColorMapping, DemoWallShearStressCoolToWarmLog)
{
  isrTest::ScratchDirectory directory;
  Scene view(480, 320);
  vtkNew<vtkISRSceneReader> reader;
  isrRenderTest::AddClippedDemo(view, reader, directory / "demo");
  const vtkISRColorMaps::Registry registry;
  vtkISRColorMapping::Settings settings;
  settings.Attribute = "wss";
  settings.ColorMap = *registry.FindColorMap("cool-to-warm");
  settings.Scale = *registry.FindScale("log");
  const auto& wss = reader->GetScene()->Attributes[reader->GetScene()->FindAttribute("wss")];
  settings.Range = wss.Range;
  // The lumen (element 1) carries wss.
  vtkISRColorMapping::Apply(vtkActor::SafeDownCast(view.Renderer->GetActors()->GetItemAsObject(1)), settings);
  vtkCamera* camera = view.Renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 8);
  camera->SetPosition(0, -20, 8);
  camera->SetViewUp(1, 0, 0);
  camera->SetViewAngle(30);
  view.Renderer->ResetCameraClippingRange();
  // Thresholds as for the SSAO images (TestSSAOPass.cxx).
  EXPECT_EQ(isrRenderTest::CompareWithBaseline(view.Window, "colormap_wss_log", 0.05), vtkTesting::PASSED);
  const auto difference = isrRenderTest::CompareStrict(view.Window, "colormap_wss_log");
  EXPECT_LE(difference.MeanAbsolute, 0.25);
  EXPECT_LE(difference.FractionAbove24, 0.0005);
}
