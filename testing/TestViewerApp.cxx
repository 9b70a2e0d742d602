// isr-viewer's window under Qt Test: loading, the timeline, toggles, and navigation with synthetic
// mouse and touch events measured against VTK's own picking and projection.
#include "isrHelp.h"
#include "isrImageDifference.h"
#include "isrMainWindow.h"
#include "isrRangeSlider.h"
#include "isrTestShapes.h"
#include "isrViewerAppFixture.h"
#include "vtkVersion.h"

#include "vtkISRCutoffLayersPass.h"
#include "vtkISRInteractorStyle.h"
#include "vtkISRResidencyPool.h"
#include "vtkISRSSAOPass.h"
#include "vtkISRSceneReader.h"
#include "vtkISRSceneView.h"
#include "vtkISRShadowCubePass.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellPicker.h"
#include "vtkDataArraySelection.h"
#include "vtkMapper.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
#include "vtkSmartPointer.h"
#include "vtkUniforms.h"
#include "vtkXMLPolyDataWriter.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileInfo>
#include <QGuiApplication>
#include <QImage>
#include <QImageReader>
#include <QLabel>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QMouseEvent>
#include <QScreen>
#include <QSettings>
#include <QSlider>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <QUrl>
#include <QWheelEvent>

#include <cmath>
#include <filesystem>
#include <functional>
#include <memory>

class TestViewerApp : public isrViewerAppFixture
{
  Q_OBJECT

private slots:
  void initTestCase() { this->OpenTheDemoInANewWindow(); }

  void loadsTheDemoScene()
  {
    vtkISRSceneView* view = this->Window->GetSceneView();
    QCOMPARE(view->GetNumberOfTimeSteps(), 20);
    QCOMPARE(this->Window->GetTimeSlider()->maximum(), 19);
    QCOMPARE(this->Window->GetElementList()->topLevelItemCount(), 3);
    QCOMPARE(this->Window->GetVariantBox()->count(), 2);
    // Listed with their units, selected by name.
    QVERIFY(this->Window->GetAttributeBox()->findText("wss (Pa)") >= 0);
    QVERIFY(this->Window->GetAttributeBox()->findText("thickness (mm)") >= 0);
    QCOMPARE(this->Window->GetAttributeBox()->findData("wss"),
      this->Window->GetAttributeBox()->findText("wss (Pa)"));
    const int wall = ElementIndex(view, "wall");
    QVERIFY(wall >= 0);
    auto* data = vtkPolyData::SafeDownCast(view->GetElementActor(wall)->GetMapper()->GetInput());
    QVERIFY(data && data->GetNumberOfCells() > 1000);
  }

  void sliderChangesTheTimeStep()
  {
    vtkISRSceneView* view = this->Window->GetSceneView();
    const int lumen = ElementIndex(view, "lumen");
    this->Window->GetTimeSlider()->setValue(0);
    this->RenderNow();
    vtkSmartPointer<vtkPolyData> first =
      vtkPolyData::SafeDownCast(view->GetElementActor(lumen)->GetMapper()->GetInput());
    this->Window->GetTimeSlider()->setValue(12);
    this->RenderNow();
    QCOMPARE(view->GetTimeStep(), 12);
    QCOMPARE(view->GetReader()->GetCurrentTimeStep(), 12);
    auto* later = vtkPolyData::SafeDownCast(view->GetElementActor(lumen)->GetMapper()->GetInput());
    QVERIFY(later != first.Get());
    // The neointima grows: the lumen narrows.
    double a[6], b[6];
    first->GetBounds(a);
    later->GetBounds(b);
    QVERIFY2(later->GetPoints()->GetNumberOfPoints() > 0, "no lumen at step 12");
    double moved = 0;
    for (vtkIdType i = 0; i < std::min<vtkIdType>(later->GetNumberOfPoints(), first->GetNumberOfPoints());
         i += 97)
    {
      double p[3], q[3];
      first->GetPoint(i, p);
      later->GetPoint(i, q);
      moved = std::max(moved, std::hypot(p[0] - q[0], p[1] - q[1]));
    }
    QVERIFY2(moved > 1e-3, "step 12 shows the same lumen as step 0");
    // Keyboard: End and Home.
    QTest::keyClick(this->Widget(), Qt::Key_End);
    QCOMPARE(view->GetTimeStep(), 19);
    QCOMPARE(this->Window->GetTimeSlider()->value(), 19);
    QTest::keyClick(this->Window->GetElementList(), Qt::Key_Home);
    QCOMPARE(view->GetTimeStep(), 0);
    QTest::keyClick(this->Widget(), Qt::Key_Right);
    QCOMPARE(view->GetTimeStep(), 1);
    QTest::keyClick(this->Widget(), Qt::Key_Left);
    QCOMPARE(view->GetTimeStep(), 0);
    // Space plays (10 steps per second by default) and pauses.
    QTest::keyClick(this->Widget(), Qt::Key_Space);
    QTRY_VERIFY_WITH_TIMEOUT(view->GetTimeStep() >= 3, 5000);
    QTest::keyClick(this->Widget(), Qt::Key_Space);
    const int paused = view->GetTimeStep();
    QTest::qWait(400);
    QCOMPARE(view->GetTimeStep(), paused);
    this->Window->GetTimeSlider()->setValue(0);
  }

