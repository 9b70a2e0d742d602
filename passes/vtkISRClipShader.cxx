#include "vtkISRClipShader.h"

#include "vtkISRSSAOShaders.h"

#include "vtkActor.h"
#include "vtkMath.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkNew.h"
#include "vtkOpenGLCamera.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"

#include <algorithm>

namespace
{
const char* DeclarationsTag = "//ISR::Clip::Dec";
const char* ImplementationTag = "//ISR::Clip::Impl";
const char* ColorTag = "//ISR::Clip::Color";
const char* NormalTag = "//ISR::Clip::Normal";

const char* Declarations = R"(
uniform int isrClipCount;
uniform vec4 isrClipPlanesVC[6];
)";

const char* CapDeclarations = R"(
uniform int isrClipParallel;
uniform int isrCapFrontFaces;
uniform vec3 isrCapAmbient;
uniform vec3 isrCapDiffuse;
)";

// vtkISRCapMask's parity, and the projection that puts a cap at the plane's depth.
const char* MaskDeclarations = R"(
uniform usampler2D isrCapMask;
uniform ivec2 isrCapMaskOrigin;
uniform int isrCapMaskValid;
uniform int isrCapGroup;
uniform mat4 isrVCDC;
)";

const char* Discard = R"(
  for (int isrPlane = 0; isrPlane < isrClipCount; ++isrPlane)
  {
    if (dot(isrClipPlanesVC[isrPlane], vec4(vertexVC.xyz, 1.0)) < 0.0)
      discard;
  }
)";

// The ray from the eye (origin O) to the fragment P is O + s (P - O), s in [0, 1]. A plane's
// value along it is a + s b; the kept side is >= 0, so the ray enters the plane's kept side at
// s = -a / b when it starts outside (a < 0) and heads inside (b > 0). The kept region is the
// intersection of the sides: the ray enters it at the largest such s, through that plane.
const char* Cap = R"(
  bool isrCapFragment = false;
  bool isrCapAtPlane = false;
  vec3 isrCapNormal = vec3(0.0, 0.0, 1.0);
  vec3 isrOrigin = isrClipParallel == 1 ? vec3(vertexVC.xy, 0.0) : vec3(0.0);
  vec3 isrRay = vertexVC.xyz - isrOrigin;
  float isrEntry = -1.0;
  if (gl_FrontFacing == (isrCapFrontFaces == 1))
  {
    for (int isrPlane = 0; isrPlane < isrClipCount; ++isrPlane)
    {
      float a = dot(isrClipPlanesVC[isrPlane], vec4(isrOrigin, 1.0));
      float b = dot(isrClipPlanesVC[isrPlane].xyz, isrRay);
      if (a < 0.0 && b > 0.0 && -a / b > isrEntry)
      {
        isrEntry = -a / b;
        isrCapNormal = -normalize(isrClipPlanesVC[isrPlane].xyz);
      }
    }
    isrCapFragment = isrEntry >= 0.0;
  }
)";

// Where the mask applies, a back face is a cap only if the ray is inside its group's volume at
// the entry point, and the cap is drawn there. Caps of overlapping groups meet at the plane's
// depth: the lower group is drawn in front by a few depth steps, so the overlap is not noise.
const char* MaskedCap = R"(
  if (isrCapFragment && isrCapMaskValid == 1)
  {
    uint isrInside = texelFetch(isrCapMask, ivec2(gl_FragCoord.xy) - isrCapMaskOrigin, 0).r;
    isrCapFragment = (isrInside & (1u << uint(isrCapGroup))) != 0u;
    isrCapAtPlane = isrCapFragment;
  }
  float isrCapDepth = ISR_CAP_SURFACE_DEPTH;
  if (isrCapAtPlane)
  {
    vec4 isrEntryDC = isrVCDC * vec4(isrOrigin + isrEntry * isrRay, 1.0);
    isrCapDepth = 0.5 * (gl_DepthRange.diff * isrEntryDC.z / isrEntryDC.w + gl_DepthRange.near +
      gl_DepthRange.far) + float(isrCapGroup) * 2.4e-7;
  }
)";

// After the colour mapping: a cap shows the material, not the value of the surface behind it.
const char* CapColor = R"(
  if (isrCapFragment)
  {
    ambientColor = isrCapAmbient;
    diffuseColor = isrCapDiffuse;
  }
)";

// After VTK's normal (which flips back faces): lit as the flat cut face.
const char* CapNormal = R"(
  if (isrCapFragment)
    normalVCVSOutput = isrCapNormal;
)";
}

void vtkISRClipShader::InsertTags(std::string& fragmentShader)
{
  vtkShaderProgram::Substitute(
    fragmentShader, "//VTK::Clip::Dec", std::string("//VTK::Clip::Dec\n") + DeclarationsTag, false);
  vtkShaderProgram::Substitute(
    fragmentShader, "//VTK::Depth::Impl", std::string("//VTK::Depth::Impl\n  ") + ImplementationTag, false);
  vtkShaderProgram::Substitute(
    fragmentShader, "//VTK::Normal::Impl", std::string(ColorTag) + "\n  //VTK::Normal::Impl", false);
  vtkShaderProgram::Substitute(
    fragmentShader, "//VTK::Light::Impl", std::string(NormalTag) + "\n  //VTK::Light::Impl", false);
}

