#include "vtkISRSSAOPass.h"

#include "vtkISRPassUtilities.h"
#include "vtkISRRandom.h"

#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkHardwareSelector.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <array>
#include <cmath>
#include <sstream>
#include <utility>

vtkStandardNewMacro(vtkISRSSAOPass);

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr int NoiseSize = 4;

const char* AODeclarations = R"(
uniform sampler2D texDepth;
uniform sampler2D texNormal;
uniform sampler2D texNoise;
uniform mat4 projection;
uniform mat4 inverseProjection;
uniform vec2 noiseScale;
uniform float radius;
uniform float bias;
uniform float intensity;
uniform float viewportHeight;

vec3 viewPosition(vec2 uv, float depth)
{
  vec4 v = inverseProjection * vec4(uv * 2.0 - 1.0, depth * 2.0 - 1.0, 1.0);
  return v.xyz / v.w;
}

// View-space z of the surface at uv: only the z and w rows of the inverse projection matter.
float viewDepth(vec2 uv)
{
  float z = texture(texDepth, uv).r * 2.0 - 1.0;
  return (inverseProjection[2].z * z + inverseProjection[3].z) /
    (inverseProjection[2].w * z + inverseProjection[3].w);
}
)";

// The normal at uv: written by the mapper into the G-buffer, or reconstructed from the depth
// buffer (the neighbour on the side with the smaller depth jump, so silhouettes keep the normal
// of the surface they belong to).
const char* GBufferNormal = R"(
vec4 fetchNormal(vec2 uv, float depth)
{
  return texture(texNormal, uv);
}
)";
const char* DepthNormal = R"(
vec4 fetchNormal(vec2 uv, float depth)
{
  vec2 texel = 1.0 / vec2(textureSize(texDepth, 0));
  vec3 p = viewPosition(uv, depth);
  vec2 ux = uv + vec2(texel.x, 0.0), lx = uv - vec2(texel.x, 0.0);
  vec2 uy = uv + vec2(0.0, texel.y), ly = uv - vec2(0.0, texel.y);
  vec3 px = viewPosition(ux, texture(texDepth, ux).r), nx = viewPosition(lx, texture(texDepth, lx).r);
  vec3 py = viewPosition(uy, texture(texDepth, uy).r), ny = viewPosition(ly, texture(texDepth, ly).r);
  vec3 dx = abs(px.z - p.z) < abs(p.z - nx.z) ? px - p : p - nx;
  vec3 dy = abs(py.z - p.z) < abs(p.z - ny.z) ? py - p : p - ny;
  vec3 n = cross(dx, dy);
  return dot(n, n) > 0.0 ? vec4(normalize(n) * 0.5 + 0.5, 1.0) : vec4(0.0);
}
)";

const char* HemisphereDeclarations = R"(
uniform vec3 samples[KERNEL_SIZE];
)";

const char* AOImplementation = R"(
  float depth = texture(texDepth, texCoord).r;
  vec4 encoded = fetchNormal(texCoord, depth);
  vec3 normal = encoded.xyz * 2.0 - 1.0;
  float ao = 1.0;
  // alpha 0: no normal was written here (background, translucent or non-polydata props)
  if (depth < 1.0 && encoded.a > 0.5 && radius > 0.0)
  {
    normal = normalize(normal);
    vec3 origin = viewPosition(texCoord, depth);
    vec3 rotation = texture(texNoise, texCoord * noiseScale).xyz;
    vec3 tangent = normalize(rotation - normal * dot(rotation, normal));
    vec3 bitangent = cross(normal, tangent);
    mat3 tbn = mat3(tangent, bitangent, normal);
    // Depth is looked up at the nearest texel: on a sloped surface that is up to a pixel away, so
    // the bias grows with the pixel's footprint at this depth (perspective) or stays flat
    // (parallel), which keeps flat surfaces free of self-occlusion at small radii.
    float pixelSize = 2.0 * (abs(origin.z) * -projection[2][3] + projection[3][3]) / (projection[1][1] * viewportHeight);
    float depthBias = bias + pixelSize;
    float occlusion = 0.0;
    for (int i = 0; i < KERNEL_SIZE; ++i)
    {
      vec3 samplePoint = origin + (tbn * samples[i]) * radius;
      vec4 offset = projection * vec4(samplePoint, 1.0);
      vec2 uv = offset.xy / offset.w * 0.5 + 0.5;
      if (uv.x < 0.0 || uv.y < 0.0 || uv.x > 1.0 || uv.y > 1.0)
        continue;
      float sampleDepth = viewDepth(uv);
      float rangeCheck = smoothstep(0.0, 1.0, radius / abs(origin.z - sampleDepth));
      occlusion += (sampleDepth >= samplePoint.z + depthBias ? 1.0 : 0.0) * rangeCheck;
    }
    ao = clamp(1.0 - intensity * occlusion / float(KERNEL_SIZE), 0.0, 1.0);
  }
  gl_FragData[0] = vec4(ao, ao, ao, 1.0);
)";

