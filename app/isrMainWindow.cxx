#include "isrMainWindow.h"
#include "isrRangeSlider.h"

#include "vtkISRHeapPolicy.h"

#include "isrClipPanel.h"
#include "isrHeadless.h"
#include "isrHelp.h"
#include "isrSettingsDialog.h"
#include "isrTouchNavigation.h"

#include "vtkISRInteractorStyle.h"
#include "vtkISRResidencyPool.h"
#include "vtkISRSSAOPass.h"
#include "vtkISRScene.h"
#include "vtkISRSceneView.h"
#include "vtkISRScreenshot.h"
#include "vtkISRShadowCubePass.h"

#include "QVTKOpenGLNativeWidget.h"
#include "vtkCallbackCommand.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTimerLog.h"

#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QDateTime>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontMetrics>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QMimeData>
#include <QScreen>
#include <QSettings>
#include <QSlider>
#include <QStatusBar>

#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <algorithm>

#include <stdexcept>

namespace
{
constexpr int MaximumRecent = 8;
}

isrMainWindow::isrMainWindow(const vtkISRViewOptions& options, QWidget* parent)
  : QMainWindow(parent)
  , Options(options)
{
  this->LoadSettings();
  this->setWindowTitle("ISR Viewer");
  this->setAcceptDrops(true);
  // The view's size plus the panel and the timeline, but never larger than the screen (a window
  // wider than the screen hides the panel, and window managers do not always shrink it).
  QSize size(this->Options.Size[0] + 320, this->Options.Size[1] + 80);
  if (const QScreen* screen = QGuiApplication::primaryScreen())
    size = size.boundedTo(screen->availableGeometry().size());
  this->resize(size);

  this->RenderWidget = new QVTKOpenGLNativeWidget(this);
  this->Window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
  this->RenderWidget->setRenderWindow(this->Window);
  // One sample a pixel and FXAA: the passes (SSAO, shadow cube, cutoff layers) draw into
  // single-sampled images, so a multisampled window antialiased only the frames drawn without
  // them (and the cutoff layers would not be used); FXAA treats every frame alike, and costs a
  // software rasteriser less than 8x MSAA.
  this->Window->SetMultiSamples(0);
  this->Renderer->UseFXAAOn();
  this->RenderWidget->setMinimumSize(320, 240);
  this->Renderer->SetBackground(1.0, 1.0, 1.0);
  this->Window->AddRenderer(this->Renderer);
  this->Window->GetInteractor()->SetInteractorStyle(this->Style);
  this->SceneView->SetRenderer(this->Renderer);
  this->GPUTimes.Attach(this->Renderer);
  for (const auto& warning : this->SceneView->GetColorMapWarnings())
    qWarning("isr-viewer: %s", warning.c_str());
  for (const auto& file : this->Options.ColorMapFiles)
  {
    try
    {
      this->SceneView->LoadColorMapFile(file);
    }
    catch (const std::exception& error)
    {
      this->Error = QString::fromStdString(error.what());
      qWarning("isr-viewer: %s", error.what());
    }
  }
  this->Style->SetResetView([this] { this->SceneView->ResetCamera(); });
  this->Style->SetViewAlongAxis(
    [this](int axis, bool positive) { this->SceneView->ViewAlongAxis(axis, positive); });
  this->Touch = new isrTouchNavigation(this->RenderWidget, this->Style, this);

  this->Overlay->GetTextProperty()->SetFontSize(14);
  this->Overlay->GetTextProperty()->SetColor(0.2, 0.2, 0.2);
  this->Overlay->SetDisplayPosition(10, 10);
  this->Overlay->SetVisibility(this->Options.FrameTimes);
  this->Renderer->AddActor2D(this->Overlay);
  vtkNew<vtkCallbackCommand> start, end;
  start->SetClientData(this);
  start->SetCallback(
    [](vtkObject*, unsigned long, void* self, void*) { static_cast<isrMainWindow*>(self)->OnRenderStart(); });
  end->SetClientData(this);
  end->SetCallback(
    [](vtkObject*, unsigned long, void* self, void*) { static_cast<isrMainWindow*>(self)->OnRenderEnd(); });
  this->Window->AddObserver(vtkCommand::StartEvent, start);
  this->Window->AddObserver(vtkCommand::EndEvent, end);

  auto* central = new QWidget(this);
  auto* layout = new QVBoxLayout(central);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* row = new QHBoxLayout;
  row->addWidget(this->RenderWidget, 1);
  row->addWidget(this->BuildScenePanel());
  layout->addLayout(row, 1);
  layout->addWidget(this->BuildTimeline());
  this->setCentralWidget(central);
  this->BuildMenus();

  qApp->installEventFilter(this);
  this->UploadTimer = new QTimer(this);
  this->UploadTimer->setSingleShot(true);
  connect(this->UploadTimer, &QTimer::timeout, this, [this] { this->Render(); });
  // Prefetched data arrives on IO threads while the window is idle: look now and then.
  this->UploadPoll = new QTimer(this);
  connect(this->UploadPoll, &QTimer::timeout, this,
    [this]
    {
      if (this->SceneView->GetGPUPool() && this->SceneView->GetResidencyPool()->WantsFrame() &&
          !this->UploadTimer->isActive())
        this->Render();
    });
  this->UploadPoll->start(100);
  this->PlayTimer = new QTimer(this);
  connect(this->PlayTimer, &QTimer::timeout, this, [this] { this->StepBy(1); });
  this->IdleTrim = new QTimer(this);
  this->IdleTrim->setSingleShot(true);
  connect(this->IdleTrim, &QTimer::timeout, this, [] { vtkISRHeapPolicy::ReturnFreedMemory(); });
}

