// vtkISRSSAOPass in tiled renders: an image larger than the window rendered tile by tile
// (vtkWindowToImageFilter with a scale; ParaView's screenshots larger than the view) is the image
// rendered at that size in one piece, with no seam where the tiles meet. Differences are mean
// absolute differences per channel (0..255) between the tiled and the whole image, within 2
// pixels of the tile borders and elsewhere.
#include "isrRenderTestUtilities.h"
#include "isrTestShapes.h"

#include "vtkISRRenderSteps.h"
#include "vtkISRSSAOPass.h"

#include "vtkActorCollection.h"
#include "vtkCameraPass.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkRenderStepsPass.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

namespace
{
using isrTestShapes::Placement;

/// A slab with a 6 x 4 grid of posts and a sphere among them: creases (occlusion) all over the
/// image, so every tile border crosses some. Its parts, or all of them in one mesh.
std::vector<vtkSmartPointer<vtkPolyData>> PostFieldParts()
{
  std::vector<vtkSmartPointer<vtkPolyData>> parts{ isrTestShapes::Box({ -3, -2, -0.2 }, { 3, 2, 0 }) };
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 4; ++j)
    {
      const double x = -2.5 + i, y = -1.5 + j, h = 0.4 + 0.15 * ((i + 2 * j) % 4);
      parts.push_back(isrTestShapes::Box({ x - 0.2, y - 0.2, 0 }, { x + 0.2, y + 0.2, h }));
    }
  parts.push_back(isrTestShapes::Sphere({ 0.5, 0.0, 0.5 }, 0.5));
  return parts;
}

vtkSmartPointer<vtkPolyData> PostField()
{
  return isrTestShapes::Append(PostFieldParts());
}

/// The slab with a dense 24 x 16 grid of thin posts, each a part: many lie wholly outside a tile
/// yet within the radius of its border pixels.
std::vector<vtkSmartPointer<vtkPolyData>> DensePostParts()
{
  std::vector<vtkSmartPointer<vtkPolyData>> parts{ isrTestShapes::Box({ -3, -2, -0.2 }, { 3, 2, 0 }) };
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 16; ++j)
    {
      const double x = -2.875 + 0.25 * i, y = -1.875 + 0.25 * j, h = 0.3 + 0.1 * ((i + 2 * j) % 4);
      parts.push_back(isrTestShapes::Box({ x - 0.06, y - 0.06, 0 }, { x + 0.06, y + 0.06, h }));
    }
  return parts;
}

/// How the scene is set up besides the arrangement: one actor or one per part (each of which
/// the renderer may cull against a tile's frustum), a plain or a gradient background.
struct SceneSetup
{
  bool ActorPerPart = false;
  bool Gradient = false;
};

enum class Arrangement
{
  OpaqueSlot,       // isr-viewer and the VTK examples: the pass wraps VTK's opaque step
  AfterCompositing, // ParaView's: the pass's delegate is a camera pass, normals from depth
};

struct TiledScene
{
  isrRenderTest::Scene Scene;
  vtkNew<vtkISRSSAOPass> Pass;

  TiledScene(int width, int height, Arrangement arrangement, int mode, const Placement& placement,
    bool parallel, const SceneSetup& setup = {})
    : Scene(width, height)
  {
    vtkSmartPointer<vtkPolyData> model = isrTestShapes::Placed(PostField(), placement);
    if (setup.ActorPerPart) // in reference units only: Placed moves each part by its own size
      for (const auto& part : DensePostParts())
        this->Scene.Add(isrTestShapes::Placed(part, Placement{}));
    else
      this->Scene.Add(model);
    if (setup.Gradient)
    {
      this->Scene.Renderer->GradientBackgroundOn();
      this->Scene.Renderer->SetBackground(0.1, 0.1, 0.3);
      this->Scene.Renderer->SetBackground2(0.9, 0.9, 1.0);
    }
    double bounds[6], centre[3];
    model->GetBounds(bounds);
    const double diagonal = vtkBoundingBox(bounds).GetDiagonalLength();
    vtkBoundingBox(bounds).GetCenter(centre);
    vtkCamera* camera = this->Scene.Renderer->GetActiveCamera();
    camera->SetFocalPoint(centre);
    camera->SetPosition(centre[0] + 0.25 * diagonal, centre[1] - 0.55 * diagonal, centre[2] + 0.5 * diagonal);
    camera->SetViewUp(0.15, 0, 1); // no edge of a post along a row or column of pixels
    camera->SetViewAngle(30);
    camera->SetParallelProjection(parallel);
    camera->SetParallelScale(0.3 * diagonal);
    this->Scene.Renderer->ResetCameraClippingRange();
    this->Pass->SetMode(mode);
    this->Pass->SetIntensity(2.0); // as the front ends use it
    this->Pass->SetRelativeRadius(0.03);
    if (arrangement == Arrangement::AfterCompositing)
    {
      vtkNew<vtkCameraPass> cameraPass;
      cameraPass->SetDelegatePass(vtkISRRenderSteps::MakeWithoutCamera());
      this->Pass->SetDelegatePass(cameraPass);
      this->Pass->NormalsFromDepthOn();
      this->Scene.Renderer->SetPass(this->Pass);
    }
    else
      this->Scene.Renderer->SetPass(vtkISRRenderSteps::Make(this->Pass));
  }

