// isrMainWindow: what figures and movies carry (View > Time Label, Title, Legend) and File > Export
// Animation, the frames drawn offscreen at any size by a second view of the same scene, with a
// progress dialog that can cancel.
#include "isrExportDialog.h"
#include "isrMainWindow.h"

#include "vtkISRAnimationExport.h"
#include "vtkISRFrameOutput.h"
#include "vtkISRScene.h"
#include "vtkISRSceneView.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QFileInfo>
#include <QInputDialog>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QProgressDialog>
#include <QStatusBar>

#include <stdexcept>

namespace
{
std::vector<long long> IndicesOf(const vtkISRSceneView* view)
{
  std::vector<long long> indices;
  if (const vtkISRScene* scene = view->GetScene())
    for (const auto& step : scene->TimeSteps)
      indices.push_back(step.Index);
  return indices;
}

}

void isrMainWindow::AddAnnotationActions(QMenu* view)
{
  view->addSeparator();
  QAction* time = view->addAction(tr("&Time Label"));
  time->setObjectName("timeLabelAction");
  time->setCheckable(true);
  time->setChecked(this->Options.TimeLabel);
  connect(time, &QAction::toggled, this,
    [this](bool on)
    {
      this->Options.TimeLabel = on;
      this->SceneView->SetTimeLabel(on);
      this->Render();
    });
  view->addAction(tr("T&itle..."), this,
    [this]
    {
      bool accepted = false;
      const QString title = QInputDialog::getText(this, tr("Title"), tr("A title at the top of the view:"),
        QLineEdit::Normal, QString::fromStdString(this->SceneView->GetTitle()), &accepted);
      if (!accepted)
        return;
      this->SceneView->SetTitle(title.trimmed().toStdString());
      this->Render();
    });
  QMenu* legend = view->addMenu(tr("&Legend"));
  auto* places = new QActionGroup(legend);
  const QStringList names = QString(vtkISRViewOptions::Find("legend")->Schema->Choices).split(',');
  for (const QString& name : names)
  {
    QAction* place = legend->addAction(name);
    place->setObjectName("legend:" + name);
    place->setCheckable(true);
    place->setChecked(QString::fromStdString(this->Options.Legend) == name);
    places->addAction(place);
    connect(place, &QAction::triggered, this,
      [this, name]
      {
        this->Options.Legend = name.toStdString();
        this->SceneView->SetLegend(name.toStdString());
        this->SceneView->ResetCamera(); // the model is fitted beside the legend's new place
        this->Render();
      });
  }
}

void isrMainWindow::ShowExportDialog()
{
  if (!this->SceneView->IsOpen())
    return;
  isrExportDialog::Request initial;
  initial.Path =
    QFileInfo(QString::fromStdString(this->SceneView->GetFileName())).absolutePath() + "/isr.mp4";
  initial.FramesPerSecond = this->Options.FramesPerSecond;
  const int* size = this->Renderer->GetSize();
  initial.Width = std::max(16, size[0] - size[0] % 2);
  initial.Height = std::max(16, size[1] - size[1] % 2);
  QStringList labels;
  for (int step = 0; step < this->SceneView->GetNumberOfTimeSteps(); ++step)
    labels << this->TimeLabelText(step);
  isrExportDialog dialog(initial, IndicesOf(this->SceneView), labels, this);
  if (dialog.exec() == QDialog::Accepted)
    this->ExportAnimation(dialog.GetRequest());
}

QString isrMainWindow::ExportAnimation(const isrExportDialog::Request& request)
{
  const std::vector<long long> indices = IndicesOf(this->SceneView);
  QString error = isrExportDialog::Check(request, indices);
  bool cancelled = false;
  if (error.isEmpty())
  {
    try
    {
      const auto frames = vtkISRAnimationPlan::Frames(indices, request.Range, request.Orbit);
      // A second view of the scene on an offscreen window of the requested size: the window's own
      // view keeps its size and its frame-time overlay, neither of which belongs in a movie.
      vtkNew<vtkRenderWindow> window;
      window->SetOffScreenRendering(1);
      window->SetMultiSamples(0);
      window->SetAlphaBitPlanes(request.Transparent ? 1 : 0);
      window->SetSize(request.Width, request.Height);
      vtkNew<vtkRenderer> renderer;
      window->AddRenderer(renderer);
      vtkNew<vtkISRSceneView> view;
      view->SetRenderer(renderer);
      view->SetReaderSettings(
        this->Options.CacheBudgetMB, this->Options.PrefetchWindow, this->Options.IOThreads);
      view->SetGPUPool(this->Options.GPUPool);
      view->Open(this->SceneView->GetFileName());
      view->CopyPresentation(this->SceneView);
      renderer->SetBackgroundAlpha(request.Transparent ? 0.0 : 1.0);
      auto output = vtkISRFrameOutput::Open(isrExportDialog::OutputSettings(request));
      QProgressDialog progress(
        tr("Exporting %1").arg(request.Path), tr("Cancel"), 0, static_cast<int>(frames.size()), this);
      progress.setObjectName("exportProgress");
      progress.setWindowModality(Qt::WindowModal);
      progress.setMinimumDuration(0);
      progress.setValue(0);
      const std::string result =
        vtkISRAnimationExport::Run(view, window, frames, *output, request.Transparent,
          [&progress](int done, int)
          {
            progress.setValue(done);
            QApplication::processEvents();
            return !progress.wasCanceled();
          });
      cancelled = result == "cancelled";
      if (!result.empty())
        error = QString::fromStdString(result);
      else
        output->Commit();
    }
    catch (const std::exception& failure)
    {
      error = QString::fromStdString(failure.what());
    }
  }
  this->Render();
  if (cancelled)
    this->statusBar()->showMessage(tr("Export cancelled: nothing was written"), 5000);
  else if (!error.isEmpty())
    QMessageBox::critical(this, tr("Cannot export the animation"), error);
  else
    this->statusBar()->showMessage(tr("Exported %1").arg(request.Path), 5000);
  return cancelled ? QString("cancelled") : error;
}