bool isrMainWindow::eventFilter(QObject* watched, QEvent* event)
{
  // The timeline's keys work wherever the focus is in this window, except in fields that edit
  // text or numbers and the cutoff slider (its arrows and Home/End move its handles). An application-wide
  // filter rather than QAction shortcuts: those need an active window, which a window manager grants and a
  // test under Xvfb cannot get.
  auto* widget = qobject_cast<QWidget*>(watched);
  if (event->type() != QEvent::KeyPress || !widget || widget->window() != this ||
      qobject_cast<QLineEdit*>(widget) || qobject_cast<QAbstractSpinBox*>(widget) ||
      qobject_cast<isrRangeSlider*>(widget) ||
      (qobject_cast<QAbstractSlider*>(widget) && widget != this->TimeSlider))
    return QMainWindow::eventFilter(watched, event);
  auto* key = static_cast<QKeyEvent*>(event);
  if (key->modifiers() & ~Qt::KeypadModifier)
    return QMainWindow::eventFilter(watched, event);
  switch (key->key())
  {
    case Qt::Key_Space:
      this->TogglePlay();
      return true;
    case Qt::Key_Right:
      this->StepBy(1);
      return true;
    case Qt::Key_Left:
      this->StepBy(-1);
      return true;
    case Qt::Key_Home:
      this->SetTimeStep(0);
      return true;
    case Qt::Key_End:
      this->SetTimeStep(-1);
      return true;
    default:
      return QMainWindow::eventFilter(watched, event);
  }
}

isrMainWindow::~isrMainWindow()
{
  qApp->removeEventFilter(this);
  this->RemoveProbeObservers();
  this->GPUTimes.Detach();
  this->SaveSettings();
}

void isrMainWindow::LoadSettings()
{
  QSettings settings;
  for (const auto& option : vtkISRViewOptions::Table())
  {
    const QString key = QString::fromStdString(option.Name);
    if (!option.Setting || !settings.contains(key))
      continue;
    // A stored value the table rejects (edited by hand, older version) keeps the default.
    const std::string error = this->Options.Set(option.Name, settings.value(key).toString().toStdString());
    if (!error.empty())
      qWarning("isr-viewer: ignoring setting %s: %s", option.Name.c_str(), error.c_str());
  }
  this->Recent = settings.value("recent-files").toStringList();
}