  /// The window's image at `scale` times its size (tiles when scale > 1), RGB rows bottom up.
  std::vector<unsigned char> Capture(int scale)
  {
    this->Scene.Window->Render();
    vtkNew<vtkWindowToImageFilter> capture;
    capture->SetInput(this->Scene.Window);
    capture->SetScale(scale, scale);
    capture->ReadFrontBufferOff();
    capture->ShouldRerenderOn();
    capture->Update();
    vtkDataArray* rgb = capture->GetOutput()->GetPointData()->GetScalars();
    std::vector<unsigned char> pixels(static_cast<std::size_t>(rgb->GetNumberOfValues()));
    for (vtkIdType i = 0; i < rgb->GetNumberOfValues(); ++i)
      pixels[static_cast<std::size_t>(i)] = static_cast<unsigned char>(rgb->GetVariantValue(i).ToInt());
    return pixels;
  }
};

struct Difference
{
  double Seams = 0, Elsewhere = 0; // mean absolute difference per channel, 0..255
};

/// Mean |a - b| over the pixels within 2 of the tile borders (at multiples of `tile` in x and
/// y) and over the others.
Difference Compare(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b, int width,
  int height, int tileWidth, int tileHeight)
{
  double seams = 0, elsewhere = 0;
  std::size_t seamCount = 0, otherCount = 0;
  auto nearBorder = [](int p, int tile, int size)
  {
    for (int border = tile; border < size; border += tile)
      if (p >= border - 2 && p < border + 2)
        return true;
    return false;
  };
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
    {
      const std::size_t i = 3 * (static_cast<std::size_t>(y) * width + x);
      double d = 0;
      for (int c = 0; c < 3; ++c)
        d += std::abs(int(a[i + c]) - int(b[i + c])) / 3.0;
      if (nearBorder(x, tileWidth, width) || nearBorder(y, tileHeight, height))
        seams += d, ++seamCount;
      else
        elsewhere += d, ++otherCount;
    }
  return { seams / seamCount, elsewhere / otherCount };
}

void ExpectTiledMatchesWhole(
  Arrangement arrangement, int mode, const Placement& placement, bool parallel, const SceneSetup& setup = {})
{
  const int width = 240, height = 160, scale = 2;
  const std::string what =
    std::string(arrangement == Arrangement::OpaqueSlot ? "opaque slot" : "after compositing") + ", " +
    vtkISRSSAOPass::ModeName(mode) + ", " + placement.Name() + (parallel ? ", parallel" : ", perspective");
  TiledScene whole(scale * width, scale * height, arrangement, mode, placement, parallel, setup);
  const auto reference = whole.Capture(1);
  EXPECT_EQ(whole.Pass->GetLastGuardBand(), 0) << what << ": an untiled render has no guard band";
  // The occlusion darkens the image enough for a seam to show.
  TiledScene plain(scale * width, scale * height, arrangement, mode, placement, parallel, setup);
  plain.Scene.Renderer->SetPass(nullptr);
  const Difference occlusion =
    Compare(reference, plain.Capture(1), scale * width, scale * height, width, height);
  EXPECT_GT(occlusion.Seams, 2.0) << what << ": too little occlusion at the borders to test";
  for (const bool band : { false, true })
  {
    TiledScene tiled(width, height, arrangement, mode, placement, parallel, setup);
    tiled.Pass->SetTiledGuardBand(band);
    const auto tiles = tiled.Capture(scale);
    ASSERT_EQ(tiles.size(), reference.size()) << what;
    const Difference d = Compare(tiles, reference, scale * width, scale * height, width, height);
    std::cerr << what << (band ? ", guard band " : ", no guard band ") << tiled.Pass->GetLastGuardBand()
              << ": tiled against whole, " << d.Seams << " at the tile borders, " << d.Elsewhere
              << " elsewhere (occlusion " << occlusion.Seams << ")\n";
    if (band)
    {
      EXPECT_GT(tiled.Pass->GetLastGuardBand(), 0) << what;
      // The renderer culls props against the tile's frustum; the band's are drawn all the same.
      if (setup.ActorPerPart)
      {
        EXPECT_EQ(
          tiled.Pass->GetNumberOfRenderedProps(), tiled.Scene.Renderer->GetActors()->GetNumberOfItems())
          << what;
      }
      EXPECT_LT(d.Elsewhere, 1.0) << what;
      EXPECT_LT(d.Seams, 0.5 + 1.5 * d.Elsewhere) << what << ": the tiles' borders show";
    }
    else // the scene shows seams where there is no band: the comparison can see them
      EXPECT_GT(d.Seams, 0.5 + 2.0 * d.Elsewhere) << what << ": no seam to remove";
  }
}
}

