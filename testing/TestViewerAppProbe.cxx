// isr-viewer's probe under the cursor: the status bar and View > Probe Label say what the cursor
// rests on, follow the time step and clear when it leaves (Qt Test; one ctest test per function).
#include "isrHistoryPanel.h"
#include "isrMainWindow.h"
#include "isrViewerAppFixture.h"

#include "vtkActor.h"
#include "vtkActorCollection.h"
#include "vtkCamera.h"
#include "vtkChartXY.h"
#include "vtkISRSceneView.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"

#include "QVTKOpenGLNativeWidget.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>
#include <QPushButton>
#include <QtTest/QtTest>

class TestViewerAppProbe : public isrViewerAppFixture
{
  Q_OBJECT

  /// Rests the cursor on a widget position: a move there, then events until the probe ran.
  void RestOn(const QPoint& q)
  {
    this->Mouse(QEvent::MouseMove, q, Qt::NoButton, Qt::NoButton);
    QTest::qWait(300);
  }

  /// A widget position where the probe finds `element` (clipped variant: the lumen is in view).
  QPoint PixelOn(const std::string& element)
  {
    vtkISRSceneView* view = this->Window->GetSceneView();
    for (int y = this->Widget()->height() / 3; y < this->Widget()->height() * 2 / 3; y += 8)
      for (int x = this->Widget()->width() / 4; x < this->Widget()->width() * 3 / 4; x += 8)
      {
        const QPointF d = this->Display(QPoint(x, y));
        auto probe = view->Probe(static_cast<int>(d.x()), static_cast<int>(d.y()));
        for (int tries = 0; probe.Pending && tries < 100; ++tries)
          probe = view->Probe(static_cast<int>(d.x()), static_cast<int>(d.y()));
        if (probe.Found && view->GetElementName(probe.Element) == element)
          return QPoint(x, y);
      }
    qFatal("no pixel on %s", element.c_str());
    return QPoint();
  }

  QString Status() const { return this->Window->GetProbeStatus()->text(); }

  /// The widget position where a world point is drawn.
  QPoint WidgetPosition(const std::array<double, 3>& world)
  {
    this->Renderer()->SetWorldPoint(world[0], world[1], world[2], 1.0);
    this->Renderer()->WorldToDisplay();
    const double* d = this->Renderer()->GetDisplayPoint();
    return QPoint(static_cast<int>(d[0]), this->Widget()->height() - 1 - static_cast<int>(d[1]));
  }

private slots:
  void initTestCase() { this->OpenTheDemoInANewWindow(); }

  void theStatusBarSaysWhatTheCursorRestsOnAndFollowsTheTimeStep()
  {
    this->Window->GetAttributeBox()->setCurrentText("wss (Pa)");
    this->RenderNow();
    double world[3];
    const QPoint surface = this->SurfacePoint(world);
    this->RestOn(surface);
    QTRY_VERIFY_WITH_TIMEOUT(!this->Status().isEmpty(), 5000);
    const QString first = this->Status();
    // The element the ray cast finds there, the value with its unit, the step.
    QVERIFY2(first.contains(" at (") && first.endsWith("(step 1 of 20)"), qPrintable(first));
    const auto probe = this->Window->GetSceneView()->Probe(
      static_cast<int>(this->Display(surface).x()), static_cast<int>(this->Display(surface).y()));
    QVERIFY(probe.Found);
    QVERIFY2(std::hypot(std::hypot(probe.Position[0] - world[0], probe.Position[1] - world[1]),
               probe.Position[2] - world[2]) < 0.05,
      qPrintable(first));
    QVERIFY2(first.startsWith(
               QString::fromStdString(this->Window->GetSceneView()->GetElementName(probe.Element) + ":")),
      qPrintable(first));
    // A new step under the resting cursor: the status says so without a move.
    this->Window->SetTimeStep(5);
    QTRY_VERIFY_WITH_TIMEOUT(this->Status().endsWith("(step 6 of 20)"), 5000);
    // Over the background: nothing.
    this->RestOn(QPoint(3, 3));
    QTRY_VERIFY_WITH_TIMEOUT(this->Status().isEmpty(), 5000);
  }

  void theProbeLabelShowsTheSameTextBesideTheCursorAndGoesWhenItLeaves()
  {
    double world[3];
    const QPoint surface = this->SurfacePoint(world);
    this->Window->GetProbeLabelAction()->setChecked(true);
    this->RestOn(surface);
    QTRY_VERIFY_WITH_TIMEOUT(this->Window->GetProbeLabel()->GetVisibility(), 5000);
    QCOMPARE(QString(this->Window->GetProbeLabel()->GetInput()), this->Status());
    // Beside the cursor, inside the view.
    const int* at = this->Window->GetProbeLabel()->GetPositionCoordinate()->GetComputedDisplayValue(
      this->Window->GetRenderer());
    const QPointF cursor = this->Display(surface);
    QVERIFY(at[0] >= 0 && at[0] <= cursor.x() + 20 && at[1] >= 0 && at[1] <= cursor.y() + 20);
    QEvent leave(QEvent::Leave);
    QApplication::sendEvent(this->Widget(), &leave);
    QTRY_VERIFY_WITH_TIMEOUT(!this->Window->GetProbeLabel()->GetVisibility(), 5000);
    QVERIFY(this->Status().isEmpty());
    this->Window->GetProbeLabelAction()->setChecked(false);
  }