void isrMainWindow::SaveSettings()
{
  QSettings settings;
  for (const auto& option : vtkISRViewOptions::Table())
    if (option.Setting)
      settings.setValue(
        QString::fromStdString(option.Name), QString::fromStdString(option.Format(this->Options)));
  settings.setValue("recent-files", this->Recent);
}

void isrMainWindow::BuildMenus()
{
  QMenu* file = this->menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open..."), this, &isrMainWindow::OpenDialog, QKeySequence::Open);
  this->RecentMenu = file->addMenu(tr("Open &Recent"));
  file->addAction(tr("Open the &Demo Scene"), this, [this] { this->OpenScene(QString()); });
  this->AddReloadActions(file);
  file->addSeparator();
  file->addAction(
    tr("Save &Screenshot..."), this, [this] { this->SaveScreenshot(); }, QKeySequence(tr("Ctrl+P")));
  file->addAction(
    tr("Export &Animation..."), this, &isrMainWindow::ShowExportDialog, QKeySequence(tr("Ctrl+E")));
  file->addAction(tr("Se&ttings..."), this, &isrMainWindow::ShowSettingsDialog);
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);
  this->UpdateRecentMenu();

  QMenu* view = this->menuBar()->addMenu(tr("&View"));
  view->addAction(
    tr("&Reset View"), this,
    [this]
    {
      this->SceneView->ResetCamera();
      this->Render();
    },
    QKeySequence(tr("R")));
  for (int axis = 0; axis < 3; ++axis)
  {
    const QString name = QString("XYZ"[axis]);
    view->addAction(tr("Look Along +%1").arg(name), this,
      [this, axis]
      {
        this->SceneView->ViewAlongAxis(axis, true);
        this->Render();
      });
    view->addAction(tr("Look Along -%1").arg(name), this,
      [this, axis]
      {
        this->SceneView->ViewAlongAxis(axis, false);
        this->Render();
      });
  }
  view->addSeparator();
  // View > Clip Planes: a dock with the planes (isrClipPanel), hidden until asked for.
  auto* clipDock = new QDockWidget(tr("Clip Planes"), this);
  clipDock->setObjectName("clipDock");
  this->ClipPanel = new isrClipPanel(
    this->SceneView, [this] { this->Render(); }, clipDock);
  this->ClipPanel->SetInteractor(this->Window->GetInteractor());
  clipDock->setWidget(this->ClipPanel);
  this->addDockWidget(Qt::RightDockWidgetArea, clipDock);
  clipDock->hide();
  QAction* clip = clipDock->toggleViewAction();
  clip->setText(tr("&Clip Planes"));
  clip->setShortcut(QKeySequence(tr("Ctrl+K")));
  view->addAction(clip);
  this->OverlayAction = view->addAction(tr("&Frame Times"));
  this->OverlayAction->setCheckable(true);
  this->OverlayAction->setChecked(this->Options.FrameTimes);
  connect(this->OverlayAction, &QAction::toggled, this,
    [this](bool on)
    {
      this->Options.FrameTimes = on;
      this->Overlay->SetVisibility(on);
      this->Render();
    });
  this->AddAnnotationActions(view);
  this->SetUpProbe(view);

  isrHelp::AddTo(this->menuBar()->addMenu(tr("&Help")), this);
}

