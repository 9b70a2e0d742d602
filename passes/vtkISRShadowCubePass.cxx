#include "vtkISRShadowCubePass.h"

#include "vtkISRCutoffMapper.h"

#include "vtkISRPassUtilities.h"

#include "vtkActor.h"
#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkDataObject.h"
#include "vtkFloatArray.h"
#include "vtkHardwareSelector.h"
#include "vtkInformation.h"
#include "vtkInformationIntegerKey.h"
#include "vtkInformationObjectBaseVectorKey.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderPass.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkOpenGLTexture.h"
#include "vtkPlane.h"
#include "vtkPlaneCollection.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkShaderProperty.h"
#include "vtkTextureObject.h"
#include "vtkUniforms.h"
#include "vtk_glew.h"

#include <cmath>
#include <cstdlib>
#include <vector>

vtkStandardNewMacro(vtkISRShadowCubePass);
vtkInformationKeyMacro(vtkISRShadowCubePass, PREPARING, Integer);

namespace
{
// For each axis, the two in-plane axes (u to the right, v up on its depth map).
constexpr int PlaneAxes[3][2] = { { 1, 2 }, { 2, 0 }, { 0, 1 } };

constexpr const char* WallMapCoordinates = "isrWallUV";
// The box's least extent along an axis, as a fraction of the model's diagonal.
constexpr double MinimumThickness = 1e-3;

// Each face has its own four vertices, in order (MakeWalls): the face of a vertex is its index
// / 4 (axis * 2 + side). Per vertex, not per fragment (the walls cover much of the screen): the
// face's map coordinates, its row in the map atlas and its shade (isrWallShade, a vertex
// uniform). The map coordinates are a vertex attribute, the corners' 0 and 1 (isrWallUV), not
// derived from vertexMC: that is the position as uploaded, which VTK shifts and scales when the
// box is large, small or far from the origin for its size, and then the walls sampled their maps
// outside [0, 1] (every wall dark, or none).
const char* WallVertexDeclaration =
  "//VTK::PositionVC::Dec\nin vec2 isrWallUV;\nflat out int isrFace;\nflat out float isrAtlasRow;\n"
  "flat out float isrShade;\nout vec2 isrMapUV;\nflat out vec4 isrEdgeWidth;\n";
// The outline is drawn by the walls themselves, a band along each drawn face's edges (no lines
// to depth-fight the walls): the pixels within one pixel of the edge where the face across it is
// not drawn, within 0.6 on each side where it is. isrDrawnFaces: bit 2 * axis + side of each
// drawn face.
const char* WallVertexImplementation = R"(//VTK::PositionVC::Impl
  isrFace = gl_VertexID / 4;
  int isrAxis = isrFace / 2;
  isrMapUV = isrWallUV;
  isrAtlasRow = float(isrAxis);
  isrShade = isrWallShade[isrAxis];
  {
    int u = isrAxis == 0 ? 1 : (isrAxis == 1 ? 2 : 0), v = isrAxis == 0 ? 2 : (isrAxis == 1 ? 0 : 1);
    ivec4 across = ivec4(2 * u, 2 * u + 1, 2 * v, 2 * v + 1); // the faces at u = 0, 1, v = 0, 1
    for (int k = 0; k < 4; ++k)
      isrEdgeWidth[k] = isrOutline * (((isrDrawnFaces >> across[k]) & 1) == 1 ? 0.6 : 1.0);
  }
)";
// The atlas is a property texture (the mapper declares and binds `isrShadowMaps`); the other
// isr* uniforms are custom uniforms, declared by the mapper from their values. The walls are
// unlit, so VTK computes no view-space normal for them (nor sets the normal matrix): they give
// an enclosing SSAO pass their own, the face's inward normal, from the view-space directions of
// the world axes (isrAxisX/Y/Z).
const char* WallFragmentDeclaration =
  "//VTK::PositionVC::Dec\nflat in int isrFace;\nflat in float isrAtlasRow;\nflat in float isrShade;\n"
  "in vec2 isrMapUV;\nflat in vec4 isrEdgeWidth;\n"
  "#define ISR_SSAO_NORMAL vec4((isrFace % 2 == 0 ? 1.0 : -1.0) * (isrFace < 2 ? isrAxisX : "
  "(isrFace < 4 ? isrAxisY : isrAxisZ)) * 0.5 + 0.5, 1.0)\n";
