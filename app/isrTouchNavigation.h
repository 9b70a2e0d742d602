/**
 * @class   isrTouchNavigation
 * @brief   Qt touch events to vtkISRInteractorStyle: every mouse navigation has a touch twin.
 *
 * One finger drags rotate; one finger held still for HoldMilliseconds and then dragged grabs the
 * surface (the middle-drag twin); two fingers pinch-zoom about their centre, and moving the
 * centre carries the picture along. The touch events are consumed here, so neither Qt's mouse
 * emulation nor VTK's own gesture recognizer sees them a second time.
 */
#ifndef isrTouchNavigation_h
#define isrTouchNavigation_h

#include <QElapsedTimer>
#include <QObject>
#include <QPointF>

class QTimer;
class QWidget;
class vtkISRInteractorStyle;

class isrTouchNavigation : public QObject
{
  Q_OBJECT
public:
  isrTouchNavigation(QWidget* widget, vtkISRInteractorStyle* style, QObject* parent = nullptr);

  static constexpr int HoldMilliseconds = 450;
  /// A finger moving less than this (pixels) is still "held".
  static constexpr double HoldTolerance = 8.0;

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private:
  enum class Mode
  {
    None,
    Waiting,
    Rotating,
    Grabbing,
    Pinching
  };
  /// Qt widget coordinates to VTK display coordinates (device pixels, origin bottom left).
  void ToDisplay(const QPointF& point, int& x, int& y) const;
  void End();

  QWidget* Widget;
  vtkISRInteractorStyle* Style;
  QTimer* HoldTimer;
  Mode Current = Mode::None;
  QPointF Start, Last;
  double PinchStartDistance = 1.0;
};

#endif