// Horizon-based ambient occlusion (Jimenez, Wu, Pesce and Jarabo, "Practical Real-Time Strategies
// for Accurate Indirect Occlusion", 2016): in SLICES planes through the view vector, the highest
// horizon on either side within the radius is found by stepping through the depth buffer; the
// cosine-weighted visible arc above both horizons is integrated in closed form and weighted by
// the length of the normal's projection onto the slice. This estimates the quantity ray-traced
// AO defines (the cosine-weighted unoccluded fraction), which the hemisphere test does not.
const char* HorizonDeclarations = R"(
const float PI = 3.14159265358979;

// The cosine-weighted visibility of the arc between the view vector and horizon angle h, for a
// normal at angle gamma in the slice (the paper's closed form of its inner integral).
float arcVisibility(float h, float gamma)
{
  return 0.25 * (-cos(2.0 * h - gamma) + cos(gamma) + 2.0 * h * sin(gamma));
}

// The pixel's own position is reconstructed at the centre of its depth texel, fetched by index
// (exact, never a mix across a silhouette). Samples read the depth bilinearly at their exact
// coordinate (the depth texture is linear-filtered for this stage): window depth is affine in
// screen space on a plane, so samples on the pixel's own plane lie exactly on it and in the
// slice, and a flat surface is not occluded at any resolution (nearest depth at the sample's
// coordinate would read a slope as steps; snapping the sample to its texel would leave the slice).
vec2 depthTexelCentre(vec2 uv, out float depth)
{
  ivec2 size = textureSize(texDepth, 0);
  ivec2 texel = clamp(ivec2(floor(uv * vec2(size))), ivec2(0), size - 1);
  depth = texelFetch(texDepth, texel, 0).r;
  return (vec2(texel) + 0.5) / vec2(size);
}

// The cosine of the elevation of the surface at uv seen from origin, faded to floorCosine (the
// tangent plane's) between 0.8 and 1 radius: only what is within the radius occludes.
float horizonCosine(vec2 uv, vec3 origin, vec3 view, float floorCosine)
{
  if (uv.x < 0.0 || uv.y < 0.0 || uv.x > 1.0 || uv.y > 1.0)
    return floorCosine;
  float sampleDepth = texture(texDepth, uv).r;
  if (sampleDepth >= 1.0)
    return floorCosine;
  vec3 toSample = viewPosition(uv, sampleDepth) - origin;
  float distance = length(toSample);
  float weight = clamp((radius - distance) / (0.2 * radius), 0.0, 1.0);
  return distance > 0.0 ? mix(floorCosine, dot(toSample, view) / distance, weight) : floorCosine;
}
)";

