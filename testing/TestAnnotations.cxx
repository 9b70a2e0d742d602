// The time label's templates, and the legend and annotations kept off the model at any aspect.
#include "vtkISRDemoScene.h"
#include "vtkISRSceneView.h"
#include "vtkISRTimeLabel.h"
#include "vtkISRViewAnnotations.h"

#include "isrDemoSceneSuite.h"
#include "isrTestUtilities.h"

#include "vtkActor2DCollection.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace
{
vtkISRTimeLabel::Values Day75()
{
  vtkISRTimeLabel::Values values;
  values.Time = 75.79;
  values.Unit = "days";
  values.Index = 1500;
  values.Step = 3;
  values.Count = 20;
  return values;
}
}

TEST(TimeLabel, PlaceholdersTakeTheStepsTimeUnitIndexAndPosition)
{
  using vtkISRTimeLabel::Format;
  EXPECT_EQ(Format("t = {time} {unit}", Day75()), "t = 75.79 days");
  EXPECT_EQ(Format("day {time:.0f}", Day75()), "day 76");
  EXPECT_EQ(Format("{time:.3f}", Day75()), "75.790");
  EXPECT_EQ(Format("{time:.2g} {unit}", Day75()), "76 days");
  EXPECT_EQ(Format("iteration {index} ({step}/{count})", Day75()), "iteration 1500 (3/20)");
  EXPECT_EQ(Format("no placeholder", Day75()), "no placeholder");
}

TEST(TimeLabel, AnUnknownOrUnclosedPlaceholderIsAnErrorNamingIt)
{
  for (const auto& [format, expected] :
    std::vector<std::pair<std::string, std::string>>{ { "t = {tiem}", "unknown placeholder {tiem}" },
      { "{time:.f}", "unknown placeholder {time:.f}" }, { "{time:.13f}", "unknown placeholder {time:.13f}" },
      { "{time:2f}", "unknown placeholder" }, { "t = {time", "a { is not closed" } })
  {
    const std::string error = vtkISRTimeLabel::Check(format);
    EXPECT_NE(error.find(expected), std::string::npos) << format << ": " << error;
    EXPECT_NE(error.find("--time-format"), std::string::npos) << error;
    EXPECT_EQ(vtkISRTimeLabel::Format(format, Day75()), "");
  }
  vtkISRViewAnnotations annotations;
  EXPECT_THROW(annotations.SetTimeFormat("{nope}"), std::runtime_error);
  EXPECT_EQ(annotations.GetTimeFormat(), "t = {time} {unit}") << "a refused template keeps the last";
}

TEST(TimeLabel, FontsAndTheLegendScaleWithTheViewport)
{
  EXPECT_EQ(vtkISRViewAnnotations::FontSize(200), 12);
  EXPECT_EQ(vtkISRViewAnnotations::FontSize(720), 18);
  EXPECT_EQ(vtkISRViewAnnotations::FontSize(8192), 205);
  // The legend's strip is the same share of a picture of the same aspect at any size.
  vtkISRViewAnnotations annotations;
  EXPECT_NEAR(annotations.LegendBox(1280, 720)[0], annotations.LegendBox(8192, 4608)[0], 0.01);
  EXPECT_GE(annotations.LegendBox(100, 1000)[0], 0.5 - 1e-9) << "never more than half the width";
  annotations.SetLegendPlacement(vtkISRViewAnnotations::Placement::Bottom);
  EXPECT_NEAR(annotations.LegendBox(1280, 720)[3], annotations.LegendBox(8192, 4608)[3], 0.01);
  EXPECT_THROW(vtkISRViewAnnotations::PlacementNamed("middle"), std::runtime_error);
}