bool vtkISRClipShader::ResolveTags(std::string& fragmentShader, bool clip, bool cap, bool masked)
{
  const bool positioned = fragmentShader.find("vec4 vertexVC =") != std::string::npos;
  clip = clip && positioned;
  cap = cap && clip;
  masked = masked && cap;
  // Every path writes gl_FragDepth once one does: the cap's, or the surface's depth as VTK left
  // it (ResolveSurfaceDepth, after VTK's replacements, which may write a coincident offset
  // before this code).
  std::string implementation;
  if (clip)
    implementation = std::string(Discard) + (cap ? Cap : "");
  if (masked)
    implementation += std::string(MaskedCap) + "  gl_FragDepth = isrCapDepth;\n";
  vtkShaderProgram::Substitute(fragmentShader, DeclarationsTag,
    clip ? std::string(Declarations) + (cap ? CapDeclarations : "") + (masked ? MaskDeclarations : "") : "",
    false);
  vtkShaderProgram::Substitute(fragmentShader, ImplementationTag, implementation, false);
  vtkShaderProgram::Substitute(fragmentShader, ColorTag, cap ? CapColor : "", false);
  vtkShaderProgram::Substitute(fragmentShader, NormalTag, cap ? CapNormal : "", false);
  // SSAO (when its pass added its hook) reads a cap's depth: a cap at the plane is the flat cut
  // face and has its normal; one at the depth of the surface behind it writes no normal, which
  // leaves it out of the occlusion as translucent props are.
  if (cap)
    vtkShaderProgram::Substitute(fragmentShader, "//VTK::ISRSSAO::Impl",
      std::string("//VTK::ISRSSAO::Impl\n  if (isrCapFragment && !isrCapAtPlane)\n    gl_FragData[1] = ") +
        vtkISRSSAOShaders::NoNormal + ";\n",
      false);
  return cap;
}

void vtkISRClipShader::ResolveSurfaceDepth(std::string& fragmentShader)
{
  const std::size_t at = fragmentShader.find("float isrCapDepth = ISR_CAP_SURFACE_DEPTH;");
  if (at == std::string::npos)
    return;
  const bool written = fragmentShader.substr(0, at).find("gl_FragDepth =") != std::string::npos;
  vtkShaderProgram::Substitute(
    fragmentShader, "ISR_CAP_SURFACE_DEPTH", written ? "gl_FragDepth" : "gl_FragCoord.z", false);
}

void vtkISRClipShader::SetPlaneUniforms(vtkShaderProgram* program, vtkRenderer* renderer, vtkActor* actor,
  const std::vector<vtkISRClipPlane>& planes)
{
  auto* camera = static_cast<vtkOpenGLCamera*>(renderer->GetActiveCamera());
  vtkMatrix4x4 *worldToView, *viewToDisplay, *worldToDisplay;
  vtkMatrix3x3* normals;
  camera->GetKeyMatrices(renderer, worldToView, normals, viewToDisplay, worldToDisplay);
  // The key matrices are stored transposed for OpenGL: with K = transpose(view), a plane's
  // covector p (world) becomes inverse(transpose(view)) p = inverse(K) p in view coordinates.
  vtkNew<vtkMatrix4x4> fromWorld;
  vtkMatrix4x4::Invert(worldToView, fromWorld);
  float inView[6][4] = {};
  // A plane that keeps all of the prop discards nothing of it and is left out: the prop is drawn
  // as without it, caps included.
  const double* bounds = actor->GetBounds();
  int count = 0;
  for (std::size_t i = 0; i < planes.size() && count < vtkISRClipPlane::MaximumCount; ++i)
  {
    if (bounds && vtkMath::AreBoundsInitialized(bounds) && planes[i].KeepsAll(bounds))
      continue;
    const int slot = count++;
    const auto world = planes[i].Equation();
    double view[4];
    fromWorld->MultiplyPoint(world.data(), view);
    for (int c = 0; c < 4; ++c)
      inView[slot][c] = static_cast<float>(view[c]);
  }
  program->SetUniformi("isrClipCount", count);
  program->SetUniform4fv("isrClipPlanesVC", 6, inView);
  if (program->IsUniformUsed("isrClipParallel"))
    program->SetUniformi("isrClipParallel", camera->GetParallelProjection() ? 1 : 0);
  if (program->IsUniformUsed("isrVCDC"))
    program->SetUniformMatrix("isrVCDC", viewToDisplay);
}

void vtkISRClipShader::SetUniforms(vtkShaderProgram* program, vtkRenderer* renderer, vtkActor* actor,
  const std::vector<vtkISRClipPlane>& planes, bool capFrontFaces, const double* capColor)
{
  if (!program->IsUniformUsed("isrClipCount"))
    return;
  SetPlaneUniforms(program, renderer, actor, planes);
  if (program->IsUniformUsed("isrCapDiffuse"))
  {
    program->SetUniformi("isrCapFrontFaces", capFrontFaces ? 1 : 0);
    vtkProperty* property = actor->GetProperty();
    const double* ambient = capColor ? capColor : property->GetAmbientColor();
    const double* diffuse = capColor ? capColor : property->GetDiffuseColor();
    const float ambientColor[3] = { static_cast<float>(property->GetAmbient() * ambient[0]),
      static_cast<float>(property->GetAmbient() * ambient[1]),
      static_cast<float>(property->GetAmbient() * ambient[2]) };
    const float diffuseColor[3] = { static_cast<float>(property->GetDiffuse() * diffuse[0]),
      static_cast<float>(property->GetDiffuse() * diffuse[1]),
      static_cast<float>(property->GetDiffuse() * diffuse[2]) };
    program->SetUniform3f("isrCapAmbient", ambientColor);
    program->SetUniform3f("isrCapDiffuse", diffuseColor);
  }
}