const char* HorizonImplementation = R"(
  float depth;
  vec2 centre = depthTexelCentre(texCoord, depth);
  vec4 encoded = fetchNormal(centre, depth);
  float ao = 1.0;
  if (depth < 1.0 && encoded.a > 0.5 && radius > 0.0)
  {
    vec3 normal = normalize(encoded.xyz * 2.0 - 1.0);
    vec3 origin = viewPosition(centre, depth);
    // projection[2][3] is -1 for a perspective camera, 0 for a parallel one
    vec3 view = projection[2][3] == 0.0 ? vec3(0.0, 0.0, 1.0) : normalize(-origin);
    float pixelSize = 2.0 * (abs(origin.z) * -projection[2][3] + projection[3][3]) / (projection[1][1] * viewportHeight);
    float radiusTexels = radius / pixelSize;
    vec2 texelUV = vec2(projection[0][0] / projection[1][1], 1.0) / viewportHeight;
    // The 4x4 tile rotates the slices and offsets the steps; the blur averages the tile away.
    vec2 rotation = texture(texNoise, texCoord * noiseScale).xy;
    float sliceOffset = atan(rotation.y, rotation.x) / (2.0 * PI) + 0.5;
    ivec2 tile = ivec2(mod(gl_FragCoord.xy, 4.0));
    float stepOffset = (float(((tile.x + 4 * tile.y) * 7) % 16) + 0.5) / 16.0;
    float visible = 0.0, unoccluded = 0.0;
    for (int s = 0; s < SLICES; ++s)
    {
      float phi = (float(s) + sliceOffset) * PI / float(SLICES);
      vec2 direction = vec2(cos(phi), sin(phi));
      vec3 along = normalize(vec3(direction, 0.0) - view * dot(vec3(direction, 0.0), view));
      vec3 axis = cross(along, view);
      vec3 projected = normal - axis * dot(normal, axis);
      float projectedLength = length(projected);
      if (projectedLength < 1e-4)
        continue;
      float cosGamma = clamp(dot(projected, view) / projectedLength, -1.0, 1.0);
      float gamma = (dot(projected, along) < 0.0 ? -1.0 : 1.0) * acos(cosGamma);
      // Horizons start at the tangent plane: gamma + pi/2 ahead, gamma - pi/2 behind.
      float floorAhead = -sin(gamma), floorBehind = sin(gamma);
      float ahead = floorAhead, behind = floorBehind;
      for (int j = 0; j < STEPS; ++j)
      {
        float t = (float(j) + stepOffset) / float(STEPS);
        vec2 offset = direction * max(1.0, t * t * radiusTexels) * texelUV;
        ahead = max(ahead, horizonCosine(centre + offset, origin, view, floorAhead));
        behind = max(behind, horizonCosine(centre - offset, origin, view, floorBehind));
      }
      float h2 = gamma + min(acos(clamp(ahead, -1.0, 1.0)) - gamma, 0.5 * PI);
      float h1 = gamma + max(-acos(clamp(behind, -1.0, 1.0)) - gamma, -0.5 * PI);
      visible += projectedLength * (arcVisibility(h1, gamma) + arcVisibility(h2, gamma));
      unoccluded += projectedLength * (cosGamma + gamma * sin(gamma));
    }
    ao = unoccluded > 0.0 ? pow(clamp(visible / unoccluded, 0.0, 1.0), 0.5 * intensity) : 1.0;
  }
  gl_FragData[0] = vec4(ao, ao, ao, 1.0);
)";

// One direction of the separable blur. With ISR_BLUR_BILATERAL (the horizon mode) cross-bilateral:
// a tap counts in proportion to how close it lies to the centre's tangent plane (within a tenth of
// the radius), so occlusion does not bleed across silhouettes or out of a crease onto the strut
// beside it; on a smooth surface every weight is 1 and the sum is the plain kernel. Without it
// (the thesis mode) the plain kernel, at no cost for positions.
const char* BlurDeclarations = R"(
uniform sampler2D texAO;
uniform sampler2D texDepth;
uniform sampler2D texNormal;
uniform mat4 inverseProjection;
uniform vec2 step;
uniform float weights[7]; // offsets 0..6 in occlusion texels
uniform float planeTolerance;

vec3 viewPositionAt(vec2 uv)
{
  vec4 v = inverseProjection * vec4(uv * 2.0 - 1.0, texture(texDepth, uv).r * 2.0 - 1.0, 1.0);
  return v.xyz / v.w;
}