// The three maps are the rows of one atlas: one fetch and no branch (llvmpipe ran the fetch of
// every branch). They hold coverage (1 where the model projects), filtered linearly: one fetch
// gives the 2x2 percentage-closer result, soft over one texel; the comparison against depth is
// made once per texel at bake time. Clamped half a texel inside the row: no bleeding between rows.
const char* WallFragmentImplementation = R"(//VTK::Light::Impl
  {
    float v = clamp(isrMapUV.y, isrHalfTexel, 1.0 - isrHalfTexel);
    vec4 map = texture(isrShadowMaps, vec2(isrMapUV.x, (isrAtlasRow + v) / 3.0));
    // Mono maps are R8 (coverage in red); element maps RGBA, colour premultiplied by coverage
    // (cleared to transparent black), so filtering at an edge keeps the element's colour.
    float covered = isrElementColors > 0.5 ? map.a : map.r;
    // An element's shadow is its colour darkened, so that light elements still cast a shadow.
    vec3 shadow = isrElementColors > 0.5 ? 0.6 * map.rgb / max(map.a, 1.0 / 255.0) : isrShadowColor;
    fragOutput0.rgb = mix(fragOutput0.rgb * isrShade, shadow, isrShadowStrength * covered);
    // Distances to the face's edges in pixels (u = 0, 1, v = 0, 1), against their widths.
    vec2 perPixel = max(fwidth(isrMapUV), vec2(1e-9));
    vec4 distance = vec4(isrMapUV.x, 1.0 - isrMapUV.x, isrMapUV.y, 1.0 - isrMapUV.y) / perPixel.xxyy;
    // Not antialiased: an edge a fraction of a pixel over moves its line by at most a pixel.
    vec4 line = step(distance, isrEdgeWidth);
    fragOutput0.rgb = mix(fragOutput0.rgb, isrOutlineColor, max(max(line.x, line.y), max(line.z, line.w)));
  }
)";

/// What a prop writes into the atlas while it is baked: its colour (element colours) and, when
/// translucent, its opacity as coverage (premultiplied; blended over what is already there, so a
/// translucent element casts a shadow as light as it is translucent). Empty: not baking.
const char* BakedFragment(bool colors, bool opacity)
{
  if (colors)
    return opacity ? "gl_FragData[0] = vec4(diffuseColor * opacity, opacity);"
                   : "gl_FragData[0] = vec4(diffuseColor, 1.0);";
  return opacity ? "gl_FragData[0] = vec4(opacity);" : "";
}

// Depth to coverage: the box lies well inside the maps' depth range (Bake), so any depth below
// the cleared 1.0 is the model, whatever its size or place.
const char* CoverageDeclarations = "uniform sampler2D depthMap;\n";
const char* CoverageImplementation = "  float covered = texture(depthMap, texCoord).r < 1.0 ? 1.0 : 0.0;\n"
                                     "  gl_FragData[0] = vec4(covered, covered, covered, 1.0);\n";

/// The six faces of the box, outward, with flat normals and map coordinates (each face its own
/// vertices).
vtkSmartPointer<vtkPolyData> MakeWalls(const std::array<double, 6>& box)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble(); // VTK shifts (and scales) doubles before its float upload
  auto normals = vtkSmartPointer<vtkFloatArray>::New();
  normals->SetNumberOfComponents(3);
  normals->SetName("Normals");
  auto mapCoordinates = vtkSmartPointer<vtkFloatArray>::New();
  mapCoordinates->SetNumberOfComponents(2);
  mapCoordinates->SetName(WallMapCoordinates);
  auto quads = vtkSmartPointer<vtkCellArray>::New();
  for (int axis = 0; axis < 3; ++axis)
    for (const int side : { 0, 1 })
    {
      const int u = PlaneAxes[axis][0], v = PlaneAxes[axis][1];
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
        const float uv[2] = { static_cast<float>(corners[k][0]), static_cast<float>(corners[k][1]) };
        mapCoordinates->InsertNextTuple(uv);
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
  data->GetPointData()->AddArray(mapCoordinates);
  return data;
}