namespace
{
class Annotations : public isrTest::DemoSceneSuite<2>
{
protected:
  /// Pixels of the model (not the background) inside the normalized-viewport box, drawn with
  /// the legend and annotations hidden after the camera was placed for them.
  static int ModelPixelsIn(vtkRenderWindow* window, vtkISRSceneView* view, const double box[4])
  {
    view->SetScalarBarVisible(false);
    const std::string title = view->GetTitle();
    view->SetTitle("");
    view->SetTimeLabel(false);
    view->Update();
    window->Render();
    const int* size = window->GetSize();
    vtkNew<vtkUnsignedCharArray> pixels;
    window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels.GetPointer(), 0);
    int count = 0;
    for (int y = static_cast<int>(box[1] * size[1]); y < static_cast<int>(box[3] * size[1]); ++y)
      for (int x = static_cast<int>(box[0] * size[0]); x < static_cast<int>(box[2] * size[0]); ++x)
      {
        const unsigned char* p = pixels->GetPointer(3 * (static_cast<vtkIdType>(y) * size[0] + x));
        count += (p[0] < 250 || p[1] < 250 || p[2] < 250) ? 1 : 0;
      }
    view->SetScalarBarVisible(true);
    view->SetTitle(title);
    view->SetTimeLabel(true);
    return count;
  }
};

}

// The legend's box (bar, labels and title) and the top band of the title and time label hold no
// pixel of the model, at wide, square, tall and very wide aspects, with the legend at each side
// (the bar's box and, above it, its title's lines).
TEST_F(Annotations, TheLegendAndTheLabelsNeverCoverTheModel)
{
  using Placement = vtkISRViewAnnotations::Placement;
  for (const auto& size :
    std::vector<std::array<int, 2>>{ { 640, 360 }, { 400, 400 }, { 300, 600 }, { 900, 200 } })
    for (const Placement placement : { Placement::Right, Placement::Left, Placement::Bottom, Placement::Top })
    {
      const char* variant = static_cast<int>(placement) % 2 ? "full" : "clipped";
      vtkNew<vtkRenderWindow> window;
      window->SetOffScreenRendering(1);
      window->SetMultiSamples(0);
      window->SetSize(size[0], size[1]);
      vtkNew<vtkRenderer> renderer;
      renderer->SetBackground(1, 1, 1);
      window->AddRenderer(renderer);
      vtkNew<vtkISRSceneView> view;
      view->SetRenderer(renderer);
      view->Open(Scene);
      view->SetVariant(variant);
      view->SetAttribute("thickness");
      view->SetTitle("A title");
      view->SetTimeLabel(true);
      view->SetLegendPlacement(static_cast<int>(placement));
      view->SetTimeStep(1);
      view->Update();
      window->Render(); // the renderer knows its size
      view->ResetCamera();
      view->Update();
      window->Render();
      vtkScalarBarActor* bar = nullptr;
      vtkActor2DCollection* actors = renderer->GetActors2D(); // rebuilt by each call
      actors->InitTraversal();
      while (vtkActor2D* actor = actors->GetNextActor2D())
        bar = bar ? bar : vtkScalarBarActor::SafeDownCast(actor);
      ASSERT_TRUE(bar);
      ASSERT_TRUE(bar->GetVisibility()) << view->GetErrors().size();
      const double* at = bar->GetPosition();
      const double* extent = bar->GetPosition2();
      const double legend[4] = { at[0], at[1], at[0] + extent[0], std::min(1.0, at[1] + extent[1] + 0.1) };
      const double band[4] = { 0.0, 0.92, 1.0, 1.0 };
      const std::string where = std::to_string(size[0]) + "x" + std::to_string(size[1]) + " " + variant +
                                ", legend " + std::to_string(static_cast<int>(placement));
      EXPECT_EQ(view->GetTimeLabelText(), "t = 180 days") << where;
      EXPECT_EQ(ModelPixelsIn(window, view, legend), 0) << where << ": the legend";
      EXPECT_EQ(ModelPixelsIn(window, view, band), 0) << where << ": the top band";
      const double all[4] = { 0.0, 0.0, 1.0, 1.0 };
      EXPECT_GT(ModelPixelsIn(window, view, all), size[0] * size[1] / 50) << where << ": the model is drawn";
    }
}
