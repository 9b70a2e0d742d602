// The depth cues on data unlike the demo: the same model scaled from 1e-4 to 1e4 and moved up to
// 10^4 of its diagonals from the origin gives the same picture (SSAO, the shadow cube, both), and
// the shadow on each wall is the model's orthographic projection, compared with a projection of
// the triangles rasterised on the CPU into the map's grid.
#include "isrImageDifference.h"
#include "isrRenderTestUtilities.h"
#include "isrTestShapes.h"

#include "vtkISRRenderSteps.h"
#include "vtkISRSSAOPass.h"
#include "vtkISRShadowCubePass.h"

#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkRenderStepsPass.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <functional>

using isrRenderTest::Scene;
using isrTestShapes::Placement;

namespace
{
enum class Cue
{
  None,
  SSAO,
  ShadowCube,
  Both
};

const char* CueName(Cue cue)
{
  return cue == Cue::SSAO ? "SSAO" : (cue == Cue::ShadowCube ? "shadow cube" : "SSAO + shadow cube");
}

double Diagonal(const double b[6])
{
  return vtkBoundingBox(b).GetDiagonalLength();
}

/// The same view of any placement: from a fixed direction, at a fixed multiple of the diagonal.
void LookAtModel(vtkRenderer* renderer, const double b[6])
{
  const double diagonal = Diagonal(b);
  const double centre[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  const double direction[3] = { -0.55, -0.75, -0.45 };
  const double n = std::sqrt(vtkMath::Dot(direction, direction));
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(centre);
  camera->SetPosition(centre[0] - 2.4 * diagonal * direction[0] / n,
    centre[1] - 2.4 * diagonal * direction[1] / n, centre[2] - 2.4 * diagonal * direction[2] / n);
  camera->SetViewUp(0, 0, 1);
  camera->SetViewAngle(30);
  double grown[6];
  for (int i = 0; i < 3; ++i)
  {
    grown[2 * i] = b[2 * i] - 0.25 * diagonal;
    grown[2 * i + 1] = b[2 * i + 1] + 0.25 * diagonal;
  }
  renderer->ResetCameraClippingRange(grown);
}

/// A frame of `model` at `placement` with `cue`, as RGB rows.
std::vector<unsigned char> Render(vtkPolyData* model, const Placement& placement, Cue cue)
{
  Scene scene(320, 240);
  scene.Renderer->SetBackground(0.32, 0.34, 0.43); // ParaView's default background, not white
  auto placed = isrTestShapes::Placed(model, placement);
  scene.Add(placed, 0.85, 0.8, 0.7);
  vtkNew<vtkISRSSAOPass> ssao;
  vtkNew<vtkISRShadowCubePass> cube;
  ssao->SetIntensity(2.0);
  if (cue == Cue::None)
    scene.Renderer->SetPass(nullptr);
  else if (cue == Cue::SSAO)
    scene.Renderer->SetPass(vtkISRRenderSteps::Make(ssao));
  else if (cue == Cue::ShadowCube)
    scene.Renderer->SetPass(vtkISRRenderSteps::Make(cube));
  else
    scene.Renderer->SetPass(vtkISRRenderSteps::Make(ssao, cube));
  double bounds[6];
  placed->GetBounds(bounds);
  // The walls are part of the picture: the camera sees the box, which is larger than the model.
  double box[6];
  const double pad = cube->GetPadding() * Diagonal(bounds);
  for (int i = 0; i < 6; ++i)
    box[i] = bounds[i] + (i % 2 ? pad : -pad);
  LookAtModel(scene.Renderer, cue == Cue::SSAO || cue == Cue::None ? bounds : box);
  return scene.Pixels();
}

struct Model
{
  const char* Name;
  std::function<vtkSmartPointer<vtkPolyData>()> Make;
  bool Occludes; ///< parts close to each other that SSAO darkens (a flat sheet has none)
};

/// The fraction of pixels whose largest channel difference exceeds `levels`.
double FractionDiffering(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, int levels)
{
  std::size_t differing = 0;
  for (std::size_t i = 0; i + 2 < a.size() && i + 2 < b.size(); i += 3)
  {
    int largest = 0;
    for (std::size_t c = 0; c < 3; ++c)
      largest = std::max(largest, std::abs(int(a[i + c]) - int(b[i + c])));
    differing += largest > levels ? 1 : 0;
  }
  return a.empty() ? 0.0 : 3.0 * differing / a.size();
}

const Model Models[] = {
  { "SphereOnSlabWithPost", isrTestShapes::SphereOnSlabWithPost, true },
  { "StrutRing", [] { return isrTestShapes::StrutRing(); }, true },
  { "FlatSheetWithHole", isrTestShapes::FlatSheetWithHole, false },
  { "OpenTube", isrTestShapes::OpenTube, false },
};

// The placements compared with scale 1 at the origin.
const Placement Placements[] = { { 1e-4, 0 }, { 1e-2, 0 }, { 1e2, 0 }, { 1e4, 0 }, { 1, 3000 },
  { 1e-3, 3000 }, { 1e3, 1e4 }, { 1e-4, 1e4 } };

class DepthCueInvariance : public ::testing::TestWithParam<int>
{
};

// Compared allowing a one-pixel shift (isrImageDifference: 32-bit positions 10^4 diagonals away
// are exact to 6e-4 of the diagonal, a third of a pixel here): mean at most 0.25 (of 255) per
// channel and at most 0.1 % of the pixels off by more than 24. A shadow or occlusion that moves,
// vanishes or floods a wall differs on 1 % to 50 % of the pixels.
TEST_P(DepthCueInvariance, SamePictureAtEveryScaleAndPlace)
{
  const Model& model = Models[GetParam()];
  auto reference = model.Make();
  const auto plain = Render(reference, Placement{}, Cue::None);
  for (const Cue cue : { Cue::SSAO, Cue::ShadowCube, Cue::Both })
  {
    const auto expected = Render(reference, Placement{}, cue);
    // The cue is there to be compared: the reference differs from the plain frame.
    if (cue == Cue::SSAO)
    {
      if (model.Occludes)
      {
        EXPECT_GE(FractionDiffering(expected, plain, 3), 0.001) << model.Name << ": SSAO shows nothing";
      }
    }
    for (const Placement& placement : Placements)
    {
      const auto difference =
        isrImageDifference::Compare(Render(reference, placement, cue), expected, 320, 240);
      std::cerr << model.Name << ", " << CueName(cue) << ", " << placement.Name() << ": mean "
                << difference.Mean << ", above 24: " << 100 * difference.FractionAbove24 << " %\n";
      EXPECT_LE(difference.Mean, 0.25) << model.Name << ", " << CueName(cue) << ", " << placement.Name();
      EXPECT_LE(difference.FractionAbove24, 0.001)
        << model.Name << ", " << CueName(cue) << ", " << placement.Name();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, DepthCueInvariance, ::testing::Range(0, 4),
  [](const ::testing::TestParamInfo<int>& info) { return std::string(Models[info.param].Name); });
}

namespace
{
// For each axis, the two in-plane axes of its map (u to the right, v up), as the pass has them.
constexpr int MapAxes[3][2] = { { 1, 2 }, { 2, 0 }, { 0, 1 } };

/// The model's orthographic projection along `axis` on the CPU: a texel is covered when its
/// centre lies in a projected triangle (the rasteriser's rule), in the grid of the pass's map.
std::vector<bool> ProjectOnCPU(vtkPolyData* data, const std::array<double, 6>& box, int axis, int resolution)
{
  const int u = MapAxes[axis][0], v = MapAxes[axis][1];
  std::vector<bool> covered(static_cast<std::size_t>(resolution) * resolution, false);
  auto texel = [&](const double* p, int a)
  { return (p[a] - box[2 * a]) / (box[2 * a + 1] - box[2 * a]) * resolution - 0.5; };
  vtkCellArray* polys = data->GetPolys();
  vtkIdType n;
  const vtkIdType* ids;
  for (polys->InitTraversal(); polys->GetNextCell(n, ids);)
  {
    double x[3], y[3];
    for (int k = 0; k < 3; ++k)
    {
      const double* p = data->GetPoint(ids[k]);
      x[k] = texel(p, u);
      y[k] = texel(p, v);
    }
    const double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    if (area == 0)
      continue;
    const int i0 = std::max(0, static_cast<int>(std::ceil(std::min({ x[0], x[1], x[2] }))));
    const int i1 = std::min(resolution - 1, static_cast<int>(std::floor(std::max({ x[0], x[1], x[2] }))));
    const int j0 = std::max(0, static_cast<int>(std::ceil(std::min({ y[0], y[1], y[2] }))));
    const int j1 = std::min(resolution - 1, static_cast<int>(std::floor(std::max({ y[0], y[1], y[2] }))));
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
      {
        bool inside = true;
        for (int k = 0; k < 3 && inside; ++k)
        {
          const int a = k, b = (k + 1) % 3;
          const double edge = (x[b] - x[a]) * (j - y[a]) - (y[b] - y[a]) * (i - x[a]);
          inside = area > 0 ? edge >= 0 : edge <= 0;
        }
        if (inside)
          covered[static_cast<std::size_t>(j) * resolution + i] = true;
      }
  }
  return covered;
}

double IntersectionOverUnion(const std::vector<bool>& a, const std::vector<bool>& b)
{
  std::size_t both = 0, either = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
  {
    both += a[i] && b[i];
    either += a[i] || b[i];
  }
  return either == 0 ? 1.0 : static_cast<double>(both) / either;
}

class ExactShadows : public ::testing::TestWithParam<int>
{
protected:
  static constexpr int Resolution = 512;

  /// Renders `model` placed at `placement` from the corner the walls leave open, with black
  /// shadows of full strength, and keeps the pass's maps (through its coverage combiner).
  void Render(vtkPolyData* model, const Placement& placement)
  {
    this->FramePointer = std::make_unique<Scene>(400, 400);
    this->Cube = vtkSmartPointer<vtkISRShadowCubePass>::New();
    this->Placed = isrTestShapes::Placed(model, placement);
    this->Frame().Add(this->Placed, 0.85, 0.8, 0.7);
    this->Cube->SetDepthResolution(Resolution);
    this->Cube->SetCoverageCombiner([this](std::vector<unsigned char>& maps) { this->Maps = maps; });
    this->Cube->SetShadowColor(0, 0, 0);
    this->Cube->SetOutline(false);
    this->Frame().Renderer->SetPass(vtkISRRenderSteps::Make(this->Cube));
    double bounds[6];
    this->Placed->GetBounds(bounds);
    vtkCamera* camera = this->Frame().Renderer->GetActiveCamera();
    const double diagonal = Diagonal(bounds);
    const double centre[3] = { 0.5 * (bounds[0] + bounds[1]), 0.5 * (bounds[2] + bounds[3]),
      0.5 * (bounds[4] + bounds[5]) };
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0] + diagonal, centre[1] + 0.8 * diagonal, centre[2] + 0.9 * diagonal);
    camera->SetViewUp(0, 0, 1);
    camera->SetParallelScale(0.75 * diagonal);
    double grown[6];
    for (int i = 0; i < 6; ++i)
      grown[i] = bounds[i] + (i % 2 ? 0.5 : -0.5) * diagonal;
    this->Frame().Renderer->ResetCameraClippingRange(grown);
    this->Cube->SetShadowStrength(0.0);
    this->Lit = this->Frame().Pixels();
    this->Cube->SetShadowStrength(1.0);
    this->Shadowed = this->Frame().Pixels();
  }

  /// The GPU's map of `axis` (covered where above half).
  std::vector<bool> GPUMap(int axis) const
  {
    std::vector<bool> covered(static_cast<std::size_t>(Resolution) * Resolution);
    for (std::size_t i = 0; i < covered.size(); ++i)
      covered[i] = this->Maps[axis * covered.size() + i] > 127;
    return covered;
  }

  std::unique_ptr<Scene> FramePointer;
  Scene& Frame() { return *this->FramePointer; }
  vtkSmartPointer<vtkISRShadowCubePass> Cube;
  vtkSmartPointer<vtkPolyData> Placed;
  std::vector<unsigned char> Maps, Lit, Shadowed;
};

const Placement ExactPlacements[] = { { 1, 0 }, { 1e-4, 0 }, { 1e4, 0 }, { 1e-3, 3000 }, { 1e3, 1e4 } };

// Each map against the CPU's projection of the triangles: intersection over union >= 0.97 per
// axis (the GPU and the CPU sample the same texel centres, so only exact ties may differ).
TEST_P(ExactShadows, MapsAreTheOrthographicProjections)
{
  const Model& model = Models[GetParam()];
  auto reference = model.Make();
  for (const Placement& placement : ExactPlacements)
  {
    this->Render(reference, placement);
    ASSERT_EQ(this->Maps.size(), 3u * Resolution * Resolution) << placement.Name();
    for (int axis = 0; axis < 3; ++axis)
    {
      const double iou = IntersectionOverUnion(
        this->GPUMap(axis), ProjectOnCPU(this->Placed, this->Cube->GetBox(), axis, Resolution));
      std::cerr << model.Name << ", map " << axis << ", " << placement.Name() << ": IoU " << iou << "\n";
      EXPECT_GE(iou, 0.97) << model.Name << ", axis " << axis << ", " << placement.Name();
    }
  }
}

// What the walls show, pixel by pixel: a wall pixel is found from the depth buffer (its point on
// the wall's plane), and is in shadow exactly where the CPU's projection covers that point
// (pixels whose texel neighbours disagree, the soft edge, are left out). Intersection over union
// >= 0.97 over each wall the camera sees.
TEST_P(ExactShadows, WallsShowTheirProjections)
{
  const Model& model = Models[GetParam()];
  auto reference = model.Make();
  for (const Placement& placement : ExactPlacements)
  {
    this->Render(reference, placement);
    const auto box = this->Cube->GetBox();
    vtkRenderer* renderer = this->Frame().Renderer;
    const int width = 400, height = 400;
    std::vector<float> depth(static_cast<std::size_t>(width) * height);
    this->Frame().Window->GetZbufferData(0, 0, width - 1, height - 1, depth.data());
    for (int axis = 0; axis < 3; ++axis)
    {
      const auto cpu = ProjectOnCPU(this->Placed, box, axis, Resolution);
      const int u = MapAxes[axis][0], v = MapAxes[axis][1];
      const double extent = box[2 * axis + 1] - box[2 * axis];
      std::vector<bool> expected, shown;
      for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
        {
          const float z = depth[static_cast<std::size_t>(y) * width + x];
          if (z >= 1.0f)
            continue;
          renderer->SetDisplayPoint(x + 0.5, y + 0.5, z);
          renderer->DisplayToWorld();
          const double* w = renderer->GetWorldPoint();
          const double p[3] = { w[0] / w[3], w[1] / w[3], w[2] / w[3] };
          // The camera looks from the +x+y+z corner: the walls it sees are the minimum ones.
          if (std::abs(p[axis] - box[2 * axis]) > 2e-3 * extent)
            continue;
          const int i = static_cast<int>((p[u] - box[2 * u]) / (box[2 * u + 1] - box[2 * u]) * Resolution);
          const int j = static_cast<int>((p[v] - box[2 * v]) / (box[2 * v + 1] - box[2 * v]) * Resolution);
          if (i < 1 || j < 1 || i >= Resolution - 1 || j >= Resolution - 1)
            continue;
          const bool covered = cpu[static_cast<std::size_t>(j) * Resolution + i];
          bool edge = false;
          for (int dj = -1; dj <= 1; ++dj)
            for (int di = -1; di <= 1; ++di)
              edge = edge || cpu[static_cast<std::size_t>(j + dj) * Resolution + i + di] != covered;
          if (edge)
            continue;
          expected.push_back(covered);
          shown.push_back(isrRenderTest::Ratio(this->Shadowed, this->Lit, width, x, y) < 0.5);
        }
      ASSERT_GT(expected.size(), 2000u) << "wall " << axis << " is not in view";
      const double iou = IntersectionOverUnion(expected, shown);
      std::cerr << model.Name << ", wall " << axis << ", " << placement.Name() << ": IoU " << iou << " over "
                << expected.size() << " pixels\n";
      EXPECT_GE(iou, 0.97) << model.Name << ", wall " << axis << ", " << placement.Name();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, ExactShadows, ::testing::Range(0, 4),
  [](const ::testing::TestParamInfo<int>& info) { return std::string(Models[info.param].Name); });
}
