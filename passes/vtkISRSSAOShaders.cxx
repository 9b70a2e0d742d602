#include "vtkISRSSAOShaders.h"

namespace vtkISRSSAOShaders
{
// The opaque pass may blend, so every normal is written with alpha 1, which blending keeps exact;
// "no normal here" (a cap, a pixel without a normal) is written as black, which no encoded unit
// normal is (n * 0.5 + 0.5 has a component of at least 0.21). Cleared texels (alpha 0) have none.
const char* const NoNormal = "vec4(0.0, 0.0, 0.0, 1.0)";

const char* const EdgeKeyConstants = R"(
const float NO_SURFACE = 3.0e38; // the edge key where there is no surface: no tap matches it
bool hasNormal(vec4 encoded)
{
  return encoded.a > 0.5 && max(max(encoded.r, encoded.g), encoded.b) > 0.1;
}
)";

// Rows of the projection P (VTK's: P01 = P10 = P30 = P31 = 0 for parallel and perspective
// cameras, with or without a window centre): clip w = P32 z + P33, ndc z = (P22 z + P23) / w,
// ndc xy = (diag(P00, P11) xy + (P02, P12) z + (P03, P13)) / w. Solved for view z from window depth
// d = (ndc z + 1) / 2 and for xy from ndc and z; the pass fills the uniforms from P.
const char* const Reconstruction = R"(
uniform sampler2D texDepth;
uniform sampler2D texNormal;
uniform mat4 projection;
uniform vec4 zFromDepth;      // view z = (x + y d) / (z d + w)
uniform vec2 wFromZ;          // clip w = x z + y
uniform vec4 xyFromZ;         // (P02, P12, P03, P13)
uniform vec2 inverseDiagonal; // (1 / P00, 1 / P11)
uniform float radius;
uniform float intensity;
uniform float viewportHeight;

float viewZ(float depth)
{
  return (zFromDepth.x + zFromDepth.y * depth) / (zFromDepth.z * depth + zFromDepth.w);
}

vec3 positionAtZ(vec2 uv, float z)
{
  vec2 ndc = uv * 2.0 - 1.0;
  return vec3((ndc * (wFromZ.x * z + wFromZ.y) - xyFromZ.xy * z - xyFromZ.zw) * inverseDiagonal, z);
}

vec3 viewPosition(vec2 uv, float depth)
{
  return positionAtZ(uv, viewZ(depth));
}

// What the blur tells surfaces apart by: a key, -1/z (perspective) or z (parallel), which is
// affine in screen space on any plane, and its change per occlusion texel along x and y on the
// plane through origin with this normal (from the plane's equation solved along the pixel's ray).
uniform vec2 occlusionSize;
vec3 edgeKey(vec3 origin, vec3 normal)
{
  vec2 perTexel = 2.0 * inverseDiagonal / occlusionSize; // d(x / -z or x) per texel, per unit of normal
  if (wFromZ.x == 0.0)
  {
    float nz = (normal.z < 0.0 ? -1.0 : 1.0) * max(abs(normal.z), 1e-6);
    return vec3(origin.z, -normal.xy * perTexel / nz);
  }
  float d = dot(normal, origin);
  d = (d < 0.0 ? -1.0 : 1.0) * max(abs(d), 1e-30);
  return vec3(-1.0 / origin.z, normal.xy * perTexel / d);
}
)";

const char* const GBufferNormal = R"(
vec4 fetchNormal(vec2 uv, float depth)
{
  return texture(texNormal, uv);
}
)";

// The neighbour on the side with the smaller depth jump, so silhouettes keep the normal of the
// surface they belong to.
const char* const DepthNormal = R"(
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

const char* const HemisphereDeclarations = R"(
uniform sampler2D texNoise;
uniform vec2 noiseScale;
uniform float bias;
uniform vec3 samples[KERNEL_SIZE];
)";

const char* const HemisphereImplementation = R"(
  float depth = texture(texDepth, texCoord).r;
  vec4 encoded = fetchNormal(texCoord, depth);
  vec3 normal = encoded.xyz * 2.0 - 1.0;
  float ao = 1.0;
  vec3 key = vec3(NO_SURFACE, 0.0, 0.0);
  // alpha 0: no normal was written here (background, translucent or non-polydata props)
  if (depth < 1.0 && hasNormal(encoded) && radius > 0.0)
  {
    normal = normalize(normal);
    vec3 origin = viewPosition(texCoord, depth);
    key = edgeKey(origin, normal);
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
      float sampleDepth = viewZ(texture(texDepth, uv).r);
      float rangeCheck = smoothstep(0.0, 1.0, radius / abs(origin.z - sampleDepth));
      occlusion += (sampleDepth >= samplePoint.z + depthBias ? 1.0 : 0.0) * rangeCheck;
    }
    ao = clamp(1.0 - intensity * occlusion / float(KERNEL_SIZE), 0.0, 1.0);
  }
  gl_FragData[0] = vec4(ao, key);
)";

