/**
 * @class   vtkISRViewAnnotations
 * @brief   The text a saved picture carries: a title, the time label, and legible legend text.
 *
 * Drawn by the scene view, so the window, its screenshots, headless images and movies show the
 * same annotations. Text is legible on any background and over the model: dark on a light
 * background and light on a dark one, on a plate of the background's colour (partly opaque). Sizes
 * follow the viewport's height (so an 8192-pixel figure's text is as large, relative to it, as a
 * 720-pixel frame's), never below 12 points.
 *
 * The legend is placed here too (LegendBox), so the camera's fit can leave its strip free.
 *
 * Invariant: the time label's template always passed vtkISRTimeLabel::Check (SetTimeFormat throws
 * otherwise and keeps the previous one).
 */
#ifndef vtkISRViewAnnotations_h
#define vtkISRViewAnnotations_h

#include "vtkISRCameraViews.h"
#include "vtkISRTimeLabel.h"
#include "vtkISRViewModule.h"
#include "vtkNew.h"

#include <array>
#include <string>

class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;
class vtkTextProperty;

class VTKISRVIEW_EXPORT vtkISRViewAnnotations
{
public:
  vtkISRViewAnnotations();
  ~vtkISRViewAnnotations();

  void AddTo(vtkRenderer* renderer);
  void RemoveFrom(vtkRenderer* renderer);

  /// A title at the top centre ("": none).
  void SetTitle(const std::string& title);
  const std::string& GetTitle() const { return this->Title; }
  /// The time label at the top left (default off).
  void SetTimeLabel(bool on) { this->TimeLabel = on; }
  bool GetTimeLabel() const { return this->TimeLabel; }
  /// The legend's title (attribute, unit, time, cutoffs), set by the scene view before Update.
  void SetLegendTitle(const std::string& title) { this->LegendTitle = title; }
  /// Throws std::runtime_error with vtkISRTimeLabel::Check's message for a bad template.
  void SetTimeFormat(const std::string& format);
  const std::string& GetTimeFormat() const { return this->TimeFormat; }

  /// Before each frame: the label for `values`, sizes from the viewport, colours from the
  /// background; the legend's text and plate get the same colours.
  void Update(vtkRenderer* renderer, const vtkISRTimeLabel::Values& values, vtkScalarBarActor* bar);
  /// The time label's text as last updated ("" when it is off).
  std::string GetTimeText() const;
  /// Font size in points for a viewport `height` pixels high.
  static int FontSize(int height);
  /// Where the legend goes: vertical at the right (the default) or the left, horizontal at the
  /// bottom or below the top band.
  enum class Placement
  {
    Right,
    Left,
    Bottom,
    Top
  };
  void SetLegendPlacement(Placement placement) { this->Legend = placement; }
  Placement GetLegendPlacement() const { return this->Legend; }
  /// Reads "right", "left", "bottom" or "top"; throws std::runtime_error naming --legend.
  static Placement PlacementNamed(const std::string& name);

  /// The legend's box in normalized viewport coordinates (x0, y0, x1, y1) for a viewport of
  /// `width` x `height`: a vertical legend is as wide as 8 characters of FontSize and a horizontal
  /// one 7.5 lines high (a title of two lines, the labels, the bar), one character from the edge, whatever
  /// the size.
  std::array<double, 4> LegendBox(int width, int height) const;
  /// What the camera's fit leaves free: the legend's strip (when `legend`) and the top band of
  /// the title and the time label (when either is shown).
  vtkISRCameraViews::FreeArea FreeArea(int width, int height, bool legend) const;

private:
  vtkISRViewAnnotations(const vtkISRViewAnnotations&) = delete;
  void operator=(const vtkISRViewAnnotations&) = delete;

  static void Style(vtkTextProperty* text, const double background[3], int size);

  std::string Title;
  bool TimeLabel = false;
  Placement Legend = Placement::Right;
  std::string LegendTitle;
  std::string TimeFormat = "t = {time} {unit}";
  vtkNew<vtkTextActor> TitleActor;
  vtkNew<vtkTextActor> TimeActor;
  vtkNew<vtkTextActor> LegendTitleActor; ///< a horizontal legend's title, above its labels
};

#endif