/**
 * The times of what a prop's depth depends on: its own settings and transform, its mapper's
 * input data and clipping planes, a composite mapper's block visibilities, and the custom
 * shader uniforms (the colour mapping's cutoffs discard fragments). Not the mapper's own time
 * (nor its lookup table's): ParaView modifies the mapper on every render, which would re-bake
 * every frame, and nothing else on a mapper changes the depth.
 */
void AppendShapeTimes(vtkProp* prop, std::vector<double>& signature)
{
  auto* actor = vtkActor::SafeDownCast(prop);
  vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
  if (!mapper)
  {
    signature.push_back(static_cast<double>(prop->GetRedrawMTime()));
    return;
  }
  signature.push_back(static_cast<double>(actor->GetMTime()));
  vtkDataObject* input = mapper->GetNumberOfInputPorts() > 0 ? mapper->GetInputDataObject(0, 0) : nullptr;
  signature.push_back(static_cast<double>(reinterpret_cast<std::uintptr_t>(input)));
  signature.push_back(input ? static_cast<double>(input->GetMTime()) : 0.0);
  vtkPlaneCollection* planes = mapper->GetClippingPlanes();
  signature.push_back(planes ? static_cast<double>(planes->GetMTime()) : 0.0);
  if (planes)
  {
    // A plane moved in place changes its own time, not the collection's.
    vtkCollectionSimpleIterator it;
    planes->InitTraversal(it);
    while (vtkPlane* plane = planes->GetNextPlane(it))
      signature.push_back(static_cast<double>(plane->GetMTime()));
  }
  if (auto* ours = vtkISRCutoffMapper::SafeDownCast(mapper))
    signature.push_back(static_cast<double>(ours->GetClipTime()));
  if (auto* composite = vtkCompositePolyDataMapper2::SafeDownCast(mapper))
    if (vtkCompositeDataDisplayAttributes* blocks = composite->GetCompositeDataDisplayAttributes())
      signature.push_back(static_cast<double>(blocks->GetMTime()));
  vtkShaderProperty* shaders = actor->GetShaderProperty();
  signature.push_back(static_cast<double>(shaders->GetMTime()));
  signature.push_back(static_cast<double>(shaders->GetFragmentCustomUniforms()->GetMTime()));
  signature.push_back(static_cast<double>(shaders->GetVertexCustomUniforms()->GetMTime()));
}
}

struct vtkISRShadowCubePass::Resources
{
  vtkNew<vtkOpenGLFramebufferObject> FrameBuffer;
  vtkISRPassUtilities::Texture Depth; // one depth target, reused for each axis
  vtkISRPassUtilities::Texture Atlas; // the axes' maps as rows: R8 (RGBA8 per element), linear
  std::unique_ptr<vtkOpenGLQuadHelper> CoverageQuad;
  vtkISRPassUtilities::Texture NearestDepth; // element colours: the nearest prop's depth so far
  bool BakingColors = false;                 // the props are drawn for the element colours
  bool BakingOpacity = false;                // translucent props are drawn for their coverage
  vtkNew<vtkOpenGLTexture> AtlasTexture;
  vtkNew<vtkCamera> MapCamera;
  vtkNew<vtkActor> Walls;
  vtkNew<vtkPolyDataMapper> WallMapper;
  std::vector<double> BakedSignature;
  std::vector<unsigned char> Combined; // the three coverage maps on the CPU, for CoverageCombiner
  std::array<double, 6> WallBox{ { 1, -1, 1, -1, 1, -1 } }; // the box the wall geometry was built for
};

