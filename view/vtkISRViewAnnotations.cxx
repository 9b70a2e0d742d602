#include "vtkISRViewAnnotations.h"

#include "vtkProperty2D.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkScalarBarActor.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTextRenderer.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace
{
/// The share of the viewport's height at the top kept for the title and the time label.
constexpr double TopBand = 0.08;

/// A text wider than `width` pixels (a long scene name, a title in half of a comparison's image)
/// gets the font size that fits, rather than running past both edges of the view.
void FitToWidth(vtkTextActor* actor, vtkRenderer* renderer, double width)
{
  vtkTextRenderer* text = vtkTextRenderer::GetInstance();
  vtkRenderWindow* window = renderer->GetRenderWindow();
  int box[4];
  if (!text || !window || !actor->GetInput() || !*actor->GetInput() ||
      !text->GetBoundingBox(actor->GetTextProperty(), actor->GetInput(), box, window->GetDPI()))
    return;
  const int measured = box[1] - box[0] + 1;
  vtkTextProperty* property = actor->GetTextProperty();
  if (measured > width)
    property->SetFontSize(
      std::max(6, static_cast<int>(std::floor(property->GetFontSize() * width / measured))));
}

/// Relative luminance (Rec. 709 weights) of a colour in [0, 1].
double Luminance(const double rgb[3])
{
  return 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
}
}

vtkISRViewAnnotations::vtkISRViewAnnotations()
{
  for (vtkTextActor* actor : { this->TitleActor.Get(), this->TimeActor.Get(), this->LegendTitleActor.Get() })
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
  this->LegendTitleActor->GetTextProperty()->SetJustificationToCentered();
  this->LegendTitleActor->GetTextProperty()->SetVerticalJustificationToBottom();
}

vtkISRViewAnnotations::~vtkISRViewAnnotations() = default;

void vtkISRViewAnnotations::AddTo(vtkRenderer* renderer)
{
  renderer->AddActor2D(this->TitleActor);
  renderer->AddActor2D(this->TimeActor);
  renderer->AddActor2D(this->LegendTitleActor);
}

void vtkISRViewAnnotations::RemoveFrom(vtkRenderer* renderer)
{
  renderer->RemoveActor2D(this->TitleActor);
  renderer->RemoveActor2D(this->TimeActor);
  renderer->RemoveActor2D(this->LegendTitleActor);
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

vtkISRViewAnnotations::Placement vtkISRViewAnnotations::PlacementNamed(const std::string& name)
{
  if (name == "right")
    return Placement::Right;
  if (name == "left")
    return Placement::Left;
  if (name == "bottom")
    return Placement::Bottom;
  if (name == "top")
    return Placement::Top;
  throw std::runtime_error("--legend: \"" + name + "\" is not right, left, bottom, top or off");
}

std::array<double, 4> vtkISRViewAnnotations::LegendBox(int width, int height) const
{
  const double points = FontSize(height);
  const double w = std::max(width, 1), h = std::max(height, 1);
  // A margin of a character (at most 5 %) and at most half the viewport for the legend.
  const double marginX = std::min(0.05, points / w), marginY = std::min(0.05, points / h);
  const double across = std::min(0.5 - marginX, 8.0 * points / w); // a vertical legend's width
  const double tall = std::min(0.5 - marginY, 7.5 * points / h);   // a horizontal legend's height
  switch (this->Legend)
  {
    case Placement::Left:
      return { { marginX, 0.06, marginX + across, 0.84 } };
    case Placement::Bottom:
      return { { 0.15, marginY, 0.85, marginY + tall } };
    case Placement::Top:
      return { { 0.15, 1.0 - TopBand - tall, 0.85, 1.0 - TopBand } };
    case Placement::Right:
    default:
      return { { 1.0 - marginX - across, 0.06, 1.0 - marginX, 0.84 } };
  }
}

vtkISRCameraViews::FreeArea vtkISRViewAnnotations::FreeArea(int width, int height, bool legend) const
{
  vtkISRCameraViews::FreeArea free;
  const bool band = !this->Title.empty() || this->TimeLabel;
  free.Top = band ? TopBand : 0.0;
  if (!legend)
    return free;
  const auto box = this->LegendBox(width, height);
  const double gap = 0.01;
  switch (this->Legend)
  {
    case Placement::Left:
      free.Left = box[2] + gap;
      break;
    case Placement::Bottom:
      free.Bottom = box[3] + gap;
      break;
    case Placement::Top:
      free.Top = 1.0 - box[1] + gap;
      break;
    case Placement::Right:
      free.Right = 1.0 - box[0] + gap;
      break;
  }
  return free;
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
  FitToWidth(this->TitleActor, renderer, 0.96 * size[0]);
  const std::string time = this->TimeLabel ? vtkISRTimeLabel::Format(this->TimeFormat, values) : "";
  this->TimeActor->SetVisibility(!time.empty());
  this->TimeActor->SetInput(time.c_str());
  Style(this->TimeActor->GetTextProperty(), background, points);
  this->LegendTitleActor->SetVisibility(false);
  if (!bar)
    return;
  auto box = this->LegendBox(size[0], size[1]);
  const bool vertical = this->Legend == Placement::Right || this->Legend == Placement::Left;
  this->LegendTitleActor->SetVisibility(!vertical && bar->GetVisibility());
  // Set once a frame to the same text, so the bar is not laid out again unless it changed.
  bar->SetTitle(vertical ? this->LegendTitle.c_str() : "");
  if (vertical)
  {
    bar->SetOrientationToVertical();
    bar->SetTextPositionToSucceedScalarBar();
  }
  else
  {
    // A horizontal bar's own title shares the labels' lines: the title goes above the box's
    // lower part, which holds the labels and the bar.
    bar->SetOrientationToHorizontal();
    bar->SetTextPositionToPrecedeScalarBar();
    const double split = box[1] + 0.6 * (box[3] - box[1]);
    this->LegendTitleActor->SetInput(this->LegendTitle.c_str());
    this->LegendTitleActor->SetPosition(0.5 * (box[0] + box[2]), split);
    Style(this->LegendTitleActor->GetTextProperty(), background, points);
    box[3] = split;
  }
  bar->SetPosition(box[0], box[1]);
  bar->SetPosition2(box[2] - box[0], box[3] - box[1]);
  bar->SetTextPad(std::max(4, points / 3)); // labels clear of the bar at any size
  bar->SetMaximumWidthInPixels(static_cast<int>(std::ceil((box[2] - box[0]) * size[0])) + 1);
  bar->SetMaximumHeightInPixels(static_cast<int>(std::ceil((box[3] - box[1]) * size[1])) + 1);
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
