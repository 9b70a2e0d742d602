// vtkISRSceneView::Probe: the probe under the cursor reads the surface drawn at the pixel and
// the mapped attribute there, as VTK's cell picker (a ray cast on the CPU) finds them, with SSAO,
// the shadow cube and the GPU pool on; a cutoff's discarded fragments show what is behind.
#include "isrDemoSceneSuite.h"

#include "vtkISRSceneView.h"

#include "vtkActor.h"
#include "vtkCell.h"
#include "vtkCellPicker.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{
class SceneProbe : public isrTest::DemoSceneSuite<2>
{
protected:
  void SetUp() override
  {
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(360, 240);
    this->Window->AddRenderer(this->Renderer);
    this->View->SetRenderer(this->Renderer);
    this->View->Open(Scene);
    this->View->SetVariant("clipped");
    this->View->SetAttribute("wss");
    this->View->SetGPUPool(true);
    this->View->SetSSAO(true);
    this->View->SetShadowCube(true);
    this->View->ResetCamera();
    this->View->SetCameraView(30, 20, 1.2);
    this->RenderInFull();
  }

  void RenderInFull()
  {
    for (int frame = 0; frame < 30; ++frame)
    {
      this->View->Update();
      this->Window->Render();
      if (this->View->IsShownInFull())
        return;
    }
    FAIL() << "the step was not shown in full";
  }

  /// The probe at a pixel, asked again while the step's files are being read.
  vtkISRSceneView::ProbeResult ProbeAt(int x, int y)
  {
    vtkISRSceneView::ProbeResult result = this->View->Probe(x, y);
    for (int tries = 0; result.Pending && tries < 100; ++tries)
      result = this->View->Probe(x, y);
    return result;
  }

  double Diagonal() const
  {
    double bounds[6];
    this->Renderer->ComputeVisiblePropBounds(bounds);
    return std::sqrt(std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) +
                     std::pow(bounds[5] - bounds[4], 2));
  }

  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkISRSceneView> View;
};
}

TEST_F(SceneProbe, EachPixelReadsTheSurfaceAndValueVTKsCellPickerFindsThere)
{
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0);
  const double diagonal = this->Diagonal();
  int hits = 0, valued = 0;
  for (int j = 1; j < 24; ++j)
    for (int i = 1; i < 36; ++i)
    {
      const int x = i * 10, y = j * 10;
      // Through the pixel's centre, where its depth was drawn.
      const bool picked = picker->Pick(x + 0.5, y + 0.5, 0, this->Renderer) != 0;
      const auto probe = this->ProbeAt(x, y);
      ASSERT_FALSE(probe.Pending);
      SCOPED_TRACE("pixel " + std::to_string(x) + ", " + std::to_string(y));
      EXPECT_EQ(probe.Found, picked);
      if (!picked || !probe.Found)
        continue;
      ++hits;
      double position[3];
      picker->GetPickPosition(position);
      const double gap = std::sqrt(std::pow(position[0] - probe.Position[0], 2) +
                                   std::pow(position[1] - probe.Position[1], 2) +
                                   std::pow(position[2] - probe.Position[2], 2));
      // The depth buffer's 24 bits over the view's depth range: well under a thousandth.
      EXPECT_LT(gap, 1e-3 * diagonal);
      // The value VTK interpolates in the picked cell, where the element has it.
      vtkDataArray* wss = picker->GetDataSet()->GetPointData()->GetArray("wss");
      EXPECT_EQ(wss != nullptr, !std::isnan(probe.Value));
      if (!wss)
        continue;
      ++valued;
      vtkCell* cell = picker->GetDataSet()->GetCell(picker->GetCellId());
      double weights[3];
      cell->InterpolateFunctions(picker->GetPCoords(), weights);
      double expected = 0;
      for (int k = 0; k < 3; ++k)
        expected += weights[k] * wss->GetTuple1(cell->GetPointId(k));
      const double range = wss->GetRange()[1] - wss->GetRange()[0];
      EXPECT_NEAR(probe.Value, expected, 0.01 * range);
    }
  // The view shows the cut lumen (coloured) and the stent and wall (not): all are tested.
  EXPECT_GT(hits, 60);
  EXPECT_GT(valued, 20);
  EXPECT_LT(valued, hits);
}

TEST_F(SceneProbe, ACutoffShowsWhatIsBehindAndTheProbeReadsThat)
{
  // Hide every value of the lumen: no pixel's probe may name it, though it did before.
  const int lumen = 1;
  ASSERT_EQ(this->View->GetElementName(lumen), "lumen");
  auto lumenPixels = [&]()
  {
    int count = 0;
    for (int j = 1; j < 24; ++j)
      for (int i = 1; i < 36; ++i)
        count += this->ProbeAt(i * 10, j * 10).Element == lumen;
    return count;
  };
  EXPECT_GT(lumenPixels(), 40);
  this->View->SetCutoff(1e6, 2e6);
  this->RenderInFull();
  EXPECT_EQ(lumenPixels(), 0);
}

TEST_F(SceneProbe, TheDescriptionNamesTheElementValueUnitPlaceAndTime)
{
  const auto probe = this->ProbeAt(180, 120);
  ASSERT_TRUE(probe.Found);
  const std::string text = this->View->DescribeProbe(probe);
  EXPECT_EQ(text.rfind(this->View->GetElementName(probe.Element) + ":", 0), 0u) << text;
  EXPECT_NE(text.find(" mm, t = 0 days (step 1 of 2)"), std::string::npos) << text;
  if (!std::isnan(probe.Value))
  {
    EXPECT_NE(text.find("wss "), std::string::npos) << text;
  }
  EXPECT_EQ(this->View->DescribeProbe(vtkISRSceneView::ProbeResult()), "");
  // Over the background: nothing.
  EXPECT_FALSE(this->ProbeAt(1, 1).Found);
}
