// isr-viewer's View > Clip Planes (isrClipPanel): planes added, typed, moved and removed reach
// the scene view, a plane the view refuses leaves the old one with a message, an element can be
// left whole, and saved images and exported frames show the cut (Qt Test; a ctest test a function).
#include "isrClipPanel.h"
#include "isrExportDialog.h"
#include "isrMainWindow.h"
#include "isrViewerAppFixture.h"

#include "vtkISRScene.h"
#include "vtkISRSceneView.h"

#include "vtkCamera.h"

#include <QAction>
#include <QCheckBox>
#include <QDockWidget>
#include <QImage>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSlider>
#include <QtTest/QtTest>

class TestViewerAppClipping : public isrViewerAppFixture
{
  Q_OBJECT

  isrClipPanel* Panel() const { return this->Window->GetClipPanel(); }
  vtkISRSceneView* View() const { return this->Window->GetSceneView(); }

  template<typename T>
  T* Child(const char* name) const
  {
    T* child = this->Panel()->findChild<T*>(name);
    if (!child)
      qWarning("no %s in the clip panel", name);
    return child;
  }

  void Type(const char* field, const QString& text)
  {
    auto* edit = this->Child<QLineEdit>(field);
    edit->setText(text);
    emit edit->editingFinished();
  }

  /// Each test runs alone (a ctest test a function): it adds the plane it works on.
  void AddAPlane()
  {
    this->Child<QPushButton>("addClipPlane")->click();
    QVERIFY(!this->View()->GetClipPlanes().empty());
  }

private slots:
  void initTestCase() { this->OpenTheDemoInANewWindow(); }
  void init() { this->View()->SetClipPlanes({}); }

  // View > Clip Planes shows the dock; Add cuts away the half facing the camera.
  void theMenuShowsThePanelAndAddCutsTheNearHalf()
  {
    QAction* action = nullptr;
    for (QAction* candidate : this->Window->findChildren<QAction*>())
      action = candidate->text() == "&Clip Planes" ? candidate : action;
    QVERIFY(action);
    action->trigger();
    QVERIFY(this->Window->findChild<QDockWidget*>("clipDock")->isVisible());
    const QImage whole = this->Widget()->grabFramebuffer();
    this->Child<QPushButton>("addClipPlane")->click();
    QCOMPARE(this->View()->GetClipPlanes().size(), std::size_t(1));
    double direction[3];
    this->Renderer()->GetActiveCamera()->GetDirectionOfProjection(direction);
    const auto& plane = this->View()->GetClipPlanes()[0];
    for (int c = 0; c < 3; ++c)
      QVERIFY(std::abs(plane.Normal[c] - direction[c]) < 1e-12);
    this->RenderNow();
    QVERIFY2(this->Widget()->grabFramebuffer() != whole, "the cut changes the picture");
  }

  // The fields set the selected plane exactly, the slider moves it along its normal, and a normal
  // the view refuses brings a message and leaves the plane as it was.
  void fieldsAndSliderMoveTheSelectedPlane()
  {
    this->AddAPlane();
    this->Type("clipOriginX", "0.25");
    this->Type("clipNormalX", "0");
    this->Type("clipNormalY", "1");
    this->Type("clipNormalZ", "0");
    auto plane = this->View()->GetClipPlanes()[0];
    QCOMPARE(plane.Origin[0], 0.25);
    QCOMPARE(plane.Normal, (std::array<double, 3>{ { 0, 1, 0 } }));
    auto* slider = this->Child<QSlider>("clipOffset");
    slider->setValue(slider->value() + 100);
    const auto moved = this->View()->GetClipPlanes()[0];
    QVERIFY(moved.Origin[1] > plane.Origin[1]); // along the normal, +y
    QCOMPARE(moved.Origin[0], plane.Origin[0]);
    QCOMPARE(moved.Origin[2], plane.Origin[2]);

    const QString message = this->AcceptMessageBoxesDuring([&] { this->Type("clipNormalY", "0"); });
    QVERIFY2(message.contains("must not be zero"), qPrintable(message));
    QCOMPARE(this->View()->GetClipPlanes()[0], moved);
    QCOMPARE(this->Child<QLineEdit>("clipNormalY")->text(), QString("1"));
  }

  // Unchecking an element in the panel leaves it whole; the caps box turns the caps off.
  void elementsAndCapsFollowTheirCheckBoxes()
  {
    this->AddAPlane();
    auto* elements = this->Child<QListWidget>("clipElements");
    const int stent = ElementIndex(this->View(), "stent");
    QCOMPARE(elements->count(), this->View()->GetNumberOfElements());
    elements->item(stent)->setCheckState(Qt::Unchecked);
    QCOMPARE(this->View()->GetElementClipMask(stent), 0u);
    elements->item(stent)->setCheckState(Qt::Checked);
    QVERIFY(this->View()->GetElementClipMask(stent) != 0u);
    auto* caps = this->Child<QCheckBox>("clipCaps");
    QVERIFY(caps->isChecked());
    caps->setChecked(false);
    QVERIFY(!this->View()->GetClipCaps());
    caps->setChecked(true);
    QVERIFY(this->View()->GetClipCaps());
  }

  // An exported frame shows the cut as the window does.
  void exportedFramesShowTheCut()
  {
    this->AddAPlane();
    isrExportDialog::Request request;
    request.Path = this->Scratch.filePath("cut_%d.png");
    request.Range.HasFirst = request.Range.HasLast = true;
    request.Range.First = request.Range.Last = this->View()->GetScene()->TimeSteps[0].Index;
    request.Width = 320;
    request.Height = 180;
    QCOMPARE(this->Window->ExportAnimation(request), QString());
    const QImage cut(this->Scratch.filePath("cut_0.png"));
    const auto planes = this->View()->GetClipPlanes();
    this->View()->SetClipPlanes({});
    request.Path = this->Scratch.filePath("whole_%d.png");
    QCOMPARE(this->Window->ExportAnimation(request), QString());
    const QImage whole(this->Scratch.filePath("whole_0.png"));
    this->View()->SetClipPlanes(planes);
    QVERIFY(!cut.isNull() && !whole.isNull());
    int differing = 0;
    for (int y = 0; y < cut.height(); ++y)
      for (int x = 0; x < cut.width(); ++x)
        differing += cut.pixel(x, y) != whole.pixel(x, y);
    QVERIFY2(differing > cut.width() * cut.height() / 50, qPrintable(QString::number(differing)));
  }

  // Remove takes the selected plane away; the panel follows a new scene's (none).
  void removeAndReopenClearThePlanes()
  {
    this->AddAPlane();
    this->Child<QPushButton>("removeClipPlane")->click();
    QVERIFY(this->View()->GetClipPlanes().empty());
    QCOMPARE(this->Child<QListWidget>("clipPlaneList")->count(), 0);
    QVERIFY(!this->Child<QLineEdit>("clipOriginX")->isEnabled());
    this->Child<QPushButton>("addClipPlane")->click();
    QVERIFY(this->Window->OpenScene(QString(), false));
    QVERIFY(this->View()->GetClipPlanes().empty());
    QCOMPARE(this->Child<QListWidget>("clipPlaneList")->count(), 0);
  }
};

QTEST_MAIN(TestViewerAppClipping)
#include "TestViewerAppClipping.moc"
