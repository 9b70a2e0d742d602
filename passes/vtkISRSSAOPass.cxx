#include "vtkISRSSAOPass.h"

#include "vtkISRPassUtilities.h"
#include "vtkISRRandom.h"
#include "vtkISRSSAOShaders.h"

#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkHardwareSelector.h"
#include "vtkMatrix4x4.h"
#include "vtkMatrixToHomogeneousTransform.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkProp.h"
#include "vtkPropCollection.h"
#include "vtkRenderState.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

vtkStandardNewMacro(vtkISRSSAOPass);

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr int NoiseSize = 4;

/**
 * Weights of the blur of `radius` (0: none) at offsets 0..6 (one side of a symmetric kernel).
 * Radius 1 is [1 2 2 2 1] / 8, whose response is zero at periods of 4 and 2 texels, so the 4x4
 * noise tile cancels exactly on smooth surfaces (a Gaussian alone leaves it as a grid); a larger
 * radius convolves it with a Gaussian of sigma (radius - 1) / 2: half-width radius + 1, at most 5.
 */
std::array<float, 7> BlurWeights(int radius)
{
  std::array<float, 7> weights{ { 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f } };
  if (radius <= 0)
    return weights;
  const int spread = std::min(radius, 4) - 1;
  const double tile[5] = { 0.125, 0.25, 0.25, 0.25, 0.125 }; // offsets -2..2
  const double sigma = 0.5 * std::max(spread, 1);
  std::vector<double> gauss(2 * spread + 1);
  double gaussTotal = 0;
  for (int i = -spread; i <= spread; ++i)
    gaussTotal += gauss[i + spread] = std::exp(-0.5 * i * i / (sigma * sigma));
  double w[7] = { 0, 0, 0, 0, 0, 0, 0 };
  for (int i = -spread; i <= spread; ++i)
    for (int j = -2; j <= 2; ++j)
      if (i + j >= 0)
        w[i + j] += gauss[i + spread] / gaussTotal * tile[j + 2];
  for (int i = 0; i < 7; ++i)
    weights[i] = static_cast<float>(w[i]);
  return weights;
}

/// Milliseconds between laps with the GPU drained at each (or nothing at all when off).
struct StageClock
{
  explicit StageClock(bool on)
    : On(on)
  {
    if (on)
      glFinish();
    this->Start = std::chrono::steady_clock::now();
  }
  double Lap()
  {
    if (!this->On)
      return 0.0;
    glFinish();
    const auto now = std::chrono::steady_clock::now();
    const double ms = std::chrono::duration<double, std::milli>(now - this->Start).count();
    this->Start = now;
    return ms;
  }
  bool On;
  std::chrono::steady_clock::time_point Start;
};

/// A guard band's width on each side of a tile, in pixels.
enum Side
{
  Left,
  Right,
  Bottom,
  Top
};
using GuardBand = std::array<int, 4>;

/**
 * For the G-buffer and the occlusion of a tile with a guard band: the camera's clip x and y
 * mapped (its UserTransform, which VTK applies after the projection) so that the tile's frustum
 * covers the buffer's pixels from band[Left] to band[Left] + width and from band[Bottom] to
 * band[Bottom] + height: x' = x width / W + w ((2 band[Left] + width) / W - 1) for a buffer W
 * wide, and so for y. Depth is unchanged, so the composite writes the depth the tile would have
 * had. Restored on destruction.
 */
class WidenedProjection
{
public:
  WidenedProjection(vtkCamera* camera, const GuardBand& band, int width, int height)
  {
    const int bufferWidth = width + band[Left] + band[Right],
              bufferHeight = height + band[Bottom] + band[Top];
    if (!camera || (bufferWidth == width && bufferHeight == height))
      return;
    this->Camera = camera;
    this->Saved = camera->GetUserTransform();
    vtkNew<vtkMatrix4x4> map;
    map->SetElement(0, 0, static_cast<double>(width) / bufferWidth);
    map->SetElement(0, 3, (2.0 * band[Left] + width) / bufferWidth - 1.0);
    map->SetElement(1, 1, static_cast<double>(height) / bufferHeight);
    map->SetElement(1, 3, (2.0 * band[Bottom] + height) / bufferHeight - 1.0);
    if (this->Saved)
      vtkMatrix4x4::Multiply4x4(map, this->Saved->GetMatrix(), map);
    vtkNew<vtkMatrixToHomogeneousTransform> widened;
    widened->SetInput(map);
    camera->SetUserTransform(widened);
  }
  ~WidenedProjection()
  {
    if (this->Camera)
      this->Camera->SetUserTransform(this->Saved);
  }
  WidenedProjection(const WidenedProjection&) = delete;
  WidenedProjection& operator=(const WidenedProjection&) = delete;

private:
  vtkCamera* Camera = nullptr;
  vtkSmartPointer<vtkHomogeneousTransform> Saved;
};