vtkISRShadowCubePass::vtkISRShadowCubePass()
  : GL(new Resources)
{
  {
    vtkActor* wall = this->GL->Walls;
    wall->SetMapper(this->GL->WallMapper);
    this->GL->WallMapper->MapDataArrayToVertexAttribute(
      WallMapCoordinates, WallMapCoordinates, vtkDataObject::FIELD_ASSOCIATION_POINTS, -1);
    wall->GetProperty()->FrontfaceCullingOn();
    // Unlit: the walls cover much of the screen; the shader shades each wall pair instead.
    wall->GetProperty()->LightingOff();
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
  const double diagonal = vtkBoundingBox(b).GetDiagonalLength();
  if (!(diagonal > 0) || !std::isfinite(diagonal))
    return false; // a point casts no shadow
  // Everything relative to the diagonal: the padding, and a least thickness that keeps a flat
  // model's box (and its maps' cameras) from collapsing when the padding is 0.
  for (int i = 0; i < 3; ++i)
  {
    const double pad =
      std::max(this->Padding * diagonal, 0.5 * MinimumThickness * diagonal - 0.5 * (b[2 * i + 1] - b[2 * i]));
    this->Box[2 * i] = b[2 * i] - std::max(pad, 0.0);
    this->Box[2 * i + 1] = b[2 * i + 1] + std::max(pad, 0.0);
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
  signature.push_back(this->ElementColors);
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (prop->GetPropertyKeys() && prop->GetPropertyKeys()->Has(PREPARING()))
      continue;
    signature.push_back(static_cast<double>(reinterpret_cast<std::uintptr_t>(prop)));
    signature.push_back(prop->GetVisibility());
    AppendShapeTimes(prop, signature);
  }
  bool fresh = gl.Depth.Ensure(
    window, this->DepthResolution, this->DepthResolution, vtkISRPassUtilities::Texture::Depth32F);
  using vtkISRPassUtilities::Texture;
  fresh = gl.Atlas.Ensure(window, this->DepthResolution, 3 * this->DepthResolution,
            this->ElementColors ? Texture::RGBA8Linear : Texture::R8) ||
          fresh;
  if (this->ElementColors)
    fresh =
      gl.NearestDepth.Ensure(window, this->DepthResolution, 3 * this->DepthResolution, Texture::Depth32F) ||
      fresh;
  bool needed = fresh || signature != gl.BakedSignature;
  // In a parallel view every rank bakes when any rank must: the combination below is collective.
  if (this->BakeSynchronizer)
    needed = this->BakeSynchronizer(needed);
  if (!needed)
    return;
  gl.BakedSignature = signature;
  ++this->BakeCount;
  const GLenum atlasFormat = this->ElementColors ? GL_RGBA : GL_RED;
  const std::size_t atlasBytes = static_cast<std::size_t>(this->DepthResolution) * 3 * this->DepthResolution *
                                 (this->ElementColors ? 4 : 1);

  vtkSmartPointer<vtkCamera> userCamera = renderer->GetActiveCamera();
  vtkOpenGLState::ScopedglViewport viewportSaver(state);
  vtkOpenGLState::ScopedglScissor scissorSaver(state);
  vtkOpenGLState::ScopedglEnableDisable scissorTest(state, GL_SCISSOR_TEST);
  gl.FrameBuffer->SetContext(window);
  gl.FrameBuffer->SaveCurrentBindingsAndBuffers();
  gl.FrameBuffer->Bind();
  if (this->ElementColors)
  {
    // The colours start transparent and the nearest depth far; each axis fills its row.
    vtkOpenGLState::ScopedglClearColor clearColor(state);
    gl.FrameBuffer->AddColorAttachment(0, gl.Atlas.Get());
    gl.FrameBuffer->AddDepthAttachment(gl.NearestDepth.Get());
    gl.FrameBuffer->ActivateDrawBuffers(1);
    state->vtkglViewport(0, 0, this->DepthResolution, 3 * this->DepthResolution);
    state->vtkglDisable(GL_SCISSOR_TEST);
    state->vtkglClearColor(0.0, 0.0, 0.0, 0.0);
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglClearDepth(1.0);
    state->vtkglClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  }
  const double centre[3] = { 0.5 * (this->Box[0] + this->Box[1]), 0.5 * (this->Box[2] + this->Box[3]),
    0.5 * (this->Box[4] + this->Box[5]) };
  if (this->ElementColors)
  {
    // The props go through this pass's shader hooks (their colour instead of lighting) while
    // the maps are drawn.
    gl.BakingColors = true;
    this->PreRender(s);
  }
  for (int axis = 0; axis < 3; ++axis)
  {
    const int u = PlaneAxes[axis][0], v = PlaneAxes[axis][1];
    const double extentAxis = this->Box[2 * axis + 1] - this->Box[2 * axis];
    const double extentU = this->Box[2 * u + 1] - this->Box[2 * u];
    const double extentV = this->Box[2 * v + 1] - this->Box[2 * v];
    vtkCamera* camera = gl.MapCamera;
    double position[3] = { centre[0], centre[1], centre[2] };
    position[axis] += extentAxis; // half an extent outside the box, looking down -axis
    double up[3] = { 0, 0, 0 };
    up[v] = 1.0;
    camera->SetFocalPoint(centre);
    camera->SetPosition(position);
    camera->SetViewUp(up);
    camera->ParallelProjectionOn();
    camera->SetParallelScale(0.5 * extentV);
    camera->SetUseExplicitAspectRatio(true);
    camera->SetExplicitAspectRatio(extentU / extentV);
    // The box spans depths 1/6 to 5/6 of the map (orthographic: depth is linear in distance),
    // so a model touching a wall is inside the range and the cleared 1.0 is only ever "no model".
    camera->SetClippingRange(0.25 * extentAxis, 1.75 * extentAxis);
    renderer->SetActiveCamera(camera);

    this->BakeAxis(s, axis);
  }
  if (this->ElementColors)
  {
    gl.BakingColors = false;
    this->PostRender(s);
  }
  if (this->CoverageCombiner)
  {
    // Each rank baked its own piece: the union of the coverages is the whole model's shadow.
    gl.Combined.resize(atlasBytes);
    gl.FrameBuffer->RemoveDepthAttachment();
    gl.FrameBuffer->AddColorAttachment(0, gl.Atlas.Get());
    gl.FrameBuffer->ActivateReadBuffer(0);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, this->DepthResolution, 3 * this->DepthResolution, atlasFormat, GL_UNSIGNED_BYTE,
      gl.Combined.data());
    this->CoverageCombiner(gl.Combined);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    gl.Atlas.Get()->Bind();
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, this->DepthResolution, 3 * this->DepthResolution, atlasFormat,
      GL_UNSIGNED_BYTE, gl.Combined.data());
    gl.Atlas.Get()->Deactivate();
  }
  gl.FrameBuffer->RemoveColorAttachment(0);
  gl.FrameBuffer->UnBind();
  gl.FrameBuffer->RestorePreviousBindingsAndBuffers();
  renderer->SetActiveCamera(userCamera);
  // The mappers' programs now hold lighting uniforms computed in the map camera's frame and
  // stamped with its (newer) time; with more than a headlight (ParaView's light kit) they would
  // not be recomputed for the user's camera, and the model would be lit from the wrong side.
  userCamera->Modified();
}

