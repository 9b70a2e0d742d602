#include "vtkISRViewAnnotations.h"

#include "vtkProperty2D.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace
{
/// Relative luminance (Rec. 709 weights) of a colour in [0, 1].
double Luminance(const double rgb[3])
{
  return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
}
}

vtkISRViewAnnotations::vtkISRViewAnnotations()
{
  for (vtkTextActor* actor : { this->TitleActor.Get(), this->TimeActor.Get() })
  {
    actor->SetTextScaleModeToNone();
    actor->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    actor->SetVisibility(false);
  }
  this->TitleActor->GetTextProperty()->SetJustificationToCentered();
  this->TitleActor->GetTextProperty()->SetVerticalJustificationToTop();
  this->TitleActor->SetPosition(0.5, 0.97);
  this->TimeActor->GetTextProperty()->SetJustificationToLeft();
  this->TimeActor->GetTextProperty()->SetVerticalJustificationToTop();
  this->TimeActor->SetPosition(0.015, 0.97);
}

vtkISRViewAnnotations::~vtkISRViewAnnotations() = default;

void vtkISRViewAnnotations::AddTo(vtkRenderer* renderer)
{
  renderer->AddActor2D(this->TitleActor);
  renderer->AddActor2D(this->TimeActor);
}

void vtkISRViewAnnotations::RemoveFrom(vtkRenderer* renderer)
{
  renderer->RemoveActor2D(this->TitleActor);
  renderer->RemoveActor2D(this->TimeActor);
}

void vtkISRViewAnnotations::SetTitle(const std::string& title)
{
  this->Title = title;
}

void vtkISRViewAnnotations::SetTimeFormat(const std::string& format)
{
  if (const std::string error = vtkISRTimeLabel::Check(format); !error.empty())
    throw std::runtime_error(error);
  this->TimeFormat = format;
}

int vtkISRViewAnnotations::FontSize(int height)
{
  return std::max(12, static_cast<int>(std::lround(height / 40.0)));
}

double vtkISRViewAnnotations::LegendLeft(int width, int height)
{
  const double points = FontSize(height);
  return std::max(0.5, 1.0 - 9.0 * points / std::max(width, 1));
}

void vtkISRViewAnnotations::Style(vtkTextProperty* text, const double background[3], int size)
{
  const double ink = Luminance(background) > 0.5 ? 0.08 : 0.95;
  text->SetColor(ink, ink, ink);
  text->SetBackgroundColor(background[0], background[1], background[2]);
  text->SetBackgroundOpacity(0.75);
  text->SetFontSize(size);
  text->SetShadow(0);
  text->SetItalic(0);
}

void vtkISRViewAnnotations::Update(
  vtkRenderer* renderer, const vtkISRTimeLabel::Values& values, vtkScalarBarActor* bar)
{
  const int* size = renderer->GetSize();
  const int points = FontSize(size[1]);
  const double* background = renderer->GetBackground();
  this->TitleActor->SetVisibility(!this->Title.empty());
  this->TitleActor->SetInput(this->Title.c_str());
  Style(this->TitleActor->GetTextProperty(), background, std::lround(points * 1.3));
  this->TitleActor->GetTextProperty()->SetBold(1);
  const std::string time = this->TimeLabel ? vtkISRTimeLabel::Format(this->TimeFormat, values) : "";
  this->TimeActor->SetVisibility(!time.empty());
  this->TimeActor->SetInput(time.c_str());
  Style(this->TimeActor->GetTextProperty(), background, points);
  if (!bar)
    return;
  const double left = LegendLeft(size[0], size[1]);
  const double width = 8.0 * points / std::max(size[0], 1);
  bar->SetPosition(left, 0.06);
  bar->SetPosition2(std::min(width, 1.0 - left), 0.78);
  bar->SetMaximumWidthInPixels(static_cast<int>(8 * points));
  for (vtkTextProperty* text : { bar->GetLabelTextProperty(), bar->GetTitleTextProperty() })
  {
    Style(text, background, points);
    text->SetBackgroundOpacity(0.0); // the bar's plate is behind all of it
    text->SetBold(0);
  }
  bar->DrawBackgroundOn();
  bar->GetBackgroundProperty()->SetColor(background[0], background[1], background[2]);
  bar->GetBackgroundProperty()->SetOpacity(0.75);
}

std::string vtkISRViewAnnotations::GetTimeText() const
{
  return this->TimeActor->GetVisibility() ? this->TimeActor->GetInput() : "";
}
