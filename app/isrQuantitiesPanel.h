/**
 * @class   isrQuantitiesPanel
 * @brief   View > Quantities: the vessel's quantities over every time step (lumen volume, the
 *          narrowest section and where it is, stenosis, neointima volume, each attribute's
 *          statistics per element) plotted beside the view, with the current time marked, and
 *          exported as the CSV of `isr stats --csv`.
 *
 * The table is vtkISRQuantitiesTable's of vtkISRVesselQuantities::Compute on the shown variant,
 * computed on a worker thread from a copy of the scene and the reader's cache (thread-safe), only
 * while the panel is shown (hidden before the table arrives, the measurement stops and starts
 * again when shown): opening a scene never waits for it. A result that arrives after the
 * scene, its cache or the variant changed is dropped (a generation count) and the measurement
 * starts again; one that is superseded stops at its next step.
 */
#ifndef isrQuantitiesPanel_h
#define isrQuantitiesPanel_h

#include "isrTimePlot.h"
#include "vtkISRScene.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <QString>
#include <QThreadPool>
#include <QWidget>

#include <atomic>
#include <memory>
#include <string>
#include <vector>

class QComboBox;
class QLabel;
class QPushButton;
class vtkChartXY;
class vtkISRCache;
class vtkTable;

class isrQuantitiesPanel : public QWidget
{
  Q_OBJECT
public:
  explicit isrQuantitiesPanel(QWidget* parent = nullptr);
  ~isrQuantitiesPanel() override;

  /// The scene, its cache and the variant shown; a change measures again (once the panel shows).
  void SetSource(const vtkISRScene* scene, std::shared_ptr<vtkISRCache> cache, int variant);
  /// Marks `time` on the plot.
  void SetCurrentTime(double time);

  /// The last measured table (null before one arrived, or without a scene).
  vtkTable* GetTable() const;
  /// The problems of the last measurement (files that could not be read, no lumen).
  const std::vector<std::string>& GetErrors() const { return this->Errors; }
  /// Writes the table as `isr stats --csv` does; "" when written, else the error.
  QString ExportCsv(const QString& path) const;

  QComboBox* GetQuantityBox() const { return this->QuantityBox; }
  QLabel* GetStatus() const { return this->Status; }
  vtkChartXY* GetChart() const { return this->TimePlot->GetChart(); }
  /// How many measurements were started (a hidden panel starts none).
  int GetMeasurementsStarted() const { return this->MeasurementsStarted; }

signals:
  /// A measurement finished and its table is in (GetTable).
  void Measured();

protected:
  void showEvent(QShowEvent* event) override;
  void hideEvent(QHideEvent* event) override;

private:
  void Measure();
  void Arrived(vtkSmartPointer<vtkTable> table, std::vector<std::string> errors);
  void FillQuantityBox();
  void Plot();
  /// The axis title of the chosen column, with the scene's length unit to its power.
  std::string AxisTitle(const std::string& column) const;

  vtkISRScene Scene;
  bool HasScene = false;
  std::shared_ptr<vtkISRCache> Cache;
  int Variant = 0;
  std::string SourceKey;                 ///< the scene, cache and variant measured (or being measured)
  bool Stale = false;                    ///< the source changed since the last measurement started
  std::atomic<unsigned> Generation{ 0 }; ///< read by the worker: a stale result is dropped
  vtkSmartPointer<vtkTable> Table;
  std::vector<std::string> Errors;
  QString Note; ///< what the status says of the measurement (progress, problems)
  int MeasurementsStarted = 0;
  double CurrentTime = 0.0;
  QThreadPool Workers; ///< one thread; waited for on destruction

  QComboBox* QuantityBox = nullptr;
  QLabel* Status = nullptr;
  QPushButton* ExportButton = nullptr;
  std::unique_ptr<isrTimePlot> TimePlot;
};

#endif
