#include "isrTimePlot.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkAxis.h"
#include "vtkChartLegend.h"
#include "vtkChartXY.h"
#include "vtkContextScene.h"
#include "vtkContextView.h"
#include "vtkDoubleArray.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkPen.h"
#include "vtkPlot.h"
#include "vtkRenderer.h"
#include "vtkTable.h"

isrTimePlot::isrTimePlot(QWidget* parent)
  : Widget(new QVTKOpenGLNativeWidget(parent))
  , Window(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New())
{
  this->Widget->setRenderWindow(this->Window);
  this->Widget->setMinimumSize(280, 200);
  this->View->SetRenderWindow(this->Window);
  this->View->GetRenderer()->SetBackground(1.0, 1.0, 1.0);
  this->View->GetScene()->AddItem(this->Chart);
  this->Chart->GetLegend()->SetInline(false);
  this->Chart->GetLegend()->SetHorizontalAlignment(vtkChartLegend::RIGHT);
  this->Chart->GetLegend()->SetVerticalAlignment(vtkChartLegend::TOP);
}

isrTimePlot::~isrTimePlot() = default;

void isrTimePlot::MarkTime(double time, double low, double high)
{
  vtkNew<vtkTable> now;
  vtkNew<vtkDoubleArray> x, y;
  x->SetName("now");
  y->SetName("current time");
  x->InsertNextValue(time);
  x->InsertNextValue(time);
  y->InsertNextValue(low);
  y->InsertNextValue(high > low ? high : low + 1);
  now->AddColumn(x);
  now->AddColumn(y);
  vtkPlot* marker = this->Chart->AddPlot(vtkChart::LINE);
  marker->SetInputData(now, 0, 1);
  marker->SetColor(90, 90, 90, 255);
  marker->GetPen()->SetLineType(vtkPen::DASH_LINE);
  marker->SetLegendVisibility(false);
}

void isrTimePlot::Finish(const std::string& timeUnit, const std::string& valueTitle)
{
  this->Chart->GetAxis(vtkAxis::BOTTOM)->SetTitle(timeUnit.empty() ? "time" : "time (" + timeUnit + ")");
  this->Chart->GetAxis(vtkAxis::LEFT)->SetTitle(valueTitle);
  this->Chart->RecalculateBounds();
  if (this->Widget->isVisible())
    this->Widget->renderWindow()->Render();
}
