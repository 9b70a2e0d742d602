// vtkISRAgentMapper: agents drawn as ray-cast spheres, with exact silhouettes and depth, at any
// scale and place, coloured by value, and lit and occluded as surfaces are.
#include "isrRenderTestUtilities.h"
#include "isrTestUtilities.h"

#include "vtkISRBinReader.h"
#include "vtkISRBinWriter.h"

#include "vtkISRAgentMapper.h"
#include "vtkISRRenderSteps.h"
#include "vtkISRSSAOPass.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDoubleArray.h"
#include "vtkLookupTable.h"
#include "vtkPoints.h"
#include "vtkRenderStepsPass.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace
{
using isrRenderTest::Scene;

/// Agents at `centers` with `radii` (a double array, as ISR3D writes them), no cells.
vtkSmartPointer<vtkPolyData> MakeAgents(
  const std::vector<std::array<double, 3>>& centers, const std::vector<double>& radii)
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> radius;
  radius->SetName("radius");
  for (std::size_t i = 0; i < centers.size(); ++i)
  {
    points->InsertNextPoint(centers[i].data());
    radius->InsertNextValue(radii[i]);
  }
  auto agents = vtkSmartPointer<vtkPolyData>::New();
  agents->SetPoints(points);
  agents->GetPointData()->AddArray(radius);
  return agents;
}

vtkActor* AddAgents(Scene& scene, vtkPolyData* agents, vtkISRAgentMapper** mapperOut = nullptr)
{
  vtkNew<vtkISRAgentMapper> mapper;
  mapper->SetInputData(agents);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.8, 0.3, 0.2);
  scene.Renderer->AddActor(actor);
  if (mapperOut)
    *mapperOut = mapper;
  return actor;
}

/// Pixels that are not the white background.
int CoveredPixels(const std::vector<unsigned char>& pixels)
{
  int covered = 0;
  for (std::size_t i = 0; i + 2 < pixels.size(); i += 3)
    covered += pixels[i] < 250 || pixels[i + 1] < 250 || pixels[i + 2] < 250;
  return covered;
}

/// The depth buffer's value at a pixel and the value a world point has there.
double BufferDepth(Scene& scene, int x, int y)
{
  scene.Window->Render();
  float depth = 0;
  scene.Window->GetZbufferData(x, y, x, y, &depth);
  return depth;
}

double DepthOf(Scene& scene, double x, double y, double z)
{
  scene.Renderer->SetWorldPoint(x, y, z, 1.0);
  scene.Renderer->WorldToDisplay();
  return scene.Renderer->GetDisplayPoint()[2];
}

/// A cluster of 27 overlapping agents of three radii around `center`, `size` across.
vtkSmartPointer<vtkPolyData> Cluster(const std::array<double, 3>& center, double size)
{
  std::vector<std::array<double, 3>> centers;
  std::vector<double> radii;
  for (int i = 0; i < 27; ++i)
  {
    const int a = i % 3, b = (i / 3) % 3, c = i / 9;
    centers.push_back({ center[0] + size * (a - 1) * 0.35, center[1] + size * (b - 1) * 0.35,
      center[2] + size * (c - 1) * 0.35 });
    radii.push_back(size * (0.12 + 0.04 * ((a + b + c) % 3)));
  }
  return MakeAgents(centers, radii);
}

void LookAtCluster(vtkRenderer* renderer, const std::array<double, 3>& center, double size)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(center.data());
  camera->SetPosition(center[0] + 2.4 * size, center[1] - 1.7 * size, center[2] + 2.0 * size);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCameraClippingRange();
}
}

