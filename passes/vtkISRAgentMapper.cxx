#include "vtkISRAgentMapper.h"

#include "vtkActor.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLActor.h"
#include "vtkOpenGLBufferObject.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkUnsignedCharArray.h"

#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

vtkStandardNewMacro(vtkISRAgentMapper);

namespace
{
/// One triangle an agent (gl_VertexID 0 to 2, gl_InstanceID the agent) around the sphere's outline:
/// in the plane through the centre facing the eye, the cone of the eye's rays that touch the sphere
/// cuts a circle of radius r d / sqrt(d^2 - r^2) (d: the eye's distance; r with a parallel
/// projection); the triangle is the equilateral one whose inscribed circle that is.
const char* const AgentVertexShader = R"(//VTK::System::Dec
in vec4 centerRadiusMC;
in vec4 agentColorMC;
uniform mat4 MCVCMatrix;
uniform mat4 VCDCMatrix;
uniform int cameraParallel;
out vec4 vertexVCVSOutput;
flat out vec3 centerVCVSOutput;
flat out float radiusVCVSOutput;
flat out vec4 agentColorVSOutput;
void main()
{
  vec4 center = MCVCMatrix * vec4(centerRadiusMC.xyz, 1.0);
  float radius = centerRadiusMC.w * length(MCVCMatrix[0].xyz);
  centerVCVSOutput = center.xyz;
  radiusVCVSOutput = radius;
  agentColorVSOutput = agentColorMC;
  vec3 toEye = vec3(0.0, 0.0, 1.0);
  float outline = radius;
  if (cameraParallel == 0)
  {
    float distance2 = dot(center.xyz, center.xyz);
    if (distance2 <= radius * radius || center.z >= 0.0)
    {
      // The eye is inside the sphere or the sphere behind the eye: not drawn.
      gl_Position = vec4(0.0, 0.0, -2.0, 1.0);
      vertexVCVSOutput = center;
      return;
    }
    toEye = -center.xyz * inversesqrt(distance2);
    outline = radius * sqrt(distance2 / (distance2 - radius * radius));
  }
  vec3 across = normalize(vec3(toEye.z, 0.0, -toEye.x));
  vec3 up = cross(toEye, across);
  float angle = 1.5707963 + 2.0943951 * float(gl_VertexID);
  vertexVCVSOutput = vec4(center.xyz + 2.0 * outline * (cos(angle) * across + sin(angle) * up), 1.0);
  gl_Position = VCDCMatrix * vertexVCVSOutput;
}
)";

/// The ray through the fragment, from its point on the quad (near the sphere, for precision)
/// along the view direction, meets the sphere or the fragment is discarded.
const char* const AgentDepth = R"(
  vec3 rayDirection = cameraParallel != 0 ? vec3(0.0, 0.0, -1.0) : normalize(vertexVC.xyz);
  vec3 fromCenter = vertexVC.xyz - centerVCVSOutput;
  float halfB = dot(fromCenter, rayDirection);
  float discriminant = halfB * halfB - (dot(fromCenter, fromCenter) - radiusVCVSOutput * radiusVCVSOutput);
  if (discriminant < 0.0) { discard; }
  vec3 normalVCVSOutput = (fromCenter + (-halfB - sqrt(discriminant)) * rayDirection) / radiusVCVSOutput;
  vertexVC = vec4(centerVCVSOutput + normalVCVSOutput * radiusVCVSOutput, 1.0);
  // Only the depth row and w of the projection (VTK's matrices are column vectors here).
  float isrClipZ = dot(vec4(VCDCMatrix[0][2], VCDCMatrix[1][2], VCDCMatrix[2][2], VCDCMatrix[3][2]), vertexVC);
  float isrClipW = dot(vec4(VCDCMatrix[0][3], VCDCMatrix[1][3], VCDCMatrix[2][3], VCDCMatrix[3][3]), vertexVC);
  gl_FragDepth = clamp(0.5 * isrClipZ / isrClipW + 0.5, 0.0, 1.0);
)";

/// A finite, positive radius or 0.
float RadiusOf(vtkDataArray* radii, vtkIdType agent)
{
  const double radius = radii->GetComponent(agent, 0);
  return std::isfinite(radius) && radius > 0 ? static_cast<float>(radius) : 0.0f;
}
}

