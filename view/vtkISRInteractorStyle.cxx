#include "vtkISRInteractorStyle.h"

#include "vtkCallbackCommand.h"
#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkRenderWindow.h"
#include "vtkRenderWindowInteractor.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"

#include <cmath>

vtkStandardNewMacro(vtkISRInteractorStyle);

namespace
{
/// Depth values at or above this are the cleared background.
constexpr double BackgroundDepth = 1.0 - 1e-6;
}

vtkISRInteractorStyle::vtkISRInteractorStyle() = default;

vtkISRInteractorStyle::~vtkISRInteractorStyle()
{
  this->SetInteractor(nullptr);
}

void vtkISRInteractorStyle::SetInteractor(vtkRenderWindowInteractor* interactor)
{
  if (this->Interactor && this->Interactor->GetRenderWindow() && this->RenderObserver)
    this->Interactor->GetRenderWindow()->RemoveObserver(this->RenderObserver);
  this->RenderObserver = 0;
  this->Superclass::SetInteractor(interactor);
  if (interactor && interactor->GetRenderWindow())
  {
    vtkNew<vtkCallbackCommand> command;
    command->SetCallback(AfterRender);
    command->SetClientData(this);
    this->RenderObserver = interactor->GetRenderWindow()->AddObserver(vtkCommand::EndEvent, command);
  }
}

void vtkISRInteractorStyle::AfterRender(vtkObject*, unsigned long, void* clientData, void*)
{
  auto* self = static_cast<vtkISRInteractorStyle*>(clientData);
  if (self->RecentrePending && self->Current == Mode::None)
  {
    self->RecentrePending = false;
    self->Recentre();
  }
}

bool vtkISRInteractorStyle::Ready(int x, int y)
{
  if (!this->Interactor)
    return false;
  this->FindPokedRenderer(x, y);
  return this->CurrentRenderer != nullptr;
}

void vtkISRInteractorStyle::DisplayToWorld(double x, double y, double depth, double world[3])
{
  vtkRenderer* renderer = this->CurrentRenderer;
  const int* size = renderer->GetRenderWindow()->GetSize();
  const double* viewport = renderer->GetViewport();
  const double left = viewport[0] * size[0], bottom = viewport[1] * size[1];
  const double width = (viewport[2] - viewport[0]) * size[0], height = (viewport[3] - viewport[1]) * size[1];
  // Normalized device coordinates, then the inverse of projection * view.
  double point[4] = { 2.0 * (x - left) / width - 1.0, 2.0 * (y - bottom) / height - 1.0, 2.0 * depth - 1.0,
    1.0 };
  vtkNew<vtkMatrix4x4> inverse;
  inverse->DeepCopy(renderer->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
    renderer->GetTiledAspectRatio(), -1, 1));
  inverse->Invert();
  inverse->MultiplyPoint(point, point);
  for (int i = 0; i < 3; ++i)
    world[i] = point[i] / point[3];
}

void vtkISRInteractorStyle::WorldToDisplay(const double world[3], double display[3])
{
  vtkRenderer* renderer = this->CurrentRenderer;
  const int* size = renderer->GetRenderWindow()->GetSize();
  const double* viewport = renderer->GetViewport();
  double point[4] = { world[0], world[1], world[2], 1.0 };
  renderer->GetActiveCamera()
    ->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1)
    ->MultiplyPoint(point, point);
  for (int i = 0; i < 3; ++i)
    point[i] /= point[3];
  display[0] = viewport[0] * size[0] + 0.5 * (point[0] + 1.0) * (viewport[2] - viewport[0]) * size[0];
  display[1] = viewport[1] * size[1] + 0.5 * (point[1] + 1.0) * (viewport[3] - viewport[1]) * size[1];
  display[2] = 0.5 * (point[2] + 1.0);
}

bool vtkISRInteractorStyle::PickSurface(int x, int y, double world[3])
{
  if (!this->CurrentRenderer && !this->Ready(x, y))
    return false;
  vtkRenderWindow* window = this->CurrentRenderer->GetRenderWindow();
  const int* size = window->GetSize();
  if (x < 0 || y < 0 || x >= size[0] || y >= size[1])
    return false;
  const double depth = window->GetZbufferDataAtPoint(x, y);
  if (!(depth < BackgroundDepth))
    return false;
  // The depth sample belongs to the pixel's centre.
  this->DisplayToWorld(x + 0.5, y + 0.5, depth, world);
  return true;
}

void vtkISRInteractorStyle::Anchor(int x, int y, double world[3])
{
  this->LastAnchorOnSurface = this->PickSurface(x, y, world);
  if (this->LastAnchorOnSurface)
    return;
  double focal[3], display[3];
  this->CurrentRenderer->GetActiveCamera()->GetFocalPoint(focal);
  this->WorldToDisplay(focal, display);
  this->DisplayToWorld(x + 0.5, y + 0.5, display[2], world);
}

