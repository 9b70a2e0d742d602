/**
 * @class   vtkISRFrameKey
 * @brief   What an opaque frame of polydata actors depends on, as a list of numbers to compare:
 *          equal keys, equal pictures (for the props that were keyed).
 *
 * vtkISRCutoffLayersPass reuses layers captured from earlier frames while the key stays the
 * same. A key is built from modification times and identities (VTK's own record of change) and,
 * where VTK keeps values without one, the values themselves (custom shader uniforms), so that a
 * caller can leave some of them out: the cutoff uniforms, which the layers do not depend on.
 */
#ifndef vtkISRFrameKey_h
#define vtkISRFrameKey_h

#include "vtkISRPassesModule.h"

#include <cstdint>
#include <string>
#include <vector>

class vtkActor;
class vtkRenderer;

namespace vtkISRFrameKey
{
using Key = std::vector<std::uint64_t>;

/// The viewport, the window's context, the active camera, the lights (and the user light
/// transform), the renderer's lighting settings and VTK's global coincident-topology settings.
VTKISRPASSES_EXPORT void AppendView(Key& key, vtkRenderer* renderer, const int viewport[4]);

/**
 * The actor, its property and textures, its shader property (replacements and custom uniforms
 * but `ignoredFragmentUniforms`), its mapper with its lookup table and clipping planes, and its
 * polydata input; the input and textures fed by pipelines are first brought up to date, as the
 * actor's render would.
 */
VTKISRPASSES_EXPORT void AppendActor(
  Key& key, vtkActor* actor, const std::vector<std::string>& ignoredFragmentUniforms);
}

#endif