// Horizon-based ambient occlusion (Jimenez, Wu, Pesce and Jarabo, "Practical Real-Time Strategies
// for Accurate Indirect Occlusion", 2016): in SLICES planes through the view vector, the highest
// horizon on either side within the radius is found by stepping through the depth buffer; the
// cosine-weighted visible arc above both horizons is integrated in closed form and weighted by
// the length of the normal's projection onto the slice. This estimates the quantity ray-traced
// AO defines (the cosine-weighted unoccluded fraction), which the hemisphere test does not.
//
// Written for a software rasteriser as much as for a GPU: no branches in the sampling loops, one
// cosine and one sine a pixel (the slices turn by a fixed rotation), arc cosines by a polynomial,
// sines of horizon angles from their cosines.
const char* const HorizonDeclarations = R"(
const float PI = 3.14159265358979;
uniform vec2 sliceRotation;   // cos and sin of PI / SLICES
uniform float inverseFalloff; // 1 / (0.2 radius)

// acos(x) within 7e-5 (Abramowitz and Stegun 4.4.45, mirrored for x < 0)
float fastAcos(float x)
{
  float a = abs(x);
  float r = sqrt(max(1.0 - a, 0.0)) * (1.5707288 + a * (-0.2121144 + a * (0.0742610 - 0.0187293 * a)));
  return x < 0.0 ? PI - r : r;
}

// The paper's inner integral, 0.25 (-cos(2h - gamma) + cos(gamma) + 2 h sin(gamma)), for a horizon
// at angle h with cosine c and sine s.
float arcVisibility(float h, float c, float s, float cosGamma, float sinGamma)
{
  float cosTwiceHMinusGamma = (2.0 * c * c - 1.0) * cosGamma + 2.0 * s * c * sinGamma;
  return 0.25 * (-cosTwiceHMinusGamma + cosGamma + 2.0 * h * sinGamma);
}

// The pixel's own position is reconstructed at the centre of its depth texel, fetched by index
// (exact, never a mix across a silhouette). Samples read the depth bilinearly at their exact
// coordinate (the depth texture is linear-filtered for this stage): window depth is affine in
// screen space on a plane, so samples on the pixel's own plane lie exactly on it and in the
// slice, and a flat surface is not occluded at any resolution (nearest depth at the sample's
// coordinate would read a slope as steps; snapping the sample to its texel would leave the slice).
vec2 depthTexelCentre(vec2 uv, out float depth, out ivec2 texel)
{
  ivec2 size = textureSize(texDepth, 0);
  texel = clamp(ivec2(floor(uv * vec2(size))), ivec2(0), size - 1);
  depth = texelFetch(texDepth, texel, 0).r;
  return (vec2(texel) + 0.5) / vec2(size);
}

// The cosine of the elevation of the surface at uv seen from origin, faded to floorCosine (the
// tangent plane's) between 0.8 and 1 radius: only what is within the radius occludes, and
// nothing off the screen or at the far plane.
float horizonCosine(vec2 uv, vec3 origin, vec3 view, float floorCosine)
{
  float sampleDepth = texture(texDepth, uv).r;
  vec3 toSample = viewPosition(uv, sampleDepth) - origin;
  float lengthSquared = dot(toSample, toSample);
  float inverseLength = inversesqrt(max(lengthSquared, 1e-30));
  bool counts = uv == clamp(uv, 0.0, 1.0) && sampleDepth < 1.0 && lengthSquared > 0.0;
  float weight = counts ? clamp((radius - lengthSquared * inverseLength) * inverseFalloff, 0.0, 1.0) : 0.0;
  // min: rounding can take the cosine of a sample almost along the view vector past 1
  return mix(floorCosine, min(dot(toSample, view) * inverseLength, 1.0), weight);
}
)";

const char* const HorizonImplementation = R"(
  float depth;
  ivec2 texel;
  vec2 centre = depthTexelCentre(texCoord, depth, texel);
#ifdef ISR_DEPTH_NORMALS
  vec4 encoded = fetchNormal(centre, depth);
#else
  vec4 encoded = texelFetch(texNormal, texel, 0); // the G-buffer has the depth buffer's size
