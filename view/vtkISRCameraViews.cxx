#include "vtkISRCameraViews.h"

#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>

void vtkISRCameraViews::Fit(vtkRenderer* renderer, const Box& box, double margin)
{
  vtkCamera* camera = renderer->GetActiveCamera();
  renderer->ResetCamera(box.data());
  if (camera->GetParallelProjection())
    return;
  double focal[3], direction[3], up[3], right[3];
  camera->GetFocalPoint(focal);
  camera->GetDirectionOfProjection(direction);
  camera->GetViewUp(up);
  vtkMath::Cross(direction, up, right);
  vtkMath::Normalize(right);
  vtkMath::Cross(right, direction, up);
  const double tangent = std::tan(vtkMath::RadiansFromDegrees(camera->GetViewAngle() / 2));
  const double aspect = std::max(1e-3, renderer->GetTiledAspectRatio());
  // Each corner must lie inside the frustum: its lateral offsets over the distance along the
  // view direction, horizontally and vertically.
  double distance = 0;
  for (int corner = 0; corner < 8; ++corner)
  {
    double offset[3];
    for (int i = 0; i < 3; ++i)
      offset[i] = box[2 * i + ((corner >> i) & 1)] - focal[i];
    const double u = std::abs(vtkMath::Dot(offset, right)), v = std::abs(vtkMath::Dot(offset, up));
    const double towardCamera = -vtkMath::Dot(offset, direction);
    distance = std::max({ distance, u / (tangent * aspect) + towardCamera, v / tangent + towardCamera });
  }
  distance *= margin;
  if (!(distance > 0))
    return;
  camera->SetPosition(focal[0] - distance * direction[0], focal[1] - distance * direction[1],
    focal[2] - distance * direction[2]);
}

void vtkISRCameraViews::Default(
  vtkRenderer* renderer, const Box& bounds, const Box& fitBox, double azimuth, double elevation, double zoom)
{
  int longest = 0;
  for (int i = 1; i < 3; ++i)
    if (bounds[2 * i + 1] - bounds[2 * i] > bounds[2 * longest + 1] - bounds[2 * longest])
      longest = i;
  const int look = longest == 1 ? 2 : 1;
  const int up = 3 - longest - look;
  vtkCamera* camera = renderer->GetActiveCamera();
  double centre[3], position[3], viewUp[3] = { 0, 0, 0 };
  for (int i = 0; i < 3; ++i)
    centre[i] = position[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
  position[look] -= 1.0;
  viewUp[up] = 1.0;
  camera->SetParallelProjection(false);
  camera->SetFocalPoint(centre);
  camera->SetPosition(position);
  camera->SetViewUp(viewUp);
  camera->Azimuth(azimuth);
  camera->Elevation(elevation);
  camera->OrthogonalizeViewUp();
  Fit(renderer, fitBox);
  if (zoom > 0 && zoom != 1.0)
    camera->Dolly(zoom);
}

void vtkISRCameraViews::AlongAxis(vtkRenderer* renderer, const Box& bounds, int axis, bool positive)
{
  if (axis < 0 || axis > 2)
    return;
  vtkCamera* camera = renderer->GetActiveCamera();
  double centre[3], position[3], viewUp[3] = { 0, 0, 0 };
  for (int i = 0; i < 3; ++i)
    centre[i] = position[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
  position[axis] += positive ? -1.0 : 1.0;
  viewUp[axis == 0 ? 2 : 0] = 1.0;
  camera->SetFocalPoint(centre);
  camera->SetPosition(position);
  camera->SetViewUp(viewUp);
  Fit(renderer, bounds);
}
