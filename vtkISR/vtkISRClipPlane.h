/**
 * @brief   A clip plane as the viewer's options and views hold it: checked before any GL.
 *
 * The rule: a plane is an origin and a normal in world coordinates; the part of the model on the
 * side the normal points to is kept (VTK's convention for mapper clipping planes), the rest is
 * cut away. A usable plane has a finite origin and a finite, non-zero normal; the normal need not
 * have unit length (Equation() normalises it). At most MaximumCount planes clip a view at once:
 * the fragment shaders evaluate them in a fixed-size array, as VTK's own clipping does.
 */
#ifndef vtkISRClipPlane_h
#define vtkISRClipPlane_h

#include "vtkISRCoreModule.h"

#include <array>
#include <string>
#include <vector>

struct VTKISRCORE_EXPORT vtkISRClipPlane
{
  static constexpr int MaximumCount = 6;

  std::array<double, 3> Origin{ { 0.0, 0.0, 0.0 } };
  std::array<double, 3> Normal{ { 1.0, 0.0, 0.0 } };

  /// Reads "OX,OY,OZ,NX,NY,NZ" (the --clip option); "" or what is wrong with it.
  static std::string Parse(const std::string& text, vtkISRClipPlane& plane);
  /// "OX,OY,OZ,NX,NY,NZ", as Parse reads it (shortest round-tripping numbers).
  std::string Format() const;
  /// "" for a usable plane, else why it is not (a zero or non-finite normal, a non-finite origin).
  std::string Problem() const;
  /// (a, b, c, d) with (a, b, c) the unit normal: a point x is kept where a x + b y + c z + d >= 0.
  std::array<double, 4> Equation() const;
  /// Whether the plane keeps every point of the box `bounds` (xmin, xmax, ...): it misses the model.
  bool KeepsAll(const double bounds[6]) const;
  /// "" when `planes` can clip one view (at most MaximumCount, each usable), else the problem.
  static std::string CheckAll(const std::vector<vtkISRClipPlane>& planes);

  bool operator==(const vtkISRClipPlane& other) const
  {
    return Origin == other.Origin && Normal == other.Normal;
  }
  bool operator!=(const vtkISRClipPlane& other) const { return !(*this == other); }
};

#endif
