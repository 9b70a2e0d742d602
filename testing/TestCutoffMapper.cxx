// vtkISRCutoffMapper: the culled draw shows exactly what the per-fragment discard shows, submits
// only the triangles that can show, and follows changes of the data.
#include "isrRenderTestUtilities.h"

#include "vtkISRColorMapping.h"
#include "vtkISRColorMaps.h"
#include "vtkISRCutoffMapper.h"
#include "vtkISRRenderSteps.h"
#include "vtkISRSSAOPass.h"

#include "vtkCellArrayIterator.h"
#include "vtkPointData.h"
#include "vtkRenderStepsPass.h"

#include <gtest/gtest.h>

#include <cmath>

using isrRenderTest::Scene;

namespace
{
constexpr int Width = 480, Height = 120;

struct View
{
  Scene Frame{ Width, Height };
  vtkNew<vtkISRCutoffMapper> Mapper;
  vtkNew<vtkActor> Actor;
  vtkNew<vtkISRSSAOPass> SSAO;

  View(vtkPolyData* data, bool ssao)
  {
    this->Mapper->SetInputData(data);
    this->Mapper->SetBuildAfterDraws(1); // culled from the first draw (the delay has its own test)
    this->Actor->SetMapper(this->Mapper);
    this->Frame.Renderer->AddActor(this->Actor);
    if (ssao)
      this->Frame.Renderer->SetPass(vtkISRRenderSteps::Make(this->SSAO));
    isrRenderTest::MapValues(this->Actor, 0.0, 1.2);
    isrRenderTest::LookAtWaves(this->Frame.Renderer);
    this->Frame.Renderer->SetBackground(1, 0, 1);
  }

  std::vector<unsigned char> Render(double low, double high, bool cull)
  {
    this->Mapper->SetCullCutOffTriangles(cull);
    vtkISRColorMapping::SetCutoff(this->Actor, low, high);
    return this->Frame.Pixels();
  }
};

/// What a draw ordered by triangle values submits for [low, high]: the fewer of the triangles
/// with minimum <= high and those with maximum >= low, computed here from the data (not by the
/// mapper). `margin` widens both tests (the mapper orders triangles in value bands of that width).
vtkIdType ExpectedDrawn(vtkPolyData* data, float low, float high, float margin = 0.0f)
{
  vtkDataArray* values = data->GetPointData()->GetArray("value");
  vtkIdType belowHigh = 0, aboveLow = 0;
  auto cells = vtk::TakeSmartPointer(data->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    cells->GetCurrentCell(n, ids);
    float minimum = 1e30f, maximum = -1e30f;
    for (int k = 0; k < 3; ++k)
    {
      minimum = std::min(minimum, static_cast<float>(values->GetTuple1(ids[k])));
      maximum = std::max(maximum, static_cast<float>(values->GetTuple1(ids[k])));
    }
    belowHigh += minimum <= high + margin;
    aboveLow += maximum >= low - margin;
  }
  return std::min(belowHigh, aboveLow);
}

/// The drawn count is at least the exact one and at most the one of triangles within two bands.
void ExpectDrawn(vtkISRCutoffMapper* mapper, vtkPolyData* data, float low, float high)
{
  double range[2];
  data->GetPointData()->GetArray("value")->GetRange(range);
  const float band = static_cast<float>((range[1] - range[0]) / mapper->GetBands());
  const vtkIdType drawn = mapper->GetLastDrawnTriangles();
  EXPECT_GE(drawn, ExpectedDrawn(data, low, high)) << low << ".." << high;
  EXPECT_LE(drawn, ExpectedDrawn(data, low, high, 2 * band)) << low << ".." << high;
}
}

