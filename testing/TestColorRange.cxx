// vtkISRColorRange (the colour range and what the legend says about it) and the legend
// vtkISRSceneView draws with it, on the demo's thickness: 0 at the first step, 0 to 0.54 later.
#include "isrTestUtilities.h"

#include "vtkISRColorRange.h"
#include "vtkISRDemoScene.h"
#include "vtkISRScene.h"
#include "vtkISRSceneView.h"

#include "vtkActor2DCollection.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

namespace
{
vtkISRColorRange::Input Data(double low, double high, bool log, double smallestPositive = 0.0)
{
  vtkISRColorRange::Input input;
  input.Known = true;
  input.Data = { { low, high } };
  input.LogScale = log;
  input.SmallestPositive = smallestPositive;
  input.Attribute = "thickness";
  return input;
}

vtkScalarBarActor* ScalarBar(vtkRenderer* renderer)
{
  vtkActor2DCollection* actors = renderer->GetActors2D();
  actors->InitTraversal();
  for (vtkActor2D* actor = actors->GetNextActor2D(); actor; actor = actors->GetNextActor2D())
    if (auto* bar = vtkScalarBarActor::SafeDownCast(actor))
      return bar;
  return nullptr;
}
}

TEST(ColorRange, ALinearRangeIsTheDataRangeWithoutANote)
{
  const auto result = vtkISRColorRange::Resolve(Data(-2, 3, false));
  EXPECT_EQ(result.Range, (std::array<double, 2>{ { -2, 3 } }));
  EXPECT_FALSE(result.Constant);
  EXPECT_TRUE(result.Note.empty());
}

TEST(ColorRange, ALogScaleOverZeroStartsAtTheSmallestPositiveValueAndSaysSo)
{
  const auto result = vtkISRColorRange::Resolve(Data(0, 0.54, true, 1.8e-4));
  EXPECT_EQ(result.Range, (std::array<double, 2>{ { 1.8e-4, 0.54 } }));
  EXPECT_NE(result.Note.find("thickness reaches 0"), std::string::npos) << result.Note;
  EXPECT_NE(result.Note.find("smallest positive value, 0.00018"), std::string::npos) << result.Note;
  // Negative values too; without a known positive value the floor stays and the note says so.
  EXPECT_EQ(vtkISRColorRange::Resolve(Data(-3, 2, true, 0.5)).Range[0], 0.5);
  const auto unknown = vtkISRColorRange::Resolve(Data(-3, 2, true));
  EXPECT_DOUBLE_EQ(unknown.Range[0], 2e-6);
  EXPECT_NE(unknown.Note.find("no smaller positive value is known"), std::string::npos) << unknown.Note;
  EXPECT_NE(vtkISRColorRange::Resolve(Data(-3, -1, true)).Note.find("no value above 0"), std::string::npos);
  // A positive range on a log scale needs nothing said.
  EXPECT_TRUE(vtkISRColorRange::Resolve(Data(0.1, 10, true, 0.1)).Note.empty());
}

TEST(ColorRange, OneValueIsConstant)
{
  for (const bool log : { false, true })
  {
    const auto result = vtkISRColorRange::Resolve(Data(0, 0, log));
    EXPECT_TRUE(result.Constant) << log;
    EXPECT_EQ(result.Range[0], 0.0);
    EXPECT_GT(result.Range[1], result.Range[0]); // the shader needs low < high
  }
  EXPECT_TRUE(vtkISRColorRange::Resolve(Data(4.5, 4.5, true, 4.5)).Constant);
  EXPECT_FALSE(vtkISRColorRange::Resolve(vtkISRColorRange::Input{}).Constant);
}

class ColorRangeView : public ::testing::Test
{
protected:
  void SetUp() override
  {
    vtkISRDemoScene::Options options;
    options.TimeSteps = 3;
    this->View->SetRenderer(this->Renderer);
    this->Renderer->SetBackground(1, 1, 1); // the faded legend goes towards it
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(300, 200);
    this->Window->AddRenderer(this->Renderer);
    this->View->Open(vtkISRDemoScene::Generate(this->Scratch.Path, options));
    this->View->SetVariant("clipped");
    this->View->SetAttribute("thickness");
  }

  std::vector<double> Labels()
  {
    this->View->Update();
    this->Window->Render();
    vtkScalarBarActor* bar = ScalarBar(this->Renderer);
    std::vector<double> labels;
    if (!bar || !bar->GetUseCustomLabels() || !bar->GetCustomLabels())
      return labels;
    for (vtkIdType i = 0; i < bar->GetCustomLabels()->GetNumberOfValues(); ++i)
      labels.push_back(bar->GetCustomLabels()->GetValue(i));
    return labels;
  }

  isrTest::ScratchDirectory Scratch;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkISRSceneView> View;
};

