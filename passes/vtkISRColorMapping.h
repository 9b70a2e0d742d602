/**
 * @class   vtkISRColorMapping
 * @brief   Colour mapping with real-time attribute cutoffs, as a shader replacement on an actor.
 *
 * The original viewer's colour mapping (Molenaar 2016, section 5.1): the attribute value of each
 * fragment (interpolated from the vertices) goes through a scale to a position in [0, 1] and
 * through the colormap, a 1-D texture, to the material colour; fragments whose value lies outside
 * [CutoffLow, CutoffHigh] are discarded. Moving a cutoff changes two uniforms: one frame, no
 * pipeline execution, no re-upload (vtkThreshold would rebuild and upload the geometry).
 *
 * The raw value reaches the shader as a vertex attribute (MapDataArrayToVertexAttribute), not as
 * colours computed on the CPU, so the colour of a fragment is the colormap of its interpolated
 * value. The replacement sets the colour where VTK sets the material colour (before lighting), so
 * the SSAO and shadow-cube passes, which hook later stages, compose with it; the shadow cube's
 * bake renders the same shader, so cut-off parts cast no shadow.
 *
 * Apply() with Enabled off restores the actor: it uses its material colour again.
 */
#ifndef vtkISRColorMapping_h
#define vtkISRColorMapping_h

#include "vtkISRColorMaps.h"
#include "vtkISRPassesModule.h"

#include "vtkSmartPointer.h"

#include <array>
#include <string>

class vtkActor;
class vtkLookupTable;
class vtkScalarBarActor;

namespace vtkISRColorMapping
{
struct Settings
{
  bool Enabled = true;
  std::string Attribute;              ///< point array name
  vtkISRColorMaps::ColorMap ColorMap; ///< e.g. *registry.FindColorMap("cool-to-warm")
  vtkISRColorMaps::Scale Scale;
  std::array<double, 2> Range{ { 0.0, 1.0 } };       ///< the colour range (series, step or manual)
  std::array<double, 2> Cutoff{ { -1e300, 1e300 } }; ///< visible values; outside is discarded
};

/// Configures `actor` (whose mapper must be an OpenGL polydata mapper).
VTKISRPASSES_EXPORT void Apply(vtkActor* actor, const Settings& settings);

/// Moves only the cutoffs (two uniforms), the real-time path.
VTKISRPASSES_EXPORT void SetCutoff(vtkActor* actor, double low, double high);
/// The cutoff the shader of `actor` applies, as the float uniforms it compares with; false when
/// the actor has no colour mapping (vtkISRCutoffMapper culls triangles by it).
VTKISRPASSES_EXPORT bool GetCutoff(vtkActor* actor, float& low, float& high);
/// The vertex attribute the attribute's values reach the shader as (the mapper's mapping of it
/// names the point array).
VTKISRPASSES_EXPORT const char* GetValueAttributeName();
/// Moves only the colour range (two uniforms): a new range recompiles nothing.
VTKISRPASSES_EXPORT void SetRange(vtkActor* actor, double low, double high);

/// A lookup table for VTK's scalar bar: log scales use VTK's log10 table so the bar's labels
/// fall on decades; other scales are sampled through the scale into 256 entries.
VTKISRPASSES_EXPORT vtkSmartPointer<vtkLookupTable> MakeLookupTable(const Settings& settings);

/// A scalar bar for the settings (title = attribute name).
VTKISRPASSES_EXPORT vtkSmartPointer<vtkScalarBarActor> MakeScalarBar(const Settings& settings);

/// Sets `bar` up for the settings: the lookup table, `title`, and labels at round values
/// (vtkISRColorMaps::Ticks) printed with the digits that tell them apart (vtkISRScalarBarCutoff
/// shows the cutoff on it). `constant`: every value is Range[0]; the bar is that value's colour
/// with that one label.
VTKISRPASSES_EXPORT void ConfigureScalarBar(
  vtkScalarBarActor* bar, const Settings& settings, const std::string& title, bool constant = false);
}

#endif