void vtkISRShadowCubePass::BakeAxis(const vtkRenderState* s, int axis)
{
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  Resources& gl = *this->GL;
  state->vtkglDisable(GL_SCISSOR_TEST);
  vtkOpenGLState::ScopedglEnableDisable depthTest(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglDepthFunc depthFunc(state);
  vtkOpenGLState::ScopedglEnableDisable blending(state, GL_BLEND);
  state->vtkglDisable(GL_BLEND);
  // The props themselves, not the delegate: other passes in the chain (SSAO) are not needed
  // here, and the walls are not props, so they cannot shadow themselves. The depth test is set
  // here, not inherited: with it off (ParaView leaves it so after its overlays) nothing would be
  // written, and every map after the first frame would be empty.
  auto renderProps = [&]()
  {
    state->vtkglEnable(GL_DEPTH_TEST);
    state->vtkglDepthMask(GL_TRUE);
    for (int i = 0; i < s->GetPropArrayCount(); ++i)
    {
      vtkProp* prop = s->GetPropArray()[i];
      if (prop->GetVisibility() && !(prop->GetPropertyKeys() && prop->GetPropertyKeys()->Has(PREPARING())))
        prop->RenderOpaqueGeometry(renderer);
    }
  };
  if (this->ElementColors)
  {
    // Every prop once, in its own colours (PostReplaceShaderValues), into the axis's row of the
    // atlas: the depth test keeps what is nearest the map's side.
    gl.FrameBuffer->AddColorAttachment(0, gl.Atlas.Get());
    gl.FrameBuffer->AddDepthAttachment(gl.NearestDepth.Get());
    gl.FrameBuffer->ActivateDrawBuffers(1);
    state->vtkglViewport(0, axis * this->DepthResolution, this->DepthResolution, this->DepthResolution);
    state->vtkglDepthFunc(GL_LESS);
    renderProps();
    this->BakeTranslucent(s);
    return;
  }
  // The props' depth seen along the axis, then coverage into the axis's row of the atlas.
  gl.FrameBuffer->RemoveColorAttachment(0);
  gl.FrameBuffer->AddDepthAttachment(gl.Depth.Get());
  gl.FrameBuffer->DeactivateDrawBuffers();
  gl.FrameBuffer->DeactivateReadBuffer();
  state->vtkglViewport(0, 0, this->DepthResolution, this->DepthResolution);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglClearDepth(1.0);
  state->vtkglClear(GL_DEPTH_BUFFER_BIT);
  state->vtkglDepthFunc(GL_LEQUAL);
  renderProps();
  gl.FrameBuffer->RemoveDepthAttachment();
  gl.FrameBuffer->AddColorAttachment(0, gl.Atlas.Get());
  gl.FrameBuffer->ActivateDrawBuffers(1);
  state->vtkglViewport(0, axis * this->DepthResolution, this->DepthResolution, this->DepthResolution);
  state->vtkglDisable(GL_DEPTH_TEST);
  if (vtkShaderProgram* program =
        vtkISRPassUtilities::ReadyQuad(window, gl.CoverageQuad, CoverageDeclarations, CoverageImplementation))
  {
    gl.Depth.Get()->Activate();
    program->SetUniformi("depthMap", gl.Depth.Get()->GetTextureUnit());
    gl.CoverageQuad->Render();
    gl.Depth.Get()->Deactivate();
  }
  this->BakeTranslucent(s);
}

void vtkISRShadowCubePass::BakeTranslucent(const vtkRenderState* s)
{
  std::vector<vtkProp*> translucent;
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkProp* prop = s->GetPropArray()[i];
    if (prop->GetVisibility() && prop->HasTranslucentPolygonalGeometry() &&
        !(prop->GetPropertyKeys() && prop->GetPropertyKeys()->Has(PREPARING())))
      translucent.push_back(prop);
  }
  if (translucent.empty())
    return;
  vtkRenderer* renderer = s->GetRenderer();
  vtkOpenGLState* state = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow())->GetState();
  // Into the axis's row as set up by the caller: coverage over coverage (mono, no depth: over a
  // covered texel it stays covered), or colour over the nearest opaque colour (element colours,
  // depth-tested against it, not written).
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFunction(state);
  state->vtkglEnable(GL_BLEND);
  state->vtkglBlendFunc(GL_ONE, this->ElementColors ? GL_ONE_MINUS_SRC_ALPHA : GL_ONE_MINUS_SRC_COLOR);
  if (this->ElementColors)
    state->vtkglEnable(GL_DEPTH_TEST);
  else
    state->vtkglDisable(GL_DEPTH_TEST);
  // Only the translucent props get this pass's hooks: the opaque ones keep their programs.
  vtkRenderState only(renderer);
  only.SetPropArrayAndCount(translucent.data(), static_cast<int>(translucent.size()));
  only.SetFrameBuffer(s->GetFrameBuffer());
  Resources& gl = *this->GL;
  const bool colors = gl.BakingColors;
  if (colors)
    this->PostRender(s);
  gl.BakingColors = this->ElementColors;
  gl.BakingOpacity = true;
  this->PreRender(&only);
  for (vtkProp* prop : translucent)
    prop->RenderTranslucentPolygonalGeometry(renderer);
  this->PostRender(&only);
  gl.BakingOpacity = false;
  gl.BakingColors = colors;
  if (colors)
    this->PreRender(s);
  state->vtkglDisable(GL_BLEND);
}