TEST_F(ColorRangeView, ALogLegendOverZeroStartsAtTheSeriesSmallestPositiveValue)
{
  this->View->SetScale("log");
  this->View->SetTimeStep(2);
  const auto labels = this->Labels();
  const auto& thickness =
    this->View->GetScene()->Attributes[this->View->GetScene()->FindAttribute("thickness")];
  ASSERT_GT(thickness.SmallestPositive, 0.0);
  EXPECT_EQ(this->View->GetColorRange()[0], thickness.SmallestPositive);
  ASSERT_FALSE(labels.empty());
  EXPECT_EQ(labels.front(), thickness.SmallestPositive) << "the legend does not show where the colours start";
  EXPECT_NE(this->View->GetColorRangeNote().find("smallest positive value"), std::string::npos)
    << this->View->GetColorRangeNote();
  // On a linear scale the same data needs no note.
  this->View->SetScale("linear");
  this->Labels();
  EXPECT_TRUE(this->View->GetColorRangeNote().empty()) << this->View->GetColorRangeNote();
}

TEST_F(ColorRangeView, TheStepRangeOnALogScaleStartsAtTheStepsSmallestPositiveValue)
{
  // The step's own range: the view finds the smallest positive value in the data it shows (as it
  // does for scenes written before the scene file kept the series' one).
  this->View->SetScale("log");
  this->View->SetRangeMode(vtkISRSceneView::RangeMode::Current);
  this->View->SetTimeStep(2);
  const auto labels = this->Labels();
  ASSERT_FALSE(labels.empty());
  EXPECT_GT(this->View->GetColorRange()[0], 0.0);
  EXPECT_LT(this->View->GetColorRange()[0], 0.01);
  EXPECT_EQ(labels.front(), this->View->GetColorRange()[0]);
}

TEST_F(ColorRangeView, AConstantAttributeShowsItsValueNotZeroToOne)
{
  this->View->SetRangeMode(vtkISRSceneView::RangeMode::Current);
  this->View->SetTimeStep(0); // no neointima yet: thickness is 0 everywhere
  EXPECT_EQ(this->Labels(), (std::vector<double>{ 0.0 }));
  vtkScalarBarActor* bar = ScalarBar(this->Renderer);
  ASSERT_NE(bar, nullptr);
  EXPECT_STREQ(bar->GetTitle(), "thickness (mm), constant\nt = 0 days"); // with the time shown
  this->View->SetTimeStep(2);
  this->Labels();
  EXPECT_STREQ(bar->GetTitle(), "thickness (mm)\nt = 180 days");
}

TEST_F(ColorRangeView, ADivergingRangeHasRoundTicksAndAnExactZero)
{
  this->View->SetManualRange(-0.5003, 0.4998);
  this->View->SetTimeStep(2);
  EXPECT_EQ(this->Labels(), (std::vector<double>{ -0.4, -0.2, 0.0, 0.2, 0.4 }));
  EXPECT_STREQ(ScalarBar(this->Renderer)->GetLabelFormat(), "%.1g");
}

TEST_F(ColorRangeView, TheLegendFadesWhatTheCutoffHides)
{
  this->View->SetTimeStep(2);
  this->Labels();
  vtkScalarBarActor* bar = ScalarBar(this->Renderer);
  ASSERT_NE(bar, nullptr);
  // The bar's place is read at each look: the cutoff adds a line ("shown LO to HI") to the
  // legend's title, which shortens the bar; a fraction of the bar is still the same value.
  auto brightnessAt = [&](double fraction)
  {
    int rect[4];
    bar->GetScalarBarRect(rect, this->Renderer);
    const int x = rect[0] + rect[2] / 2;
    vtkNew<vtkUnsignedCharArray> pixel;
    const int y = rect[1] + static_cast<int>(fraction * rect[3]);
    this->Window->GetPixelData(x, y, x, y, 0, pixel);
    return pixel->GetValue(0) + pixel->GetValue(1) + pixel->GetValue(2);
  };
  const int above = brightnessAt(0.9), inside = brightnessAt(0.3);
  const auto range = this->View->GetColorRange();
  this->View->SetCutoff(range[0], range[0] + 0.5 * (range[1] - range[0]));
  this->Labels();
  EXPECT_GT(brightnessAt(0.9), above + 60) << "the hidden values are not faded on the legend";
  // Within a colour step: the shorter bar's pixel at 0.3 is not at exactly the same value.
  EXPECT_NEAR(brightnessAt(0.3), inside, 12) << "the shown values changed on the legend";
  EXPECT_GT(brightnessAt(0.9), 3 * 200);
}

TEST_F(ColorRangeView, TheLegendFollowsARangeChangeAtAnyScale)
{
  // Ranges that agree in their first six decimals (a model in metres with values of 1e-8) are
  // still different ranges: the legend's ticks follow each.
  this->View->SetManualRange(1e-8, 2e-8);
  this->View->SetTimeStep(2);
  const auto first = this->Labels();
  ASSERT_FALSE(first.empty());
  EXPECT_GE(first.front(), 1e-8);
  EXPECT_LE(first.back(), 2e-8);
  this->View->SetManualRange(1e-8, 5e-8);
  const auto second = this->Labels();
  ASSERT_FALSE(second.empty());
  EXPECT_GT(second.back(), 2e-8) << "the legend kept the previous range's ticks";
  EXPECT_LE(second.back(), 5e-8);
}