TEST(SSAOTiles, ATiledImageIsTheWholeImageWithoutSeamsInTheOpaqueSlot)
{
  for (const int mode : { vtkISRSSAOPass::Horizon, vtkISRSSAOPass::Thesis })
    for (const bool parallel : { false, true })
      ExpectTiledMatchesWhole(Arrangement::OpaqueSlot, mode, Placement{ 1.0, 0.0 }, parallel);
}

TEST(SSAOTiles, ATiledImageIsTheWholeImageWithoutSeamsAfterCompositing)
{
  for (const bool parallel : { false, true })
    ExpectTiledMatchesWhole(
      Arrangement::AfterCompositing, vtkISRSSAOPass::Horizon, Placement{ 1.0, 0.0 }, parallel);
}

// The renderer culls props against a tile's own frustum: those beside the tile are drawn into its
// band all the same. A gradient background, which a camera pass draws over its viewport, fills
// the tile as in the whole image, not the band's width squeezed into it.
TEST(SSAOTiles, PropsBesideTheTileAndAGradientBackgroundAreTheWholeImages)
{
  for (const Arrangement arrangement : { Arrangement::OpaqueSlot, Arrangement::AfterCompositing })
  {
    ExpectTiledMatchesWhole(
      arrangement, vtkISRSSAOPass::Horizon, Placement{}, false, SceneSetup{ true, false });
    ExpectTiledMatchesWhole(
      arrangement, vtkISRSSAOPass::Horizon, Placement{}, false, SceneSetup{ false, true });
  }
}

TEST(SSAOTiles, TheGuardBandFollowsTheModelsScaleAndPlace)
{
  for (const Placement placement : { Placement{ 1e-4, 50.0 }, Placement{ 1e4, 50.0 } })
    ExpectTiledMatchesWhole(Arrangement::OpaqueSlot, vtkISRSSAOPass::Horizon, placement, false);
}

TEST(SSAOTiles, TheGuardBandCoversTheRadiusAndTheBlurAndKeepsTheOcclusionTexelsInPlace)
{
  // 10 px radius + (1 + 1) / 0.75 px blur + 2: 15, to 16 (a multiple of 4 whose 12 texels are too)
  EXPECT_EQ(vtkISRSSAOPass::GuardBandPixels(10.0, 1, 0.75, 400), 16);
  EXPECT_EQ(vtkISRSSAOPass::GuardBandPixels(10.0, 1, 0.5, 400), 16);  // 15 -> 16 (8 texels)
  EXPECT_EQ(vtkISRSSAOPass::GuardBandPixels(10.0, 0, 1.0, 400), 12);  // no blur: 12
  EXPECT_EQ(vtkISRSSAOPass::GuardBandPixels(17.0, 1, 0.75, 400), 32); // 22 -> 32 (24 texels)
  EXPECT_EQ(vtkISRSSAOPass::GuardBandPixels(10.0, 1, 0.7, 400), 40);  // 16 -> 40 (28 texels)
  EXPECT_EQ(vtkISRSSAOPass::GuardBandPixels(10.0, 1, 0.63, 400), 16); // none within 64: 16
  EXPECT_EQ(vtkISRSSAOPass::GuardBandPixels(1e9, 1, 0.75, 401), 400); // at most the limit
  EXPECT_EQ(vtkISRSSAOPass::GuardBandPixels(std::nan(""), 1, 0.75, 100), 100);
  EXPECT_EQ(vtkISRSSAOPass::GuardBandPixels(10.0, 1, 0.75, 3), 0);
}