/// The depth texture's filter, sent when it is next bound (linear only for the horizon samples).
void SetDepthFiltering(vtkTextureObject* depth, int filter)
{
  depth->SetMinificationFilter(filter);
  depth->SetMagnificationFilter(filter);
}
}

struct vtkISRSSAOPass::Resources
{
  vtkNew<vtkOpenGLFramebufferObject> FrameBuffer;
  vtkISRPassUtilities::Texture Color, Normal, Depth, AO, AOHalfBlurred, AOBlurred, Noise;
  std::unique_ptr<vtkOpenGLQuadHelper> AOQuad, BlurQuad, CombineQuad;
  int Width = 0, Height = 0, X = 0, Y = 0; ///< the viewport (tiled) the pass renders
  GuardBand Band{};                        ///< around the viewport in the G-buffer
  int BufferWidth() const { return this->Width + this->Band[Left] + this->Band[Right]; }
  int BufferHeight() const { return this->Height + this->Band[Bottom] + this->Band[Top]; }
  int AOWidth = 0, AOHeight = 0;
  int CompiledKernelSize = 0;
  bool CompiledNormalsFromDepth = false;
  int CompiledMode = -1;
  std::vector<float> Kernel;
  bool RenderingDelegate = false;
  std::string BlurDefines; ///< the blur shader's variant (bilateral or plain)
  /// The frame's projection, transposed for vtkShaderProgram, and the rows of it that
  /// reconstruct positions from depth (vtkISRSSAOShaders::Reconstruction).
  vtkNew<vtkMatrix4x4> Projection;
  float ZFromDepth[4] = { 0, 0, 0, 0 }, WFromZ[2] = { 0, 0 }, XYFromZ[4] = { 0, 0, 0, 0 },
        InverseDiagonal[2] = { 0, 0 };
  void SetProjection(vtkMatrix4x4* projection);
  void SetReconstructionUniforms(vtkShaderProgram* program) const;
};

void vtkISRSSAOPass::Resources::SetProjection(vtkMatrix4x4* p)
{
  auto at = [p](int row, int column) { return p->GetElement(row, column); };
  const double reconstruction[12] = { at(2, 3) + at(3, 3), -2 * at(3, 3), 2 * at(3, 2), -at(3, 2) - at(2, 2),
    at(3, 2), at(3, 3), at(0, 2), at(1, 2), at(0, 3), at(1, 3), 1 / at(0, 0), 1 / at(1, 1) };
  float* targets[12] = { &ZFromDepth[0], &ZFromDepth[1], &ZFromDepth[2], &ZFromDepth[3], &WFromZ[0],
    &WFromZ[1], &XYFromZ[0], &XYFromZ[1], &XYFromZ[2], &XYFromZ[3], &InverseDiagonal[0],
    &InverseDiagonal[1] };
  for (int i = 0; i < 12; ++i)
    *targets[i] = static_cast<float>(reconstruction[i]);
  this->Projection->DeepCopy(p);
  this->Projection->Transpose(); // vtkShaderProgram uploads row-major data as GL's column-major
}

void vtkISRSSAOPass::Resources::SetReconstructionUniforms(vtkShaderProgram* program) const
{
  program->SetUniform4f("zFromDepth", this->ZFromDepth);
  program->SetUniform2f("wFromZ", this->WFromZ);
  program->SetUniform4f("xyFromZ", this->XYFromZ);
  program->SetUniform2f("inverseDiagonal", this->InverseDiagonal);
}

vtkISRSSAOPass::vtkISRSSAOPass()
  : GL(new Resources)
{
}

vtkISRSSAOPass::~vtkISRSSAOPass() = default;

std::vector<float> vtkISRSSAOPass::GenerateKernel(int size, std::uint64_t seed)
{
  vtkISRRandom random{ seed };
  std::vector<float> kernel;
  for (int i = 0; i < size; ++i)
  {
    // Polar angle from the normal below 85 degrees, any azimuth (thesis, section 4.4.3).
    const double theta = random.Uniform(0.0, 85.0) * Pi / 180.0;
    const double phi = random.Uniform(0.0, 2.0 * Pi);
    double scale = static_cast<double>(i) / size;
    scale = 0.1 + 0.9 * scale * scale;
    kernel.push_back(static_cast<float>(scale * std::sin(theta) * std::cos(phi)));
    kernel.push_back(static_cast<float>(scale * std::sin(theta) * std::sin(phi)));
    kernel.push_back(static_cast<float>(scale * std::cos(theta)));
  }
  return kernel;
}

