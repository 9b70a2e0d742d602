// isr-viewer's View > Quantities: the vessel's quantities over time beside the view, measured
// only once shown, the current time marked, exported as isr stats' CSV (Qt Test; one ctest test
// per function).
#include "isrMainWindow.h"
#include "isrQuantitiesPanel.h"
#include "isrViewerAppFixture.h"

#include "vtkAbstractArray.h"
#include "vtkAxis.h"
#include "vtkChartXY.h"
#include "vtkISRQuantitiesTable.h"
#include "vtkISRSceneView.h"
#include "vtkPlot.h"
#include "vtkTable.h"
#include "vtkVariant.h"

#include <QAction>
#include <QComboBox>
#include <QDockWidget>
#include <QLabel>
#include <QProcess>
#include <QtTest/QtTest>

#include <cmath>
#include <fstream>
#include <sstream>

class TestViewerAppQuantities : public isrViewerAppFixture
{
  Q_OBJECT

  isrQuantitiesPanel* Panel() const { return this->Window->GetQuantitiesPanel(); }

  void ShowPanel()
  {
    auto* show = this->Window->findChild<QAction*>("showQuantities");
    QVERIFY(show);
    if (!show->isChecked())
      show->trigger();
    QVERIFY(this->Panel()->isVisible());
  }

  /// The time marker: the last plot, a vertical line at its x.
  double MarkerTime() const
  {
    vtkChartXY* chart = this->Panel()->GetChart();
    vtkTable* marker = chart->GetPlot(chart->GetNumberOfPlots() - 1)->GetInput();
    return marker->GetValue(0, 0).ToDouble();
  }

private slots:
  void initTestCase() { this->OpenTheDemoInANewWindow(); }

  void theDockMeasuresOnlyOnceShownAndPlotsEachQuantityWithTheCurrentTime()
  {
    this->RenderNow();
    // Hidden, it measures nothing: opening a scene does not wait for it.
    QVERIFY(!this->Panel()->isVisible());
    this->Window->SetTimeStep(3);
    this->RenderNow();
    QTest::qWait(300);
    QCOMPARE(this->Panel()->GetMeasurementsStarted(), 0);
    QVERIFY(this->Panel()->GetTable() == nullptr);
    // Shown and hidden at once: the measurement stops, and runs again when shown.
    this->ShowPanel();
    QCOMPARE(this->Panel()->GetMeasurementsStarted(), 1);
    this->Window->findChild<QAction*>("showQuantities")->trigger();
    QVERIFY(!this->Panel()->isVisible());
    QSignalSpy measured(this->Panel(), &isrQuantitiesPanel::Measured);
    QVERIFY(!measured.wait(3000)); // the stopped one's result is dropped
    this->ShowPanel();
    QCOMPARE(this->Panel()->GetMeasurementsStarted(), 2);
    QVERIFY(measured.wait(60000));
    vtkTable* table = this->Panel()->GetTable();
    QVERIFY(table);
    QCOMPARE(table->GetNumberOfRows(), vtkIdType(20));
    QVERIFY(this->Panel()->GetErrors().empty());
    // The demo's lumen narrows as its neointima grows.
    auto column = [table](const char* name) { return table->GetColumnByName(name); };
    QVERIFY(column("lumen_volume")->GetVariantValue(19).ToDouble() <
            column("lumen_volume")->GetVariantValue(0).ToDouble());
    QVERIFY(column("neointima_volume")->GetVariantValue(19).ToDouble() > 1.0);
    // Lumen volume first: one line and the time marker, at the shown step's time.
    vtkChartXY* chart = this->Panel()->GetChart();
    QCOMPARE(chart->GetNumberOfPlots(), vtkIdType(2));
    QCOMPARE(std::string(chart->GetAxis(vtkAxis::LEFT)->GetTitle()), std::string("lumen volume (mm\u00b3)"));
    this->Window->SetTimeStep(7);
    this->RenderNow();
    QTRY_COMPARE(this->MarkerTime(), this->Window->GetSceneView()->GetTime(7));
    // Every quantity and each element's attribute statistics (mean and the 5-95 % band).
    QComboBox* box = this->Panel()->GetQuantityBox();
    QCOMPARE(box->count(), static_cast<int>(vtkISRQuantitiesTable::Quantities().size()) + 2);
    box->setCurrentIndex(box->findData("area_stenosis_percent"));
    QCOMPARE(chart->GetNumberOfPlots(), vtkIdType(2));
    box->setCurrentIndex(box->findData("lumen.wss"));
    QCOMPARE(chart->GetNumberOfPlots(), vtkIdType(4));
    QVERIFY(this->Panel()->GetStatus()->text().isEmpty());
  }

  void exportWritesTheCsvOfIsrStats()
  {
    this->ShowPanel();
    QTRY_VERIFY_WITH_TIMEOUT(this->Panel()->GetTable() != nullptr, 60000);
    const QString path = this->Scratch.filePath("quantities.csv");
    QCOMPARE(this->Panel()->ExportCsv(path), QString());
    std::ifstream in(path.toStdString());
    std::stringstream exported;
    exported << in.rdbuf();
    QProcess stats;
    stats.start(ISR_EXECUTABLE,
      { "stats", QString::fromStdString(this->Window->GetSceneView()->GetScene()->Directory), "--csv" });
    QVERIFY(stats.waitForFinished(120000));
    QCOMPARE(stats.exitCode(), 0);
    QCOMPARE(QString::fromStdString(exported.str()), QString::fromUtf8(stats.readAllStandardOutput()));
    QVERIFY(!this->Panel()->ExportCsv("/nonexistent-folder/q.csv").isEmpty());
  }

  void aClippedVariantSaysWhatItCannotMeasureAndTheFullOneMeasuresAgain()
  {
    this->ShowPanel();
    QSignalSpy measured(this->Panel(), &isrQuantitiesPanel::Measured);
    this->Window->GetVariantBox()->setCurrentText("clipped");
    this->RenderNow();
    QVERIFY(measured.wait(60000));
    QComboBox* box = this->Panel()->GetQuantityBox();
    box->setCurrentIndex(box->findData("lumen_volume"));
    // The clipped lumen is cut open: no volume, and the panel says so instead of an empty plot.
    QVERIFY(
      std::isnan(this->Panel()->GetTable()->GetColumnByName("lumen_volume")->GetVariantValue(0).ToDouble()));
    QVERIFY2(this->Panel()->GetStatus()->text().contains("no value at any step"),
      qPrintable(this->Panel()->GetStatus()->text()));
    this->Window->GetVariantBox()->setCurrentText("full");
    this->RenderNow();
    QVERIFY(measured.wait(60000));
    QVERIFY(std::isfinite(
      this->Panel()->GetTable()->GetColumnByName("lumen_volume")->GetVariantValue(0).ToDouble()));
    QVERIFY(this->Panel()->GetStatus()->text().isEmpty());
  }
};

QTEST_MAIN(TestViewerAppQuantities)
#include "TestViewerAppQuantities.moc"