vtkISRAgentMapper::vtkISRAgentMapper()
{
  this->SetRadiusArrayName("radius");
  this->Agents->SetType(vtkOpenGLBufferObject::ArrayBuffer);
}

vtkISRAgentMapper::~vtkISRAgentMapper()
{
  this->ReleaseAgents();
  this->SetRadiusArrayName(nullptr);
}

void vtkISRAgentMapper::ComputeBounds()
{
  vtkMath::UninitializeBounds(this->Bounds);
  vtkPolyData* input = this->GetInput();
  if (!input || !input->GetPoints() || input->GetNumberOfPoints() == 0)
    return;
  input->GetPoints()->GetBounds(this->Bounds);
  vtkDataArray* radii =
    this->RadiusArrayName ? input->GetPointData()->GetArray(this->RadiusArrayName) : nullptr;
  // Asked several times a frame (culling, clipping range): the largest radius is kept.
  const vtkMTimeType time = std::max(input->GetMTime(), radii ? radii->GetMTime() : 0);
  if (radii != this->LargestRadiusOf || time != this->LargestRadiusTime)
  {
    this->LargestRadius = 0;
    for (vtkIdType agent = 0; radii && agent < radii->GetNumberOfTuples(); ++agent)
      this->LargestRadius = std::max(this->LargestRadius, static_cast<double>(RadiusOf(radii, agent)));
    this->LargestRadiusOf = radii;
    this->LargestRadiusTime = time;
  }
  const double largest = this->LargestRadius;
  for (int axis = 0; axis < 3; ++axis)
  {
    this->Bounds[2 * axis] -= largest;
    this->Bounds[2 * axis + 1] += largest;
  }
}

void vtkISRAgentMapper::GetShaderTemplate(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* renderer, vtkActor* actor)
{
  this->Superclass::GetShaderTemplate(shaders, renderer, actor);
  shaders[vtkShader::Vertex]->SetSource(AgentVertexShader);
  shaders[vtkShader::Geometry]->SetSource("");
}

void vtkISRAgentMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* renderer, vtkActor* actor)
{
  std::string fragment = shaders[vtkShader::Fragment]->GetSource();
  vtkShaderProgram::Substitute(fragment, "//VTK::PositionVC::Dec", "in vec4 vertexVCVSOutput;");
  vtkShaderProgram::Substitute(fragment, "//VTK::PositionVC::Impl", "vec4 vertexVC = vertexVCVSOutput;");
  vtkShaderProgram::Substitute(fragment, "//VTK::Normal::Dec",
    "uniform mat4 VCDCMatrix;\nflat in vec3 centerVCVSOutput;\n"
    "flat in float radiusVCVSOutput;\nflat in vec4 agentColorVSOutput;");
  vtkShaderProgram::Substitute(fragment, "//VTK::Depth::Impl", AgentDepth);
  vtkShaderProgram::Substitute(fragment, "//VTK::Normal::Impl", "");
  vtkShaderProgram::Substitute(
    fragment, "//VTK::Color::Impl", "//VTK::Color::Impl\n//VTK::ISRAgentColor::Impl", false);
  // What VTK would add for its clipping planes, surface edges and picking reads outputs of its own
  // vertex shader, which this one does not write: those features are left out (not drawn).
  for (const char* tag : { "//VTK::Clip::Dec", "//VTK::Clip::Impl", "//VTK::Edges::Dec", "//VTK::Edges::Impl",
         "//VTK::Picking::Dec", "//VTK::Picking::Impl" })
    vtkShaderProgram::Substitute(fragment, tag, "");
  shaders[vtkShader::Fragment]->SetSource(fragment);

  this->Superclass::ReplaceShaderValues(shaders, renderer, actor);

  // After VTK's colour code (it declares the colours from the property): each agent's own.
  fragment = shaders[vtkShader::Fragment]->GetSource();
  vtkShaderProgram::Substitute(fragment, "//VTK::ISRAgentColor::Impl",
    this->AgentColors ? "  ambientColor = ambientIntensity * agentColorVSOutput.rgb;\n"
                        "  diffuseColor = diffuseIntensity * agentColorVSOutput.rgb;\n"
                        "  opacity = opacity * agentColorVSOutput.a;"
                      : "");
  shaders[vtkShader::Fragment]->SetSource(fragment);
  this->ShaderAgentColors = this->AgentColors;
}