#endif
  float ao = 1.0;
  vec3 key = vec3(NO_SURFACE, 0.0, 0.0);
  if (depth < 1.0 && hasNormal(encoded) && radius > 0.0)
  {
    vec3 normal = normalize(encoded.xyz * 2.0 - 1.0);
    vec3 origin = viewPosition(centre, depth);
    // The key belongs to this occlusion texel's centre, which the depth texel's need not be (at
    // a resolution scale other than 1 or 1/2 their offset varies from texel to texel, and the
    // blur's predictions along whole texels would show it as a pattern).
    key = edgeKey(origin, normal);
    key.x += dot(key.yz, (texCoord - centre) * occlusionSize);
    // projection[2][3] is -1 for a perspective camera, 0 for a parallel one
    vec3 view = projection[2][3] == 0.0 ? vec3(0.0, 0.0, 1.0) : normalize(-origin);
    float pixelSize = 2.0 * (abs(origin.z) * -projection[2][3] + projection[3][3]) / (projection[1][1] * viewportHeight);
    float radiusTexels = radius / pixelSize;
    vec2 texelUV = vec2(projection[0][0] / projection[1][1], 1.0) / viewportHeight;
    // The 4x4 tile: 16 slice rotations in a Bayer order and 16 step offsets in another; the
    // blur's [1 2 2 2 1] / 8 kernel averages any 4x4-periodic pattern to its mean.
    const int bayer[16] = int[16](0, 8, 2, 10, 12, 4, 14, 6, 3, 11, 1, 9, 15, 7, 13, 5);
    ivec2 tile = ivec2(gl_FragCoord.xy) & 3;
    int index = tile.x + 4 * tile.y;
    float phi = (float(bayer[index]) + 0.5) / 16.0 * PI / float(SLICES);
    float stepOffset = (float((index * 7) % 16) + 0.5) / 16.0;
    vec2 direction = vec2(cos(phi), sin(phi));
    float visible = 0.0, unoccluded = 0.0;
    for (int s = 0; s < SLICES; ++s)
    {
      vec3 along = normalize(vec3(direction, 0.0) - view * dot(direction, view.xy));
      vec3 axis = cross(along, view);
      vec3 projected = normal - axis * dot(normal, axis);
      float projectedLength = length(projected);
      float cosGamma = clamp(dot(projected, view) / max(projectedLength, 1e-6), -1.0, 1.0);
      float side = dot(projected, along) < 0.0 ? -1.0 : 1.0;
      float sinGamma = side * sqrt(max(1.0 - cosGamma * cosGamma, 0.0));
      float gamma = side * fastAcos(cosGamma);
      // Horizons start at the tangent plane: gamma + pi/2 ahead, gamma - pi/2 behind.
      float ahead = -sinGamma, behind = sinGamma;
      for (int j = 0; j < STEPS; ++j)
      {
        float t = (float(j) + stepOffset) / float(STEPS);
        vec2 offset = direction * (max(1.0, t * t * radiusTexels) * texelUV);
        ahead = max(ahead, horizonCosine(centre + offset, origin, view, -sinGamma));
        behind = max(behind, horizonCosine(centre - offset, origin, view, sinGamma));
      }
      // h2 = acos(ahead) and h1 = -acos(behind) lie within the hemisphere by construction (the
      // floors are the tangent plane's cosines), so they need no clamping, and their sines come
      // from their cosines.
      float h2 = fastAcos(ahead), h1 = -fastAcos(behind);
      float sinH1 = -sqrt(max(1.0 - behind * behind, 0.0)), sinH2 = sqrt(max(1.0 - ahead * ahead, 0.0));
      visible += projectedLength * (arcVisibility(h1, behind, sinH1, cosGamma, sinGamma) +
                                    arcVisibility(h2, ahead, sinH2, cosGamma, sinGamma));
      unoccluded += projectedLength * (cosGamma + gamma * sinGamma);
      direction = vec2(direction.x * sliceRotation.x - direction.y * sliceRotation.y,
        direction.x * sliceRotation.y + direction.y * sliceRotation.x);
    }
    ao = unoccluded > 0.0 ? pow(clamp(visible / unoccluded, 0.0, 1.0), 0.5 * intensity) : 1.0;
  }
  gl_FragData[0] = vec4(ao, key);
)";

