// isrMainWindow: the probe under the cursor (vtkISRSceneView::Probe), in the status bar and,
// with View > Probe Label, beside the cursor; pinned points (View > Point History) and the
// vessel's quantities (View > Quantities).
#include "isrMainWindow.h"

#include "isrHistoryPanel.h"
#include "isrQuantitiesPanel.h"

#include "vtkISRInteractorStyle.h"
#include "vtkISRSceneView.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkISRSceneReader.h"
#include "vtkInteractorStyle.h"
#include "vtkMath.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"

#include <QAction>
#include <QDockWidget>
#include <QLabel>
#include <QMenu>
#include <QStatusBar>
#include <QThread>
#include <QTimer>

namespace
{
/// How long the cursor rests before it is probed: a scan of the shown meshes per pause, not per
/// mouse event.
constexpr int ProbeDelayMs = 40;
/// How soon, and how often, a probe is tried again while the step's files are being read.
constexpr int ProbeRetryMs = 100;
constexpr int ProbeRetryLimit = 30;
}

void isrMainWindow::SetUpProbe(QMenu* view)
{
  this->ProbeStatus = new QLabel(this);
  this->ProbeStatus->setObjectName("probe");
  this->statusBar()->addPermanentWidget(this->ProbeStatus);
  this->ProbeTimer = new QTimer(this);
  this->ProbeTimer->setSingleShot(true);
  connect(this->ProbeTimer, &QTimer::timeout, this, &isrMainWindow::UpdateProbe);
  this->ProbeLabelAction = view->addAction(tr("&Probe Label"));
  this->ProbeLabelAction->setCheckable(true);
  connect(this->ProbeLabelAction, &QAction::toggled, this, &isrMainWindow::UpdateProbe);

  this->ProbeLabel->GetTextProperty()->SetFontSize(13);
  this->ProbeLabel->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  this->ProbeLabel->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 1.0);
  this->ProbeLabel->GetTextProperty()->SetBackgroundOpacity(0.8);
  this->ProbeLabel->GetTextProperty()->SetFrame(true);
  this->ProbeLabel->GetTextProperty()->SetFrameColor(0.5, 0.5, 0.5);
  this->ProbeLabel->SetVisibility(false);
  this->Renderer->AddActor2D(this->ProbeLabel);

  vtkNew<vtkCallbackCommand> moved;
  moved->SetClientData(this);
  moved->SetCallback(
    [](vtkObject* caller, unsigned long event, void* self, void*)
    {
      auto* window = static_cast<isrMainWindow*>(self);
      auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
      window->ProbeInside = event == vtkCommand::MouseMoveEvent;
      window->ProbeX = interactor->GetEventPosition()[0];
      window->ProbeY = interactor->GetEventPosition()[1];
      window->ProbeRetries = 0;
      window->ProbeTimer->start(ProbeDelayMs);
    });
  // The observers hold this window as client data: removed in its destructor (RemoveProbeObservers).
  this->ProbeObservers.push_back(
    this->Window->GetInteractor()->AddObserver(vtkCommand::MouseMoveEvent, moved));
  this->ProbeObservers.push_back(this->Window->GetInteractor()->AddObserver(vtkCommand::LeaveEvent, moved));
  this->SetUpPins(view);
  this->SetUpQuantities(view);
}

QAction* isrMainWindow::AddPanelDock(
  QMenu* view, QDockWidget* dock, QWidget* panel, const QKeySequence& shortcut)
{
  dock->setWidget(panel);
  this->addDockWidget(Qt::RightDockWidgetArea, dock);
  dock->hide();
  QAction* show = dock->toggleViewAction();
  show->setShortcut(shortcut);
  view->addAction(show);
  return show;
}

