/**
 * @class   isrRangeSlider
 * @brief   The colour-mapping widget: a double-ended slider for the cutoffs drawn over the
 *          colormap's gradient, with tick marks from the colour scale.
 *
 * Handles move in the scale's position space (a log scale's decades are evenly spaced, as on the
 * gradient), values are data values: dragging inverts the scale by bisection, which needs only
 * that vtkISRColorMaps::ToPosition is monotonic. Outside the cutoffs the gradient is greyed, so
 * the widget shows what the surface shows.
 *
 * Keyboard: one handle is selected (the last one pressed; outlined when the slider has focus).
 * Left/Right move it by 1 % of the bar (with Shift 10 %), Home/End to the ends; Down selects the
 * low handle, Up the high one.
 */
#ifndef isrRangeSlider_h
#define isrRangeSlider_h

#include "vtkISRColorMaps.h"

#include <QWidget>

#include <array>

class isrRangeSlider : public QWidget
{
  Q_OBJECT
public:
  explicit isrRangeSlider(QWidget* parent = nullptr);

  void SetColorMap(const vtkISRColorMaps::ColorMap& map);
  void SetScale(const vtkISRColorMaps::Scale& scale);
  /// The colour range (the ends of the slider); the cutoffs are clamped into it.
  void SetRange(double low, double high);
  void SetCutoff(double low, double high);
  std::array<double, 2> GetCutoff() const { return this->Cutoff; }
  std::array<double, 2> GetRange() const { return this->Range; }
  /// True when both handles sit at the ends: nothing is cut off.
  bool IsFullRange() const;

  /// Data value at a position in [0, 1] of the slider (inverse of the scale).
  double ValueAt(double position) const;
  double PositionOf(double value) const;

  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

signals:
  void CutoffChanged(double low, double high);

protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

private:
  QRect Bar() const;
  double PositionAtPixel(int x) const;
  int PixelAt(double position) const;

  vtkISRColorMaps::ColorMap Map;
  vtkISRColorMaps::Scale Scale;
  std::array<double, 2> Range{ { 0.0, 1.0 } };
  std::array<double, 2> Cutoff{ { 0.0, 1.0 } };
  /// Moves handle `which` to `position` in [0, 1] (not past the other one); emits on a change.
  void MoveHandle(int which, double position);

  int Dragging = -1; ///< 0: low handle, 1: high handle
  int Selected = 1;  ///< the handle the keys move
};

#endif