TEST(CutoffMapper, CulledDrawsShowWhatTheDiscardShows)
{
  auto data = isrRenderTest::MakeWaves();
  for (const bool ssao : { false, true })
  {
    View view(data, ssao);
    const vtkIdType all = data->GetNumberOfPolys();
    for (const auto& cutoff : { std::array<double, 2>{ { 0.0, 0.3 } }, std::array<double, 2>{ { 0.75, 2.0 } },
           std::array<double, 2>{ { 0.4, 0.55 } }, std::array<double, 2>{ { -1.0, 2.0 } },
           std::array<double, 2>{ { 1.5, 2.0 } } })
    {
      const auto discarded = view.Render(cutoff[0], cutoff[1], false);
      EXPECT_EQ(view.Mapper->GetLastDrawnTriangles(), all);
      const auto culled = view.Render(cutoff[0], cutoff[1], true);
      int worst = 0;
      for (std::size_t i = 0; i < culled.size(); ++i)
        worst = std::max(worst, std::abs(culled[i] - discarded[i]));
      // The same triangles show; SSAO samples the same depth, so the same occlusion.
      EXPECT_LE(worst, 1) << "cutoff " << cutoff[0] << ".." << cutoff[1] << (ssao ? " with SSAO" : "");
      EXPECT_LE(view.Mapper->GetLastDrawnTriangles(), all);
    }
    // Everything cut off: nothing is submitted and nothing shows.
    const auto empty = view.Render(1.5, 2.0, true);
    EXPECT_EQ(view.Mapper->GetLastDrawnTriangles(), 0);
    for (std::size_t i = 0; i < empty.size(); i += 3)
      ASSERT_TRUE(empty[i] == 255 && empty[i + 1] == 0 && empty[i + 2] == 255) << "pixel " << i / 3;
  }
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
}

TEST(CutoffMapper, SubmitsOnlyTrianglesThatCanShowAndFollowsTheData)
{
  auto data = isrRenderTest::MakeWaves();
  View view(data, false);
  // Fine bands and no cost rule: the count follows the triangles' values.
  view.Mapper->SetBands(4096);
  view.Mapper->SetMaximumCulledFraction(1.0);
  for (const auto& cutoff : { std::array<float, 2>{ { 0.0f, 0.3f } }, std::array<float, 2>{ { 0.8f, 2.0f } },
         std::array<float, 2>{ { 0.9f, 2.0f } } })
  {
    view.Render(cutoff[0], cutoff[1], true);
    ExpectDrawn(view.Mapper, data, cutoff[0], cutoff[1]);
    EXPECT_LT(view.Mapper->GetLastDrawnTriangles(), data->GetNumberOfPolys() / 2)
      << "the cutoff should hide most of the plane";
  }
  // New values (the same array, modified): the orders are rebuilt from them.
  vtkDataArray* values = data->GetPointData()->GetArray("value");
  for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
    values->SetTuple1(i, 1.0 - values->GetTuple1(i));
  values->Modified();
  view.Render(0.0f, 0.3f, true);
  ExpectDrawn(view.Mapper, data, 0.0f, 0.3f);

  // The default cost rule: a cutoff keeping most triangles draws VTK's own buffer, all of them.
  view.Mapper->SetMaximumCulledFraction(0.6);
  view.Render(0.05f, 2.0f, true);
  EXPECT_EQ(view.Mapper->GetLastDrawnTriangles(), data->GetNumberOfPolys());
  // Colour mapping off: no cutoff, no culling.
  vtkISRColorMapping::Settings off;
  off.Enabled = false;
  vtkISRColorMapping::Apply(view.Actor, off);
  view.Frame.Pixels();
  EXPECT_EQ(view.Mapper->GetLastDrawnTriangles(), data->GetNumberOfPolys());
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
}

TEST(CutoffMapper, BuildsTheOrdersOnlyForAPieceThatStays)
{
  auto data = isrRenderTest::MakeWaves();
  View view(data, false);
  view.Mapper->SetBuildAfterDraws(3);
  // The first two draws of this input use VTK's buffer (all triangles), the third culls.
  for (int draw = 1; draw <= 3; ++draw)
  {
    view.Render(0.0, 0.3, true);
    if (draw < 3)
      EXPECT_EQ(view.Mapper->GetLastDrawnTriangles(), data->GetNumberOfPolys()) << "draw " << draw;
    else
      EXPECT_LT(view.Mapper->GetLastDrawnTriangles(), data->GetNumberOfPolys() / 2) << "draw " << draw;
  }
  // Another input (the next time step) starts again; the first one's orders were for it only.
  auto next = isrRenderTest::MakeWaves();
  view.Mapper->SetInputData(next);
  view.Render(0.0, 0.3, true);
  EXPECT_EQ(view.Mapper->GetLastDrawnTriangles(), next->GetNumberOfPolys());
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
}