bool vtkISRShadowCubePass::PreReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp*)
{
  if ((this->GL->BakingColors || this->GL->BakingOpacity) && vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
    vtkShaderProgram::Substitute(
      fragmentShader, "//VTK::Light::Impl", "//VTK::Light::Impl\n  //VTK::ISRShadowColor::Impl\n", false);
  return true;
}

bool vtkISRShadowCubePass::PostReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper*, vtkProp*)
{
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::ISRShadowColor::Impl",
    BakedFragment(this->GL->BakingColors, this->GL->BakingOpacity), false);
  return true;
}

void vtkISRShadowCubePass::RenderWalls(const vtkRenderState* s)
{
  vtkRenderer* renderer = s->GetRenderer();
  Resources& gl = *this->GL;
  // The walls are drawn through the same passes' shader hooks as the props (an enclosing SSAO
  // pass's G-buffer has a normal output; a shader that did not write it left garbage there,
  // seen as black blotches on the walls).
  vtkActor* walls = gl.Walls;
  if (!walls->GetPropertyKeys())
    walls->SetPropertyKeys(vtk::TakeSmartPointer(vtkInformation::New()));
  walls->GetPropertyKeys()->Remove(vtkOpenGLRenderPass::RenderPasses());
  for (int i = 0; i < s->GetPropArrayCount(); ++i)
  {
    vtkInformation* keys = s->GetPropArray()[i]->GetPropertyKeys();
    if (keys && keys->Has(vtkOpenGLRenderPass::RenderPasses()))
    {
      walls->GetPropertyKeys()->CopyEntry(keys, vtkOpenGLRenderPass::RenderPasses());
      break;
    }
  }
  // New geometry only when the box changes: new input data would be uploaded again.
  if (gl.WallBox != this->Box)
  {
    gl.WallMapper->SetInputData(MakeWalls(this->Box));
    gl.WallBox = this->Box;
  }
  vtkActor* wall = gl.Walls;
  wall->GetProperty()->SetColor(this->WallColor);
  // Only when the atlas is new: SetTexture modifies the property, which makes the mapper check
  // (and rebuild) its shader.
  if (gl.AtlasTexture->GetTextureObject() != gl.Atlas.Get())
  {
    gl.AtlasTexture->SetTextureObject(gl.Atlas.Get());
    wall->GetProperty()->SetTexture("isrShadowMaps", gl.AtlasTexture);
  }
  const float shadowColor[3] = { static_cast<float>(this->ShadowColor[0]),
    static_cast<float>(this->ShadowColor[1]), static_cast<float>(this->ShadowColor[2]) };
  // A fixed shade per wall pair (the floor darkest) reads as a lit box without lighting.
  const float shade[3] = { 0.97f, 1.0f, 0.92f };
  vtkUniforms* vertexUniforms = wall->GetShaderProperty()->GetVertexCustomUniforms();
  vertexUniforms->SetUniform3f("isrWallShade", shade);
  vtkUniforms* uniforms = wall->GetShaderProperty()->GetFragmentCustomUniforms();
  uniforms->SetUniformf("isrShadowStrength", static_cast<float>(this->ShadowStrength));
  uniforms->SetUniform3f("isrShadowColor", shadowColor);
  uniforms->SetUniformf("isrHalfTexel", 0.5f / static_cast<float>(this->DepthResolution));
  uniforms->SetUniformf("isrElementColors", this->ElementColors ? 1.0f : 0.0f);
  const float outlineColor[3] = { 0.55f, 0.56f, 0.6f };
  uniforms->SetUniform3f("isrOutlineColor", outlineColor);
  vertexUniforms->SetUniformi("isrDrawnFaces", this->DrawnFaces(renderer));
  vertexUniforms->SetUniformf("isrOutline", this->Outline ? 1.0f : 0.0f);
  // World axes in view space: the columns of the view rotation (the walls' matrix is identity).
  vtkMatrix4x4* view = renderer->GetActiveCamera()->GetViewTransformMatrix();
  static const char* axes[3] = { "isrAxisX", "isrAxisY", "isrAxisZ" };
  for (int axis = 0; axis < 3; ++axis)
  {
    const float direction[3] = { static_cast<float>(view->GetElement(0, axis)),
      static_cast<float>(view->GetElement(1, axis)), static_cast<float>(view->GetElement(2, axis)) };
    uniforms->SetUniform3f(axes[axis], direction);
  }
  wall->RenderOpaqueGeometry(renderer);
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
  // Picking: hand the props to the selector as vtkRenderer would (VTK's pass path loses the
  // per-prop ids); the walls are not pickable.
  if (vtkHardwareSelector* selector = renderer->GetSelector())
  {
    this->NumberOfRenderedProps = selector->Render(renderer, s->GetPropArray(), s->GetPropArrayCount());
    return;
  }
  if (!this->ComputeBox(renderer))
  {
    this->DelegatePass->Render(s);
    this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
    return;
  }
  this->Bake(s);
  this->DelegatePass->Render(s);
  this->NumberOfRenderedProps = this->DelegatePass->GetNumberOfRenderedProps();
  this->RenderWalls(s);
}

