// Ray-traced ambient occlusion (isrAOGroundTruth), the reference of `isr bench ao`: checked
// against closed forms, and the default SSAO mode checked against it on small frames.
#include "isrAOCases.h"
#include "isrAOGroundTruth.h"

#include "vtkISRRenderSteps.h"
#include "vtkISRSSAOPass.h"

#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

namespace
{
std::vector<unsigned char> Pixels(vtkRenderWindow* window)
{
  vtkNew<vtkUnsignedCharArray> rgb;
  const int* size = window->GetSize();
  window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, rgb);
  return std::vector<unsigned char>(rgb->GetPointer(0), rgb->GetPointer(0) + rgb->GetNumberOfValues());
}

/// The agreement of vtkISRSSAOPass (in `mode`, -1: its default) with the truth on a case, at a
/// radius of `fraction` of the diagonal, in a small frame (64 rays a pixel: the test's noise).
isrAOAgreement Agreement(const isrAOCase& shape, double fraction, int mode = -1)
{
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(320, 180);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  window->AddRenderer(renderer);
  shape.Show(renderer);
  window->Render();
  const std::vector<unsigned char> plain = Pixels(window);
  const double radius = fraction * shape.Diagonal();
  const std::vector<float> truth = isrAOGroundTruth(shape.Surfaces()).Frame(renderer, radius, 64);
  vtkNew<vtkISRSSAOPass> ssao;
  ssao->SetRadius(radius);
  if (mode >= 0)
    ssao->SetMode(mode);
  renderer->SetPass(vtkISRRenderSteps::Make(ssao));
  window->Render();
  const isrAOAgreement agreement = isrCompareWithTruth(truth, plain, Pixels(window));
  std::cerr << shape.Name << ", mode " << vtkISRSSAOPass::ModeName(ssao->GetMode()) << ": Pearson "
            << agreement.Pearson << ", strength " << agreement.StrengthA << ", halo " << agreement.Halo
            << "\n";
  return agreement;
}
}

TEST(AOGroundTruth, AFlatPlaneIsUnoccludedEverywhere)
{
  vtkNew<vtkPlaneSource> plane;
  plane->SetResolution(8, 8);
  plane->Update();
  const isrAOGroundTruth truth({ plane->GetOutput() });
  for (double x : { -0.4, 0.0, 0.3 })
    EXPECT_EQ(truth.Visibility({ x, 0.1, 0 }, { 0, 0, 1 }, 0.2, 256), 1.0) << x;
}

TEST(AOGroundTruth, ACreaseMatchesItsClosedFormWithinOneHundredth)
{
  const isrAOCase crease = isrAOCrease();
  const isrAOGroundTruth truth({ crease.Meshes[0], crease.Meshes[1] });
  const double radius = 0.3;
  double worst = 0;
  for (int i = 0; i < 30; ++i)
  {
    const double distance = 1.2 * radius * (i + 0.5) / 30.0;
    const double traced = truth.Visibility({ distance, 0, 0 }, { 0, 0, 1 }, radius, 1024, i + 1);
    worst = std::max(worst, std::abs(traced - isrCreaseVisibility(distance, radius)));
  }
  EXPECT_LT(worst, 0.01);
  EXPECT_NEAR(isrCreaseVisibility(0.0, radius), 0.5, 1e-12); // the wall hides half the hemisphere
  EXPECT_EQ(isrCreaseVisibility(radius, radius), 1.0);
}

TEST(AOGroundTruth, TheSameCreaseInMillimetresFarFromTheOriginGivesTheSameValues)
{
  isrAOCase far = isrAOCrease();
  const double scale = 1e-3;
  const std::array<double, 3> offset{ 1e4, -2e4, 5e3 };
  far.Transform(scale, offset);
  const isrAOCase crease = isrAOCrease();
  const isrAOGroundTruth near({ crease.Meshes[0], crease.Meshes[1] }),
    moved({ far.Meshes[0], far.Meshes[1] });
  for (double distance : { 0.01, 0.05, 0.1, 0.2 })
  {
    const double expected = near.Visibility({ distance, 0, 0 }, { 0, 0, 1 }, 0.25, 256);
    const double got = moved.Visibility(
      { offset[0] + scale * distance, offset[1], offset[2] }, { 0, 0, 1 }, 0.25 * scale, 256);
    EXPECT_NEAR(got, expected, 0.01) << distance;
  }
}

TEST(AOGroundTruth, APointInsideAClosedSphereIsFullyOccludedAndOneOutsideIsNot)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetRadius(1.0);
  sphere->SetThetaResolution(48);
  sphere->SetPhiResolution(24);
  sphere->Update();
  const isrAOGroundTruth truth({ sphere->GetOutput() });
  EXPECT_EQ(truth.Visibility({ 0, 0, 0 }, { 0, 0, 1 }, 2.0, 256), 0.0);
  EXPECT_EQ(truth.Visibility({ 0, 0, 1.5 }, { 0, 0, 1 }, 2.0, 256), 1.0); // facing away
  const isrAOGroundTruth::Hit hit = truth.Trace({ 0, 0, 5 }, { 0, 0, -1 });
  ASSERT_TRUE(hit.Found);
  EXPECT_NEAR(hit.Distance, 4.0, 0.01);
  EXPECT_GT(hit.Normal[2], 0.99); // facing the ray's origin
}

TEST(AOGroundTruth, TheDefaultSSAOModeFollowsTheTruthOnTheCreaseAndTheStentedTube)
{
  // Bounds below the figures this test measured with the defaults of 2026-12-22 (horizon mode,
  // three quarters of the resolution, the tile's own blur; docs/performance.md, `ao`): crease
  // 0.96 / 0.45 / 0.0006, stented tube 0.87 / 0.57 / 0.012 (Pearson / strength / halo). A drop
  // below them is a regression of the estimator or of its defaults.
  EXPECT_EQ(vtkNew<vtkISRSSAOPass>()->GetMode(), vtkISRSSAOPass::Horizon);
  const isrAOAgreement crease = Agreement(isrAOCrease(), 0.03);
  EXPECT_GT(crease.Pixels, 20000u);
  EXPECT_GT(crease.Pearson, 0.93);
  EXPECT_GT(crease.StrengthA, 0.42);
  const isrAOAgreement tube = Agreement(isrAOStentedTube(), 0.03);
  EXPECT_GT(tube.Pearson, 0.84);
  EXPECT_GT(tube.StrengthA, 0.53);
  EXPECT_LT(tube.Halo, 0.014);
}

TEST(AOGroundTruth, TheHorizonModeFollowsTheTruthMoreCloselyThanTheThesisMode)
{
  for (const isrAOCase& shape : { isrAOCrease(), isrAOStentedTube() })
  {
    const isrAOAgreement horizon = Agreement(shape, 0.03, vtkISRSSAOPass::Horizon);
    const isrAOAgreement thesis = Agreement(shape, 0.03, vtkISRSSAOPass::Thesis);
    EXPECT_GT(horizon.Pearson, thesis.Pearson) << shape.Name;
    EXPECT_GT(horizon.StrengthA, thesis.StrengthA) << shape.Name;
  }
}