// One direction of the separable blur. The occlusion target holds the occlusion and the edge key
// with its slopes (edgeKey): one fetch a tap. With ISR_BLUR_BILATERAL (the horizon mode)
// cross-bilateral: a tap counts in proportion to how close its depth lies to the centre's
// tangent plane there (within a fortieth of the radius: docs/performance.md, ao, variant 9), so
// occlusion does not bleed across silhouettes or out of a crease onto the strut beside it, and
// not at all where there is no surface; on a smooth surface every weight is 1 and the sum is the plain
// kernel. Taps are fetched by index (no filtering: far cheaper in a software rasteriser), clamped to the
// edge.
const char* const BlurDeclarations = R"(
uniform sampler2D texAO;
uniform ivec2 stepTexels; // (1, 0) or (0, 1)
uniform float weights[7]; // offsets 0..6 in occlusion texels
uniform float inversePlaneTolerance;
uniform float perspective; // 1: the key is -1/z, 0: it is z

// One tap pair at `offset` texels: the weight (times its plane factor), added to sum and total.
// `plane` is the centre's key and its slope along the blur; the gap is in view depth, exactly
// (|1/k - 1/k'| for keys -1/z, which are positive on every visible surface; a prediction at or
// below 0 is a plane that does not reach that pixel).
void addTaps(ivec2 here, int offset, float weight, vec2 plane, inout float sum, inout float total)
{
  ivec2 size = textureSize(texAO, 0);
  for (int side = -1; side <= 1; side += 2)
  {
    ivec2 texel = clamp(here + stepTexels * (side * offset), ivec2(0), size - 1);
    vec2 tap = texelFetch(texAO, texel, 0).rg;
#ifdef ISR_BLUR_BILATERAL
    float predicted = plane.x + float(side * offset) * plane.y;
    float gap = abs(tap.g - predicted) / (perspective > 0.5 ? max(tap.g * predicted, 1e-30) : 1.0);
    bool surface = tap.g < NO_SURFACE && (perspective < 0.5 || predicted > 0.0);
    float w = surface ? weight * max(0.0, 1.0 - gap * inversePlaneTolerance) : 0.0;
#else
    float w = weight;
#endif
    sum += w * tap.r;
    total += w;
  }
}

vec4 blurredAO()
{
  ivec2 here = ivec2(texCoord * vec2(textureSize(texAO, 0)));
  vec4 own = texelFetch(texAO, here, 0);
  if (own.g >= NO_SURFACE)
    return own;
  vec2 plane = vec2(own.g, dot(vec2(stepTexels), own.ba));
  float sum = weights[0] * own.r, total = weights[0];
  // Unrolled (constant indices; llvmpipe runs loops over uniform arrays slowly); the weights
  // beyond the blur's half-width are zero and their taps are skipped uniformly.
  addTaps(here, 1, weights[1], plane, sum, total);
  addTaps(here, 2, weights[2], plane, sum, total);
  if (weights[3] > 0.0)
    addTaps(here, 3, weights[3], plane, sum, total);
  if (weights[4] > 0.0)
    addTaps(here, 4, weights[4], plane, sum, total);
  if (weights[5] > 0.0)
    addTaps(here, 5, weights[5], plane, sum, total);
  if (weights[6] > 0.0)
    addTaps(here, 6, weights[6], plane, sum, total);
  return vec4(sum / total, own.gba);
}
)";

const char* const BlurImplementation = R"(
  gl_FragData[0] = blurredAO();
)";

const char* const CompositeDeclarations = R"(
uniform sampler2D texColor;
uniform sampler2D texDepth;
uniform sampler2D texAO;
uniform float aoWeight; // 0: the occlusion could not be computed, the colour shows as it is
uniform sampler2D texNormal;
uniform float normalsWritten; // 1: the G-buffer has the geometry's normals (alpha 0: none written)
uniform vec4 targetInBuffer; // the target's origin and size in the G-buffer (a guard band around it)
)";

// Replaces the target: the G-buffer started as a copy of it (RenderGBuffer). The background
// keeps its colour: the upsampled occlusion of a silhouette must not darken it. Nor may it darken
// a pixel that has no normal (a clip plane's cap; EdgeKeyConstants), which the occlusion leaves
// out: at a lower resolution its occlusion texel can be the surface's beside it.
const char* const CompositeImplementation = R"(
  vec2 uv = targetInBuffer.xy + texCoord * targetInBuffer.zw;
  vec4 color = texture(texColor, uv);
  float depth = texture(texDepth, uv).r;
  bool occludable = depth < 1.0 && (normalsWritten < 0.5 || hasNormal(texture(texNormal, uv)));
  float ao = occludable ? mix(1.0, texture(texAO, uv).r, aoWeight) : 1.0;
  gl_FragData[0] = vec4(color.rgb * ao, color.a);
  gl_FragDepth = depth;
)";
}
