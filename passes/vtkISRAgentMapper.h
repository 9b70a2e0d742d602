/**
 * @class   vtkISRAgentMapper
 * @brief   Draws each point of a polydata as a sphere of its own radius: a ray-cast impostor.
 *
 * An ISR3D run is a cloud of agents (cells), each a sphere with a centre and a radius. Tessellated
 * spheres (vtkGlyph3DMapper) cost tens of triangles an agent; this mapper draws one camera-facing
 * triangle an agent (three vertices of an instanced draw, no geometry shader) and, per fragment,
 * intersects the pixel's ray with the sphere: a fragment off the sphere is discarded,
 * one on it gets the exact depth (gl_FragDepth) and the exact normal (normalVCVSOutput, where VTK's
 * lighting and the SSAO pass read it). So the depth buffer holds the spheres themselves: ambient
 * occlusion, intersections between agents and everything depth-tested with them are as for meshes.
 *
 * The rules:
 * - Input: the polydata's points are the centres; its point array named RadiusArrayName (default
 *   "radius", one component, any numeric type) their radii, in the points' units, scaled by the
 *   actor's transform (whose scale must be uniform). Cells are ignored: the points need none.
 *   Without that array, or with a radius that is not finite and positive, that agent is not drawn;
 *   a missing array is reported once per input.
 * - Bounds: the centres' bounds widened by the largest radius, so the camera's reset and clipping
 *   range include the whole spheres.
 * - Colour: with scalar colouring (the mapper's ScalarVisibility and a point array), each agent has
 *   the colour VTK's lookup table gives its value, flat over the sphere; otherwise the property's
 *   colour. The property's lighting (ambient, diffuse, specular) applies as to a surface.
 * - Far from the origin: the centres are stored relative to the middle of their bounds (computed
 *   in double precision), and the shift is put back in the model-view matrix, so a model far from
 *   the origin is drawn as precisely as at it.
 * - The triangle covers the sphere's whole outline: in the plane through the centre facing the
 *   eye, it is the equilateral triangle around the circle the eye's tangent rays cut there, so the
 *   picture does not depend on the camera's angle or distance. An agent the eye is inside of, or
 *   whose centre is behind the eye, is not drawn; a sphere's part in front of the near plane is
 *   drawn at the near plane.
 * - Parallel and perspective projections are both exact.
 *
 * Not yet: vtkISRCutoffMapper's cutoffs and clip planes, VTK's mapper clipping planes and surface
 * edges (left out of the shader), hardware selection (picking: GetSupportsSelection is false),
 * translucent agents (each agent's front surface is drawn only, as for opaque ones).
 */
#ifndef vtkISRAgentMapper_h
#define vtkISRAgentMapper_h

#include "vtkISRPassesModule.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkWeakPointer.h"

#include <array>

class vtkDataArray;
class vtkOpenGLBufferObject;
class vtkOpenGLRenderWindow;
class vtkMatrix4x4;

class VTKISRPASSES_EXPORT vtkISRAgentMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkISRAgentMapper* New();
  vtkTypeMacro(vtkISRAgentMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The point array of the radii (default "radius").
  vtkSetStringMacro(RadiusArrayName);
  vtkGetStringMacro(RadiusArrayName);

  /// The centres' bounds widened by the largest radius.
  void ComputeBounds() override;

  /// Agents drawn by the last buffer build (those with a finite, positive radius).
  vtkIdType GetNumberOfDrawnAgents() const { return this->DrawnAgents; }

  void ReleaseGraphicsResources(vtkWindow* window) override;
  /// Hardware selection reads primitive ids, which restart with every instance: not supported.
  bool GetSupportsSelection() override { return false; }

protected:
  vtkISRAgentMapper();
  ~vtkISRAgentMapper() override;

  void GetShaderTemplate(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* renderer, vtkActor* actor) override;
  void ReplaceShaderValues(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* renderer, vtkActor* actor) override;
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* renderer, vtkActor* actor) override;
  void SetCameraShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* renderer, vtkActor* actor) override;
  void SetMapperShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* renderer, vtkActor* actor) override;
  void BuildBufferObjects(vtkRenderer* renderer, vtkActor* actor) override;
  void RenderPieceDraw(vtkRenderer* renderer, vtkActor* actor) override;

private:
  vtkISRAgentMapper(const vtkISRAgentMapper&) = delete;
  void operator=(const vtkISRAgentMapper&) = delete;

  /// Deletes the agents' buffer in the context it was made in.
  void ReleaseAgents();
  /// The model-to-view matrix of the stored (shifted) centres: view * actor * shift.
  void ShiftedModelView(vtkRenderer* renderer, vtkActor* actor, vtkMatrix4x4* result) const;

  char* RadiusArrayName = nullptr;
  /// Per agent, five 32-bit words: centre x, y, z (relative to Shift), radius, RGBA bytes.
  vtkNew<vtkOpenGLBufferObject> Agents;
  vtkWeakPointer<vtkOpenGLRenderWindow> AgentsWindow; ///< where Agents was uploaded
  vtkIdType DrawnAgents = 0;
  std::array<double, 3> Shift{ 0, 0, 0 };
  bool AgentColors = false;           ///< the buffer holds scalar colours
  bool ShaderAgentColors = false;     ///< the shader was built for them
  vtkMTimeType ReportedMissingAt = 0; ///< the input time a missing radius array was reported at
  double LargestRadius = 0;           ///< of LargestRadiusOf at LargestRadiusTime (ComputeBounds)
  vtkDataArray* LargestRadiusOf = nullptr;
  vtkMTimeType LargestRadiusTime = 0;
};

#endif
