/**
 * @brief   Camera placements for a scene's box: the default view, views along an axis, and a fit
 *          of the box to the frustum.
 *
 * vtkRenderer::ResetCamera fits the bounding sphere, which leaves an elongated model (a vessel
 * segment is five to ten times longer than wide) small in a wide window; Fit moves the camera
 * along its view direction until the box's eight corners just fit, with a margin.
 */
#ifndef vtkISRCameraViews_h
#define vtkISRCameraViews_h

#include "vtkISRViewModule.h"

#include <array>

class vtkRenderer;

namespace vtkISRCameraViews
{
using Box = std::array<double, 6>;

/// Parts of the viewport kept free of the model for the legend and the annotations: fractions of
/// its width (at the left and the right) and of its height (at the bottom and the top); each pair
/// together is scaled down to at most 0.75 (the model keeps at least a quarter).
struct FreeArea
{
  double Left = 0.0;
  double Right = 0.0;
  double Bottom = 0.0;
  double Top = 0.0;
};

/// Keeps the direction, sets the distance so that `box` fits (perspective), or what ResetCamera
/// does (parallel). With a free area the box fits the rest of the viewport: the frustum's
/// horizontal (vertical) extent is shrunk by 1 - Left - Right (1 - Bottom - Top) and the camera
/// moved sideways so the box's centre is at the middle of the rest; the view direction does not
/// change.
VTKISRVIEW_EXPORT void Fit(
  vtkRenderer* renderer, const Box& box, double margin = 1.08, const FreeArea& free = FreeArea());

/// A flat model: its thinnest extent is under this fraction of the middle one.
constexpr double FlatRatio = 0.25;

/// The default view's direction: along +Look (Positive) or -Look, with Up up.
struct DefaultDirection
{
  int Look = 1;
  bool Positive = true;
  int Up = 2;
};

/**
 * The longest axis of `bounds` horizontal, and the view along the thinnest axis from its + side
 * when the model is flat (an unrolled map is seen face on), else along +y (+z when y is the
 * longest), which looks at a vessel from its side. Relative to the bounds only: any scale.
 */
VTKISRVIEW_EXPORT DefaultDirection DefaultDirectionOf(const Box& bounds);

/// DefaultDirectionOf(bounds), then azimuth and elevation in degrees about the centre, a fit of
/// `fitBox` leaving `free`, and a dolly by `zoom`.
VTKISRVIEW_EXPORT void Default(vtkRenderer* renderer, const Box& bounds, const Box& fitBox, double azimuth,
  double elevation, double zoom, const FreeArea& free = FreeArea());

/// Looking along +axis (positive) or -axis, x up unless looking along x (then z up), fitted.
VTKISRVIEW_EXPORT void AlongAxis(vtkRenderer* renderer, const Box& bounds, int axis, bool positive);
}

#endif