void isrMainWindow::SetUpQuantities(QMenu* view)
{
  // View > Quantities: the vessel's quantities over time, measured while the dock is shown.
  auto* dock = new QDockWidget(tr("Quantities"), this);
  dock->setObjectName("quantitiesDock");
  this->Quantities = new isrQuantitiesPanel(dock);
  QAction* show = this->AddPanelDock(view, dock, this->Quantities, QKeySequence(tr("Ctrl+M")));
  show->setObjectName("showQuantities");
  // Its source before it first shows, so that showing it measures the scene in view.
  connect(show, &QAction::triggered, this, &isrMainWindow::UpdateAnalysisSources);
}

void isrMainWindow::SetUpPins(QMenu* view)
{
  // View > Point History: a dock with the pins' plot, shown when the first point is pinned.
  auto* dock = new QDockWidget(tr("Point History"), this);
  dock->setObjectName("historyDock");
  this->History = new isrHistoryPanel(dock);
  this->AddPanelDock(view, dock, this->History, QKeySequence(tr("Ctrl+H")));
  connect(this->History, &isrHistoryPanel::PinsChanged, this, &isrMainWindow::UpdatePinMarkers);

  // Ctrl+click pins the point under the cursor; before the style, which would start a rotation.
  vtkNew<vtkCallbackCommand> press;
  press->SetClientData(this);
  press->SetCallback(
    [](vtkObject* caller, unsigned long, void* self, void*)
    {
      auto* window = static_cast<isrMainWindow*>(self);
      auto* interactor = static_cast<vtkRenderWindowInteractor*>(caller);
      if (!interactor->GetControlKey())
        return;
      window->PinAt(interactor->GetEventPosition()[0], interactor->GetEventPosition()[1]);
      window->PinCommand->SetAbortFlag(1);
    });
  this->PinCommand = press;
  this->ProbeObservers.push_back(
    this->Window->GetInteractor()->AddObserver(vtkCommand::LeftButtonPressEvent, press, 1.0f));
}

void isrMainWindow::RemoveProbeObservers()
{
  for (const unsigned long tag : this->ProbeObservers)
    this->Window->GetInteractor()->RemoveObserver(tag);
  this->ProbeObservers.clear();
}

vtkISRSceneView::ProbeResult isrMainWindow::ProbeAt(int x, int y, int& pin)
{
  pin = -1;
  std::array<double, 3> drawn;
  double tolerance = 0.0;
  if (this->SceneView->DrawnPoint(x, y, drawn, &tolerance))
  {
    const auto& pins = this->History->GetPins();
    for (std::size_t p = 0; p < pins.size() && p < this->PinMarkers.size(); ++p)
      if (std::sqrt(vtkMath::Distance2BetweenPoints(drawn.data(), pins[p].Point.data())) <=
          this->PinMarkerRadius + tolerance)
      {
        pin = static_cast<int>(p);
        return this->SceneView->ProbePoint(pins[p].Point);
      }
  }
  return this->SceneView->Probe(x, y);
}

bool isrMainWindow::PinAt(int x, int y)
{
  int onPin = -1;
  auto result = this->ProbeAt(x, y, onPin);
  // The step's full meshes are being read (the pool shows proxies): wait for them, up to a second.
  for (int tries = 0; result.Pending && tries < 100; ++tries)
  {
    QThread::msleep(10);
    result = this->ProbeAt(x, y, onPin);
  }
  if (!result.Found || onPin >= 0)
    return false; // nothing there, or a pin's marker: that point is pinned already
  this->UpdateAnalysisSources();
  this->History->AddPin(result.Position, result.Element);
  this->History->parentWidget()->show();
  return true;
}

void isrMainWindow::UpdateAnalysisSources()
{
  const vtkISRScene* scene = this->SceneView->GetScene();
  const int variant = scene ? std::max(0, scene->FindVariant(this->SceneView->GetVariant())) : 0;
  const auto cache = scene ? this->SceneView->GetReader()->GetCache() : nullptr;
  this->History->SetSource(scene, cache, variant, this->SceneView->GetAttribute());
  this->Quantities->SetSource(scene, cache, variant);
  if (scene)
  {
    const double now = this->SceneView->GetTime(this->SceneView->GetTimeStep());
    this->History->SetCurrentTime(now);
    this->Quantities->SetCurrentTime(now);
  }
}