TEST(AgentMapper, EachAgentIsASphereOfItsOwnRadiusWithTheSpheresExactDepth)
{
  Scene scene(600, 300);
  vtkSmartPointer<vtkPolyData> agents = MakeAgents({ { -1.5, 0, 0 }, { 1.5, 0, 0.5 } }, { 1.0, 0.5 });
  AddAgents(scene, agents);
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0, 0, 10);
  camera->SetViewUp(0, 1, 0);
  camera->SetParallelScale(1.5); // 100 pixels a unit
  scene.Renderer->ResetCameraClippingRange();
  const std::vector<unsigned char> pixels = scene.Pixels();
  // Silhouettes: the discs' areas, pi r^2 at 100 pixels a unit, within the pixels of their rims.
  const double expected = M_PI * (100.0 * 100.0 + 50.0 * 50.0);
  const double rim = 2 * M_PI * (100.0 + 50.0);
  EXPECT_NEAR(CoveredPixels(pixels), expected, rim);

  // Depth: the front of each sphere, at its centre and half a radius off it (a disc at the
  // centre's or the front's depth would be wrong at one of them).
  for (const auto& sphere :
    { std::array<double, 4>{ -1.5, 0, 0, 1.0 }, std::array<double, 4>{ 1.5, 0, 0.5, 0.5 } })
  {
    for (const double off : { 0.0, 0.5 })
    {
      const double x = sphere[0] + off * sphere[3];
      const double z = sphere[2] + sphere[3] * std::sqrt(1.0 - off * off);
      int px, py;
      scene.ToDisplay(x, 0, z, px, py);
      EXPECT_NEAR(BufferDepth(scene, px, py), DepthOf(scene, x, 0, z), 2e-3)
        << "sphere at x " << sphere[0] << ", " << off << " radius off its centre";
    }
  }
}

TEST(AgentMapper, InPerspectiveEveryPixelIsTheNearestSphereAlongItsRay)
{
  Scene scene(400, 400);
  // Two unit spheres 1.2 apart: they cut each other in a circle, where the nearer one changes.
  AddAgents(scene, MakeAgents({ { 0, 0, 0 }, { 1.2, 0, 0 } }, { 1.0, 1.0 }));
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetFocalPoint(0.6, 0, 0);
  camera->SetPosition(0.6, -1.5, 6); // close and off-axis: wide, skewed outlines
  camera->SetViewUp(0, 1, 0);
  camera->SetViewAngle(60);
  scene.Renderer->ResetCameraClippingRange();
  const std::vector<unsigned char> pixels = scene.Pixels();
  std::vector<float> depths(400 * 400);
  scene.Window->GetZbufferData(0, 0, 399, 399, depths.data());
  double eye[3];
  camera->GetPosition(eye);
  int outlineErrors = 0, depthErrors = 0, hitPixels = 0;
  for (int y = 0; y < 400; y += 2)
    for (int x = 0; x < 400; x += 2)
    {
      // The pixel centre's ray, and the nearest of its intersections with the spheres (CPU).
      scene.Renderer->SetDisplayPoint(x + 0.5, y + 0.5, 0.5);
      scene.Renderer->DisplayToWorld();
      const double* w = scene.Renderer->GetWorldPoint();
      double direction[3] = { w[0] / w[3] - eye[0], w[1] / w[3] - eye[1], w[2] / w[3] - eye[2] };
      vtkMath::Normalize(direction);
      double nearest = std::numeric_limits<double>::infinity(), margin = -1;
      for (const double cx : { 0.0, 1.2 })
      {
        const double o[3] = { eye[0] - cx, eye[1], eye[2] };
        const double b = vtkMath::Dot(o, direction), d = b * b - (vtkMath::Dot(o, o) - 1.0);
        margin = std::max(margin, d);
        if (d > 0)
          nearest = std::min(nearest, -b - std::sqrt(d));
      }
      const std::size_t at = static_cast<std::size_t>(y) * 400 + x;
      const bool drawn = pixels[3 * at] < 250 || pixels[3 * at + 1] < 250 || pixels[3 * at + 2] < 250;
      if (std::abs(margin) < 0.02)
        continue; // the rims' pixels may go either way
      outlineErrors += drawn != (margin > 0);
      if (margin > 0)
      {
        ++hitPixels;
        const double expected = DepthOf(scene, eye[0] + nearest * direction[0],
          eye[1] + nearest * direction[1], eye[2] + nearest * direction[2]);
        depthErrors += std::abs(depths[at] - expected) > 1e-3;
      }
    }
  EXPECT_GT(hitPixels, 3000);
  EXPECT_EQ(outlineErrors, 0);
  EXPECT_EQ(depthErrors, 0);
}

