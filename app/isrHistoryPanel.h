/**
 * @class   isrHistoryPanel
 * @brief   View > Point History: pinned points and a plot of the mapped attribute at each of them
 *          over every time step, with the current time marked.
 *
 * A pin is a point on an element (Ctrl+click on the model). Its history is vtkISRPointHistory on
 * that element's files, computed on a worker thread from a copy of the scene and the reader's
 * cache (thread-safe), so the window never waits and no frame is drawn per step; a result that
 * arrives after the pins, the scene or the attribute changed is dropped (a generation count).
 * Each pin has its own colour, the same in the plot and for its marker in the view.
 */
#ifndef isrHistoryPanel_h
#define isrHistoryPanel_h

#include "isrTimePlot.h"
#include "vtkISRScene.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <QColor>
#include <QThreadPool>
#include <QWidget>

#include <array>
#include <atomic>
#include <memory>
#include <string>
#include <vector>

class QLabel;
class QPushButton;
class vtkChartXY;
class vtkISRCache;

class isrHistoryPanel : public QWidget
{
  Q_OBJECT
public:
  struct Pin
  {
    std::array<double, 3> Point{ {} };
    int Element = -1;        ///< in the current scene
    std::string ElementName; ///< what finds it again after a reload
    QColor Color;
    bool Ready = false;         ///< the history has arrived
    std::vector<double> Values; ///< one a time step (NaN: none there)
    double MillisecondsToCompute = 0.0;
  };

  explicit isrHistoryPanel(QWidget* parent = nullptr);
  ~isrHistoryPanel() override;

  /// The scene the pins are on, its cache, variant and mapped attribute ("": none): a change
  /// computes every pin's history again (a reload: a new cache; pins find their element again by
  /// name, those whose element is gone are removed); a scene from another folder removes them.
  void SetSource(
    const vtkISRScene* scene, std::shared_ptr<vtkISRCache> cache, int variant, const std::string& attribute);
  void AddPin(const std::array<double, 3>& point, int element);
  void ClearPins();
  const std::vector<Pin>& GetPins() const { return this->Pins; }
  /// Marks `time` on the plot.
  void SetCurrentTime(double time);
  vtkChartXY* GetChart() const { return this->TimePlot->GetChart(); }

signals:
  /// A pin was added or removed (the markers), or a history arrived (the plot).
  void PinsChanged();

private:
  void Compute(std::size_t pin);
  void Plot();

  std::vector<Pin> Pins;
  vtkISRScene Scene;
  bool HasScene = false;
  std::shared_ptr<vtkISRCache> Cache;
  int Variant = 0;
  std::string Attribute;
  std::string SceneKey;                  ///< the scene's file and the variant and attribute the pins were for
  std::atomic<unsigned> Generation{ 0 }; ///< read by the worker: a stale result is dropped
  double CurrentTime = 0.0;
  QThreadPool Workers; ///< one thread; waited for on destruction

  QLabel* Title = nullptr;
  QPushButton* ClearButton = nullptr;
  std::unique_ptr<isrTimePlot> TimePlot;
};

#endif
