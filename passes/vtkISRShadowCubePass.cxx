#include "vtkISRShadowCubePass.h"

#include "vtkISRPassUtilities.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkHardwareSelector.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLTexture.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProperty.h"
#include "vtkTextureObject.h"
#include "vtkUniforms.h"
#include "vtk_glew.h"

#include <cmath>
#include <vector>

vtkStandardNewMacro(vtkISRShadowCubePass);

namespace
{
// For each axis, the two in-plane axes (u to the right, v up on its depth map).
constexpr int PlaneAxes[3][2] = { { 1, 2 }, { 2, 0 }, { 0, 1 } };

const char* WallVertexDeclaration = "//VTK::PositionVC::Dec\nout vec4 isrWallPosition;\n";
const char* WallVertexImplementation = "//VTK::PositionVC::Impl\n  isrWallPosition = vertexMC;\n";
// The map is a property texture (the mapper declares and binds `isrShadowMap`); the other
// isr* uniforms are custom uniforms, declared by the mapper from their values.
const char* WallFragmentDeclaration = "//VTK::PositionVC::Dec\nin vec4 isrWallPosition;\n";
// Coverage of the 3x3 neighbourhood (percentage-closer filtering): a map texel covered by the
// model has a depth below 1; the bias keeps the cleared far plane from counting.
const char* WallFragmentImplementation = R"(//VTK::Light::Impl
  {
    vec3 boxCoord = (isrWallPosition.xyz - isrBoxMin) / (isrBoxMax - isrBoxMin);
    vec2 mapCoord = isrAxis == 0 ? boxCoord.yz : (isrAxis == 1 ? boxCoord.zx : boxCoord.xy);
    float covered = 0.0;
    for (int i = -1; i <= 1; ++i)
    {
      for (int j = -1; j <= 1; ++j)
      {
        covered += texture(isrShadowMap, mapCoord + vec2(float(i), float(j)) * isrTexel).r < 0.9999 ? 1.0 : 0.0;
      }
    }
    float shadow = isrShadowStrength * covered / 9.0;
    fragOutput0.rgb = mix(fragOutput0.rgb, isrShadowColor, shadow);
  }
)";

vtkSmartPointer<vtkPolyData> MakeWallPair(const std::array<double, 6>& box, int axis)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  auto normals = vtkSmartPointer<vtkFloatArray>::New();
  normals->SetNumberOfComponents(3);
  normals->SetName("Normals");
  auto quads = vtkSmartPointer<vtkCellArray>::New();
  const int u = PlaneAxes[axis][0], v = PlaneAxes[axis][1];
  for (const int side : { 0, 1 })
  {
    // Outward normal: -axis at the minimum, +axis at the maximum.
    const double sign = side == 0 ? -1.0 : 1.0;
    vtkIdType ids[4];
    const double corners[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
    for (int k = 0; k < 4; ++k)
    {
      double p[3];
      p[axis] = box[2 * axis + side];
      p[u] = box[2 * u + static_cast<int>(corners[k][0])];
      p[v] = box[2 * v + static_cast<int>(corners[k][1])];
      ids[k] = points->InsertNextPoint(p);
      float n[3] = { 0, 0, 0 };
      n[axis] = static_cast<float>(sign);
      normals->InsertNextTuple(n);
    }
    // Counter-clockwise seen from outside: (u, v) order is counter-clockwise seen from +axis.
    if (side == 1)
      quads->InsertNextCell({ ids[0], ids[1], ids[2], ids[3] });
    else
      quads->InsertNextCell({ ids[0], ids[3], ids[2], ids[1] });
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(quads);
  data->GetPointData()->SetNormals(normals);
  return data;
}
}

struct vtkISRShadowCubePass::Resources
{
  vtkNew<vtkOpenGLFramebufferObject> FrameBuffer;
  vtkISRPassUtilities::Texture Maps[3];
  vtkNew<vtkOpenGLTexture> MapTextures[3];
  vtkNew<vtkCamera> MapCamera;
  vtkSmartPointer<vtkActor> Walls[3];
  vtkNew<vtkPolyDataMapper> WallMappers[3];
  std::vector<double> BakedSignature;
};

