// Per-element opacity in vtkISRSceneView: what is behind shows through, the picture is VTK's own
// order-independent transparency, the GPU pool draws the same, and SSAO and the shadow cube
// treat an invisible element as absent (it casts neither occlusion nor shadow).
#include "isrTestUtilities.h"

#include "vtkISRDemoScene.h"
#include "vtkISRResidencyPool.h"
#include "vtkISRSceneView.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace
{
constexpr int Width = 480, Height = 270;

struct Difference
{
  double Mean = 0;    ///< mean absolute channel difference
  double Above24 = 0; ///< fraction of pixels with a channel off by more than 24
};

Difference Compare(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  Difference d;
  std::size_t far = 0;
  for (std::size_t p = 0; p < a.size(); p += 3)
  {
    int worst = 0;
    for (int c = 0; c < 3; ++c)
    {
      const int delta = std::abs(a[p + c] - b[p + c]);
      d.Mean += delta;
      worst = std::max(worst, delta);
    }
    far += worst > 24;
  }
  d.Mean /= static_cast<double>(a.size());
  d.Above24 = static_cast<double>(far) / static_cast<double>(a.size() / 3);
  return d;
}

class Translucency : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    Scratch = std::make_unique<isrTest::ScratchDirectory>();
    vtkISRDemoScene::Options options;
    options.TimeSteps = 2;
    Path = vtkISRDemoScene::Generate(Scratch->Path, options);
  }
  static void TearDownTestSuite() { Scratch.reset(); }

  void SetUp() override
  {
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(Width, Height);
    this->Window->AddRenderer(this->Renderer);
    this->Renderer->SetBackground(1, 1, 1);
    this->View->SetRenderer(this->Renderer);
    this->View->SetScalarBarVisible(false);
    this->View->Open(Path);
    this->View->SetVariant("full");
    this->View->SetTimeStep(-1);
    this->View->SetAttribute("wss");
    this->View->ResetCamera();
    for (int e = 0; e < this->View->GetNumberOfElements(); ++e)
      if (this->View->GetElementName(e) == "wall")
        this->Wall = e;
    ASSERT_GE(this->Wall, 0);
  }

  std::vector<unsigned char> Pixels(bool update = true)
  {
    for (int frame = 0; frame < 200 && update; ++frame)
    {
      this->View->Update();
      this->Window->Render();
      if (this->View->IsShownInFull())
        break;
    }
    if (!update)
      this->Window->Render();
    vtkNew<vtkUnsignedCharArray> data;
    this->Window->GetPixelData(0, 0, Width - 1, Height - 1, 0, data);
    return std::vector<unsigned char>(data->GetPointer(0), data->GetPointer(0) + 3 * Width * Height);
  }

  static std::unique_ptr<isrTest::ScratchDirectory> Scratch;
  static std::string Path;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkISRSceneView> View;
  int Wall = -1;
};
std::unique_ptr<isrTest::ScratchDirectory> Translucency::Scratch;
std::string Translucency::Path;
}

TEST_F(Translucency, ATranslucentWallShowsWhatIsInsideIt)
{
  const auto opaque = this->Pixels();
  this->View->SetElementOpacity(this->Wall, 0.3);
  EXPECT_EQ(this->View->GetElementOpacity(this->Wall), 0.3);
  const auto translucent = this->Pixels();
  this->View->SetElementVisible(this->Wall, false);
  const auto hidden = this->Pixels();
  // Where the wall hides something, the translucent picture lies between the two.
  std::size_t covered = 0, between = 0, changed = 0;
  for (std::size_t p = 0; p < opaque.size(); p += 3)
  {
    int o = 0, t = 0, h = 0;
    for (int c = 0; c < 3; ++c)
    {
      o += std::abs(opaque[p + c] - hidden[p + c]);
      t += std::abs(translucent[p + c] - hidden[p + c]);
    }
    h = std::abs(translucent[p] - opaque[p]) + std::abs(translucent[p + 1] - opaque[p + 1]) +
        std::abs(translucent[p + 2] - opaque[p + 2]);
    if (o <= 30)
      continue;
    ++covered;
    between += t < o;
    changed += h > 30;
  }
  ASSERT_GT(covered, static_cast<std::size_t>(Width * Height / 20)) << "the wall covers nothing";
  EXPECT_GT(static_cast<double>(between) / covered, 0.9);
  EXPECT_GT(static_cast<double>(changed) / covered, 0.5) << "the translucent wall looks opaque";
}

