/**
 * @brief   Clip planes and their caps in a polydata mapper's fragment shader (vtkISRCutoffMapper).
 *
 * Clipping: a fragment whose view-space position lies on the cut side of a plane is discarded.
 * The planes are uniforms in view coordinates, set for each draw from the camera of that draw,
 * so moving a plane costs one frame (no upload, no new shader), and every camera that renders
 * the props (the view's, the shadow cube's bake, the SSAO G-buffer pass) clips the same model.
 *
 * Caps: where a plane cuts a set of surfaces that bounds a volume, with the faces' winding
 * pointing out of it, the cut exposes the volume's inside exactly where the first surface behind
 * the cut is seen from behind: the pixels of the cross-section are the back-face fragments in the
 * kept region that the ray from the eye reached after entering the kept region through a plane.
 * Those fragments are shaded as the cut face: the entering plane's normal towards the viewer and
 * the surface's material colour, lit as a flat face; the picture is that of a filled cut, with no
 * extra geometry and no stencil. A surface wound the other way round (normals
 * into the volume) shows its inside through its front faces (SetUniforms' capFrontFaces). Back
 * faces the eye sees without a plane between (a camera inside the kept region) stay back faces.
 * The cap is drawn where the surface behind the cut is drawn: a cutoff that hides that surface
 * hides its cap there too.
 *
 * Depth: with a vtkISRCapMask (built once per render for the view's camera), a cap fragment is
 * drawn only where the ray is inside its volume at the entry point, and at that point's depth:
 * surfaces between the plane and the face behind it (neighbours that interpenetrate the volume)
 * stay hidden, and SSAO reads the cut face with its normal. Without a mask, or for other cameras
 * (the shadow cube's bakes), a cap pixel keeps the depth of the surface behind it (moving it
 * forward there would let it pass the depth test in front of nearer surfaces, since without the
 * parity a back face cannot tell whether the ray was inside at the plane); SSAO then leaves caps
 * out (no normal, as translucent props), and the shadow cube's silhouettes, which do not depend
 * on depth, show the cut either way. The code needs the fragment's view-space position, which
 * VTK's shaders compute for lit surfaces; an unlit prop is clipped without caps.
 */
#ifndef vtkISRClipShader_h
#define vtkISRClipShader_h

#include "vtkISRClipPlane.h"
#include "vtkISRPassesModule.h"

#include <string>
#include <vector>

class vtkActor;
class vtkRenderer;
class vtkShaderProgram;

namespace vtkISRClipShader
{
/// Marks the places the code goes in a fragment shader template (before VTK's replacements).
VTKISRPASSES_EXPORT void InsertTags(std::string& fragmentShader);
/// Replaces the tags: `clip` adds the planes' discard, `cap` the caps, `masked` the caps at the
/// plane's depth where a vtkISRCapMask applies. After VTK's PositionVC replacement; returns
/// whether the caps could be added (false: no view-space position).
VTKISRPASSES_EXPORT bool ResolveTags(std::string& fragmentShader, bool clip, bool cap, bool masked);
/// After all of VTK's replacements: a fragment that is not a cap at the plane keeps the depth
/// VTK gave it (its coincident-topology offset, written before the caps' code), or its own.
VTKISRPASSES_EXPORT void ResolveSurfaceDepth(std::string& fragmentShader);
/// Sets the planes (those that cut the bounds of `actor`), in the view coordinates of the
/// renderer's active camera, and the projection: what any program with the planes' uniforms reads.
VTKISRPASSES_EXPORT void SetPlaneUniforms(vtkShaderProgram* program, vtkRenderer* renderer, vtkActor* actor,
  const std::vector<vtkISRClipPlane>& planes);
/// Sets the uniforms for one draw: the planes (world coordinates) that cut the bounds of `actor`,
/// in the view coordinates of
/// the renderer's active camera, its kind, which faces of `actor` show its inside
/// (`capFrontFaces`: its winding points into the volume) and the cap colour (`capColor`, RGB, or
/// null: the actor's), lit with the actor's ambient and diffuse coefficients.
VTKISRPASSES_EXPORT void SetUniforms(vtkShaderProgram* program, vtkRenderer* renderer, vtkActor* actor,
  const std::vector<vtkISRClipPlane>& planes, bool capFrontFaces, const double* capColor);
}

#endif