TEST(AgentMapper, TheSamePictureAtEveryScaleAndFarFromTheOrigin)
{
  auto picture = [](double size, double offset)
  {
    Scene scene(300, 300);
    const std::array<double, 3> center{ offset, -0.5 * offset, 0.25 * offset };
    AddAgents(scene, Cluster(center, size));
    LookAtCluster(scene.Renderer, center, size);
    return scene.Pixels();
  };
  const std::vector<unsigned char> reference = picture(1.0, 0.0);
  EXPECT_GT(CoveredPixels(reference), 300 * 300 / 10);
  for (const auto& [size, offset] : { std::pair{ 1e-4, 0.0 }, std::pair{ 1e4, 0.0 }, std::pair{ 1e-3, 1e3 },
         std::pair{ 1e-4, 10.0 }, std::pair{ 1.0, 1e4 }, std::pair{ 1e3, 1e7 } })
  {
    const std::vector<unsigned char> other = picture(size, offset);
    int differing = 0;
    for (std::size_t i = 0; i < reference.size(); i += 3)
      differing += std::abs(reference[i] - other[i]) > 24 || std::abs(reference[i + 1] - other[i + 1]) > 24 ||
                   std::abs(reference[i + 2] - other[i + 2]) > 24;
    EXPECT_LT(differing, 300 * 300 / 200) << "size " << size << " at " << offset;
  }
}

TEST(AgentMapper, BoundsAreTheCentresWidenedByTheLargestRadiusAndNeedNoCells)
{
  vtkSmartPointer<vtkPolyData> agents = MakeAgents({ { 0, 0, 0 }, { 10, 1, 2 } }, { 1.0, 2.0 });
  vtkNew<vtkISRAgentMapper> mapper;
  mapper->SetInputData(agents);
  double bounds[6];
  mapper->GetBounds(bounds);
  const double expected[6] = { -2, 12, -2, 3, -2, 4 };
  for (int i = 0; i < 6; ++i)
    EXPECT_DOUBLE_EQ(bounds[i], expected[i]) << i;
}

TEST(AgentMapper, AgentsWithoutAFinitePositiveRadiusAreNotDrawn)
{
  Scene scene;
  vtkISRAgentMapper* mapper = nullptr;
  AddAgents(scene,
    MakeAgents({ { 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, { 3, 0, 0 } },
      { 0.4, 0.0, -1.0, std::numeric_limits<double>::quiet_NaN() }),
    &mapper);
  scene.Renderer->ResetCamera();
  scene.Pixels();
  EXPECT_EQ(mapper->GetNumberOfDrawnAgents(), 1);
}

TEST(AgentMapper, WithoutItsRadiusArrayNothingIsDrawnAndOneErrorNamesTheArray)
{
  Scene scene;
  vtkSmartPointer<vtkPolyData> agents = MakeAgents({ { 0, 0, 0 }, { 1, 0, 0 } }, { 0.4, 0.4 });
  vtkISRAgentMapper* mapper = nullptr;
  AddAgents(scene, agents, &mapper);
  mapper->SetRadiusArrayName("size");
  std::vector<std::string> errors;
  vtkNew<vtkCallbackCommand> onError;
  onError->SetClientData(&errors);
  onError->SetCallback([](vtkObject*, unsigned long, void* client, void* text)
    { static_cast<std::vector<std::string>*>(client)->push_back(static_cast<const char*>(text)); });
  mapper->AddObserver(vtkCommand::ErrorEvent, onError);
  scene.Renderer->GetActiveCamera()->SetPosition(0.5, 0, 5);
  scene.Renderer->GetActiveCamera()->SetFocalPoint(0.5, 0, 0);
  scene.Renderer->ResetCameraClippingRange();
  EXPECT_EQ(CoveredPixels(scene.Pixels()), 0);
  mapper->Modified(); // the buffers are built again: still one error for the same input
  EXPECT_EQ(CoveredPixels(scene.Pixels()), 0);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("\"size\""), std::string::npos) << errors[0];
}