// One tap pair at `offset` texels: the weight (times its plane factor), added to sum and total.
void addTaps(float offset, float weight, vec3 centre, vec3 normal, inout float sum, inout float total)
{
  for (int side = -1; side <= 1; side += 2)
  {
    vec2 uv = texCoord + step * (float(side) * offset);
#ifdef ISR_BLUR_BILATERAL
    float w = weight * max(0.0, 1.0 - abs(dot(viewPositionAt(uv) - centre, normal)) / planeTolerance);
#else
    float w = weight;
#endif
    sum += w * texture(texAO, uv).r;
    total += w;
  }
}

float blurredAO()
{
#ifndef ISR_BLUR_BILATERAL
  vec3 centre = vec3(0.0), normal = vec3(0.0);
#else
  vec3 centre = viewPositionAt(texCoord);
#ifdef ISR_BLUR_NORMALS
  vec3 normal = texture(texNormal, texCoord).xyz * 2.0 - 1.0;
#else
  vec3 normal = normalize(cross(dFdx(centre), dFdy(centre)));
#endif
#endif
  float sum = weights[0] * texture(texAO, texCoord).r, total = weights[0];
  // Unrolled (constant indices; llvmpipe runs loops over uniform arrays slowly); the weights
  // beyond the blur's half-width are zero and their taps are skipped uniformly.
  addTaps(1.0, weights[1], centre, normal, sum, total);
  addTaps(2.0, weights[2], centre, normal, sum, total);
  if (weights[3] > 0.0)
    addTaps(3.0, weights[3], centre, normal, sum, total);
  if (weights[4] > 0.0)
    addTaps(4.0, weights[4], centre, normal, sum, total);
  if (weights[5] > 0.0)
    addTaps(5.0, weights[5], centre, normal, sum, total);
  if (weights[6] > 0.0)
    addTaps(6.0, weights[6], centre, normal, sum, total);
  return sum / total;
}
)";

const char* BlurImplementation = R"(
  float value = blurredAO();
  gl_FragData[0] = vec4(value, value, value, 1.0);
)";

const char* CombineDeclarations = R"(
uniform sampler2D texColor;
uniform sampler2D texDepth;
uniform sampler2D texAO;
uniform float aoWeight; // 0: the occlusion could not be computed, the colour shows as it is
)";

// Replaces the target: the G-buffer started as a copy of it (RenderGBuffer). The background
// keeps its colour: the upsampled occlusion of a silhouette must not darken it.
const char* CombineImplementation = R"(
  vec4 color = texture(texColor, texCoord);
  float depth = texture(texDepth, texCoord).r;
  float ao = depth < 1.0 ? mix(1.0, texture(texAO, texCoord).r, aoWeight) : 1.0;
  gl_FragData[0] = vec4(color.rgb * ao, color.a);
  gl_FragDepth = depth;
)";

/**
 * Weights of the blur of `radius` (0: none) at offsets 0..6 (one side of a symmetric kernel).
 * The kernel is [1 2 2 2 1] / 8, whose response is zero at periods of 4 and 2 texels, so the 4x4
 * noise tile cancels exactly on smooth surfaces (a Gaussian alone leaves it as a grid), convolved
 * with a Gaussian of sigma radius / 2: half-width radius + 2, at most 6.
 */
std::array<float, 7> BlurWeights(int radius)
{
  std::array<float, 7> weights{ { 1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f } };
  if (radius <= 0)
    return weights;
  radius = std::min(radius, 4);
  const double tile[5] = { 0.125, 0.25, 0.25, 0.25, 0.125 }; // offsets -2..2
  const double sigma = std::max(0.5, 0.5 * radius);
  std::vector<double> gauss(2 * radius + 1);
  double gaussTotal = 0;
  for (int i = -radius; i <= radius; ++i)
    gaussTotal += gauss[i + radius] = std::exp(-0.5 * i * i / (sigma * sigma));
  double w[7] = { 0, 0, 0, 0, 0, 0, 0 };
  for (int i = -radius; i <= radius; ++i)
    for (int j = -2; j <= 2; ++j)
      if (i + j >= 0)
        w[i + j] += gauss[i + radius] / gaussTotal * tile[j + 2];
  for (int i = 0; i < 7; ++i)
    weights[i] = static_cast<float>(w[i]);
  return weights;
}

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
  int AOWidth = 0, AOHeight = 0;
  int CompiledKernelSize = 0;
  bool CompiledNormalsFromDepth = false;
  int CompiledMode = -1;
  std::vector<float> Kernel;
  bool RenderingDelegate = false;
  std::string BlurDefines; ///< the blur shader's variant (bilateral, normals)
  /// The frame's projection and its inverse, transposed for vtkShaderProgram (ComputeOcclusion).
  vtkNew<vtkMatrix4x4> Projection, InverseProjection;
};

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

