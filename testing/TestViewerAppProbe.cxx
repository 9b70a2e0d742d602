// isr-viewer's probe under the cursor: the status bar and View > Probe Label say what the cursor
// rests on, follow the time step and clear when it leaves (Qt Test; one ctest test per function).
#include "isrMainWindow.h"
#include "isrViewerAppFixture.h"

#include "vtkISRSceneView.h"
#include "vtkTextActor.h"

#include "QVTKOpenGLNativeWidget.h"

#include <QAction>
#include <QComboBox>
#include <QLabel>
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

  QString Status() const { return this->Window->GetProbeStatus()->text(); }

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
};

QTEST_MAIN(TestViewerAppProbe)
#include "TestViewerAppProbe.moc"