  void ctrlClickPinsAPointWhoseHistoryIsPlottedWithAMarkerOfItsColour()
  {
    this->Window->GetVariantBox()->setCurrentText("clipped");
    this->Window->GetAttributeBox()->setCurrentText("wss (Pa)");
    this->Window->SetTimeStep(0);
    this->RenderNow();
    const QPoint surface = this->PixelOn("lumen");
    auto* camera = this->Renderer()->GetActiveCamera();
    double before[3];
    camera->GetPosition(before);
    QTest::mouseClick(this->Widget(), Qt::LeftButton, Qt::ControlModifier, surface);
    isrHistoryPanel* history = this->Window->GetHistoryPanel();
    QCOMPARE(history->GetPins().size(), std::size_t(1));
    QVERIFY(history->parentWidget()->isVisible());
    // A click that pins does not turn the view.
    double after[3];
    camera->GetPosition(after);
    QCOMPARE(after[0], before[0]);
    // Its marker, in the pin's colour, in the view.
    QCOMPARE(this->Window->GetPinMarkers().size(), std::size_t(1));
    vtkActor* marker = this->Window->GetPinMarkers()[0];
    QVERIFY(this->Renderer()->GetActors()->IsItemPresent(marker));
    QCOMPARE(marker->GetProperty()->GetColor()[0], history->GetPins()[0].Color.redF());
    QTRY_VERIFY_WITH_TIMEOUT(history->GetPins()[0].Ready, 10000);
    const auto& pin = history->GetPins()[0];
    QCOMPARE(pin.Values.size(), std::size_t(20));
    // The history's first value is what the probe reads there at the first step.
    const auto probe = this->Window->GetSceneView()->ProbePoint(pin.Point);
    QVERIFY(probe.Found && probe.Element == pin.Element);
    QVERIFY2(std::fabs(pin.Values[0] - probe.Value) < 1e-9, qPrintable(QString::number(pin.Values[0])));
    // The demo's shear stress at a point changes as the neointima grows.
    QVERIFY(std::fabs(pin.Values[19] - pin.Values[0]) > 1e-3);
    // One line a ready pin and the current time's marker.
    QCOMPARE(history->GetChart()->GetNumberOfPlots(), vtkIdType(2));
    // Over its marker (which hides the surface there) the probe reads the pinned point, and a
    // Ctrl+click there pins nothing more.
    this->RenderNow(); // the dock took room: the view is narrower, the marker elsewhere
    const QPoint onMarker = this->WidgetPosition(pin.Point);
    this->RestOn(onMarker);
    vtkISRSceneView* view = this->Window->GetSceneView();
    QCOMPARE(this->Status(), QString::fromStdString(view->DescribeProbe(view->ProbePoint(pin.Point))));
    QVERIFY(!this->Status().isEmpty());
    QTest::mouseClick(this->Widget(), Qt::LeftButton, Qt::ControlModifier, onMarker);
    QCOMPARE(history->GetPins().size(), std::size_t(1));

    const std::vector<double> wss = pin.Values;
    // A second pin, another colour; another attribute computes both again.
    this->RenderNow();
    QTest::mouseClick(this->Widget(), Qt::LeftButton, Qt::ControlModifier, this->PixelOn("lumen"));
    QCOMPARE(history->GetPins().size(), std::size_t(2));
    QVERIFY(history->GetPins()[1].Color != history->GetPins()[0].Color);
    this->Window->GetAttributeBox()->setCurrentText("thickness (mm)");
    this->RenderNow();
    QTRY_VERIFY_WITH_TIMEOUT(history->GetPins()[0].Ready && history->GetPins()[1].Ready, 10000);
    // The demo's neointima thickness at the last step, not its shear stress.
    QVERIFY(std::fabs(history->GetPins()[0].Values[19] - wss[19]) > 1e-3);
    QVERIFY(history->GetPins()[0].Values[19] > 0 && history->GetPins()[0].Values[19] < 1);

    // Clear Pins: no pins, no markers.
    history->findChild<QPushButton*>("clearPins")->click();
    QVERIFY(history->GetPins().empty());
    QVERIFY(this->Window->GetPinMarkers().empty());
    QVERIFY(!this->Renderer()->GetActors()->IsItemPresent(marker));
    // Ctrl+click on the background pins nothing.
    QTest::mouseClick(this->Widget(), Qt::LeftButton, Qt::ControlModifier, QPoint(3, 3));
    QVERIFY(history->GetPins().empty());
  }
};

QTEST_MAIN(TestViewerAppProbe)
#include "TestViewerAppProbe.moc"
