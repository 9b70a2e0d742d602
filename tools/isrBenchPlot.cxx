// The frame-time distribution plot of `isr bench scrub` (docs/images/scrub.png): for each run, the
// fraction of frames finished within a frame time, as in the thesis's figure 3.4.
#include "isrBench.h"

#include "vtkAxis.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTable.h"
#include "vtkTextProperty.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <stdexcept>

void isrWritePercentilePlot(
  const std::string& path, const std::string& title, const std::vector<isrPlotSeries>& series)
{
  vtkNew<vtkContextView> view;
  view->GetRenderWindow()->SetOffScreenRendering(1);
  view->GetRenderWindow()->SetSize(900, 520);
  view->GetRenderer()->SetBackground(1, 1, 1);
  vtkNew<vtkChartXY> chart;
  view->GetScene()->AddItem(chart);
  chart->SetTitle(title);
  chart->GetTitleProperties()->SetFontSize(16);
  chart->SetShowLegend(true);
  chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::BOTTOM);
  chart->GetAxis(vtkAxis::BOTTOM)->SetTitle("frame time (ms)");
  chart->GetAxis(vtkAxis::LEFT)->SetTitle("fraction of frames within it");
  chart->GetAxis(vtkAxis::LEFT)->SetRange(0.0, 1.0);
  chart->GetAxis(vtkAxis::LEFT)->SetBehavior(vtkAxis::FIXED);
  double longest = 0;
  for (const auto& one : series)
    if (!one.Milliseconds.empty())
      longest = std::max(longest, *std::max_element(one.Milliseconds.begin(), one.Milliseconds.end()));
  chart->GetAxis(vtkAxis::BOTTOM)->SetRange(0.0, 1.05 * longest);
  chart->GetAxis(vtkAxis::BOTTOM)->SetBehavior(vtkAxis::FIXED);

  std::vector<vtkSmartPointer<vtkTable>> tables;
  for (const auto& one : series)
  {
    std::vector<double> sorted = one.Milliseconds;
    std::sort(sorted.begin(), sorted.end());
    auto table = vtkSmartPointer<vtkTable>::New();
    vtkNew<vtkFloatArray> x, y;
    x->SetName("ms");
    y->SetName(one.Name.c_str());
    // A step curve: after the k-th fastest frame, k of n frames are within its time.
    x->InsertNextValue(0.0f);
    y->InsertNextValue(0.0f);
    for (std::size_t k = 0; k < sorted.size(); ++k)
    {
      x->InsertNextValue(static_cast<float>(sorted[k]));
      y->InsertNextValue(static_cast<float>(k) / sorted.size());
      x->InsertNextValue(static_cast<float>(sorted[k]));
      y->InsertNextValue(static_cast<float>(k + 1) / sorted.size());
    }
    table->AddColumn(x);
    table->AddColumn(y);
    vtkPlot* line = chart->AddPlot(vtkChart::LINE);
    line->SetInputData(table, 0, 1);
    line->SetColor(one.Color[0], one.Color[1], one.Color[2], 255);
    line->SetWidth(2.5);
    if (one.Dashed)
      line->GetPen()->SetLineType(vtkPen::DASH_LINE);
    tables.push_back(table);
  }
  view->GetRenderWindow()->Render();
  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(view->GetRenderWindow());
  capture->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode())
    throw std::runtime_error(path + ": cannot write the plot");
}
