/**
 * @class   vtkISRScalarBarCutoff
 * @brief   Fades the parts of a scalar bar outside the colour mapping's cutoff: the legend shows
 *          which values are drawn, as the cutoff slider does.
 *
 * A 2D actor drawn after its scalar bar (add it to the renderer after the bar): at render time it
 * takes the bar's rectangle from the bar's own layout (vtkScalarBarActor::GetScalarBarRect) and
 * covers the part below the low cutoff and above the high one with the background colour at
 * Fade opacity. Values map to the bar as the colour mapping maps them to the colormap
 * (vtkISRColorMaps::ToPosition), so the edges sit where the colours change on the surface.
 * Moving a cutoff moves eight points: the bar itself (its labels, its texture) is not rebuilt,
 * which keeps a cutoff drag at the cost of the cutoff-layers composite.
 */
#ifndef vtkISRScalarBarCutoff_h
#define vtkISRScalarBarCutoff_h

#include "vtkActor2D.h"
#include "vtkISRColorMaps.h"
#include "vtkISRPassesModule.h"

#include <array>

class vtkPolyData;
class vtkScalarBarActor;

class VTKISRPASSES_EXPORT vtkISRScalarBarCutoff : public vtkActor2D
{
public:
  static vtkISRScalarBarCutoff* New();
  vtkTypeMacro(vtkISRScalarBarCutoff, vtkActor2D);

  void SetScalarBar(vtkScalarBarActor* bar);
  /// The scale and colour range the bar shows, and the cutoff (values outside it are faded).
  void SetMapping(const vtkISRColorMaps::Scale& scale, const std::array<double, 2>& range,
    const std::array<double, 2>& cutoff);
  /// The faded parts' opacity in [0, 1] (default 0.75).
  void SetFade(double opacity);

  int RenderOverlay(vtkViewport* viewport) override;

protected:
  vtkISRScalarBarCutoff();
  ~vtkISRScalarBarCutoff() override;

private:
  vtkISRScalarBarCutoff(const vtkISRScalarBarCutoff&) = delete;
  void operator=(const vtkISRScalarBarCutoff&) = delete;

  vtkScalarBarActor* Bar = nullptr; // not owned: the bar outlives its shade in the renderer
  vtkISRColorMaps::Scale Scale;
  std::array<double, 2> Range{ { 0.0, 1.0 } };
  std::array<double, 2> Cutoff{ { -1e300, 1e300 } };
  vtkPolyData* Quads = nullptr;
};

#endif