std::vector<float> vtkISRSSAOPass::GenerateNoise(std::uint64_t seed)
{
  vtkISRRandom random{ seed };
  std::vector<float> noise;
  for (int i = 0; i < NoiseSize * NoiseSize; ++i)
  {
    const double angle = random.Uniform(0.0, 2.0 * Pi);
    noise.push_back(static_cast<float>(std::cos(angle)));
    noise.push_back(static_cast<float>(std::sin(angle)));
    noise.push_back(0.0f);
  }
  return noise;
}

void vtkISRSSAOPass::SetBounds(const double bounds[6])
{
  if (this->HasBounds && std::equal(bounds, bounds + 6, this->Bounds))
    return;
  std::copy(bounds, bounds + 6, this->Bounds);
  this->HasBounds = true;
  this->Modified();
}

void vtkISRSSAOPass::ClearBounds()
{
  if (this->HasBounds)
  {
    this->HasBounds = false;
    this->Modified();
  }
}

bool vtkISRSSAOPass::SceneBounds(vtkRenderer* renderer, double bounds[6]) const
{
  if (this->HasBounds)
    std::copy(this->Bounds, this->Bounds + 6, bounds);
  else
    renderer->ComputeVisiblePropBounds(bounds);
  return bounds[0] <= bounds[1] && bounds[2] <= bounds[3] && bounds[4] <= bounds[5];
}

double vtkISRSSAOPass::ComputeRadius(vtkRenderer* renderer)
{
  if (this->Radius > 0.0)
    return this->Radius;
  double bounds[6];
  if (!this->SceneBounds(renderer, bounds))
    return 0.0;
  const double diagonal = vtkBoundingBox(bounds).GetDiagonalLength();
  return std::isfinite(diagonal) ? this->RelativeRadius * diagonal : 0.0;
}

int vtkISRSSAOPass::GuardBandPixels(double radiusPixels, int blurRadius, double resolutionScale, int limit)
{
  const int largest = limit / 4 * 4;
  if (largest <= 0)
    return 0;
  if (!(radiusPixels < largest)) // also NaN
    return largest;
  const double blur = blurRadius > 0 ? (blurRadius + 1) / std::max(resolutionScale, 1e-3) : 0.0;
  const int reach = static_cast<int>(std::ceil(std::max(radiusPixels, 0.0) + blur + 2.0));
  // The first width at least `reach` whose occlusion texels are a whole multiple of 4, tried up to
  // 64 pixels further (0.7 finds 40; a scale like 0.63 has none near and takes the multiple of 4).
  for (int pixels = reach; pixels <= std::min(largest, reach + 64); ++pixels)
  {
    const double texels = pixels * resolutionScale;
    if (pixels % 4 == 0 && std::abs(texels - 4.0 * std::round(texels / 4.0)) < 1e-6)
      return pixels;
  }
  return std::min(largest, 4 * ((reach + 3) / 4));
}

int vtkISRSSAOPass::GetLastGuardBand() const
{
  const GuardBand& band = this->GL->Band;
  return *std::max_element(band.begin(), band.end());
}

GuardBand vtkISRSSAOPass::ComputeGuardBand(vtkRenderer* renderer, int width, int height)
{
  vtkRenderWindow* window = renderer->GetRenderWindow();
  int tileScale[2];
  window->GetTileScale(tileScale);
  if (!this->TiledGuardBand || (tileScale[0] <= 1 && tileScale[1] <= 1))
    return {};
  double bounds[6];
  const double radius = this->ComputeRadius(renderer);
  if (!(radius > 0.0) || !this->SceneBounds(renderer, bounds))
    return {};
  // The nearest view distance of the scene's box is at one of its corners (depth is affine), and
  // no less than the near plane's (the camera may be inside the box); a sample a radius nearer
  // than a surface projects farthest.
  vtkCamera* camera = renderer->GetActiveCamera();
  vtkMatrix4x4* view = camera->GetViewTransformMatrix();
  double nearest = std::numeric_limits<double>::infinity();
  for (int corner = 0; corner < 8; ++corner)
  {
    const double p[3] = { bounds[corner & 1], bounds[2 + ((corner >> 1) & 1)],
      bounds[4 + ((corner >> 2) & 1)] };
    const double z = view->GetElement(2, 0) * p[0] + view->GetElement(2, 1) * p[1] +
                     view->GetElement(2, 2) * p[2] + view->GetElement(2, 3);
    nearest = std::min(nearest, -z);
  }
  const double distance = std::max(nearest - radius, camera->GetClippingRange()[0]);
  const double pixelsPerUnit =
    camera->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1)->GetElement(1, 1) * height /
    2.0;
  const double radiusPixels =
    camera->GetParallelProjection() ? radius * pixelsPerUnit : radius * pixelsPerUnit / distance;
  GLint maximumSize = 0;
  glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maximumSize);
  const int side = std::max(width, height);
  const int limit = std::min(side / 2, (static_cast<int>(maximumSize) - side) / 2);
  const int pixels = GuardBandPixels(radiusPixels, this->BlurRadius, this->ResolutionScale, limit);
  // Only towards the neighbouring tiles: at the image's own edges the tiles see what an untiled
  // render of the whole image would see.
  const double* tile = window->GetTileViewport();
  const double* viewport = renderer->GetViewport();
  const double epsilon = 1e-9;
  return { tile[0] > viewport[0] + epsilon ? pixels : 0, tile[2] < viewport[2] - epsilon ? pixels : 0,
    tile[1] > viewport[1] + epsilon ? pixels : 0, tile[3] < viewport[3] - epsilon ? pixels : 0 };
}

void vtkISRSSAOPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  if (!this->DelegatePass)
  {
    vtkWarningMacro("vtkISRSSAOPass has no delegate.");
    return;
  }
  vtkRenderer* renderer = s->GetRenderer();
  // Picking: ids, not shaded colours. VTK's pass path does not call the selector's per-prop
  // hooks (only vtkRenderer::UpdateGeometry does), so hand the props to the selector the way
  // the renderer would; the occlusion is skipped.
  if (vtkHardwareSelector* selector = renderer->GetSelector())
  {
    this->NumberOfRenderedProps = selector->Render(renderer, s->GetPropArray(), s->GetPropArrayCount());
    return;
  }
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthSaver(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(state);
  vtkOpenGLState::ScopedglBlendFuncSeparate blendFuncSaver(state);
  vtkOpenGLState::ScopedglClearColor clearColorSaver(state);
  vtkOpenGLState::ScopedglViewport viewportSaver(state);
  vtkOpenGLState::ScopedglScissor scissorSaver(state);

  StageClock clock{ this->MeasureStages };
  this->AllocateTargets(renderer);
  bool occluded = false;
  {
    const WidenedProjection band(
      renderer->GetActiveCamera(), this->GL->Band, this->GL->Width, this->GL->Height);
    this->RenderGBuffer(s);
    this->LastStageTimes.GBuffer = clock.Lap();
    occluded = this->ComputeOcclusion(renderer);
    this->LastStageTimes.Occlusion = clock.Lap();
  }
  // BlurRadius 0: no blur at all, the composite reads the occlusion as computed.
  const bool blurred = occluded && this->BlurRadius > 0;
  if (blurred)
    this->BlurOcclusion(window);
  this->LastStageTimes.Blur = clock.Lap();
  this->GL->FrameBuffer->UnBind();
  this->GL->FrameBuffer->RestorePreviousBindingsAndBuffers();
  this->Composite(renderer, occluded, blurred ? this->GL->AOBlurred.Get() : this->GL->AO.Get());
  this->LastStageTimes.Composite = clock.Lap();
}

void vtkISRSSAOPass::AllocateTargets(vtkRenderer* renderer)
{
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  Resources& gl = *this->GL;
  renderer->GetTiledSizeAndOrigin(&gl.Width, &gl.Height, &gl.X, &gl.Y);
  gl.Band = this->ComputeGuardBand(renderer, gl.Width, gl.Height);
  const int width = gl.BufferWidth(), height = gl.BufferHeight();
  using vtkISRPassUtilities::Texture;
  gl.Color.Ensure(window, width, height, Texture::RGBA8);
  gl.Normal.Ensure(window, width, height, Texture::RGBA8);
  gl.Depth.Ensure(window, width, height, Texture::Depth32F);
  // Occlusion is low-frequency: computed and blurred at ResolutionScale, upsampled bilinearly.
  gl.AOWidth = std::max(1, static_cast<int>(std::lround(width * this->ResolutionScale)));
  gl.AOHeight = std::max(1, static_cast<int>(std::lround(height * this->ResolutionScale)));
  gl.AO.Ensure(window, gl.AOWidth, gl.AOHeight, Texture::RGBA32FLinear);
  gl.AOHalfBlurred.Ensure(window, gl.AOWidth, gl.AOHeight, Texture::RGBA32FLinear);
  gl.AOBlurred.Ensure(window, gl.AOWidth, gl.AOHeight, Texture::RGBA32FLinear);
  if (!gl.Noise.Get())
    gl.Noise.CreateNoise(window, NoiseSize, GenerateNoise());
  gl.FrameBuffer->SetContext(window);
}