QWidget* isrMainWindow::BuildTimeline()
{
  auto* bar = new QWidget(this);
  auto* layout = new QHBoxLayout(bar);
  auto button = [&](const QString& text, const QString& tip, auto slot)
  {
    auto* b = new QToolButton(bar);
    b->setText(text);
    b->setToolTip(tip);
    connect(b, &QToolButton::clicked, this, slot);
    layout->addWidget(b);
    return b;
  };
  button("|<", tr("First time step (Home)"), [this] { this->SetTimeStep(0); });
  button("<", tr("Step back (Left)"), [this] { this->StepBy(-1); });
  this->PlayButton = button(tr("Pause"), tr("Play or pause (Space)"), [this] { this->TogglePlay(); });
  // As wide as its wider label, so that the slider keeps its width when playback starts.
  this->PlayButton->setFixedWidth(this->PlayButton->sizeHint().width());
  this->PlayButton->setText(tr("Play"));
  this->PlayButton->setFixedWidth(std::max(this->PlayButton->width(), this->PlayButton->sizeHint().width()));
  button(">", tr("Step forward (Right)"), [this] { this->StepBy(1); });
  button(">|", tr("Last time step (End)"), [this] { this->SetTimeStep(-1); });
  this->TimeSlider = new QSlider(Qt::Horizontal, bar);
  this->TimeSlider->setFocusPolicy(Qt::NoFocus);
  layout->addWidget(this->TimeSlider, 1);
  connect(this->TimeSlider, &QSlider::valueChanged, this, [this](int value) { this->SetTimeStep(value); });
  this->SpeedBox = new QDoubleSpinBox(bar);
  this->SpeedBox->setRange(0.5, 60.0);
  this->SpeedBox->setValue(10.0);
  this->SpeedBox->setSuffix(tr(" steps/s"));
  this->SpeedBox->setToolTip(tr("Playback speed"));
  connect(this->SpeedBox, QOverload<double>::of(&QDoubleSpinBox::valueChanged), this,
    [this](double speed) { this->PlayTimer->setInterval(static_cast<int>(1000.0 / speed)); });
  layout->addWidget(this->SpeedBox);
  this->TimeLabel = new QLabel(bar);
  this->TimeLabel->setFixedWidth(170); // FitTimeLabel() once a scene is open
  layout->addWidget(this->TimeLabel);

  return bar;
}

bool isrMainWindow::OpenScene(const QString& path, bool showErrors)
{
  try
  {
    const std::string file = path.isEmpty() ? isrHeadless::DemoScene() : path.toStdString();
    this->SceneView->SetReaderSettings(
      this->Options.CacheBudgetMB, this->Options.PrefetchWindow, this->Options.IOThreads);
    this->ApplyResidencySettings();
    this->SceneView->Open(file);
    this->PlayTimer->stop();
    this->PlayButton->setText(tr("Play"));
    this->FrameTimes.Clear();
    this->GPUTimes.Clear();
    // The command line's picture applies to the scene it names; a later Open starts plain.
    this->SceneView->Apply(this->Options);
    this->Options.HasCamera = false;
    this->Options.HasCutoff = false;
    this->Options.HasTimeStepIndex = false;
    this->Options.HasStep = false;
    this->Options.Attribute.clear();
    this->Options.Variant.clear();
    this->Options.ClipPlanes.clear(); // planes are in the scene's coordinates
    this->Options.Unclipped.clear();
    this->PopulateScenePanel();
    this->ClipPanel->Refresh();
    this->SetFollow(this->Options.Follow); // the new scene's file
    if (!path.isEmpty())
      this->AddRecent(QFileInfo(path).absoluteFilePath());
    this->setWindowTitle(QString("ISR Viewer - %1").arg(QString::fromStdString(file)));
    this->Error.clear();
    this->statusBar()->showMessage(tr("Opened %1").arg(QString::fromStdString(file)), 5000);
    this->RangeNote.clear(); // a note on the new scene's colours replaces "Opened"
    this->Render();
    return true;
  }
  catch (const std::exception& error)
  {
    this->Error = QString::fromStdString(error.what());
    qWarning("isr-viewer: %s", error.what());
    if (showErrors)
      QMessageBox::critical(this, tr("Cannot open the scene"), this->Error);
    return false;
  }
}

void isrMainWindow::OpenDialog()
{
  const QString path = QFileDialog::getOpenFileName(this, tr("Open an ISR scene"),
    this->Recent.isEmpty() ? QString() : QFileInfo(this->Recent.front()).absolutePath(),
    tr("ISR scenes (*.isr);;All files (*)"));
  if (!path.isEmpty())
    this->OpenScene(path);
}