void isrMainWindow::UpdatePinMarkers()
{
  for (const auto& marker : this->PinMarkers)
    this->Renderer->RemoveActor(marker);
  this->PinMarkers.clear();
  const vtkISRScene* scene = this->SceneView->GetScene();
  if (!scene)
    return;
  // A marker's size is the scene's: 0.6 % of its diagonal.
  const auto bounds = scene->GetSeriesBounds();
  const double diagonal = std::sqrt(std::pow(bounds[1] - bounds[0], 2) + std::pow(bounds[3] - bounds[2], 2) +
                                    std::pow(bounds[5] - bounds[4], 2));
  this->PinMarkerRadius = 0.006 * diagonal;
  for (const auto& pin : this->History->GetPins())
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(pin.Point.data());
    sphere->SetRadius(this->PinMarkerRadius);
    sphere->SetThetaResolution(16);
    sphere->SetPhiResolution(12);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    auto marker = vtkSmartPointer<vtkActor>::New();
    marker->SetMapper(mapper);
    marker->GetProperty()->SetColor(pin.Color.redF(), pin.Color.greenF(), pin.Color.blueF());
    this->Renderer->AddActor(marker);
    this->PinMarkers.push_back(marker);
  }
  this->Render();
}

void isrMainWindow::UpdateProbe()
{
  vtkISRSceneView::ProbeResult result;
  // While the view is dragged or zoomed the cursor stays on the same point of the model: the
  // probe waits for the hand to rest.
  const bool interacting = this->Style->GetState() != VTKIS_NONE;
  if (this->ProbeInside && !interacting && this->SceneView->IsOpen())
  {
    int onPin = -1; // over a pin's marker: the pinned point
    result = this->ProbeAt(this->ProbeX, this->ProbeY, onPin);
    // Asked again while the step's files are read; a file that cannot be read would keep it
    // pending, so after a while the probe gives up until the cursor moves or the step changes.
    if (result.Pending && ++this->ProbeRetries <= ProbeRetryLimit)
    {
      this->ProbeTimer->start(ProbeRetryMs);
      return;
    }
  }
  else if (interacting)
  {
    this->ProbeTimer->start(ProbeRetryMs);
    return;
  }
  const std::string text = this->SceneView->DescribeProbe(result);
  this->ProbeStatus->setText(QString::fromStdString(text));
  const bool label = this->ProbeLabelAction->isChecked() && !text.empty();
  const bool changed = label != static_cast<bool>(this->ProbeLabel->GetVisibility()) ||
                       (label && text != this->ProbeLabel->GetInput());
  if (!changed)
    return;
  this->ProbeLabel->SetInput(text.c_str());
  // Above and right of the cursor, kept inside the view.
  const int* size = this->Renderer->GetSize();
  double box[4];
  this->ProbeLabel->GetBoundingBox(this->Renderer, box);
  const int width = static_cast<int>(box[1] - box[0]), height = static_cast<int>(box[3] - box[2]);
  const int x = std::min(this->ProbeX + 14, std::max(0, size[0] - width - 4));
  const int y = std::min(this->ProbeY + 14, std::max(0, size[1] - height - 4));
  this->ProbeLabel->SetDisplayPosition(x, y);
  this->ProbeLabel->SetVisibility(label);
  this->Render();
}

void isrMainWindow::ProbeAfterFrame()
{
  // After the frame, not inside its end event: the history may render its plot and the markers.
  QTimer::singleShot(0, this, &isrMainWindow::UpdateAnalysisSources);
  // The step or the view changed under a resting cursor: what it points at may have too.
  if (this->ProbeInside && !this->ProbeTimer->isActive())
  {
    this->ProbeRetries = 0;
    this->ProbeTimer->start(ProbeDelayMs);
  }
}