void vtkISRSSAOPass::RenderGBuffer(const vtkRenderState* s)
{
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  Resources& gl = *this->GL;
  // With normals from depth the delegate renders unchanged (it may be a compositing pass that
  // draws an image, not props).
  const bool geometryNormals = !this->NormalsFromDepth;
  if (geometryNormals)
    this->PreRender(s);
  unsigned int target = 0, targetBuffer = 0;
  state->GetCurrentDrawFramebufferState(target, targetBuffer);
  gl.FrameBuffer->SaveCurrentBindingsAndBuffers();
  gl.FrameBuffer->Bind();
  gl.FrameBuffer->AddColorAttachment(0, gl.Color.Get());
  if (geometryNormals)
    gl.FrameBuffer->AddColorAttachment(1, gl.Normal.Get());
  gl.FrameBuffer->AddDepthAttachment(gl.Depth.Get());
  gl.FrameBuffer->ActivateDrawBuffers(geometryNormals ? 2 : 1);
  gl.FrameBuffer->StartNonOrtho(gl.BufferWidth(), gl.BufferHeight());
  // The whole buffer (a camera pass before this one set the renderer's viewport in the window).
  state->vtkglViewport(0, 0, gl.BufferWidth(), gl.BufferHeight());
  state->vtkglScissor(0, 0, gl.BufferWidth(), gl.BufferHeight());
  // The colour starts as what the target holds, so whatever the delegate does with the
  // background (leave it: the opaque slot, where the renderer cleared the target; clear it with
  // the background colour at alpha 0: a camera or compositing pass) the composite can replace
  // the target with the G-buffer and never blend onto a stale frame.
  state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, target);
  state->vtkglReadBuffer(targetBuffer);
  state->vtkglBlitFramebuffer(gl.X, gl.Y, gl.X + gl.Width, gl.Y + gl.Height, gl.Band[Left], gl.Band[Bottom],
    gl.Band[Left] + gl.Width, gl.Band[Bottom] + gl.Height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.FrameBuffer->Bind();
  const float noNormal[4] = { 0, 0, 0, 0 };
  if (geometryNormals)
    glClearBufferfv(GL_COLOR, 1, noNormal);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglClearDepth(1.0);
  state->vtkglClear(GL_DEPTH_BUFFER_BIT);
  gl.RenderingDelegate = true;
  if (gl.BufferWidth() != gl.Width || gl.BufferHeight() != gl.Height)
    this->RenderDelegateWithBand(s);
  else
    this->DelegatePass->Render(s);
  gl.RenderingDelegate = false;
  this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
  if (geometryNormals)
  {
    gl.FrameBuffer->RemoveColorAttachment(1);
    gl.FrameBuffer->ActivateDrawBuffers(1);
    this->PostRender(s);
  }
}

void vtkISRSSAOPass::RenderDelegateWithBand(const vtkRenderState* s)
{
  vtkRenderer* renderer = s->GetRenderer();
  vtkOpenGLState* state = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow())->GetState();
  Resources& gl = *this->GL;
  // The renderer culled its props against the tile's frustum: the band needs those beside it.
  std::vector<vtkProp*> visible;
  vtkCollectionSimpleIterator it;
  vtkPropCollection* props = renderer->GetViewProps();
  props->InitTraversal(it);
  while (vtkProp* prop = props->GetNextProp(it))
    if (prop->GetVisibility())
      visible.push_back(prop);
  // The renderer's background over the tile's part only (a gradient or texture is drawn over the
  // viewport), instead of a camera pass's clear over the whole buffer; the band's colour is
  // never shown.
  const vtkTypeBool erase = renderer->GetErase();
  if (erase && renderer->GetRenderWindow()->GetErase())
  {
    state->vtkglViewport(gl.Band[Left], gl.Band[Bottom], gl.Width, gl.Height);
    state->vtkglScissor(gl.Band[Left], gl.Band[Bottom], gl.Width, gl.Height);
    renderer->Clear();
    state->vtkglViewport(0, 0, gl.BufferWidth(), gl.BufferHeight());
    state->vtkglScissor(0, 0, gl.BufferWidth(), gl.BufferHeight());
    state->vtkglClear(GL_DEPTH_BUFFER_BIT);
  }
  renderer->SetErase(false);
  // The delegate draws the whole buffer: a camera pass among its steps takes its viewport from the
  // framebuffer of the state it is given (else the renderer's tile).
  vtkRenderState banded(renderer);
  banded.SetPropArrayAndCount(visible.data(), static_cast<int>(visible.size()));
  banded.SetFrameBuffer(gl.FrameBuffer);
  banded.SetRequiredKeys(s->GetRequiredKeys());
  this->DelegatePass->Render(&banded);
  renderer->SetErase(erase);
}