void isrMainWindow::AddRecent(const QString& path)
{
  this->Recent.removeAll(path);
  this->Recent.prepend(path);
  while (this->Recent.size() > MaximumRecent)
    this->Recent.removeLast();
  this->UpdateRecentMenu();
}

void isrMainWindow::UpdateRecentMenu()
{
  this->RecentMenu->clear();
  for (const QString& path : this->Recent)
    this->RecentMenu->addAction(path, this, [this, path] { this->OpenScene(path); });
  this->RecentMenu->setEnabled(!this->Recent.isEmpty());
}

void isrMainWindow::dragEnterEvent(QDragEnterEvent* event)
{
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile() && url.toLocalFile().endsWith(".isr"))
    {
      event->acceptProposedAction();
      return;
    }
}

void isrMainWindow::dropEvent(QDropEvent* event)
{
  for (const QUrl& url : event->mimeData()->urls())
    if (url.isLocalFile() && url.toLocalFile().endsWith(".isr"))
    {
      this->OpenScene(url.toLocalFile());
      event->acceptProposedAction();
      return;
    }
}

void isrMainWindow::SetTimeStep(int timeStep)
{
  const int count = this->SceneView->GetNumberOfTimeSteps();
  if (count == 0)
    return;
  this->SceneView->SetTimeStep(timeStep);
  const int shown = this->SceneView->GetTimeStep();
  if (this->TimeSlider->value() != shown)
  {
    const QSignalBlocker blocker(this->TimeSlider);
    this->TimeSlider->setValue(shown);
  }
  this->UpdateTimeLabel();
  if (this->SceneView->GetRangeMode() == vtkISRSceneView::RangeMode::Current)
    this->UpdateCutoffSlider();
  this->Render();
}

void isrMainWindow::StepBy(int delta)
{
  const int count = this->SceneView->GetNumberOfTimeSteps();
  if (count == 0)
    return;
  // Playing wraps around; stepping by hand stops at the ends.
  int next = this->SceneView->GetTimeStep() + delta;
  if (this->PlayTimer->isActive())
    next = (next % count + count) % count;
  this->SetTimeStep(std::min(std::max(next, 0), count - 1));
}

void isrMainWindow::TogglePlay()
{
  if (this->PlayTimer->isActive())
  {
    this->PlayTimer->stop();
    this->PlayButton->setText(tr("Play"));
  }
  else
  {
    this->PlayTimer->start(static_cast<int>(1000.0 / this->SpeedBox->value()));
    this->PlayButton->setText(tr("Pause"));
  }
}

QString isrMainWindow::TimeLabelText(int step) const
{
  const auto* scene = this->SceneView->GetScene();
  const QString unit = scene ? QString::fromStdString(scene->TimeUnit) : QString();
  return tr("step %1/%2  t = %3 %4")
    .arg(step + 1)
    .arg(this->SceneView->GetNumberOfTimeSteps())
    .arg(this->SceneView->GetTime(step), 0, 'g', 4)
    .arg(unit);
}

void isrMainWindow::FitTimeLabel()
{
  // As wide as the widest label of the scene's steps, so that the slider beside it keeps its
  // width while stepping and playing.
  const QFontMetrics metrics(this->TimeLabel->font());
  int widest = 0;
  for (int step = 0; step < this->SceneView->GetNumberOfTimeSteps(); ++step)
    widest = std::max(widest, metrics.horizontalAdvance(this->TimeLabelText(step)));
  this->TimeLabel->setFixedWidth(std::max(170, widest + 2 * this->TimeLabel->margin() + 8));
}

void isrMainWindow::UpdateTimeLabel()
{
  this->TimeLabel->setText(this->TimeLabelText(this->SceneView->GetTimeStep()));
}

