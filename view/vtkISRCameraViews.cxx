#include "vtkISRCameraViews.h"

#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkMath.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace
{
/// The centre of `bounds` (into both outputs) and their diagonal, 1 for a point: the camera is
/// first placed a diagonal from the centre, which gives its direction at any scale (Fit then
/// sets the distance).
double CentreAndDiagonal(const vtkISRCameraViews::Box& bounds, double centre[3], double position[3])
{
  for (int i = 0; i < 3; ++i)
    centre[i] = position[i] = 0.5 * (bounds[2 * i] + bounds[2 * i + 1]);
  const double diagonal = vtkBoundingBox(bounds.data()).GetDiagonalLength();
  return diagonal > 0 ? diagonal : 1.0;
}
}

void vtkISRCameraViews::Fit(vtkRenderer* renderer, const Box& box, double margin, const FreeArea& free)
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
  // Shares of the viewport, each pair scaled down together to at most three quarters of it.
  auto pair = [](double a, double b)
  {
    a = std::max(a, 0.0);
    b = std::max(b, 0.0);
    const double scale = a + b > 0.75 ? 0.75 / (a + b) : 1.0;
    return std::array<double, 2>{ { a * scale, b * scale } };
  };
  const auto horizontal = pair(free.Left, free.Right), vertical = pair(free.Bottom, free.Top);
  const double keepWidth = 1.0 - horizontal[0] - horizontal[1];
  const double keepHeight = 1.0 - vertical[0] - vertical[1];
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
    distance = std::max({ distance, u / (tangent * aspect * keepWidth) + towardCamera,
      v / (tangent * keepHeight) + towardCamera });
  }
  distance *= margin;
  if (!(distance > 0))
    return;
  // The box's centre goes to the middle of the kept part, at NDC (left - right, bottom - top):
  // moving the camera right (up) by a share of the half-frustum at the focal distance moves the
  // picture left (down) by that share.
  const double sideways = (horizontal[1] - horizontal[0]) * distance * tangent * aspect;
  const double upwards = (vertical[1] - vertical[0]) * distance * tangent;
  double position[3];
  for (int i = 0; i < 3; ++i)
  {
    focal[i] += sideways * right[i] + upwards * up[i];
    position[i] = focal[i] - distance * direction[i];
  }
  camera->SetFocalPoint(focal);
  camera->SetPosition(position);
}

vtkISRCameraViews::DefaultDirection vtkISRCameraViews::DefaultDirectionOf(const Box& bounds)
{
  // Axes by extent, longest first; extents within a thousandth of the diagonal count as equal
  // and keep the axes' order, so that float rounding of a model far from the origin (a ring as
  // wide as high) cannot turn the view. Extents are rounded to that tolerance first, which makes
  // the comparison a strict weak ordering (a tolerance inside the comparator would not be).
  const double tie = 1e-3 * vtkBoundingBox(bounds.data()).GetDiagonalLength();
  double extent[3], rounded[3];
  for (int i = 0; i < 3; ++i)
  {
    extent[i] = bounds[2 * i + 1] - bounds[2 * i];
    rounded[i] = tie > 0 ? std::round(extent[i] / tie) : extent[i];
  }
  int order[3] = { 0, 1, 2 };
  std::stable_sort(order, order + 3, [&](int a, int b) { return rounded[a] > rounded[b]; });
  const int longest = order[0];
  const double middle = extent[order[1]], thinnest = extent[order[2]];
  DefaultDirection view;
  if (thinnest < FlatRatio * middle)
  {
    // Flat: face on, from the side of +thinnest (an unrolled map on z = 0 seen from above).
    view.Look = order[2];
    view.Positive = false;
  }
  else
  {
    view.Look = longest == 1 ? 2 : 1;
    view.Positive = true;
  }
  view.Up = 3 - longest - view.Look;
  return view;
}

void vtkISRCameraViews::Default(vtkRenderer* renderer, const Box& bounds, const Box& fitBox, double azimuth,
  double elevation, double zoom, const FreeArea& free)
{
  const DefaultDirection view = DefaultDirectionOf(bounds);
  vtkCamera* camera = renderer->GetActiveCamera();
  double centre[3], position[3], viewUp[3] = { 0, 0, 0 };
  const double diagonal = CentreAndDiagonal(bounds, centre, position);
  position[view.Look] -= (view.Positive ? 1.0 : -1.0) * diagonal;
  viewUp[view.Up] = 1.0;
  camera->SetParallelProjection(false);
  camera->SetFocalPoint(centre);
  camera->SetPosition(position);
  camera->SetViewUp(viewUp);
  camera->Azimuth(azimuth);
  camera->Elevation(elevation);
  camera->OrthogonalizeViewUp();
  Fit(renderer, fitBox, 1.08, free);
  if (zoom > 0 && zoom != 1.0)
    camera->Dolly(zoom);
}

void vtkISRCameraViews::AlongAxis(vtkRenderer* renderer, const Box& bounds, int axis, bool positive)
{
  if (axis < 0 || axis > 2)
    return;
  vtkCamera* camera = renderer->GetActiveCamera();
  double centre[3], position[3], viewUp[3] = { 0, 0, 0 };
  const double diagonal = CentreAndDiagonal(bounds, centre, position);
  position[axis] += (positive ? -1.0 : 1.0) * diagonal;
  viewUp[axis == 0 ? 2 : 0] = 1.0;
  camera->SetFocalPoint(centre);
  camera->SetPosition(position);
  camera->SetViewUp(viewUp);
  Fit(renderer, bounds);
}