bool vtkISRSSAOPass::ComputeOcclusion(vtkRenderer* renderer)
{
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  Resources& gl = *this->GL;
  gl.SetProjection(
    renderer->GetActiveCamera()->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1));
  this->EffectiveRadius = this->ComputeRadius(renderer);
  if (gl.CompiledKernelSize != this->KernelSize || gl.CompiledNormalsFromDepth != this->NormalsFromDepth ||
      gl.CompiledMode != this->Mode)
  {
    gl.CompiledNormalsFromDepth = this->NormalsFromDepth;
    gl.CompiledMode = this->Mode;
    gl.AOQuad.reset();
    gl.Kernel = GenerateKernel(this->KernelSize);
    gl.CompiledKernelSize = this->KernelSize;
  }
  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST);
  if (!gl.AOQuad)
    ++this->ShaderBuilds;
  vtkShaderProgram* program = this->ReadyOcclusionShader(window);
  if (!program)
  {
    vtkErrorMacro("Cannot build the SSAO shader.");
    return false;
  }
  const bool geometryNormals = !this->NormalsFromDepth;
  if (this->Mode == Horizon)
    SetDepthFiltering(gl.Depth.Get(), vtkTextureObject::Linear);
  gl.Depth.Get()->Activate();
  if (geometryNormals)
    gl.Normal.Get()->Activate();
  if (this->Mode == Thesis)
    gl.Noise.Get()->Activate();
  program->SetUniformi("texDepth", gl.Depth.Get()->GetTextureUnit());
  if (geometryNormals)
    program->SetUniformi("texNormal", gl.Normal.Get()->GetTextureUnit());
  this->SetOcclusionUniforms(program);
  gl.FrameBuffer->AddColorAttachment(0, gl.AO.Get());
  gl.FrameBuffer->RemoveDepthAttachment();
  gl.FrameBuffer->ActivateDrawBuffers(1);
  state->vtkglViewport(0, 0, gl.AOWidth, gl.AOHeight);
  state->vtkglScissor(0, 0, gl.AOWidth, gl.AOHeight);
  gl.AOQuad->Render();
  if (this->Mode == Horizon)
    SetDepthFiltering(gl.Depth.Get(), vtkTextureObject::Nearest);
  if (this->Mode == Thesis)
    gl.Noise.Get()->Deactivate();
  if (geometryNormals)
    gl.Normal.Get()->Deactivate();
  gl.Depth.Get()->Deactivate();
  return true;
}

void vtkISRSSAOPass::SetOcclusionUniforms(vtkShaderProgram* program)
{
  Resources& gl = *this->GL;
  program->SetUniformMatrix("projection", gl.Projection);
  gl.SetReconstructionUniforms(program);
  const float occlusionSize[2] = { static_cast<float>(gl.AOWidth), static_cast<float>(gl.AOHeight) };
  program->SetUniform2f("occlusionSize", occlusionSize);
  program->SetUniformf("radius", static_cast<float>(this->EffectiveRadius));
  program->SetUniformf("intensity", static_cast<float>(this->Intensity));
  program->SetUniformf("viewportHeight", static_cast<float>(gl.AOHeight));
  if (this->Mode == Horizon)
  {
    const double turn = Pi / HorizonSampling(this->KernelSize).first;
    const float rotation[2] = { static_cast<float>(std::cos(turn)), static_cast<float>(std::sin(turn)) };
    program->SetUniform2f("sliceRotation", rotation);
    program->SetUniformf("inverseFalloff", static_cast<float>(1.0 / (0.2 * this->EffectiveRadius)));
    return;
  }
  program->SetUniformi("texNoise", gl.Noise.Get()->GetTextureUnit());
  program->SetUniform3fv("samples", this->KernelSize, reinterpret_cast<const float(*)[3]>(gl.Kernel.data()));
  const float noiseScale[2] = { static_cast<float>(gl.AOWidth) / NoiseSize,
    static_cast<float>(gl.AOHeight) / NoiseSize };
  program->SetUniform2f("noiseScale", noiseScale);
  program->SetUniformf("bias", static_cast<float>(this->Bias * this->EffectiveRadius));
}

vtkShaderProgram* vtkISRSSAOPass::ReadyOcclusionShader(vtkOpenGLRenderWindow* window)
{
  std::string declarations =
    std::string(this->NormalsFromDepth ? "#define ISR_DEPTH_NORMALS\n" : "") +
    vtkISRSSAOShaders::EdgeKeyConstants + vtkISRSSAOShaders::Reconstruction +
    (this->NormalsFromDepth ? vtkISRSSAOShaders::DepthNormal : vtkISRSSAOShaders::GBufferNormal);
  std::string implementation;
  if (this->Mode == Horizon)
  {
    const auto [slices, steps] = HorizonSampling(this->KernelSize);
    declarations += vtkISRSSAOShaders::HorizonDeclarations;
    implementation = vtkISRSSAOShaders::HorizonImplementation;
    vtkShaderProgram::Substitute(implementation, "SLICES", std::to_string(slices), true);
    vtkShaderProgram::Substitute(implementation, "STEPS", std::to_string(steps), true);
  }
  else
  {
    declarations += vtkISRSSAOShaders::HemisphereDeclarations;
    implementation = vtkISRSSAOShaders::HemisphereImplementation;
  }
  vtkShaderProgram::Substitute(declarations, "KERNEL_SIZE", std::to_string(this->KernelSize), true);
  vtkShaderProgram::Substitute(implementation, "KERNEL_SIZE", std::to_string(this->KernelSize), true);
  return vtkISRPassUtilities::ReadyQuad(window, this->GL->AOQuad, declarations, implementation);
}