bool vtkISRAgentMapper::GetNeedToRebuildShaders(
  vtkOpenGLHelper& cellBO, vtkRenderer* renderer, vtkActor* actor)
{
  // The superclass first: it also brings its lighting state up to date.
  const bool superclassNeeds = this->Superclass::GetNeedToRebuildShaders(cellBO, renderer, actor);
  return superclassNeeds || this->ShaderAgentColors != this->AgentColors;
}

void vtkISRAgentMapper::ShiftedModelView(vtkRenderer* renderer, vtkActor* actor, vtkMatrix4x4* result) const
{
  // VTK's key matrices are transposed (for OpenGL): the products run right to left.
  vtkMatrix4x4 *worldToView, *viewToDisplay, *worldToDisplay;
  vtkMatrix3x3* normals;
  static_cast<vtkOpenGLCamera*>(renderer->GetActiveCamera())
    ->GetKeyMatrices(renderer, worldToView, normals, viewToDisplay, worldToDisplay);
  vtkNew<vtkMatrix4x4> modelToView;
  modelToView->DeepCopy(worldToView);
  if (!actor->GetIsIdentity())
  {
    vtkMatrix4x4* modelToWorld;
    vtkMatrix3x3* actorNormals;
    static_cast<vtkOpenGLActor*>(actor)->GetKeyMatrices(modelToWorld, actorNormals);
    vtkMatrix4x4::Multiply4x4(modelToWorld, worldToView, modelToView);
  }
  vtkNew<vtkMatrix4x4> shift;
  for (int axis = 0; axis < 3; ++axis)
    shift->SetElement(3, axis, this->Shift[axis]);
  vtkMatrix4x4::Multiply4x4(shift, modelToView, result);
}

void vtkISRAgentMapper::SetCameraShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* renderer, vtkActor* actor)
{
  vtkShaderProgram* program = cellBO.Program;
  vtkMatrix4x4 *worldToView, *viewToDisplay, *worldToDisplay;
  vtkMatrix3x3* normals;
  auto* camera = static_cast<vtkOpenGLCamera*>(renderer->GetActiveCamera());
  camera->GetKeyMatrices(renderer, worldToView, normals, viewToDisplay, worldToDisplay);
  program->SetUniformMatrix("VCDCMatrix", viewToDisplay);
  vtkNew<vtkMatrix4x4> modelToView;
  this->ShiftedModelView(renderer, actor, modelToView);
  program->SetUniformMatrix("MCVCMatrix", modelToView);
  program->SetUniformi("cameraParallel", camera->GetParallelProjection());
}

void vtkISRAgentMapper::SetMapperShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* renderer, vtkActor* actor)
{
  // Also when the shader cache reloaded the program (the VAO was released then).
  if (this->VBOBuildTime > cellBO.AttributeUpdateTime ||
      cellBO.ShaderSourceTime > cellBO.AttributeUpdateTime ||
      cellBO.VAO->GetMTime() > cellBO.AttributeUpdateTime)
  {
    cellBO.VAO->Bind();
    const size_t stride = 5 * sizeof(float);
    // The colours are an input only while the shader uses them (the compiler drops them otherwise).
    const bool colors = cellBO.Program->IsAttributeUsed("agentColorMC");
    if (!cellBO.VAO->AddAttributeArrayWithDivisor(
          cellBO.Program, this->Agents, "centerRadiusMC", 0, stride, VTK_FLOAT, 4, false, 1, false) ||
        (colors && !cellBO.VAO->AddAttributeArrayWithDivisor(cellBO.Program, this->Agents, "agentColorMC",
                     4 * sizeof(float), stride, VTK_UNSIGNED_CHAR, 4, true, 1, false)))
      vtkErrorMacro("the agents' buffer could not be bound to the shader's inputs");
    cellBO.AttributeUpdateTime.Modified();
  }
  this->Superclass::SetMapperShaderParameters(cellBO, renderer, actor);
}

