/**
 * @class   isrTimePlot
 * @brief   Values over a scene's time in a Qt widget (vtkChartXY), with the current time marked:
 *          what the Point History and Quantities panels plot into.
 *
 * A white chart whose legend, when shown, sits beside the plot (a rising line would run under an
 * inline legend's box). A panel clears the plots, adds its lines, marks the time, then finishes.
 */
#ifndef isrTimePlot_h
#define isrTimePlot_h

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <string>

class QVTKOpenGLNativeWidget;
class QWidget;
class vtkChartXY;
class vtkContextView;
class vtkGenericOpenGLRenderWindow;

class isrTimePlot
{
public:
  explicit isrTimePlot(QWidget* parent);
  ~isrTimePlot();
  isrTimePlot(const isrTimePlot&) = delete;
  isrTimePlot& operator=(const isrTimePlot&) = delete;

  QVTKOpenGLNativeWidget* GetWidget() const { return this->Widget; }
  vtkChartXY* GetChart() const { return this->Chart; }

  /// The current time: a dashed grey vertical line over [low, high] (a unit tall when they are
  /// equal), not in the legend.
  void MarkTime(double time, double low, double high);
  /// The axes' titles ("time (UNIT)" at the bottom), the bounds, and a redraw when shown.
  void Finish(const std::string& timeUnit, const std::string& valueTitle);

private:
  QVTKOpenGLNativeWidget* Widget = nullptr;
  vtkSmartPointer<vtkGenericOpenGLRenderWindow> Window;
  vtkNew<vtkContextView> View;
  vtkNew<vtkChartXY> Chart;
};

#endif