TEST(AgentMapper, EachAgentHasTheLookupTablesColourOfItsValue)
{
  Scene scene(400, 200);
  vtkSmartPointer<vtkPolyData> agents = MakeAgents({ { -1, 0, 0 }, { 1, 0, 0 } }, { 0.8, 0.8 });
  vtkNew<vtkFloatArray> values;
  values->SetName("value");
  values->InsertNextValue(0.0f);
  values->InsertNextValue(1.0f);
  agents->GetPointData()->SetScalars(values);
  vtkISRAgentMapper* mapper = nullptr;
  AddAgents(scene, agents, &mapper);
  vtkNew<vtkLookupTable> table;
  table->SetHueRange(0.0, 0.667); // red to blue
  table->Build();
  mapper->SetLookupTable(table);
  mapper->SetScalarRange(0, 1);
  mapper->ScalarVisibilityOn();
  vtkCamera* camera = scene.Renderer->GetActiveCamera();
  camera->SetPosition(0, 0, 8);
  camera->SetFocalPoint(0, 0, 0);
  scene.Renderer->ResetCameraClippingRange();
  const std::vector<unsigned char> pixels = scene.Pixels();
  int lx, ly, rx, ry;
  scene.ToDisplay(-1, 0, 0.8, lx, ly);
  scene.ToDisplay(1, 0, 0.8, rx, ry);
  const unsigned char* left = &pixels[3 * (ly * 400 + lx)];
  const unsigned char* right = &pixels[3 * (ry * 400 + rx)];
  EXPECT_GT(left[0], 200);
  EXPECT_LT(left[2], 40);
  EXPECT_GT(right[2], 200);
  EXPECT_LT(right[0], 40);
  // Lit from the first frame on: towards the outline the surface turns from the headlight.
  int ex, ey;
  scene.ToDisplay(-1 + 0.8 * 0.8, 0, 0.8 * 0.6, ex, ey);
  EXPECT_LT(pixels[3 * (ey * 400 + ex)], 0.8 * left[0]) << "the first frame is unlit";
}

TEST(AgentMapper, AmbientOcclusionDarkensWhereAgentsMeetAndMatchesItsBaseline)
{
  Scene scene(400, 300);
  const std::array<double, 3> center{ 0, 0, 0 };
  AddAgents(scene, Cluster(center, 1.0));
  LookAtCluster(scene.Renderer, center, 1.0);
  const std::vector<unsigned char> without = scene.Pixels();
  vtkNew<vtkISRSSAOPass> pass;
  scene.Renderer->SetPass(vtkISRRenderSteps::Make(pass));
  const std::vector<unsigned char> with = scene.Pixels();
  // Occlusion only darkens, and darkens the crevices between agents clearly.
  int darker = 0, lighter = 0;
  for (std::size_t i = 0; i < with.size(); i += 3)
  {
    const int a = with[i] + with[i + 1] + with[i + 2], b = without[i] + without[i + 1] + without[i + 2];
    darker += a < b - 30;
    lighter += a > b + 6;
  }
  EXPECT_GT(darker, CoveredPixels(without) / 20);
  EXPECT_EQ(lighter, 0);
  EXPECT_EQ(isrRenderTest::CompareWithBaseline(scene.Window, "agent_mapper_ssao", 0.05), vtkTesting::PASSED);
}

TEST(AgentMapper, DrawsTheAgentsOfABinFileAsTheBinReaderGivesThem)
{
  isrTest::ScratchDirectory dir;
  const std::vector<float> centers = { 0, 0, 0, 1, 0, 0, 0, 1, 0 }, radii = { 0.3f, 0.2f, 0.4f };
  const std::string path = dir / "agents.bin";
  vtkISRBinWriter::WriteAgents(path, centers.data(), radii.data(), radii.size());
  vtkNew<vtkISRBinReader> reader;
  reader->SetFileName(path.c_str());
  Scene scene;
  vtkISRAgentMapper* mapper = nullptr;
  vtkNew<vtkPolyData> agents;
  reader->Update();
  agents->ShallowCopy(reader->GetOutput());
  AddAgents(scene, agents, &mapper);
  scene.Renderer->ResetCamera();
  EXPECT_GT(CoveredPixels(scene.Pixels()), 400 * 300 / 20);
  EXPECT_EQ(mapper->GetNumberOfDrawnAgents(), 3);
}
