// isr-viewer's window and the figures and movies it saves (Qt Test; one ctest test per function).
#include "isrExportDialog.h"
#include "isrMainWindow.h"
#include "isrViewerAppFixture.h"

#include "vtkISRScene.h"
#include "vtkISRSceneView.h"

#include "QVTKOpenGLNativeWidget.h"

#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QProgressDialog>
#include <QTimer>
#include <QtTest/QtTest>

class TestViewerAppFigures : public isrViewerAppFixture
{
  Q_OBJECT

private slots:
  void initTestCase() { this->OpenTheDemoInANewWindow(); }

  // File > Export Animation draws offscreen at its own size with what the window shows, and a
  // cancelled export leaves no file.
  void exportAnimationDrawsAtItsSizeAndACancelLeavesNothing()
  {
    const auto& steps = this->Window->GetSceneView()->GetScene()->TimeSteps;
    QVERIFY(steps.size() >= 10);
    isrExportDialog::Request request;
    request.Path = this->Scratch.filePath("frame_%02d.png");
    request.Range.HasFirst = request.Range.HasLast = true;
    request.Range.First = steps[2].Index;
    request.Range.Last = steps[8].Index;
    request.Range.Stride = 3;
    request.Width = 320;
    request.Height = 180;
    this->Window->GetAttributeBox()->setCurrentText("thickness");
    QCOMPARE(this->Window->ExportAnimation(request), QString());
    QStringList frames;
    for (int k = 0; k < 3; ++k)
      frames << this->Scratch.filePath(QString("frame_%1.png").arg(k, 2, 10, QChar('0')));
    for (const QString& frame : frames)
      QCOMPARE(QImage(frame).size(), QSize(320, 180));
    QVERIFY(!QFileInfo::exists(this->Scratch.filePath("frame_03.png")));
    QVERIFY(QImage(frames[0]) != QImage(frames[2]));

    request.Path = this->Scratch.filePath("cancelled.mp4");
    request.Range = vtkISRAnimationPlan::Range();
    QTimer::singleShot(0, this->Window.get(),
      [this]
      {
        if (auto* progress = this->Window->findChild<QProgressDialog*>("exportProgress"))
          progress->cancel();
      });
    QCOMPARE(this->Window->ExportAnimation(request), QString("cancelled"));
    QCOMPARE(QDir(this->Scratch.path()).entryList(QDir::Files | QDir::Hidden).filter("cancelled").size(), 0);

    request.Path = "/no/such/folder/x.mp4";
    const QString message = this->AcceptMessageBoxesDuring([&] { this->Window->ExportAnimation(request); });
    QVERIFY2(message.contains("/no/such/folder"), qPrintable(message));
  }

  // The frame-time overlay is for the screen: a screenshot and an exported frame are the same with
  // it on as with it off, while the window itself shows it.
  void savedImagesNeverShowTheFrameTimeOverlay()
  {
    QAction* overlay = nullptr;
    for (QAction* action : this->Window->findChildren<QAction*>())
      overlay = action->text() == "&Frame Times" ? action : overlay;
    QVERIFY(overlay);
    isrExportDialog::Request request;
    request.Path = this->Scratch.filePath("still_%d.png");
    request.Range.HasFirst = request.Range.HasLast = true;
    request.Range.First = request.Range.Last = this->Window->GetSceneView()->GetScene()->TimeSteps[0].Index;
    request.Width = 320;
    request.Height = 180;
    QImage shot[2], frame[2];
    for (const bool on : { false, true })
    {
      overlay->setChecked(on);
      const QString name = this->Scratch.filePath(QString("shot_%1.png").arg(on));
      this->Window->SaveScreenshot(name);
      shot[on] = QImage(name);
      QCOMPARE(this->Window->ExportAnimation(request), QString());
      frame[on] = QImage(this->Scratch.filePath("still_0.png"));
    }
    QVERIFY(!shot[0].isNull() && !frame[0].isNull());
    QVERIFY(shot[0] == shot[1]);
    QVERIFY(frame[0] == frame[1]);
    const QImage window = this->Window->GetRenderWidget()->grabFramebuffer();
    QVERIFY2(window != shot[0].convertToFormat(window.format()), "the window shows the overlay");
    overlay->setChecked(false);
  }
};

QTEST_MAIN(TestViewerAppFigures)
#include "TestViewerAppFigures.moc"