const char* vtkISRSSAOPass::ModeName(int mode)
{
  return mode == Thesis ? "thesis" : "horizon";
}

int vtkISRSSAOPass::ModeNamed(const std::string& name)
{
  return name == ModeName(Thesis) ? Thesis : Horizon;
}

std::pair<int, int> vtkISRSSAOPass::HorizonSampling(int kernelSize)
{
  const int slices = std::max(1, static_cast<int>(std::sqrt(kernelSize / 2.0)));
  return { slices, std::max(1, kernelSize / (2 * slices)) };
}

void vtkISRSSAOPass::BlurOcclusion(vtkOpenGLRenderWindow* window)
{
  Resources& gl = *this->GL;
  const bool bilateral = this->Mode == Horizon;
  const std::string defines = bilateral ? "#define ISR_BLUR_BILATERAL\n" : "";
  if (gl.BlurDefines != defines)
    gl.BlurQuad.reset();
  gl.BlurDefines = defines;
  const std::string declarations =
    defines + vtkISRSSAOShaders::EdgeKeyConstants + vtkISRSSAOShaders::BlurDeclarations;
  vtkShaderProgram* program =
    vtkISRPassUtilities::ReadyQuad(window, gl.BlurQuad, declarations, vtkISRSSAOShaders::BlurImplementation);
  if (!program)
    return;
  const std::array<float, 7> weights = BlurWeights(this->BlurRadius);
  program->SetUniform1fv("weights", 7, weights.data());
  if (bilateral)
  {
    program->SetUniformf("inversePlaneTolerance", static_cast<float>(1.0 / (0.025 * this->EffectiveRadius)));
    program->SetUniformf("perspective", gl.WFromZ[0] != 0.0f ? 1.0f : 0.0f);
  }
  const std::pair<vtkTextureObject*, vtkTextureObject*> steps[2] = { { gl.AO.Get(), gl.AOHalfBlurred.Get() },
    { gl.AOHalfBlurred.Get(), gl.AOBlurred.Get() } };
  for (int direction = 0; direction < 2; ++direction)
  {
    steps[direction].first->Activate();
    program->SetUniformi("texAO", steps[direction].first->GetTextureUnit());
    const int stepTexels[2] = { direction == 0 ? 1 : 0, direction == 0 ? 0 : 1 };
    program->SetUniform2i("stepTexels", stepTexels);
    gl.FrameBuffer->AddColorAttachment(0, steps[direction].second);
    gl.BlurQuad->Render();
    steps[direction].first->Deactivate();
  }
}

void vtkISRSSAOPass::Composite(vtkRenderer* renderer, bool occluded, vtkTextureObject* occlusion)
{
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  Resources& gl = *this->GL;
  vtkShaderProgram* program = vtkISRPassUtilities::ReadyQuad(window, gl.CombineQuad,
    std::string(vtkISRSSAOShaders::EdgeKeyConstants) + vtkISRSSAOShaders::CompositeDeclarations,
    vtkISRSSAOShaders::CompositeImplementation);
  if (!program)
  {
    vtkErrorMacro("Cannot build the SSAO composite shader.");
    return;
  }
  const bool geometryNormals = !this->NormalsFromDepth;
  gl.Color.Get()->Activate();
  gl.Depth.Get()->Activate();
  if (geometryNormals)
    gl.Normal.Get()->Activate();
  occlusion->Activate();
  program->SetUniformi("texColor", gl.Color.Get()->GetTextureUnit());
  program->SetUniformi("texDepth", gl.Depth.Get()->GetTextureUnit());
  // Without normals the sampler still names a bound texture, which the shader does not read.
  program->SetUniformi("texNormal", (geometryNormals ? gl.Normal.Get() : gl.Depth.Get())->GetTextureUnit());
  program->SetUniformf("normalsWritten", geometryNormals ? 1.0f : 0.0f);
  program->SetUniformi("texAO", occlusion->GetTextureUnit());
  program->SetUniformf("aoWeight", occluded ? 1.0f : 0.0f);
  const float width = static_cast<float>(gl.BufferWidth()), height = static_cast<float>(gl.BufferHeight());
  const float target[4] = { gl.Band[Left] / width, gl.Band[Bottom] / height, gl.Width / width,
    gl.Height / height };
  program->SetUniform4f("targetInBuffer", target);
  state->vtkglViewport(gl.X, gl.Y, gl.Width, gl.Height);
  state->vtkglScissor(gl.X, gl.Y, gl.Width, gl.Height);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthFunc(GL_ALWAYS);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglDisable(GL_BLEND);
  gl.CombineQuad->Render();
  occlusion->Deactivate();
  if (geometryNormals)
    gl.Normal.Get()->Deactivate();
  gl.Depth.Get()->Deactivate();
  gl.Color.Get()->Deactivate();
}