int vtkISRShadowCubePass::DrawnFaces(vtkRenderer* renderer) const
{
  // The faces whose inner side faces the camera (front-face culling keeps exactly these).
  vtkCamera* camera = renderer->GetActiveCamera();
  double eye[3], direction[3];
  camera->GetPosition(eye);
  camera->GetDirectionOfProjection(direction);
  const bool parallel = camera->GetParallelProjection();
  int drawn = 0; // bit 2 * axis + side
  for (int axis = 0; axis < 3; ++axis)
    for (int side = 0; side < 2; ++side)
    {
      const double outward = side == 0 ? -1.0 : 1.0;
      const double facing =
        parallel ? outward * direction[axis] : outward * (this->Box[2 * axis + side] - eye[axis]);
      if (facing > 0)
        drawn |= 1 << (2 * axis + side);
    }
  return drawn;
}

void vtkISRShadowCubePass::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Superclass::ReleaseGraphicsResources(window);
  Resources& gl = *this->GL;
  gl.FrameBuffer->ReleaseGraphicsResources(window);
  gl.CoverageQuad.reset();
  gl.NearestDepth.Release(window);
  gl.Depth.Release(window);
  gl.Atlas.Release(window);
  gl.Walls->ReleaseGraphicsResources(window);
  gl.AtlasTexture->ReleaseGraphicsResources(window);
  gl.BakedSignature.clear();
}

void vtkISRShadowCubePass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Bounds: " << (this->HasBounds ? "fixed" : "visible props") << "\n";
  os << indent << "Padding: " << this->Padding << "\n";
  os << indent << "DepthResolution: " << this->DepthResolution << "\n";
  os << indent << "ShadowStrength: " << this->ShadowStrength << "\n";
  os << indent << "ElementColors: " << this->ElementColors << "\n";
  os << indent << "BakeCount: " << this->BakeCount << "\n";
}