void vtkISRInteractorStyle::TranslateToCursor(const double world[3], int x, int y)
{
  // The point at the anchor's depth under the cursor; moving the camera by the difference puts
  // the anchor there (the difference lies in a plane of constant depth).
  double display[3], under[3];
  this->WorldToDisplay(world, display);
  this->DisplayToWorld(x + 0.5, y + 0.5, display[2], under);
  vtkCamera* camera = this->CurrentRenderer->GetActiveCamera();
  double position[3], focal[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  for (int i = 0; i < 3; ++i)
  {
    const double delta = world[i] - under[i];
    position[i] += delta;
    focal[i] += delta;
  }
  camera->SetPosition(position);
  camera->SetFocalPoint(focal);
}

void vtkISRInteractorStyle::ZoomAbout(const double world[3], double factor)
{
  if (!(factor > 0) || !std::isfinite(factor))
    return;
  vtkCamera* camera = this->CurrentRenderer->GetActiveCamera();
  double position[3], focal[3];
  camera->GetPosition(position);
  camera->GetFocalPoint(focal);
  if (camera->GetParallelProjection())
  {
    // A parallel view scales about the centre: shift so the anchor keeps its place.
    double direction[3], lateral[3];
    camera->GetDirectionOfProjection(direction);
    for (int i = 0; i < 3; ++i)
      lateral[i] = world[i] - focal[i];
    const double along = vtkMath::Dot(lateral, direction);
    for (int i = 0; i < 3; ++i)
    {
      const double shift = (lateral[i] - along * direction[i]) * (1.0 - 1.0 / factor);
      position[i] += shift;
      focal[i] += shift;
    }
    camera->SetParallelScale(camera->GetParallelScale() / factor);
  }
  else
  {
    // A homothety about the anchor: its direction from the camera, and so its place on the
    // screen, does not change.
    for (int i = 0; i < 3; ++i)
    {
      position[i] = world[i] + (position[i] - world[i]) / factor;
      focal[i] = world[i] + (focal[i] - world[i]) / factor;
    }
  }
  camera->SetPosition(position);
  camera->SetFocalPoint(focal);
}

void vtkISRInteractorStyle::Changed()
{
  if (this->AutoAdjustCameraClippingRange)
    this->CurrentRenderer->ResetCameraClippingRange();
  if (this->Interactor && this->Interactor->GetLightFollowCamera())
    this->CurrentRenderer->UpdateLightsGeometryToFollowCamera();
  this->CurrentRenderer->GetActiveCamera()->Modified();
  if (this->Interactor)
    this->Interactor->Render();
}

void vtkISRInteractorStyle::BeginRotate(int x, int y)
{
  this->Ready(x, y);
}

void vtkISRInteractorStyle::Rotate(double dx, double dy)
{
  if (!this->CurrentRenderer)
    return;
  vtkCamera* camera = this->CurrentRenderer->GetActiveCamera();
  camera->Azimuth(-dx * this->DegreesPerPixel);
  camera->Elevation(-dy * this->DegreesPerPixel);
  camera->OrthogonalizeViewUp();
  this->Changed();
}

void vtkISRInteractorStyle::BeginGrab(int x, int y)
{
  if (!this->Ready(x, y))
    return;
  this->Anchor(x, y, this->AnchorPoint);
  this->Current = Mode::Grabbing;
}

void vtkISRInteractorStyle::GrabTo(int x, int y)
{
  if (this->Current != Mode::Grabbing || !this->CurrentRenderer)
    return;
  this->TranslateToCursor(this->AnchorPoint, x, y);
  this->Changed();
}

void vtkISRInteractorStyle::EndGrab()
{
  if (this->Current != Mode::Grabbing)
    return;
  this->Current = Mode::None;
  this->RecentrePending = true;
  if (this->Interactor)
    this->Interactor->Render();
}

void vtkISRInteractorStyle::ZoomAt(int x, int y, double factor)
{
  if (!this->Ready(x, y))
    return;
  double anchor[3];
  this->Anchor(x, y, anchor);
  this->ZoomAbout(anchor, factor);
  this->RecentrePending = true;
  this->Changed();
}

void vtkISRInteractorStyle::BeginPinch(int x, int y)
{
  if (!this->Ready(x, y))
    return;
  this->Anchor(x, y, this->AnchorPoint);
  this->LastPinchScale = 1.0;
  this->Current = Mode::Pinching;
}

void vtkISRInteractorStyle::PinchTo(int x, int y, double scale)
{
  if (this->Current != Mode::Pinching || !this->CurrentRenderer || !(scale > 0))
    return;
  // Zoom about the anchor (it stays where it is on the screen), then carry it to the new centre.
  this->ZoomAbout(this->AnchorPoint, scale / this->LastPinchScale);
  this->LastPinchScale = scale;
  this->TranslateToCursor(this->AnchorPoint, x, y);
  this->Changed();
}

void vtkISRInteractorStyle::EndPinch()
{
  if (this->Current != Mode::Pinching)
    return;
  this->Current = Mode::None;
  this->RecentrePending = true;
  if (this->Interactor)
    this->Interactor->Render();
}

void vtkISRInteractorStyle::Recentre()
{
  vtkRenderer* renderer = this->CurrentRenderer;
  if (!renderer)
    return;
  const int* size = renderer->GetRenderWindow()->GetSize();
  const double* viewport = renderer->GetViewport();
  const int x = static_cast<int>(0.5 * (viewport[0] + viewport[2]) * size[0]);
  const int y = static_cast<int>(0.5 * (viewport[1] + viewport[3]) * size[1]);
  double surface[3];
  if (!this->PickSurface(x, y, surface))
    return;
  // Onto the view axis at the surface's distance: the picture stays the same.
  vtkCamera* camera = renderer->GetActiveCamera();
  double position[3], direction[3], offset[3];
  camera->GetPosition(position);
  camera->GetDirectionOfProjection(direction);
  for (int i = 0; i < 3; ++i)
    offset[i] = surface[i] - position[i];
  const double distance = vtkMath::Dot(offset, direction);
  if (!(distance > 0))
    return;
  camera->SetFocalPoint(position[0] + distance * direction[0], position[1] + distance * direction[1],
    position[2] + distance * direction[2]);
}

void vtkISRInteractorStyle::OnLeftButtonDown()
{
  const int* p = this->Interactor->GetEventPosition();
  if (!this->Ready(p[0], p[1]))
    return;
  this->Current = Mode::Rotating;
  this->LastPosition[0] = p[0];
  this->LastPosition[1] = p[1];
  this->GrabFocus(this->EventCallbackCommand);
}

void vtkISRInteractorStyle::OnLeftButtonUp()
{
  if (this->Current == Mode::Rotating)
    this->Current = Mode::None;
  this->ReleaseFocus();
}

void vtkISRInteractorStyle::OnMiddleButtonDown()
{
  const int* p = this->Interactor->GetEventPosition();
  this->BeginGrab(p[0], p[1]);
  this->GrabFocus(this->EventCallbackCommand);
}

void vtkISRInteractorStyle::OnMiddleButtonUp()
{
  this->EndGrab();
  this->ReleaseFocus();
}

void vtkISRInteractorStyle::OnRightButtonDown()
{
  const int* p = this->Interactor->GetEventPosition();
  if (!this->Ready(p[0], p[1]))
    return;
  this->Anchor(p[0], p[1], this->AnchorPoint);
  this->LastPosition[0] = p[0];
  this->LastPosition[1] = p[1];
  this->Current = Mode::ZoomDragging;
  this->GrabFocus(this->EventCallbackCommand);
}

void vtkISRInteractorStyle::OnRightButtonUp()
{
  if (this->Current == Mode::ZoomDragging)
  {
    this->Current = Mode::None;
    this->RecentrePending = true;
    this->Interactor->Render();
  }
  this->ReleaseFocus();
}

void vtkISRInteractorStyle::OnMouseMove()
{
  const int* p = this->Interactor->GetEventPosition();
  switch (this->Current)
  {
    case Mode::Rotating:
      this->Rotate(p[0] - this->LastPosition[0], p[1] - this->LastPosition[1]);
      break;
    case Mode::Grabbing:
      this->GrabTo(p[0], p[1]);
      break;
    case Mode::ZoomDragging:
      // Up: closer, 1% per pixel; always about the point under the press.
      this->ZoomAbout(this->AnchorPoint, std::pow(1.01, p[1] - this->LastPosition[1]));
      this->Changed();
      break;
    default:
      return;
  }
  this->LastPosition[0] = p[0];
  this->LastPosition[1] = p[1];
}

void vtkISRInteractorStyle::OnMouseWheelForward()
{
  const int* p = this->Interactor->GetEventPosition();
  this->ZoomAt(p[0], p[1], this->WheelFactor);
}

void vtkISRInteractorStyle::OnMouseWheelBackward()
{
  const int* p = this->Interactor->GetEventPosition();
  this->ZoomAt(p[0], p[1], 1.0 / this->WheelFactor);
}

void vtkISRInteractorStyle::OnChar()
{
  const char key = this->Interactor->GetKeyCode();
  const int* p = this->Interactor->GetEventPosition();
  if (!this->Ready(p[0], p[1]))
    return;
  switch (key)
  {
    case 'r':
    case 'R':
      if (this->ResetView)
        this->ResetView();
      else
        this->CurrentRenderer->ResetCamera();
      break;
    case 'x':
    case 'X':
    case 'y':
    case 'Y':
    case 'z':
    case 'Z':
    {
      if (!this->ViewAlongAxis)
        return;
      const int axis = (key == 'x' || key == 'X') ? 0 : (key == 'y' || key == 'Y') ? 1 : 2;
      this->ViewAlongAxis(axis, !this->Interactor->GetShiftKey());
      break;
    }
    default:
      // VTK's defaults (quit on q/e, wireframe on w, ...) do not belong in a viewer.
      return;
  }
  this->Interactor->Render();
}

void vtkISRInteractorStyle::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "DegreesPerPixel: " << this->DegreesPerPixel << "\n";
  os << indent << "WheelFactor: " << this->WheelFactor << "\n";
  os << indent << "LastAnchorOnSurface: " << this->LastAnchorOnSurface << "\n";
}