bool vtkISRSSAOPass::PreReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp*)
{
  if (vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
  {
    vtkShaderProgram::Substitute(
      fragmentShader, "//VTK::Light::Impl", "//VTK::Light::Impl\n  //VTK::ISRSSAO::Impl\n", false);
  }
  return true;
}

bool vtkISRSSAOPass::PostReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop)
{
  if (!vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
    return true;
  // The mapper's own lit normal: flat shading, missing normals and back faces are already
  // handled there. Alpha 1: the opaque pass may blend, and only alpha 1 writes exactly what it
  // writes (alpha 0 would keep whatever a fragment drawn before left). Translucent props write
  // no normal (vtkISRSSAOShaders::NoNormal), which leaves them (and what they cover)
  // unoccluded, as in the thesis.
  const bool translucent = prop && prop->HasTranslucentPolygonalGeometry();
  const std::string none = vtkISRSSAOShaders::NoNormal;
  std::string normal = none;
  auto declares = [&](const char* text) { return fragmentShader.find(text) != std::string::npos; };
  if (translucent)
    normal = none;
  else if (declares("vec3 normalVC =") || declares("vec3 normalVC;"))
    normal = "vec4(normalVC * 0.5 + 0.5, 1.0)";
  else if (declares("normalVCVSOutput"))
    // Normalised and front-facing by now (VTK 9.2) when the prop is lit; zero (no normal: no
    // occlusion) rather than NaN when the mapper declares it without computing it.
    normal =
      "(dot(normalVCVSOutput, normalVCVSOutput) > 1e-6 ? vec4(normalize(normalVCVSOutput) * 0.5 + 0.5, "
      "1.0) : " +
      none + ")";
  else if (declares("vertexVC"))
    normal = "vec4(normalize(cross(dFdx(vertexVC.xyz), dFdy(vertexVC.xyz))) * 0.5 + 0.5, 1.0)";
  // A prop that knows its normal better (the shadow cube's unlit walls) defines ISR_SSAO_NORMAL.
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::ISRSSAO::Impl",
    "\n#ifdef ISR_SSAO_NORMAL\n  gl_FragData[1] = ISR_SSAO_NORMAL;\n#else\n  gl_FragData[1] = " + normal +
      ";\n#endif\n",
    false);
  return true;
}

bool vtkISRSSAOPass::SetShaderParameters(
  vtkShaderProgram*, vtkAbstractMapper* mapper, vtkProp*, vtkOpenGLVertexArrayObject*)
{
  // Only while our G-buffer is bound: another pass's framebuffer may have one attachment.
  Resources& gl = *this->GL;
  if (gl.RenderingDelegate && vtkISRPassUtilities::IsBound(gl.FrameBuffer))
  {
    gl.FrameBuffer->ActivateDrawBuffers(vtkOpenGLPolyDataMapper::SafeDownCast(mapper) ? 2 : 1);
  }
  return true;
}

void vtkISRSSAOPass::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Superclass::ReleaseGraphicsResources(window);
  Resources& gl = *this->GL;
  gl.AOQuad.reset();
  gl.BlurQuad.reset();
  gl.CombineQuad.reset();
  gl.CompiledKernelSize = 0;
  gl.FrameBuffer->ReleaseGraphicsResources(window);
  for (auto* texture :
    { &gl.Color, &gl.Normal, &gl.Depth, &gl.AO, &gl.AOHalfBlurred, &gl.AOBlurred, &gl.Noise })
    texture->Release(window);
}

void vtkISRSSAOPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Radius: " << this->Radius << " (relative " << this->RelativeRadius << ", last "
     << this->EffectiveRadius << ")\n";
  os << indent << "Bias: " << this->Bias << "\n";
  os << indent << "Mode: " << ModeName(this->Mode) << "\n";
  os << indent << "KernelSize: " << this->KernelSize << "\n";
  os << indent << "BlurRadius: " << this->BlurRadius << "\n";
  os << indent << "Intensity: " << this->Intensity << "\n";
}
