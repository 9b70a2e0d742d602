/**
 * @brief   What isr-viewer's Qt tests share: the window under test, a scratch folder, a touch
 * device, and the helpers that drive and measure the window (TestViewerApp).
 */
#ifndef isrViewerAppFixture_h
#define isrViewerAppFixture_h

#include "isrMainWindow.h"

#include "vtkISRSceneView.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkCellPicker.h"
#include "vtkNew.h"
#include "vtkRenderer.h"

#include <QApplication>
#include <QMessageBox>
#include <QMouseEvent>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QTouchDevice>
#include <QtTest/QtTest>

#include <cmath>
#include <functional>
#include <memory>
#include <string>

/// The index of the scene view's element `name`, or -1.
inline int ElementIndex(vtkISRSceneView* view, const std::string& name)
{
  for (int e = 0; e < view->GetNumberOfElements(); ++e)
    if (view->GetElementName(e) == name)
      return e;
  return -1;
}

class isrViewerAppFixture : public QObject
{
protected:
  QTemporaryDir Scratch;
  std::unique_ptr<isrMainWindow> Window;
  QTouchDevice* Touch = nullptr;

  QVTKOpenGLNativeWidget* Widget() const { return this->Window->GetRenderWidget(); }

  /// Every suite's initTestCase: default settings, a 640x400 window showing the built-in demo
  /// (generated into the scratch folder's cache), a touch device.
  void OpenTheDemoInANewWindow()
  {
    QVERIFY(this->Scratch.isValid());
    qputenv("XDG_CACHE_HOME", this->Scratch.filePath("cache").toUtf8());
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear(); // settings persist between runs: start from the defaults
    vtkISRViewOptions options;
    options.Size = { { 640, 400 } };
    this->Window = std::make_unique<isrMainWindow>(options);
    this->Window->show();
    QVERIFY(QTest::qWaitForWindowExposed(this->Window.get()));
    QVERIFY2(this->Window->OpenScene(QString(), false), qPrintable(this->Window->LastError()));
    this->Touch = QTest::createTouchDevice();
  }
  vtkRenderer* Renderer() const { return this->Window->GetRenderer(); }

  void RenderNow()
  {
    this->Window->Render();
    QApplication::processEvents();
  }

  /// Runs `action`, accepting the message boxes it opens; returns the last one's text.
  QString AcceptMessageBoxesDuring(const std::function<void()>& action)
  {
    QString text;
    QTimer closer;
    connect(&closer, &QTimer::timeout, this,
      [&]
      {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget()))
        {
          text = box->text();
          box->accept();
        }
      });
    closer.start(50);
    action();
    closer.stop();
    return text;
  }

  /// VTK display coordinates (origin bottom left, pixel centres at +0.5) of a widget position.
  QPointF Display(const QPoint& q) const
  {
    return { q.x() + 0.5, this->Widget()->height() - 1 - q.y() + 0.5 };
  }

  /// The surface point under a widget position, by ray casting the geometry (not the depth
  /// buffer the style uses): an independent reference.
  bool Pick(const QPoint& q, double world[3])
  {
    vtkNew<vtkCellPicker> picker;
    picker->SetTolerance(0.0005);
    const QPointF d = this->Display(q);
    if (!picker->Pick(d.x(), d.y(), 0, this->Renderer()))
      return false;
    picker->GetPickPosition(world);
    return true;
  }

  /// Pixel distance between where `world` projects now and the widget position `q`.
  double Miss(const double world[3], const QPoint& q)
  {
    vtkRenderer* renderer = this->Renderer();
    renderer->SetWorldPoint(world[0], world[1], world[2], 1.0);
    renderer->WorldToDisplay();
    const double* p = renderer->GetDisplayPoint();
    const QPointF d = this->Display(q);
    return std::hypot(p[0] - d.x(), p[1] - d.y());
  }

  void Mouse(QEvent::Type type, const QPoint& q, Qt::MouseButton button, Qt::MouseButtons buttons)
  {
    QMouseEvent event(type, q, this->Widget()->mapToGlobal(q), button, buttons, Qt::NoModifier);
    QApplication::sendEvent(this->Widget(), &event);
  }

  /// A surface position near the centre with room around it, and its world point.
  QPoint SurfacePoint(double world[3], int dx = 0, int dy = 0)
  {
    const QPoint centre(this->Widget()->width() / 2 + dx, this->Widget()->height() / 2 + dy);
    if (!this->Pick(centre, world))
      qFatal("no surface at (%d, %d)", centre.x(), centre.y());
    return centre;
  }

  void StandardView()
  {
    this->Window->GetSceneView()->SetCameraView(30, 15, 1.6);
    this->RenderNow();
  }
};

#endif
