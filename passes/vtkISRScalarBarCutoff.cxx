#include "vtkISRScalarBarCutoff.h"

#include "vtkCellArray.h"
#include "vtkObjectFactory.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper2D.h"
#include "vtkProperty2D.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"

vtkStandardNewMacro(vtkISRScalarBarCutoff);

vtkISRScalarBarCutoff::vtkISRScalarBarCutoff()
{
  this->Quads = vtkPolyData::New();
  vtkNew<vtkPoints> points;
  points->SetNumberOfPoints(8);
  for (vtkIdType i = 0; i < 8; ++i)
    points->SetPoint(i, 0, 0, 0);
  vtkNew<vtkCellArray> quads;
  quads->InsertNextCell({ 0, 1, 2, 3 });
  quads->InsertNextCell({ 4, 5, 6, 7 });
  this->Quads->SetPoints(points);
  this->Quads->SetPolys(quads);
  vtkNew<vtkPolyDataMapper2D> mapper;
  mapper->SetInputData(this->Quads);
  this->SetMapper(mapper);
  this->GetProperty()->SetOpacity(0.75);
  this->PickableOff();
}

vtkISRScalarBarCutoff::~vtkISRScalarBarCutoff()
{
  this->Quads->Delete();
}

void vtkISRScalarBarCutoff::SetScalarBar(vtkScalarBarActor* bar)
{
  this->Bar = bar;
  this->Modified();
}

void vtkISRScalarBarCutoff::SetMapping(const vtkISRColorMaps::Scale& scale,
  const std::array<double, 2>& range, const std::array<double, 2>& cutoff)
{
  this->Scale = scale;
  this->Range = range;
  this->Cutoff = cutoff;
  this->Modified();
}

void vtkISRScalarBarCutoff::SetFade(double opacity)
{
  this->GetProperty()->SetOpacity(opacity);
}

int vtkISRScalarBarCutoff::RenderOverlay(vtkViewport* viewport)
{
  if (!this->Bar || !this->Bar->GetVisibility())
    return 0;
  const double low =
    vtkISRColorMaps::ToPosition(this->Scale, this->Cutoff[0], this->Range[0], this->Range[1]);
  const double high =
    vtkISRColorMaps::ToPosition(this->Scale, this->Cutoff[1], this->Range[0], this->Range[1]);
  const bool cutLow = this->Cutoff[0] > this->Range[0], cutHigh = this->Cutoff[1] < this->Range[1];
  if (!cutLow && !cutHigh)
    return 0;
  int rect[4]; // x, y, width, height in pixels, from the bar's last layout
  this->Bar->GetScalarBarRect(rect, viewport);
  const bool vertical = this->Bar->GetOrientation() == VTK_ORIENT_VERTICAL;
  const double length = vertical ? rect[3] : rect[2];
  // Each quad spans [from, to] along the bar (fractions), the bar's whole width across it.
  auto place = [&](vtkIdType first, double from, double to)
  {
    const double a = from * length, b = to * length;
    const double along[4] = { a, a, b, b }, across[4] = { 0.0, 1.0, 1.0, 0.0 };
    for (int k = 0; k < 4; ++k)
    {
      const double side = across[k] * (vertical ? rect[2] : rect[3]);
      const double x = rect[0] + (vertical ? side : along[k]);
      const double y = rect[1] + (vertical ? along[k] : side);
      this->Quads->GetPoints()->SetPoint(first + k, x, y, 0.0);
    }
  };
  place(0, 0.0, cutLow ? low : 0.0);
  place(4, cutHigh ? high : 1.0, 1.0);
  this->Quads->GetPoints()->Modified();
  if (auto* renderer = vtkRenderer::SafeDownCast(viewport))
    this->GetProperty()->SetColor(renderer->GetBackground());
  return this->Superclass::RenderOverlay(viewport);
}