void vtkISRAgentMapper::BuildBufferObjects(vtkRenderer* renderer, vtkActor* actor)
{
  vtkPolyData* input = this->CurrentInput;
  this->DrawnAgents = 0;
  this->VBOBuildTime.Modified();
  if (!input || !input->GetPoints())
    return;
  vtkDataArray* radii =
    this->RadiusArrayName ? input->GetPointData()->GetArray(this->RadiusArrayName) : nullptr;
  if (!radii || radii->GetNumberOfTuples() < input->GetNumberOfPoints())
  {
    if (this->ReportedMissingAt != input->GetMTime())
      vtkErrorMacro("the agents have " << (radii ? "too few radii in" : "no") << " the point array \""
                                       << (this->RadiusArrayName ? this->RadiusArrayName : "")
                                       << "\": nothing is drawn");
    this->ReportedMissingAt = input->GetMTime();
    return;
  }
  // Colours per agent, not a texture of interpolated values (the sphere is one colour).
  int cellFlag = 0;
  const vtkTypeBool interpolate = this->InterpolateScalarsBeforeMapping;
  this->InterpolateScalarsBeforeMapping = 0;
  this->MapScalars(input, 1.0, cellFlag);
  this->InterpolateScalarsBeforeMapping = interpolate;
  // RGBA or RGB per point; anything else (cell colours, a single colour) is the property's.
  const int components = this->Colors ? this->Colors->GetNumberOfComponents() : 0;
  this->AgentColors = this->Colors && cellFlag == 0 && (components == 3 || components == 4) &&
                      this->Colors->GetNumberOfTuples() == input->GetNumberOfPoints();
  double bounds[6];
  input->GetPoints()->GetBounds(bounds);
  for (int axis = 0; axis < 3; ++axis)
    this->Shift[axis] = 0.5 * (bounds[2 * axis] + bounds[2 * axis + 1]);

  std::vector<float> packed;
  packed.reserve(5 * static_cast<size_t>(input->GetNumberOfPoints()));
  for (vtkIdType agent = 0; agent < input->GetNumberOfPoints(); ++agent)
  {
    const float radius = RadiusOf(radii, agent);
    if (radius <= 0)
      continue;
    double center[3];
    input->GetPoint(agent, center);
    for (int axis = 0; axis < 3; ++axis)
      packed.push_back(static_cast<float>(center[axis] - this->Shift[axis]));
    packed.push_back(radius);
    unsigned char color[4] = { 255, 255, 255, 255 };
    if (this->AgentColors)
      std::memcpy(color, this->Colors->GetPointer(components * agent), components);
    float word;
    std::memcpy(&word, color, sizeof(word));
    packed.push_back(word);
  }
  this->DrawnAgents = static_cast<vtkIdType>(packed.size() / 5);
  if (!packed.empty())
  {
    this->Agents->Upload(packed, vtkOpenGLBufferObject::ArrayBuffer);
    this->AgentsWindow = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  }
  (void)actor;
}

void vtkISRAgentMapper::RenderPieceDraw(vtkRenderer* renderer, vtkActor* actor)
{
  if (this->DrawnAgents == 0)
    return;
  this->UpdateShaders(this->Primitives[PrimitiveTris], renderer, actor);
  glDrawArraysInstanced(GL_TRIANGLES, 0, 3, static_cast<GLsizei>(this->DrawnAgents));
}

void vtkISRAgentMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->ReleaseAgents();
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkISRAgentMapper::ReleaseAgents()
{
  // With the context the buffer was made in current: a release can come from outside a render
  // (an actor removed, a mapper deleted) while another context, or none, is current.
  if (this->AgentsWindow)
    this->AgentsWindow->PushContext();
  this->Agents->ReleaseGraphicsResources();
  if (this->AgentsWindow)
    this->AgentsWindow->PopContext();
  this->AgentsWindow = nullptr;
  this->DrawnAgents = 0;
}

void vtkISRAgentMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RadiusArrayName: " << (this->RadiusArrayName ? this->RadiusArrayName : "(none)") << "\n";
  os << indent << "DrawnAgents: " << this->DrawnAgents << "\n";
}