TEST_F(Translucency, ThePictureIsVTKsOwnDualDepthPeeling)
{
  // With and without the cutoff-layers pass (and so through vtkISRRenderSteps or through no
  // pass): the same picture as VTK's renderer peeling by itself.
  for (const bool layers : { true, false })
  {
    this->View->SetCutoffLayers(layers);
    this->View->SetElementOpacity(this->Wall, 0.3);
    this->View->SetElementOpacity(0, 0.6);
    const auto ours = this->Pixels();
    this->Renderer->SetPass(nullptr);
    this->Renderer->SetUseDepthPeeling(1);
    const auto reference = this->Pixels(false);
    const Difference d = Compare(ours, reference);
    // The same peeling on the same GL: the same pixels (measured: identical).
    EXPECT_LT(d.Mean, 0.05) << "layers " << layers;
    EXPECT_EQ(d.Above24, 0.0) << "layers " << layers;
    // The comparison can tell: blending in actor order without peeling differs (0.67 % of the
    // pixels by more than 24 levels, where the stent shows through two layers of the wall).
    this->Renderer->SetUseDepthPeeling(0);
    const auto unsorted = this->Pixels(false);
    EXPECT_GT(Compare(ours, unsorted).Above24, 0.003) << "layers " << layers;
    // A pass rebuilt on the next change: a new opacity brings them back.
    this->View->SetElementOpacity(0, 0.5);
  }
}

TEST_F(Translucency, TheGPUPoolDrawsTheSamePicture)
{
  this->View->SetElementOpacity(this->Wall, 0.3);
  const auto plain = this->Pixels();
  this->View->SetGPUPool(true);
  const auto pooled = this->Pixels();
  ASSERT_TRUE(this->View->IsShownInFull());
  const Difference d = Compare(plain, pooled);
  EXPECT_LT(d.Mean, 1.0);
  EXPECT_LT(d.Above24, 0.002);
}

TEST_F(Translucency, AnInvisibleElementCastsNeitherOcclusionNorShadow)
{
  this->View->SetSSAO(true);
  this->View->SetShadowCube(true);
  this->View->SetElementOpacity(this->Wall, 0.0);
  const auto invisible = this->Pixels();
  this->View->SetElementOpacity(this->Wall, 1.0);
  this->View->SetElementVisible(this->Wall, false);
  const auto hidden = this->Pixels();
  const Difference d = Compare(invisible, hidden);
  EXPECT_LT(d.Mean, 1.0);
  EXPECT_LT(d.Above24, 0.002);
  // And a translucent one casts a lighter shadow than an opaque one, but a shadow.
  this->View->SetElementVisible(this->Wall, true);
  const auto opaque = this->Pixels();
  this->View->SetElementOpacity(this->Wall, 0.5);
  const auto translucent = this->Pixels();
  EXPECT_GT(Compare(translucent, hidden).Mean, 1.0);
  EXPECT_GT(Compare(translucent, opaque).Mean, 1.0);
}

TEST_F(Translucency, CutoffsHideTranslucentPartsToo)
{
  int lumen = -1;
  for (int e = 0; e < this->View->GetNumberOfElements(); ++e)
    if (this->View->GetElementName(e) == "lumen")
      lumen = e;
  ASSERT_GE(lumen, 0);
  this->View->SetElementOpacity(this->Wall, 0.3);
  this->View->SetElementOpacity(lumen, 0.5);
  const auto shown = this->Pixels();
  this->View->SetCutoff(-2.0, -1.0); // wss is positive: nothing of the lumen passes
  const auto cut = this->Pixels();
  this->View->ClearCutoff();
  this->View->SetElementVisible(lumen, false);
  const auto hidden = this->Pixels();
  EXPECT_GT(Compare(shown, hidden).Mean, 1.0) << "the translucent lumen does not show";
  const Difference d = Compare(cut, hidden);
  EXPECT_LT(d.Mean, 1.0);
  EXPECT_LT(d.Above24, 0.002);
}
