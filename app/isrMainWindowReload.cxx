// isrMainWindow: File > Reload and File > Follow the Scene File (--follow): the scene file read
// again when a conversion changed it, the view kept (vtkISRSceneView::Reload).
#include "isrClipPanel.h"
#include "isrMainWindow.h"

#include "vtkISRSceneView.h"

#include <QAction>
#include <QFileInfo>
#include <QFileSystemWatcher>
#include <QMenu>
#include <QMessageBox>
#include <QStatusBar>
#include <QTimer>

namespace
{
/// A conversion replaces the scene file by a rename when it is complete: a file system event
/// comes for the folder and for the file, sometimes several; one reload follows the last.
constexpr int SettleMilliseconds = 300;
}

void isrMainWindow::AddReloadActions(QMenu* file)
{
  file->addAction(
    tr("&Reload"), this, [this] { this->ReloadScene(false); }, QKeySequence(Qt::Key_F5));
  this->FollowAction = file->addAction(tr("&Follow the Scene File"));
  this->FollowAction->setCheckable(true);
  this->FollowAction->setToolTip(
    tr("Reload when the scene file changes, showing the newest step when the last was shown"));
  this->FollowAction->setChecked(this->Options.Follow);
  connect(this->FollowAction, &QAction::toggled, this, &isrMainWindow::SetFollow);
  this->ReloadTimer = new QTimer(this);
  this->ReloadTimer->setSingleShot(true);
  this->ReloadTimer->setInterval(SettleMilliseconds);
  connect(this->ReloadTimer, &QTimer::timeout, this, [this] { this->ReloadIfChanged(); });
  this->Watcher = new QFileSystemWatcher(this);
  connect(
    this->Watcher, &QFileSystemWatcher::fileChanged, this->ReloadTimer, QOverload<>::of(&QTimer::start));
  connect(
    this->Watcher, &QFileSystemWatcher::directoryChanged, this->ReloadTimer, QOverload<>::of(&QTimer::start));
}

bool isrMainWindow::ReloadScene(bool following)
{
  if (!this->SceneView->IsOpen())
    return false;
  const QString file = QString::fromStdString(this->SceneView->GetFileName());
  try
  {
    const int added = this->SceneView->Reload(following);
    this->PopulateScenePanel();
    this->ClipPanel->Refresh();
    this->RememberSceneFile();
    const int steps = this->SceneView->GetNumberOfTimeSteps();
    this->statusBar()->showMessage(
      added > 0 ? tr("Reloaded %1: %2 time steps, %3 new").arg(file).arg(steps).arg(added)
                : tr("Reloaded %1: %2 time steps").arg(file).arg(steps),
      5000);
    this->Render();
    return true;
  }
  catch (const std::exception& error)
  {
    this->Error = QString::fromStdString(error.what());
    if (following)
      this->statusBar()->showMessage(tr("Not reloaded: %1").arg(this->Error));
    else
      QMessageBox::warning(this, tr("Reload"), this->Error);
    return false;
  }
}

void isrMainWindow::SetFollow(bool on)
{
  this->Options.Follow = on;
  if (this->FollowAction && this->FollowAction->isChecked() != on)
    this->FollowAction->setChecked(on);
  if (!this->Watcher->files().isEmpty())
    this->Watcher->removePaths(this->Watcher->files());
  if (!this->Watcher->directories().isEmpty())
    this->Watcher->removePaths(this->Watcher->directories());
  if (on && this->SceneView->IsOpen())
  {
    const QFileInfo scene(QString::fromStdString(this->SceneView->GetFileName()));
    // The folder too: a rename onto the file ends the watch of the old one.
    this->Watcher->addPath(scene.absolutePath());
    this->Watcher->addPath(scene.absoluteFilePath());
    this->RememberSceneFile();
  }
}

void isrMainWindow::RememberSceneFile()
{
  const QFileInfo scene(QString::fromStdString(this->SceneView->GetFileName()));
  this->WatchedTime = scene.lastModified();
  this->WatchedSize = scene.size();
  this->WatchedInode = scene.exists() ? scene.metadataChangeTime() : QDateTime();
}

void isrMainWindow::ReloadIfChanged()
{
  if (!this->Options.Follow || !this->SceneView->IsOpen())
    return;
  const QFileInfo scene(QString::fromStdString(this->SceneView->GetFileName()));
  // Other files of the folder change while a conversion writes; the scene file last.
  const bool changed =
    scene.exists() && (scene.lastModified() != this->WatchedTime || scene.size() != this->WatchedSize ||
                        scene.metadataChangeTime() != this->WatchedInode);
  if (!this->Watcher->files().contains(scene.absoluteFilePath()) && scene.exists())
    this->Watcher->addPath(scene.absoluteFilePath());
  if (changed)
    this->ReloadScene(true);
}
