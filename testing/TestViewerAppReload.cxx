// isr-viewer's File > Reload and File > Follow the Scene File (--follow): a scene that a
// conversion rewrote with more time steps shows them, the view kept; following, the newest step
// is shown when the last one was (Qt Test; a ctest test a function).
#include "isrMainWindow.h"
#include "isrTestUtilities.h"
#include "isrViewerAppFixture.h"

#include "vtkISRDemoScene.h"
#include "vtkISRScene.h"
#include "vtkISRSceneView.h"

#include "vtkActor.h"
#include "vtkMapper.h"
#include "vtkPolyData.h"

#include <QAction>
#include <QSlider>
#include <QStatusBar>
#include <QTreeWidget>
#include <QtTest/QtTest>

#include <filesystem>

class TestViewerAppReload : public isrViewerAppFixture
{
  Q_OBJECT

  std::filesystem::path Live;

  /// The demo of `steps` steps into the live folder, its scene file renamed in last.
  void WriteLive(int steps)
  {
    isrTest::CopySceneCommittingLast(
      this->Scratch.filePath(QString("steps%1").arg(steps)).toStdString(), this->Live);
  }

  QAction* Action(const QString& text) const
  {
    for (QAction* action : this->Window->findChildren<QAction*>())
      if (action->text() == text)
        return action;
    return nullptr;
  }

  vtkISRSceneView* View() const { return this->Window->GetSceneView(); }
  long long ShownIndex() const
  {
    return this->View()->GetScene()->TimeSteps[this->View()->GetTimeStep()].Index;
  }

private slots:
  void initTestCase()
  {
    this->OpenTheDemoInANewWindow();
    for (const int steps : { 3, 5 })
    {
      vtkISRDemoScene::Options options;
      options.TimeSteps = steps;
      options.Proxies = false;
      vtkISRDemoScene::Generate(this->Scratch.filePath(QString("steps%1").arg(steps)).toStdString(), options);
    }
  }

  void init()
  {
    static int count = 0;
    this->Live = this->Scratch.filePath(QString("live%1").arg(count++)).toStdString();
    std::filesystem::create_directories(this->Live);
    this->WriteLive(3);
    QVERIFY2(this->Window->OpenScene(QString::fromStdString((this->Live / "scene.isr").string()), false),
      qPrintable(this->Window->LastError()));
  }

  // File > Reload (F5) shows the added steps on the timeline; the step shown stays.
  void reloadShowsAddedStepsOnTheTimeline()
  {
    this->Window->SetTimeStep(1);
    this->WriteLive(5);
    QAction* reload = this->Action("&Reload");
    QVERIFY(reload);
    QCOMPARE(reload->shortcut(), QKeySequence(Qt::Key_F5));
    reload->trigger();
    QCOMPARE(this->View()->GetNumberOfTimeSteps(), 5);
    QCOMPARE(this->Window->GetTimeSlider()->maximum(), 4);
    QCOMPARE(this->ShownIndex(), 1LL);
    QCOMPARE(this->Window->GetTimeSlider()->value(), 1);
    const QString message = this->Window->statusBar()->currentMessage();
    QVERIFY2(message.contains("2 new"), qPrintable(message));
  }

  // Following, a rewrite is picked up without a click, and the newest step is shown when the last
  // one was.
  void followingPicksUpARewriteAndShowsTheNewestStep()
  {
    QAction* follow = this->Action("&Follow the Scene File");
    QVERIFY(follow && follow->isCheckable());
    follow->setChecked(true);
    this->Window->SetTimeStep(-1);
    QCOMPARE(this->ShownIndex(), 2LL);
    this->WriteLive(5);
    QTRY_COMPARE_WITH_TIMEOUT(this->View()->GetNumberOfTimeSteps(), 5, 10000);
    QCOMPARE(this->ShownIndex(), 4LL);
    QCOMPARE(this->Window->GetTimeSlider()->value(), 4);
    follow->setChecked(false);
  }

  // Following a running simulation: each `isr convert` of its run adds the new outputs, shown
  // without a click, and an agent type that first appears (the neointima) joins the elements.
  void followingARunningISR3DSimulationShowsWhatEachConversionAdds()
  {
    namespace fs = std::filesystem;
    const fs::path run = this->Scratch.filePath("isr3d-run").toStdString();
    const fs::path growing = this->Scratch.filePath("isr3d-growing").toStdString();
    const fs::path scene = this->Scratch.filePath("isr3d-scene").toStdString();
    QCOMPARE(isrTest::RunIsr({ "demo", "--isr3d", run.string(), "--timesteps", "2" }).ExitCode, 0);
    fs::create_directories(growing);
    const auto addOutput = [&](const std::vector<std::string>& names)
    {
      for (const auto& name : names)
        fs::copy_file(run / name, growing / name);
      return isrTest::RunIsr({ "convert", growing.string(), "-o", scene.string() });
    };
    QCOMPARE(addOutput({ "input_stage4.ymmsl", "vessel_000000.vtp" }).ExitCode, 0);
    QVERIFY2(this->Window->OpenScene(QString::fromStdString((scene / "scene.isr").string()), false),
      qPrintable(this->Window->LastError()));
    QAction* follow = this->Action("&Follow the Scene File");
    follow->setChecked(true);
    auto* elements = this->Window->findChild<QTreeWidget*>();
    QVERIFY(elements);
    QVERIFY(elements->findItems("neointima", Qt::MatchExactly).isEmpty());
    const auto lumen = elements->findItems("lumen", Qt::MatchExactly);
    QCOMPARE(lumen.size(), 1);
    QCOMPARE(lumen[0]->checkState(1), Qt::Unchecked); // the scene opens with its cast hidden

    const auto converted = addOutput({ "vessel_000240.vtp" });
    QVERIFY2(converted.ExitCode == 0, converted.Output.c_str());
    QTRY_COMPARE_WITH_TIMEOUT(this->View()->GetNumberOfTimeSteps(), 2, 10000);
    QCOMPARE(this->ShownIndex(), 240LL);
    QCOMPARE(elements->findItems("neointima", Qt::MatchExactly).size(), 1);
    int neointima = 0;
    while (this->View()->GetElementName(neointima) != "neointima")
      ++neointima;
    QVERIFY(this->View()->GetElementVisible(neointima));
    auto* shown =
      vtkPolyData::SafeDownCast(this->View()->GetElementActor(neointima)->GetMapper()->GetInput());
    QVERIFY(shown && shown->GetNumberOfCells() > 0);
    follow->setChecked(false);
  }
};

QTEST_MAIN(TestViewerAppReload)
#include "TestViewerAppReload.moc"