vtkISRShadowCubePass::vtkISRShadowCubePass()
  : GL(new Resources)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    auto& wall = this->GL->Walls[axis];
    wall = vtkSmartPointer<vtkActor>::New();
    wall->SetMapper(this->GL->WallMappers[axis]);
    wall->GetProperty()->FrontfaceCullingOn();
    wall->GetProperty()->SetAmbient(0.75);
    wall->GetProperty()->SetDiffuse(0.3);
    wall->GetProperty()->SetSpecular(0.0);
    vtkShaderProperty* shaders = wall->GetShaderProperty();
    shaders->AddVertexShaderReplacement("//VTK::PositionVC::Dec", true, WallVertexDeclaration, false);
    shaders->AddVertexShaderReplacement("//VTK::PositionVC::Impl", true, WallVertexImplementation, false);
    shaders->AddFragmentShaderReplacement("//VTK::PositionVC::Dec", true, WallFragmentDeclaration, false);
    shaders->AddFragmentShaderReplacement("//VTK::Light::Impl", true, WallFragmentImplementation, false);
  }
}

vtkISRShadowCubePass::~vtkISRShadowCubePass() = default;

void vtkISRShadowCubePass::SetBounds(const double bounds[6])
{
  std::copy(bounds, bounds + 6, this->Bounds);
  this->HasBounds = true;
  this->Modified();
}

void vtkISRShadowCubePass::ClearBounds()
{
  this->HasBounds = false;
  this->Modified();
}

bool vtkISRShadowCubePass::ComputeBox(vtkRenderer* renderer)
{
  double b[6];
  if (this->HasBounds)
    std::copy(this->Bounds, this->Bounds + 6, b);
  else
    renderer->ComputeVisiblePropBounds(b);
  if (!(b[0] <= b[1] && b[2] <= b[3] && b[4] <= b[5]))
    return false;
  const double diagonal =
    std::sqrt(std::pow(b[1] - b[0], 2) + std::pow(b[3] - b[2], 2) + std::pow(b[5] - b[4], 2));
  const double pad = std::max(this->Padding * diagonal, 1e-6 * std::max(1.0, diagonal));
  for (int i = 0; i < 3; ++i)
  {
    this->Box[2 * i] = b[2 * i] - pad;
    this->Box[2 * i + 1] = b[2 * i + 1] + pad;
  }
  return true;
}

void vtkISRShadowCubePass::Bake(const vtkRenderState* s)
{
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  Resources& gl = *this->GL;

  // What the maps depend on: the box, the resolution, and every prop's redraw time and visibility.
  std::vector<double> signature(this->Box.begin(), this->Box.end());
  signature.push_back(this->DepthResolution);
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    signature.push_back(static_cast<double>(reinterpret_cast<std::uintptr_t>(prop)));
    signature.push_back(prop->GetVisibility());
    signature.push_back(static_cast<double>(prop->GetRedrawMTime()));
  }
  bool fresh = false;
  for (auto& map : gl.Maps)
    fresh = map.Ensure(
              window, this->DepthResolution, this->DepthResolution, vtkISRPassUtilities::Texture::Depth32F) ||
            fresh;
  if (!fresh && signature == gl.BakedSignature)
    return;
  gl.BakedSignature = signature;
  ++this->BakeCount;

  vtkSmartPointer<vtkCamera> userCamera = renderer->GetActiveCamera();
  vtkOpenGLState::ScopedglViewport viewportSaver(state);
  vtkOpenGLState::ScopedglScissor scissorSaver(state);
  vtkOpenGLState::ScopedglEnableDisable scissorTest(state, GL_SCISSOR_TEST);
  gl.FrameBuffer->SetContext(window);
  gl.FrameBuffer->SaveCurrentBindingsAndBuffers();
  gl.FrameBuffer->Bind();
  const double centre[3] = { 0.5 * (this->Box[0] + this->Box[1]), 0.5 * (this->Box[2] + this->Box[3]),
    0.5 * (this->Box[4] + this->Box[5]) };
  for (int axis = 0; axis < 3; ++axis)
  {
    const int u = PlaneAxes[axis][0], v = PlaneAxes[axis][1];
    const double extentAxis = this->Box[2 * axis + 1] - this->Box[2 * axis];
    const double extentU = this->Box[2 * u + 1] - this->Box[2 * u];
    const double extentV = this->Box[2 * v + 1] - this->Box[2 * v];
    vtkCamera* camera = gl.MapCamera;
    double position[3] = { centre[0], centre[1], centre[2] };
    position[axis] += extentAxis; // one extent outside the box, looking down -axis
    double up[3] = { 0, 0, 0 };
    up[v] = 1.0;
    camera->SetFocalPoint(centre);
    camera->SetPosition(position);
    camera->SetViewUp(up);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(0.5 * extentV);
    camera->SetUseExplicitAspectRatio(true);
    camera->SetExplicitAspectRatio(extentU / extentV);
    camera->SetClippingRange(0.5 * extentAxis, 1.5 * extentAxis);
    renderer->SetActiveCamera(camera);

    gl.FrameBuffer->AddDepthAttachment(gl.Maps[axis].Get());
    gl.FrameBuffer->DeactivateDrawBuffers();
    gl.FrameBuffer->DeactivateReadBuffer();
    state->vtkglViewport(0, 0, this->DepthResolution, this->DepthResolution);
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglClearDepth(1.0);
    state->vtkglClear(GL_DEPTH_BUFFER_BIT);
    // The props themselves, not the delegate: other passes in the chain (SSAO) are not needed
    // for depth, and the walls are not props, so they cannot shadow themselves.
    for (int i = 0; i < s->GetPropArrayCount(); ++i)
    {
      vtkProp* prop = s->GetPropArray()[i];
      if (prop->GetVisibility())
        prop->RenderOpaqueGeometry(renderer);
    }
  }
  gl.FrameBuffer->RemoveDepthAttachment();
  gl.FrameBuffer->UnBind();
  gl.FrameBuffer->RestorePreviousBindingsAndBuffers();
  renderer->SetActiveCamera(userCamera);
}