double vtkISRSSAOPass::ComputeRadius(vtkRenderer* renderer)
{
  if (this->Radius > 0.0)
    return this->Radius;
  double bounds[6];
  if (this->HasBounds)
    std::copy(this->Bounds, this->Bounds + 6, bounds);
  else
    renderer->ComputeVisiblePropBounds(bounds);
  if (!(bounds[0] <= bounds[1] && bounds[2] <= bounds[3] && bounds[4] <= bounds[5]))
    return 0.0;
  const double diagonal = vtkBoundingBox(bounds).GetDiagonalLength();
  return std::isfinite(diagonal) ? this->RelativeRadius * diagonal : 0.0;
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

  this->AllocateTargets(renderer);
  this->RenderGBuffer(s);
  const bool occluded = this->ComputeOcclusion(renderer);
  // BlurRadius 0: no blur at all, the composite reads the occlusion as computed.
  const bool blurred = occluded && this->BlurRadius > 0;
  if (blurred)
    this->BlurOcclusion(window);
  this->GL->FrameBuffer->UnBind();
  this->GL->FrameBuffer->RestorePreviousBindingsAndBuffers();
  this->Composite(renderer, occluded, blurred ? this->GL->AOBlurred.Get() : this->GL->AO.Get());
}

void vtkISRSSAOPass::AllocateTargets(vtkRenderer* renderer)
{
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  Resources& gl = *this->GL;
  renderer->GetTiledSizeAndOrigin(&gl.Width, &gl.Height, &gl.X, &gl.Y);
  using vtkISRPassUtilities::Texture;
  gl.Color.Ensure(window, gl.Width, gl.Height, Texture::RGBA8);
  gl.Normal.Ensure(window, gl.Width, gl.Height, Texture::RGBA8);
  gl.Depth.Ensure(window, gl.Width, gl.Height, Texture::Depth32F);
  // Occlusion is low-frequency: computed and blurred at ResolutionScale, upsampled bilinearly.
  gl.AOWidth = std::max(1, static_cast<int>(std::lround(gl.Width * this->ResolutionScale)));
  gl.AOHeight = std::max(1, static_cast<int>(std::lround(gl.Height * this->ResolutionScale)));
  gl.AO.Ensure(window, gl.AOWidth, gl.AOHeight, Texture::R8);
  gl.AOHalfBlurred.Ensure(window, gl.AOWidth, gl.AOHeight, Texture::R8);
  gl.AOBlurred.Ensure(window, gl.AOWidth, gl.AOHeight, Texture::R8);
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
  gl.FrameBuffer->StartNonOrtho(gl.Width, gl.Height);
  // The colour starts as what the target holds, so whatever the delegate does with the
  // background (leave it: the opaque slot, where the renderer cleared the target; clear it with
  // the background colour at alpha 0: a camera or compositing pass) the composite can replace
  // the target with the G-buffer and never blend onto a stale frame.
  state->vtkglBindFramebuffer(GL_READ_FRAMEBUFFER, target);
  state->vtkglReadBuffer(targetBuffer);
  state->vtkglBlitFramebuffer(gl.X, gl.Y, gl.X + gl.Width, gl.Y + gl.Height, 0, 0, gl.Width, gl.Height,
    GL_COLOR_BUFFER_BIT, GL_NEAREST);
  gl.FrameBuffer->Bind();
  const float noNormal[4] = { 0, 0, 0, 0 };
  if (geometryNormals)
    glClearBufferfv(GL_COLOR, 1, noNormal);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglClearDepth(1.0);
  state->vtkglClear(GL_DEPTH_BUFFER_BIT);
  gl.RenderingDelegate = true;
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

bool vtkISRSSAOPass::ComputeOcclusion(vtkRenderer* renderer)
{
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  Resources& gl = *this->GL;
  vtkMatrix4x4* projection = gl.Projection;
  vtkMatrix4x4* inverse = gl.InverseProjection;
  projection->DeepCopy(
    renderer->GetActiveCamera()->GetProjectionTransformMatrix(renderer->GetTiledAspectRatio(), -1, 1));
  vtkMatrix4x4::Invert(projection, inverse);
  projection->Transpose(); // vtkShaderProgram uploads row-major data as GL's column-major
  inverse->Transpose();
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
  gl.Noise.Get()->Activate();
  program->SetUniformi("texDepth", gl.Depth.Get()->GetTextureUnit());
  if (geometryNormals)
    program->SetUniformi("texNormal", gl.Normal.Get()->GetTextureUnit());
  program->SetUniformi("texNoise", gl.Noise.Get()->GetTextureUnit());
  if (this->Mode == Thesis)
    program->SetUniform3fv(
      "samples", this->KernelSize, reinterpret_cast<const float(*)[3]>(gl.Kernel.data()));
  program->SetUniformMatrix("projection", projection);
  program->SetUniformMatrix("inverseProjection", inverse);
  const float noiseScale[2] = { static_cast<float>(gl.AOWidth) / NoiseSize,
    static_cast<float>(gl.AOHeight) / NoiseSize };
  program->SetUniform2f("noiseScale", noiseScale);
  program->SetUniformf("radius", static_cast<float>(this->EffectiveRadius));
  if (this->Mode == Thesis)
    program->SetUniformf("bias", static_cast<float>(this->Bias * this->EffectiveRadius));
  program->SetUniformf("intensity", static_cast<float>(this->Intensity));
  program->SetUniformf("viewportHeight", static_cast<float>(gl.AOHeight));
  gl.FrameBuffer->AddColorAttachment(0, gl.AO.Get());
  gl.FrameBuffer->RemoveDepthAttachment();
  gl.FrameBuffer->ActivateDrawBuffers(1);
  state->vtkglViewport(0, 0, gl.AOWidth, gl.AOHeight);
  state->vtkglScissor(0, 0, gl.AOWidth, gl.AOHeight);
  gl.AOQuad->Render();
  if (this->Mode == Horizon)
    SetDepthFiltering(gl.Depth.Get(), vtkTextureObject::Nearest);
  gl.Noise.Get()->Deactivate();
  if (geometryNormals)
    gl.Normal.Get()->Deactivate();
  gl.Depth.Get()->Deactivate();
  return true;
}

vtkShaderProgram* vtkISRSSAOPass::ReadyOcclusionShader(vtkOpenGLRenderWindow* window)
{
  std::string declarations =
    std::string(AODeclarations) + (this->NormalsFromDepth ? DepthNormal : GBufferNormal);
  std::string implementation;
  if (this->Mode == Horizon)
  {
    const auto [slices, steps] = HorizonSampling(this->KernelSize);
    declarations += HorizonDeclarations;
    implementation = HorizonImplementation;
    vtkShaderProgram::Substitute(implementation, "SLICES", std::to_string(slices), true);
    vtkShaderProgram::Substitute(implementation, "STEPS", std::to_string(steps), true);
  }
  else
  {
    declarations += HemisphereDeclarations;
    implementation = AOImplementation;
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
  const bool geometryNormals = bilateral && !this->NormalsFromDepth;
  const std::string defines = std::string(bilateral ? "#define ISR_BLUR_BILATERAL\n" : "") +
                              (geometryNormals ? "#define ISR_BLUR_NORMALS\n" : "");
  if (gl.BlurDefines != defines)
    gl.BlurQuad.reset();
  gl.BlurDefines = defines;
  const std::string declarations = defines + BlurDeclarations;
  vtkShaderProgram* program =
    vtkISRPassUtilities::ReadyQuad(window, gl.BlurQuad, declarations, BlurImplementation);
  if (!program)
    return;
  const std::array<float, 7> weights = BlurWeights(this->BlurRadius);
  program->SetUniform1fv("weights", 7, weights.data());
  if (bilateral)
  {
    program->SetUniformMatrix("inverseProjection", gl.InverseProjection);
    program->SetUniformf("planeTolerance", static_cast<float>(0.1 * this->EffectiveRadius));
    gl.Depth.Get()->Activate();
    program->SetUniformi("texDepth", gl.Depth.Get()->GetTextureUnit());
  }
  if (geometryNormals)
  {
    gl.Normal.Get()->Activate();
    program->SetUniformi("texNormal", gl.Normal.Get()->GetTextureUnit());
  }
  const float horizontal[2] = { 1.0f / gl.AOWidth, 0.0f }, vertical[2] = { 0.0f, 1.0f / gl.AOHeight };
  const std::pair<vtkTextureObject*, vtkTextureObject*> steps[2] = { { gl.AO.Get(), gl.AOHalfBlurred.Get() },
    { gl.AOHalfBlurred.Get(), gl.AOBlurred.Get() } };
  for (int direction = 0; direction < 2; ++direction)
  {
    steps[direction].first->Activate();
    program->SetUniformi("texAO", steps[direction].first->GetTextureUnit());
    program->SetUniform2f("step", direction == 0 ? horizontal : vertical);
    gl.FrameBuffer->AddColorAttachment(0, steps[direction].second);
    gl.BlurQuad->Render();
    steps[direction].first->Deactivate();
  }
  if (geometryNormals)
    gl.Normal.Get()->Deactivate();
  if (bilateral)
    gl.Depth.Get()->Deactivate();
}

void vtkISRSSAOPass::Composite(vtkRenderer* renderer, bool occluded, vtkTextureObject* occlusion)
{
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  Resources& gl = *this->GL;
  vtkShaderProgram* program =
    vtkISRPassUtilities::ReadyQuad(window, gl.CombineQuad, CombineDeclarations, CombineImplementation);
  if (!program)
  {
    vtkErrorMacro("Cannot build the SSAO composite shader.");
    return;
  }
  gl.Color.Get()->Activate();
  gl.Depth.Get()->Activate();
  occlusion->Activate();
  program->SetUniformi("texColor", gl.Color.Get()->GetTextureUnit());
  program->SetUniformi("texDepth", gl.Depth.Get()->GetTextureUnit());
  program->SetUniformi("texAO", occlusion->GetTextureUnit());
  program->SetUniformf("aoWeight", occluded ? 1.0f : 0.0f);
  state->vtkglViewport(gl.X, gl.Y, gl.Width, gl.Height);
  state->vtkglScissor(gl.X, gl.Y, gl.Width, gl.Height);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthFunc(GL_ALWAYS);
  state->vtkglDepthMask(GL_TRUE);
  state->vtkglDisable(GL_BLEND);
  gl.CombineQuad->Render();
  occlusion->Deactivate();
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
  // handled there. Alpha 1: the opaque pass may blend, and alpha 0 would keep the cleared zero. Translucent
  // props write no normal, which leaves them (and what they cover) unoccluded, as in the thesis.
  const bool translucent = prop && prop->HasTranslucentPolygonalGeometry();
  std::string normal = "vec4(0.0)";
  auto declares = [&](const char* text) { return fragmentShader.find(text) != std::string::npos; };
  if (translucent)
    normal = "vec4(0.0)";
  else if (declares("vec3 normalVC =") || declares("vec3 normalVC;"))
    normal = "vec4(normalVC * 0.5 + 0.5, 1.0)";
  else if (declares("normalVCVSOutput"))
    // Normalised and front-facing by now (VTK 9.2) when the prop is lit; zero (no normal: no
    // occlusion) rather than NaN when the mapper declares it without computing it.
    normal =
      "(dot(normalVCVSOutput, normalVCVSOutput) > 1e-6 ? vec4(normalize(normalVCVSOutput) * 0.5 + 0.5, "
      "1.0) : vec4(0.0))";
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
