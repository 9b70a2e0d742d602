/**
 * @class   vtkISRAgentMapper
 * @brief   Draws each point of a polydata as a sphere of its own radius: a ray-cast impostor.
 *
 * An ISR3D run is a cloud of agents (cells), each a sphere with a centre and a radius. Tessellated
 * spheres (vtkGlyph3DMapper) cost tens of triangles an agent; this mapper draws one camera-facing
 * quad an agent (four vertices of an instanced triangle strip, no geometry shader) and, per
 * fragment, intersects the pixel's ray with the sphere: a fragment off the sphere is discarded,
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
 * - The quad covers the sphere's whole projection (the projection of its bounding cube onto the
 *   plane in front of it): the picture does not depend on the camera's angle or distance. An agent
 *   the eye is inside of is not drawn.
 * - Parallel and perspective projections are both exact.
 *
 * Not yet: vtkISRCutoffMapper's cutoffs and clip planes, hardware selection (picking), translucent
 * agents (each agent's front surface is drawn only, as for opaque ones).
 */
#ifndef vtkISRAgentMapper_h
#define vtkISRAgentMapper_h

#include "vtkISRPassesModule.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"

#include <array>

class vtkOpenGLBufferObject;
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

  /// The model-to-view matrix of the stored (shifted) centres: view * actor * shift.
  void ShiftedModelView(vtkRenderer* renderer, vtkActor* actor, vtkMatrix4x4* result) const;

  char* RadiusArrayName = nullptr;
  /// Per agent, five 32-bit words: centre x, y, z (relative to Shift), radius, RGBA bytes.
  vtkNew<vtkOpenGLBufferObject> Agents;
  vtkIdType DrawnAgents = 0;
  std::array<double, 3> Shift{ 0, 0, 0 };
  bool AgentColors = false;           ///< the buffer holds scalar colours
  bool ShaderAgentColors = false;     ///< the shader was built for them
  vtkMTimeType ReportedMissingAt = 0; ///< the input time a missing radius array was reported at
};

#endif