void isrMainWindow::Render()
{
  this->SceneView->Update();
  if (!this->SceneView->GetErrors().empty())
  {
    this->statusBar()->showMessage(QString::fromStdString(this->SceneView->GetErrors().back()));
    this->SceneView->ClearErrors();
  }
  const QString note = QString::fromStdString(this->SceneView->GetColorRangeNote());
  if (note != this->RangeNote)
  {
    this->RangeNote = note;
    if (note.isEmpty())
      this->statusBar()->clearMessage();
    else
      this->statusBar()->showMessage(note);
  }
  std::string summary = this->FrameTimes.Summary();
  if (this->GPUTimes.IsSupported() && this->GPUTimes.GetTimes().GetCount() > 0)
    summary += "   GPU p50 " + vtkISRFrameTimes::Format(this->GPUTimes.GetTimes().GetPercentile(50)) +
               " p99 " + vtkISRFrameTimes::Format(this->GPUTimes.GetTimes().GetPercentile(99));
  this->Overlay->SetInput(summary.c_str());
  this->Window->Render();
}

void isrMainWindow::OnRenderStart()
{
  this->RenderStartSeconds = vtkTimerLog::GetUniversalTime();
}

void isrMainWindow::OnRenderEnd()
{
  this->FrameTimes.Add(1000.0 * (vtkTimerLog::GetUniversalTime() - this->RenderStartSeconds));
  this->IdleTrim->start(2000);
  this->ProbeAfterFrame();
  // The window renders on demand; the pool's uploads need frames to progress (and the full
  // meshes to replace the proxies), so it gets them while it has work.
  if (this->SceneView->GetGPUPool() && this->SceneView->GetResidencyPool()->WantsFrame())
    this->UploadTimer->start(0);
}

void isrMainWindow::ApplyResidencySettings()
{
  this->SceneView->SetGPUPool(this->Options.GPUPool);
  this->SceneView->GetResidencyPool()->SetFrameBudgetBytes(
    static_cast<std::uint64_t>(this->Options.UploadBudgetMB * 1024.0 * 1024.0));
  this->SceneView->GetResidencyPool()->SetWindow(this->Options.PrefetchWindow);
}

void isrMainWindow::SaveScreenshot(const QString& requested)
{
  QString path = requested;
  if (path.isEmpty())
  {
    QFileDialog dialog(this, tr("Save a screenshot"),
      QString("isr-%1.png").arg(QDateTime::currentDateTime().toString("yyyyMMdd-hhmmss")),
      tr("Images (*.png *.jpg *.jpeg)"));
    dialog.setAcceptMode(QFileDialog::AcceptSave);
    dialog.setDefaultSuffix("png"); // a name typed without an extension is a PNG
    if (dialog.exec() == QDialog::Accepted && !dialog.selectedFiles().isEmpty())
      path = dialog.selectedFiles().first();
  }
  if (path.isEmpty())
    return;
  if (const std::string error = vtkISRScreenshot::CheckName(path.toStdString()); !error.empty())
  {
    QMessageBox::critical(this, tr("Cannot save the screenshot"), QString::fromStdString(error));
    return;
  }
  this->SceneView->Update();
  // A saved image is a figure: the frame-time overlay is for the screen only.
  const bool overlay = this->Overlay->GetVisibility();
  this->Overlay->SetVisibility(false);
  const bool written = vtkISRScreenshot::Write(this->Window, path.toStdString());
  this->Overlay->SetVisibility(overlay);
  if (!written)
    QMessageBox::critical(this, tr("Cannot save the screenshot"), tr("%1: cannot write the image").arg(path));
  else
    this->statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
}

void isrMainWindow::ShowSettingsDialog()
{
  isrSettingsDialog dialog(this->Options, this);
  if (dialog.exec() != QDialog::Accepted)
    return;
  this->Options = dialog.GetOptions();
  this->SaveSettings();
  this->SceneView->ApplyPassSettings(this->Options);
  this->SceneView->SetTimeLabel(this->Options.TimeLabel);
  this->SceneView->SetTimeFormat(this->Options.TimeFormat);
  this->ApplyResidencySettings();
  this->statusBar()->showMessage(tr("Cache and thread settings apply to the next scene opened"), 5000);
  this->PopulateScenePanel();
  this->Render();
}