void vtkISRShadowCubePass::RenderWalls(vtkRenderer* renderer)
{
  Resources& gl = *this->GL;
  const float boxMin[3] = { static_cast<float>(this->Box[0]), static_cast<float>(this->Box[2]),
    static_cast<float>(this->Box[4]) };
  const float boxMax[3] = { static_cast<float>(this->Box[1]), static_cast<float>(this->Box[3]),
    static_cast<float>(this->Box[5]) };
  const float texel[2] = { 1.0f / this->DepthResolution, 1.0f / this->DepthResolution };
  const float shadowColor[3] = { static_cast<float>(this->ShadowColor[0]),
    static_cast<float>(this->ShadowColor[1]), static_cast<float>(this->ShadowColor[2]) };
  for (int axis = 0; axis < 3; ++axis)
  {
    vtkActor* wall = gl.Walls[axis];
    gl.WallMappers[axis]->SetInputData(MakeWallPair(this->Box, axis));
    wall->GetProperty()->SetColor(this->WallColor);
    gl.MapTextures[axis]->SetTextureObject(gl.Maps[axis].Get());
    wall->GetProperty()->SetTexture("isrShadowMap", gl.MapTextures[axis]);
    vtkUniforms* uniforms = wall->GetShaderProperty()->GetFragmentCustomUniforms();
    uniforms->SetUniformi("isrAxis", axis);
    uniforms->SetUniform3f("isrBoxMin", boxMin);
    uniforms->SetUniform3f("isrBoxMax", boxMax);
    uniforms->SetUniform2f("isrTexel", texel);
    uniforms->SetUniformf("isrShadowStrength", static_cast<float>(this->ShadowStrength));
    uniforms->SetUniform3f("isrShadowColor", shadowColor);
    wall->RenderOpaqueGeometry(renderer);
  }
}

void vtkISRShadowCubePass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  if (!this->DelegatePass)
  {
    vtkWarningMacro("vtkISRShadowCubePass has no delegate.");
    return;
  }
  vtkRenderer* renderer = s->GetRenderer();
  if (renderer->GetSelector() || !this->ComputeBox(renderer))
  {
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    return;
  }
  this->Bake(s);
  this->DelegatePass->Render(s);
  this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
  this->RenderWalls(renderer);
}

void vtkISRShadowCubePass::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Superclass::ReleaseGraphicsResources(window);
  Resources& gl = *this->GL;
  gl.FrameBuffer->ReleaseGraphicsResources(window);
  for (auto& map : gl.Maps)
    map.Release(window);
  for (auto& wall : gl.Walls)
    wall->ReleaseGraphicsResources(window);
  for (auto& texture : gl.MapTextures)
    texture->ReleaseGraphicsResources(window);
  gl.BakedSignature.clear();
}

void vtkISRShadowCubePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Bounds: " << (this->HasBounds ? "fixed" : "visible props") << "\n";
  os << indent << "Padding: " << this->Padding << "\n";
  os << indent << "DepthResolution: " << this->DepthResolution << "\n";
  os << indent << "ShadowStrength: " << this->ShadowStrength << "\n";
  os << indent << "BakeCount: " << this->BakeCount << "\n";
}