  void togglesChangeThePipeline()
  {
    vtkISRSceneView* view = this->Window->GetSceneView();
    // The opaque step: the cutoff layers by default, SSAO (outermost) when it is on.
    auto opaqueStep = [this]() -> vtkRenderPass*
    {
      auto* steps = vtkRenderStepsPass::SafeDownCast(this->Renderer()->GetPass());
      return steps ? steps->GetOpaquePass() : nullptr;
    };
    QCOMPARE(opaqueStep(), static_cast<vtkRenderPass*>(view->GetCutoffLayersPass()));
    this->Window->GetSSAOBox()->setChecked(true);
    QCOMPARE(opaqueStep(), static_cast<vtkRenderPass*>(view->GetSSAOPass()));
    QVERIFY(view->GetSSAO());
    const int bakes = view->GetShadowCubePass()->GetBakeCount();
    this->Window->GetShadowCubeBox()->setChecked(true);
    this->RenderNow();
    QVERIFY(view->GetShadowCubePass()->GetBakeCount() > bakes);
    this->Window->GetSSAOBox()->setChecked(false);
    this->Window->GetShadowCubeBox()->setChecked(false);
    QCOMPARE(opaqueStep(), static_cast<vtkRenderPass*>(view->GetCutoffLayersPass()));

    // Hiding an element hides its actor and stops reading it.
    const int wall = ElementIndex(view, "wall");
    QTreeWidgetItem* item = this->Window->GetElementList()->topLevelItem(wall);
    item->setCheckState(1, Qt::Unchecked);
    this->RenderNow();
    QVERIFY(!view->GetElementActor(wall)->GetVisibility());
    QVERIFY(!view->GetReader()->GetElementSelection()->ArrayIsEnabled("wall"));
    item->setCheckState(1, Qt::Checked);
    this->RenderNow();
    QVERIFY(view->GetElementActor(wall)->GetVisibility());

    // The attribute colours the elements that have it, and only those with the box checked.
    const int lumen = ElementIndex(view, "lumen"), stent = ElementIndex(view, "stent");
    this->Window->GetAttributeBox()->setCurrentIndex(this->Window->GetAttributeBox()->findData("wss"));
    this->RenderNow();
    QVERIFY(view->GetElementActor(lumen)->GetProperty()->GetTexture("isrColormap") != nullptr);
    QVERIFY(view->GetElementActor(stent)->GetProperty()->GetTexture("isrColormap") == nullptr);
    this->Window->GetElementList()->topLevelItem(lumen)->setCheckState(2, Qt::Unchecked);
    this->RenderNow();
    QVERIFY(view->GetElementActor(lumen)->GetProperty()->GetTexture("isrColormap") == nullptr);
    this->Window->GetElementList()->topLevelItem(lumen)->setCheckState(2, Qt::Checked);
    this->RenderNow();
    QVERIFY(view->GetElementActor(lumen)->GetProperty()->GetTexture("isrColormap") != nullptr);

    // Dragging the cutoff slider's low handle sets the lumen's cutoff uniform.
    isrRangeSlider* slider = this->Window->GetCutoffSlider();
    const auto range = slider->GetRange();
    QTest::mousePress(slider, Qt::LeftButton, {}, QPoint(2, 10));
    QMouseEvent move(
      QEvent::MouseMove, QPoint(slider->width() * 2 / 5, 10), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(slider, &move);
    QTest::mouseRelease(slider, Qt::LeftButton, {}, QPoint(slider->width() * 2 / 5, 10));
    QVERIFY(view->HasCutoff());
    const auto cutoff = view->GetCutoff();
    QVERIFY(cutoff[0] > range[0]);
    QCOMPARE(cutoff[1], range[1]);
    float uniform = 0;
    QVERIFY(view->GetElementActor(lumen)->GetShaderProperty()->GetFragmentCustomUniforms()->GetUniformf(
      "isrCutoffLow", uniform));
    QVERIFY(std::abs(uniform - cutoff[0]) <= 1e-5 * std::abs(cutoff[0]) + 1e-6);
    // Moving it on a scene that stays: the frame is composited from the captured layers.
    this->RenderNow();
    for (const double f : { 0.3, 0.35, 0.4, 0.45, 0.5 })
    {
      view->SetCutoff(range[0] + f * (range[1] - range[0]), range[1]);
      this->RenderNow();
    }
    QVERIFY(view->GetCutoffLayersPass()->GetLastFrameComposited());
    QCOMPARE(view->GetCutoffLayersPass()->GetCaptures(), 1);
    QVERIFY(view->GetCutoffLayersPass()->GetStorageBytes() > 0);
    // SSAO takes the opaque slot: the layers' memory goes back.
    this->Window->GetSSAOBox()->setChecked(true);
    this->RenderNow();
    QCOMPARE(view->GetCutoffLayersPass()->GetStorageBytes(), std::size_t(0));
    this->Window->GetSSAOBox()->setChecked(false);
    this->RenderNow();
    this->Window->GetAttributeBox()->setCurrentIndex(0);
    this->RenderNow();
    QVERIFY(view->GetElementActor(lumen)->GetProperty()->GetTexture("isrColormap") == nullptr);
  }

  void grabKeepsThePointUnderTheCursor()
  {
    this->StandardView();
    double world[3];
    const QPoint start = this->SurfacePoint(world, 40, 10);
    const QPoint end = start + QPoint(-70, 35);
    this->Mouse(QEvent::MouseButtonPress, start, Qt::MiddleButton, Qt::MiddleButton);
    for (int i = 1; i <= 5; ++i)
      this->Mouse(QEvent::MouseMove, start + (end - start) * i / 5, Qt::NoButton, Qt::MiddleButton);
    this->Mouse(QEvent::MouseButtonRelease, end, Qt::MiddleButton, Qt::NoButton);
    this->RenderNow();
    QVERIFY(this->Window->GetStyle()->GetLastAnchorOnSurface());
    const double miss = this->Miss(world, end);
    QVERIFY2(miss <= 2.0, qPrintable(QString("the grabbed point is %1 px from the cursor").arg(miss)));
    QVERIFY(this->Miss(world, start) > 50); // it did move
  }

  void grabOnTheBackgroundPans()
  {
    this->StandardView();
    const QPoint corner(5, 5);
    double world[3];
    QVERIFY(!this->Pick(corner, world));
    double before[3];
    this->Renderer()->GetActiveCamera()->GetFocalPoint(before);
    this->Mouse(QEvent::MouseButtonPress, corner, Qt::MiddleButton, Qt::MiddleButton);
    this->Mouse(QEvent::MouseMove, corner + QPoint(30, 20), Qt::NoButton, Qt::MiddleButton);
    this->Mouse(QEvent::MouseButtonRelease, corner + QPoint(30, 20), Qt::MiddleButton, Qt::NoButton);
    this->RenderNow();
    QVERIFY(!this->Window->GetStyle()->GetLastAnchorOnSurface());
    // The focal point (on the focal plane) followed the cursor: it is 36 px from where it was.
    const double miss = this->Miss(before, this->Widget()->rect().center());
    QVERIFY2(std::abs(miss - std::hypot(30.0, 20.0)) < 2.0, qPrintable(QString::number(miss)));
  }

  void wheelZoomKeepsThePointUnderTheCursor()
  {
    this->StandardView();
    double world[3];
    const QPoint cursor = this->SurfacePoint(world, -60, 15);
    double before[3], after[3];
    this->Renderer()->GetActiveCamera()->GetPosition(before);
    for (int i = 0; i < 3; ++i)
    {
      QWheelEvent wheel(QPointF(cursor), QPointF(this->Widget()->mapToGlobal(cursor)), QPoint(),
        QPoint(0, 120), Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
      QApplication::sendEvent(this->Widget(), &wheel);
      this->RenderNow();
    }
    this->Renderer()->GetActiveCamera()->GetPosition(after);
    const double miss = this->Miss(world, cursor);
    QVERIFY2(miss <= 2.0, qPrintable(QString("the point under the cursor moved %1 px").arg(miss)));
    const double distanceBefore =
      std::hypot(before[0] - world[0], before[1] - world[1], before[2] - world[2]);
    const double distanceAfter = std::hypot(after[0] - world[0], after[1] - world[1], after[2] - world[2]);
    QVERIFY2(std::abs(distanceBefore / distanceAfter - std::pow(1.1, 3)) < 0.01, "not a 1.1x step per notch");
    QCOMPARE(this->Renderer()->GetActiveCamera()->GetViewAngle(), 30.0); // no field-of-view zoom

    // Right drag zooms about the press point too.
    double second[3];
    const QPoint press = this->SurfacePoint(second, 50, -20);
    this->Mouse(QEvent::MouseButtonPress, press, Qt::RightButton, Qt::RightButton);
    this->Mouse(QEvent::MouseMove, press + QPoint(0, -30), Qt::NoButton, Qt::RightButton);
    this->Mouse(QEvent::MouseButtonRelease, press + QPoint(0, -30), Qt::RightButton, Qt::NoButton);
    this->RenderNow();
    const double dragMiss = this->Miss(second, press);
    QVERIFY2(dragMiss <= 2.0, qPrintable(QString("right-drag zoom moved the anchor %1 px").arg(dragMiss)));
  }

  void zoomMovesTheLookAtPointOntoTheSurface()
  {
    this->StandardView();
    double world[3];
    const QPoint cursor = this->SurfacePoint(world, -50, 10);
    QWheelEvent wheel(QPointF(cursor), QPointF(this->Widget()->mapToGlobal(cursor)), QPoint(), QPoint(0, 120),
      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(this->Widget(), &wheel);
    this->RenderNow(); // the frame after the zoom moves the focal point
    this->RenderNow();
    double focal[3], centre[3];
    this->Renderer()->GetActiveCamera()->GetFocalPoint(focal);
    const QPoint middle(this->Widget()->width() / 2, this->Widget()->height() / 2);
    QVERIFY(this->Pick(middle, centre));
    const double* bounds = this->Renderer()->ComputeVisiblePropBounds();
    const double diagonal = std::hypot(bounds[1] - bounds[0], bounds[3] - bounds[2], bounds[5] - bounds[4]);
    const double gap = std::hypot(focal[0] - centre[0], focal[1] - centre[1], focal[2] - centre[2]);
    QVERIFY2(gap < 0.01 * diagonal, qPrintable(QString("focal point %1 off the surface").arg(gap)));
    QVERIFY(this->Miss(focal, middle) < 1.5);
  }

  void pinchZoomsAboutItsCentre()
  {
    this->StandardView();
    double world[3];
    const QPoint centre = this->SurfacePoint(world, 30, -10);
    double before[3], after[3];
    this->Renderer()->GetActiveCamera()->GetPosition(before);
    const QPoint spread(40, 0);
    QTest::touchEvent(this->Widget(), this->Touch)
      .press(0, centre - spread, this->Widget())
      .press(1, centre + spread, this->Widget());
    for (int i = 1; i <= 4; ++i)
      QTest::touchEvent(this->Widget(), this->Touch)
        .move(0, centre - spread - QPoint(10 * i, 0), this->Widget())
        .move(1, centre + spread + QPoint(10 * i, 0), this->Widget());
    QTest::touchEvent(this->Widget(), this->Touch)
      .release(0, centre - spread - QPoint(40, 0), this->Widget())
      .release(1, centre + spread + QPoint(40, 0), this->Widget());
    this->RenderNow();
    this->Renderer()->GetActiveCamera()->GetPosition(after);
    const double miss = this->Miss(world, centre);
    QVERIFY2(miss <= 2.0, qPrintable(QString("the pinch centre's point moved %1 px").arg(miss)));
    const double ratio = std::hypot(before[0] - world[0], before[1] - world[1], before[2] - world[2]) /
                         std::hypot(after[0] - world[0], after[1] - world[1], after[2] - world[2]);
    QVERIFY2(std::abs(ratio - 2.0) < 0.05, qPrintable(QString("zoomed %1x for a 2x spread").arg(ratio)));
  }

  void touchHoldThenDragGrabs()
  {
    this->StandardView();
    double world[3];
    const QPoint start = this->SurfacePoint(world, -30, 0);
    const QPoint end = start + QPoint(60, 25);
    QTest::touchEvent(this->Widget(), this->Touch).press(0, start, this->Widget());
    QTest::qWait(700);
    for (int i = 1; i <= 4; ++i)
      QTest::touchEvent(this->Widget(), this->Touch).move(0, start + (end - start) * i / 4, this->Widget());
    QTest::touchEvent(this->Widget(), this->Touch).release(0, end, this->Widget());
    this->RenderNow();
    const double miss = this->Miss(world, end);
    QVERIFY2(miss <= 2.0, qPrintable(QString("the held point is %1 px from the finger").arg(miss)));

    // Without the hold, a one-finger drag rotates: the point does not follow the finger.
    this->StandardView();
    double camera[3], rotated[3];
    this->Renderer()->GetActiveCamera()->GetPosition(camera);
    QTest::touchEvent(this->Widget(), this->Touch).press(0, start, this->Widget());
    for (int i = 1; i <= 4; ++i)
      QTest::touchEvent(this->Widget(), this->Touch).move(0, start + (end - start) * i / 4, this->Widget());
    QTest::touchEvent(this->Widget(), this->Touch).release(0, end, this->Widget());
    this->RenderNow();
    this->Renderer()->GetActiveCamera()->GetPosition(rotated);
    double focal[3];
    this->Renderer()->GetActiveCamera()->GetFocalPoint(focal);
    const double radiusBefore = std::hypot(camera[0] - focal[0], camera[1] - focal[1], camera[2] - focal[2]);
    const double radiusAfter =
      std::hypot(rotated[0] - focal[0], rotated[1] - focal[1], rotated[2] - focal[2]);
    QVERIFY(std::abs(radiusBefore - radiusAfter) < 1e-6 * radiusBefore); // about the focal point
    QVERIFY(std::hypot(camera[0] - rotated[0], camera[1] - rotated[1], camera[2] - rotated[2]) >
            0.1 * radiusBefore);
  }

  void corruptSceneShowsAnErrorAndKeepsThePrevious()
  {
    namespace fs = std::filesystem;
    vtkISRSceneView* view = this->Window->GetSceneView();
    const std::string previous = view->GetFileName();
    const fs::path demo = fs::path(previous).parent_path();
    const fs::path copy = this->Scratch.filePath("corrupt").toStdString();
    fs::copy(demo, copy, fs::copy_options::recursive);
    const fs::path mesh = copy / "full" / "lumen" / "lumen_0000.bin";
    QVERIFY(fs::exists(mesh));
    fs::resize_file(mesh, fs::file_size(mesh) / 3);

    bool opened = true;
    const QString dialogText = this->AcceptMessageBoxesDuring(
      [&] { opened = this->Window->OpenScene(QString::fromStdString((copy / "scene.isr").string())); });
    QVERIFY(!opened);
    QVERIFY2(dialogText.contains("lumen_0000.bin"), qPrintable(dialogText));
    QCOMPARE(view->GetFileName(), previous);
    QCOMPARE(view->GetNumberOfTimeSteps(), 20);
    this->RenderNow();
    QVERIFY(view->GetErrors().empty());
  }

  void droppingASceneFileOpensIt()
  {
    namespace fs = std::filesystem;
    vtkISRSceneView* view = this->Window->GetSceneView();
    const std::string previous = view->GetFileName();
    const fs::path copy = this->Scratch.filePath("dropped").toStdString();
    fs::copy(fs::path(previous).parent_path(), copy, fs::copy_options::recursive);
    const QString dropped = QString::fromStdString((copy / "scene.isr").string());
    QMimeData mime;
    mime.setUrls({ QUrl::fromLocalFile(dropped) });
    const QPoint where = this->Window->rect().center();
    QDragEnterEvent enter(where, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(this->Window.get(), &enter);
    QVERIFY(enter.isAccepted());
    QDropEvent drop(where, Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(this->Window.get(), &drop);
    QCOMPARE(QString::fromStdString(view->GetFileName()), dropped);
    // Other files are not accepted.
    QMimeData text;
    text.setUrls({ QUrl::fromLocalFile(this->Scratch.filePath("notes.txt")) });
    QDragEnterEvent refused(where, Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
    refused.ignore();
    QApplication::sendEvent(this->Window.get(), &refused);
    QVERIFY(!refused.isAccepted());
    QVERIFY(this->Window->OpenScene(QString::fromStdString(previous), false));
  }

  void aLargeViewSizeStillFitsTheWindowOnTheScreen()
  {
    vtkISRViewOptions options;
    options.Size = { { 4000, 3000 } };
    isrMainWindow window(options);
    const QSize available = QGuiApplication::primaryScreen()->availableGeometry().size();
    QVERIFY2(window.width() <= available.width() && window.height() <= available.height(),
      qPrintable(QString("%1x%2 on a %3x%4 screen")
                   .arg(window.width())
                   .arg(window.height())
                   .arg(available.width())
                   .arg(available.height())));
  }

  void screenshotWritesTheRenderArea()
  {
    const QString path = this->Scratch.filePath("window.png");
    this->Window->SaveScreenshot(path);
    QImage image(path);
    QVERIFY2(!image.isNull(), "no PNG written");
    const double ratio = this->Widget()->devicePixelRatioF();
    QCOMPARE(image.width(), static_cast<int>(this->Widget()->width() * ratio));
    QCOMPARE(image.height(), static_cast<int>(this->Widget()->height() * ratio));
    int coloured = 0;
    for (int y = 0; y < image.height(); y += 4)
      for (int x = 0; x < image.width(); x += 4)
        coloured += qGray(image.pixel(x, y)) < 235 ? 1 : 0;
    QVERIFY2(coloured > image.width() * image.height() / 16 / 10, "the screenshot is empty");
  }

  void screenshotTakesItsFormatFromTheExtension()
  {
    const QString jpeg = this->Scratch.filePath("window.jpg");
    this->Window->SaveScreenshot(jpeg);
    QCOMPARE(QImageReader::imageFormat(jpeg), QByteArray("jpeg"));
    const QString png = this->Scratch.filePath("window.PNG");
    this->Window->SaveScreenshot(png);
    QCOMPARE(QImageReader::imageFormat(png), QByteArray("png"));
    // Another extension is refused with a message naming the file, and nothing is written.
    const QString bitmap = this->Scratch.filePath("window.bmp");
    const QString dialogText = this->AcceptMessageBoxesDuring([&] { this->Window->SaveScreenshot(bitmap); });
    QVERIFY2(
      dialogText.contains(bitmap) && dialogText.contains("unknown image extension"), qPrintable(dialogText));
    QVERIFY(!QFileInfo::exists(bitmap));
  }

  void gpuPoolReplacesProxiesWithoutInput()
  {
    vtkISRSceneView* view = this->Window->GetSceneView();
    QVERIFY2(view->GetGPUPool(), "the pool is the app's default");
    vtkISRResidencyPool* pool = view->GetResidencyPool();
    // A small fixed budget: the step takes several frames, and the first shows its proxies.
    pool->SetUploadFraction(0.0);
    pool->SetFrameBudgetBytes(256 << 10);
    this->Window->GetTimeSlider()->setValue(17); // a jump: nothing prefetched there
    this->Window->Render();                      // one frame, before any event is processed
    QCOMPARE(int(pool->GetShown()), int(vtkISRResidencyPool::Shown::Proxy));
    // Nobody touches the window: it renders by itself until the full meshes are shown.
    QTRY_VERIFY_WITH_TIMEOUT(view->IsShownInFull(), 20000);
    QVERIFY(pool->GetNumberOfVisiblePieceActors() >= view->GetNumberOfElements());
    pool->SetUploadFraction(0.3);
    pool->SetFrameBudgetBytes(64 << 20);
  }

  void settingsPersistUnderTheOptionNames()
  {
    {
      QSettings settings;
      settings.setValue("ssao-kernel-size", "16");
      settings.setValue("io-threads", "many"); // rejected by the option's parser: the default stays
    }
    {
      vtkISRViewOptions options;
      isrMainWindow second(options);
      QVERIFY(second.OpenScene(QString(), false));
      QCOMPARE(second.GetSceneView()->GetSSAOPass()->GetKernelSize(), 16);
    }
    QSettings settings;
    QCOMPARE(settings.value("ssao-kernel-size").toString(), QString("16"));
    QCOMPARE(settings.value("io-threads").toString(), QString("2"));
    QVERIFY(settings.contains("cache-budget"));
    settings.clear();
  }

  /// A model converted the way a user brings their own mesh in: a .vtp, then `isr convert`.
  QString Convert(vtkPolyData* model, const isrTestShapes::Placement& placement, const QString& name)
  {
    const std::string vtp = this->Scratch.filePath(name + ".vtp").toStdString();
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(vtp.c_str());
    writer->SetInputData(isrTestShapes::Placed(model, placement));
    writer->Write();
    const std::string out = this->Scratch.filePath(name).toStdString();
    const std::string command =
      "'" ISR_EXECUTABLE "' convert '" + vtp + "' -o '" + out + "' > /dev/null 2>&1";
    if (std::system(command.c_str()) != 0)
      qFatal("isr convert failed: %s", command.c_str());
    return QString::fromStdString(out + "/scene.isr");
  }

  /// Opens `scene`, presses r (reset view) in the render area and returns the rendered frame.
  QImage OpenResetAndGrab(const QString& scene)
  {
    if (!this->Window->OpenScene(scene, false))
      qFatal("cannot open %s: %s", qPrintable(scene), qPrintable(this->Window->LastError()));
    QTest::keyClick(this->Widget(), Qt::Key_R);
    this->RenderNow();
    if (!QTest::qWaitFor([this] { return this->Window->GetSceneView()->IsShownInFull(); }, 20000))
      qFatal("%s is not shown in full after 20 s", qPrintable(scene));
    const QString path = this->Scratch.filePath("grab.png");
    this->Window->SaveScreenshot(path);
    return QImage(path).convertToFormat(QImage::Format_RGB888);
  }

  void depthCuesHoldOnAnyScaleAndPlace()
  {
    // The panel's check boxes, as a user turns the cues on; they stay on for the next scene.
    this->Window->GetSSAOBox()->setChecked(true);
    this->Window->GetShadowCubeBox()->setChecked(true);
    auto model = isrTestShapes::SphereOnSlabWithPost();
    const QImage reference = this->OpenResetAndGrab(this->Convert(model, { 1, 0 }, "near"));
    const QImage far = this->OpenResetAndGrab(this->Convert(model, { 1e-3, 3000 }, "far"));
    QCOMPARE(far.size(), reference.size());
    auto rgb = [](const QImage& image)
    {
      std::vector<unsigned char> bytes;
      for (int y = image.height() - 1; y >= 0; --y)
        bytes.insert(bytes.end(), image.constScanLine(y), image.constScanLine(y) + 3 * image.width());
      return bytes;
    };
    // As the command-line test compares (TestViewerInvariance).
    const auto difference = isrImageDifference::Compare(rgb(far), rgb(reference), far.width(), far.height());
    QVERIFY2(difference.Mean <= 0.25, qPrintable(QString("mean difference %1").arg(difference.Mean)));
    QVERIFY2(difference.FractionAbove24 <= 0.001,
      qPrintable(QString("%1 % of the pixels differ").arg(100 * difference.FractionAbove24)));
    this->Window->GetSSAOBox()->setChecked(false);
    this->Window->GetShadowCubeBox()->setChecked(false);
  }

  void resetShowsAFlatMeshFaceOn()
  {
    this->Renderer()->GetActiveCamera()->Elevation(40); // away from any default
    const QImage image =
      this->OpenResetAndGrab(this->Convert(isrTestShapes::FlatSheetWithHole(), { 1e-4, 0 }, "sheet"));
    QVERIFY(!image.isNull());
    // The sheet lies on z = 0: face on is a view along z (the screenshot test of the picture is
    // TestViewerInvariance.DefaultViewSeesAFlatMeshFaceOn).
    double direction[3];
    this->Renderer()->GetActiveCamera()->GetDirectionOfProjection(direction);
    QVERIFY2(std::abs(direction[2]) > 0.999,
      qPrintable(
        QString("looking along (%1, %2, %3)").arg(direction[0]).arg(direction[1]).arg(direction[2])));
  }

  void timelineKeepsItsWidthsWhilePlayingAndStepping()
  {
    QSlider* slider = this->Window->GetTimeSlider();
    slider->setValue(0);
    QApplication::processEvents();
    const int width = slider->width();
    QVERIFY(width > 0);
    QTest::keyClick(this->Widget(), Qt::Key_Space); // play: the button says Pause
    QApplication::processEvents();
    bool pausable = false;
    for (const QToolButton* button : this->Window->findChildren<QToolButton*>())
      pausable = pausable || button->text() == "Pause";
    QVERIFY2(pausable, "playback did not start");
    QCOMPARE(slider->width(), width);
    QTest::keyClick(this->Widget(), Qt::Key_Space);
    QApplication::processEvents();
    for (const int step : { 9, 19, 0 })
    {
      slider->setValue(step); // "step 1/20" to "step 20/20", other times
      QApplication::processEvents();
      QCOMPARE(slider->width(), width);
    }
  }

  void helpMenuShowsTheControlsAndTheVersions()
  {
    QStringList entries;
    for (QAction* menu : this->Window->menuBar()->actions())
      if (menu->text() == "&Help")
        for (QAction* entry : menu->menu()->actions())
          entries << entry->text();
    QVERIFY2(entries.contains("&Controls") && entries.contains("&Documentation") &&
               entries.contains("&About ISR Viewer"),
      qPrintable(entries.join(", ")));
    // Every control the window has, as the README lists them.
    for (const char* control :
      { "Left drag", "Middle drag", "Wheel", "Pinch", "Hold", "Space", "Home, End", "R<", "X, Y, Z" })
      QVERIFY2(isrHelp::ControlsText().contains(control), control);
    QVERIFY(isrHelp::AboutText().contains(QStringLiteral("ISR Viewer ") + ISR_TEST_VERSION));
    QVERIFY(isrHelp::AboutText().contains(vtkVersion::GetVTKVersion()));
    QVERIFY2(!isrHelp::DocumentationPath().isEmpty(), "the README of this build is not found");
  }

  void cutoffsTakeTypedValuesAndKeys()
  {
    vtkISRSceneView* view = this->Window->GetSceneView();
    QComboBox* attributes = this->Window->GetAttributeBox();
    attributes->setCurrentIndex(attributes->findData("wss"));
    this->RenderNow();
    isrRangeSlider* slider = this->Window->GetCutoffSlider();
    const auto range = slider->GetRange();
    QLineEdit* low = this->Window->GetCutoffLowEdit();
    QLineEdit* high = this->Window->GetCutoffHighEdit();
    bool unitShown = false; // the fields are in the attribute's unit
    for (const QLabel* label : this->Window->findChildren<QLabel*>())
      unitShown = unitShown || label->text() == "Pa";
    QVERIFY(unitShown);

    // Typed values, C-locale numbers of any magnitude, clamped into the colour range.
    low->setText("2");
    high->setText("4.5e0");
    emit high->editingFinished();
    QVERIFY(view->HasCutoff());
    QCOMPARE(view->GetCutoff()[0], 2.0);
    QCOMPARE(view->GetCutoff()[1], 4.5);
    QCOMPARE(slider->GetCutoff()[1], 4.5);
    high->setText("1e9");
    emit high->editingFinished();
    QCOMPARE(view->GetCutoff()[1], range[1]);
    QCOMPARE(high->text(), QString::number(range[1], 'g', 6));
    // Not a number: nothing changes, the field shows the cutoff again.
    low->setText("2,5");
    emit low->editingFinished();
    QCOMPARE(view->GetCutoff()[0], 2.0);
    QCOMPARE(low->text(), QString("2"));

    // Keys move the selected handle (the high one at first), not the time step.
    QApplication::setActiveWindow(this->Window.get());
    slider->setFocus();
    QTRY_VERIFY(slider->hasFocus());
    const int step = view->GetTimeStep();
    const double before = slider->GetCutoff()[1];
    QTest::keyClick(slider, Qt::Key_Left);
    QVERIFY(slider->GetCutoff()[1] < before);
    QCOMPARE(view->GetCutoff()[1], slider->GetCutoff()[1]);
    QTest::keyClick(slider, Qt::Key_Down); // the low handle
    QTest::keyClick(slider, Qt::Key_Home);
    QCOMPARE(slider->GetCutoff()[0], range[0]);
    QTest::keyClick(slider, Qt::Key_Up);
    QTest::keyClick(slider, Qt::Key_End);
    QCOMPARE(view->GetTimeStep(), step);
    QVERIFY(!view->HasCutoff()); // both handles at the ends: nothing is cut off
    QCOMPARE(low->text(), QString::number(range[0], 'g', 6));
  }

  void aLogScaleOverZeroSaysWhereItsColoursStart()
  {
    QComboBox* attributes = this->Window->GetAttributeBox();
    attributes->setCurrentIndex(attributes->findData("thickness"));
    for (QComboBox* box : this->Window->findChildren<QComboBox*>())
      if (box->findText("log") >= 0)
        box->setCurrentText("log");
    this->RenderNow();
    const QString message = this->Window->statusBar()->currentMessage();
    QVERIFY2(message.contains("smallest positive value"), qPrintable(message));
    for (QComboBox* box : this->Window->findChildren<QComboBox*>())
      if (box->findText("linear") >= 0)
        box->setCurrentText("linear");
    this->RenderNow();
    QVERIFY2(this->Window->statusBar()->currentMessage().isEmpty(),
      qPrintable(this->Window->statusBar()->currentMessage()));
  }

  void opacitySlidersSetEachElementsOpacity()
  {
    vtkISRSceneView* view = this->Window->GetSceneView();
    const int wall = ElementIndex(view, "wall");
    auto* slider = this->Window->findChild<QSlider*>("opacity:wall");
    QVERIFY(slider && slider->value() == 100);
    slider->setValue(30);
    this->RenderNow();
    QCOMPARE(view->GetElementOpacity(wall), 0.3);
    QCOMPARE(view->GetElementActor(wall)->GetProperty()->GetOpacity(), 0.3);
    // Its arrow keys move it, not the time step.
    QApplication::setActiveWindow(this->Window.get());
    slider->setFocus();
    QTRY_VERIFY(slider->hasFocus());
    const int step = view->GetTimeStep();
    QTest::keyClick(slider, Qt::Key_Right);
    QCOMPARE(slider->value(), 31);
    QCOMPARE(view->GetTimeStep(), step);
  }

  void cleanupTestCase() { this->Window.reset(); }
};

QTEST_MAIN(TestViewerApp)
#include "TestViewerApp.moc"
