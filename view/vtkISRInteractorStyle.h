/**
 * @class   vtkISRInteractorStyle
 * @brief   Navigation for inspecting surfaces: rotate about the look-at point, grab the surface,
 *          zoom toward the cursor; mouse through VTK's events, touch through the same methods.
 *
 * After the original viewer's navigation (Molenaar 2016, section 4.5), which replaced the usual
 * "rotate about the centre of the bounding box, zoom the field of view" with direct manipulation:
 *
 * - Rotate (left drag, one-finger drag): azimuth and elevation about the focal point.
 * - Grab (middle drag, one-finger press-and-hold then drag): the surface point under the cursor
 *   stays under the cursor. The point comes from the depth buffer of the last frame and the
 *   inverse of the camera's view-projection matrix; the camera then translates by the difference
 *   between that point and the point at the same depth under the new cursor position, which keeps
 *   the point's depth and puts it exactly under the cursor. On the background the grab uses the
 *   focal plane's depth: plain panning.
 * - Zoom (wheel, right drag, two-finger pinch): a homothety of the camera about the point under
 *   the cursor (or under the pinch centre), so that point stays fixed on the screen. The camera
 *   moves; the field of view never changes (a parallel camera scales and shifts instead).
 * - After a grab or a zoom the look-at point moves, after the next frame, onto the surface point
 *   at the centre of the viewport (along the view direction, so the picture does not change); on
 *   background it stays where the translation took it. Rotation then pivots about what the user
 *   looks at.
 *
 * Touch front ends call BeginGrab/GrabTo, ZoomAt and BeginPinch/PinchTo with display coordinates
 * (pixels, origin at the bottom left, as VTK's events). Keys: r resets the view (ResetView
 * callback), x/y/z look along an axis (shift: the opposite direction).
 */
#ifndef vtkISRInteractorStyle_h
#define vtkISRInteractorStyle_h

#include "vtkISRViewModule.h"
#include "vtkInteractorStyle.h"

#include <functional>

class VTKISRVIEW_EXPORT vtkISRInteractorStyle : public vtkInteractorStyle
{
public:
  static vtkISRInteractorStyle* New();
  vtkTypeMacro(vtkISRInteractorStyle, vtkInteractorStyle);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void SetInteractor(vtkRenderWindowInteractor* interactor) override;

  void OnLeftButtonDown() override;
  void OnLeftButtonUp() override;
  void OnMiddleButtonDown() override;
  void OnMiddleButtonUp() override;
  void OnRightButtonDown() override;
  void OnRightButtonUp() override;
  void OnMouseMove() override;
  void OnMouseWheelForward() override;
  void OnMouseWheelBackward() override;
  void OnChar() override;

  /// The surface point under a display position from the last frame's depth; false on background.
  bool PickSurface(int x, int y, double world[3]);
  /// The world point at a display position and a normalized depth (0..1) for the current camera.
  void DisplayToWorld(double x, double y, double depth, double world[3]);
  /// The display position and normalized depth of a world point for the current camera.
  void WorldToDisplay(const double world[3], double display[3]);

  /// Rotation by a cursor motion in pixels, after BeginRotate at the press position.
  void BeginRotate(int x, int y);
  void Rotate(double dx, double dy);
  void BeginGrab(int x, int y);
  void GrabTo(int x, int y);
  void EndGrab();
  /// Zoom by `factor` (> 1: closer) keeping the point under (x, y) fixed on the screen.
  void ZoomAt(int x, int y, double factor);
  /// Pinch: `scale` is the finger distance relative to the start; the centre may move.
  void BeginPinch(int x, int y);
  void PinchTo(int x, int y, double scale);
  void EndPinch();
  /// Moves the focal point onto the surface at the viewport centre now (needs a current frame).
  void Recentre();

  /// Degrees of rotation per pixel of cursor motion.
  vtkSetMacro(DegreesPerPixel, double);
  vtkGetMacro(DegreesPerPixel, double);
  /// Zoom factor of one wheel step.
  vtkSetMacro(WheelFactor, double);
  vtkGetMacro(WheelFactor, double);
  /// True when the last grab or zoom anchored on the surface (false: background).
  vtkGetMacro(LastAnchorOnSurface, bool);

  /// Called for the r key (the scene view's ResetCamera); the renderer's ResetCamera without it.
  void SetResetView(std::function<void()> reset) { this->ResetView = std::move(reset); }
  /// Called for x/y/z (axis 0..2, positive unless shift).
  void SetViewAlongAxis(std::function<void(int, bool)> view) { this->ViewAlongAxis = std::move(view); }

protected:
  vtkISRInteractorStyle();
  ~vtkISRInteractorStyle() override;

private:
  vtkISRInteractorStyle(const vtkISRInteractorStyle&) = delete;
  void operator=(const vtkISRInteractorStyle&) = delete;

  enum class Mode
  {
    None,
    Rotating,
    Grabbing,
    ZoomDragging,
    Pinching
  };
  bool Ready(int x, int y);
  /// The anchor for a grab or zoom at a display position: the surface, or the focal plane.
  void Anchor(int x, int y, double world[3]);
  void TranslateToCursor(const double world[3], int x, int y);
  void ZoomAbout(const double world[3], double factor);
  void Changed();
  static void AfterRender(vtkObject*, unsigned long, void* clientData, void*);

  double DegreesPerPixel = 0.4;
  double WheelFactor = 1.1;
  bool LastAnchorOnSurface = false;
  Mode Current = Mode::None;
  double AnchorPoint[3] = { 0, 0, 0 };
  int LastPosition[2] = { 0, 0 };
  double LastPinchScale = 1.0;
  bool RecentrePending = false;
  unsigned long RenderObserver = 0;
  std::function<void()> ResetView;
  std::function<void(int, bool)> ViewAlongAxis;
};

#endif
