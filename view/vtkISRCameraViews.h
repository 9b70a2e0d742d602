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

/// Keeps the direction and focal point, sets the distance so that `box` fits (perspective), or
/// what ResetCamera does (parallel).
VTKISRVIEW_EXPORT void Fit(vtkRenderer* renderer, const Box& box, double margin = 1.08);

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
/// `fitBox`, and a dolly by `zoom`.
VTKISRVIEW_EXPORT void Default(
  vtkRenderer* renderer, const Box& bounds, const Box& fitBox, double azimuth, double elevation, double zoom);

/// Looking along +axis (positive) or -axis, x up unless looking along x (then z up), fitted.
VTKISRVIEW_EXPORT void AlongAxis(vtkRenderer* renderer, const Box& bounds, int axis, bool positive);
}

#endif
