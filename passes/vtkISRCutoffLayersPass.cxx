#include "vtkISRCutoffLayersPass.h"

#include "vtkISRColorMapping.h"
#include "vtkISRCutoffMapper.h"
#include "vtkISRFrameKey.h"
#include "vtkISRPassUtilities.h"

#include "vtkActor.h"
#include "vtkCommand.h"
#include "vtkInformation.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLState.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderState.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace
{
constexpr int MaximumSlots = 32; // actors with a cutoff, plus slot 0: no cutoff, always shown

// Opaque polydata actors, but for imposter mappers, composite data (whose blocks' changes the
// key does not see), actors forced opaque with an opacity below one (the ordinary frame blends
// them) and mappers observed at UpdateShaderEvent (their observers may set any uniform, which
// the key cannot see): those are drawn after the composite like any prop that is not peeled.
bool IsPeelable(vtkProp* prop)
{
  auto* actor = vtkActor::SafeDownCast(prop);
  vtkMapper* mapper = actor ? actor->GetMapper() : nullptr;
  return mapper && mapper->IsA("vtkOpenGLPolyDataMapper") && !mapper->IsA("vtkOpenGLSphereMapper") &&
         !mapper->IsA("vtkOpenGLStickMapper") && !mapper->IsA("vtkOpenGLPointGaussianMapper") &&
         vtkPolyData::SafeDownCast(mapper->GetInputDataObject(0, 0)) && prop->HasOpaqueGeometry() &&
         actor->GetProperty()->GetOpacity() >= 1.0 && !mapper->HasObserver(vtkCommand::UpdateShaderEvent);
}

// Whether GLSL `source` assigns gl_FragDepth (VTK's template also names it in a comment).
bool WritesDepth(const std::string& source)
{
  const std::string name = "gl_FragDepth";
  for (auto at = source.find(name); at != std::string::npos; at = source.find(name, at + 1))
  {
    auto next = source.find_first_not_of(" \t\n", at + name.size());
    if (next != std::string::npos && source[next] == '=' &&
        (next + 1 == source.size() || source[next + 1] != '='))
      return true;
  }
  return false;
}

const char* PeelDeclarations = R"(//VTK::DepthPeeling::Dec
uniform sampler2D isrPeelDepth;
uniform sampler2D isrPeelEnd;
uniform int isrPeelFirst;
uniform float isrLayerSlot;
uniform float isrDrawOrder;
)";

// Layers follow fragments in the order the ordinary frame's depth test ranks them: nearer
// first, and at equal depth the later drawn actor first (GL_LEQUAL keeps the last). The layer in
// front's fragment, and every fragment before it, was captured already (where it holds none, the
// cleared depth 1.0 peels away all). Behind a fragment without a cutoff nothing can ever show:
// the pixel's layers end there (and stay empty after). Fragments of one actor at one depth are
// peeled together.
const char* PeelTest = R"(//VTK::DepthPeeling::PreColor
  if (isrPeelFirst == 0)
  {
    ivec2 isrPixel = ivec2(gl_FragCoord.xy);
    float isrFrontDepth = texelFetch(isrPeelDepth, isrPixel, 0).r;
    vec4 isrFront = texelFetch(isrPeelEnd, isrPixel, 0);
    if (isrFront.r > 0.5 || ISR_DEPTH < isrFrontDepth || (ISR_DEPTH == isrFrontDepth && isrDrawOrder >= isrFront.g))
    {
      discard;
    }
  }
)";

// A layer texel: (value, cutoff slot, depth, colour). The colour, as the framebuffer would store
// it (8 bits a channel, rounded), packed into an integer below 2^24 that a float holds exactly,
// plus one: 0 marks a texel without a fragment.
const char* PeelOutput = R"(//VTK::Coincident::Impl
  {
    vec3 isrRGB = floor(clamp(gl_FragData[0].rgb, 0.0, 1.0) * 255.0 + 0.5);
    gl_FragData[1] = vec4(ISR_VALUE, isrLayerSlot, ISR_DEPTH,
      isrRGB.r * 65536.0 + isrRGB.g * 256.0 + isrRGB.b + 1.0);
    gl_FragData[2] = vec4(isrLayerSlot == 0.0 ? 1.0 : 0.0, isrDrawOrder, 0.0, 1.0);
  }
)";

const std::string CompositeDeclarations = "uniform sampler3D isrLayers;\nuniform int isrLayerCount;\n"
                                          "uniform float isrLow[" +
                                          std::to_string(MaximumSlots) + "];\nuniform float isrHigh[" +
                                          std::to_string(MaximumSlots) + "];\n";

// Front to back until a fragment shows; a loop (not unrolled layers) so that a block of pixels
// stops fetching once all of its pixels are resolved. The cutoff test is the discard's own: a
// value shows unless it is below low or above high.
const char* CompositeImplementation = R"(
  ivec2 isrTexel = ivec2(texCoord * vec2(textureSize(isrLayers, 0).xy)); // texel centres: exact
  for (int k = 0; k < isrLayerCount; ++k)
  {
    vec4 isrData = texelFetch(isrLayers, ivec3(isrTexel, k), 0);
    if (isrData.a == 0.0)
    {
      break;
    }
    int isrSlot = int(isrData.g + 0.5);
    if (isrSlot == 0 || !(isrData.r < isrLow[isrSlot] || isrData.r > isrHigh[isrSlot]))
    {
      float isrPacked = isrData.a - 1.0;
      vec3 isrRGB = vec3(floor(isrPacked / 65536.0), mod(floor(isrPacked / 256.0), 256.0), mod(isrPacked, 256.0));
      gl_FragData[0] = vec4(isrRGB / 255.0, 1.0);
      gl_FragDepth = isrData.b;
      return;
    }
  }
  discard;
)";
}

struct vtkISRCutoffLayersPass::Internals
{
  vtkSmartPointer<vtkTextureObject> Stack; ///< 3-D: one slice a layer
  int StackSize[3] = { 0, 0, 0 };
  vtkISRPassUtilities::Texture Color;    ///< VTK's colour output, not kept
  vtkISRPassUtilities::Texture Depth[2]; ///< this layer's and the one in front's
  vtkISRPassUtilities::Texture End[2];   ///< likewise: (1 if no cutoff, draw order)
  vtkNew<vtkOpenGLFramebufferObject> FrameBuffer;
  std::unique_ptr<vtkOpenGLQuadHelper> CompositeQuad;
  unsigned int Query = 0;

  // This frame's props: peeled ones (with the cutoff slot of each) and the rest.
  std::vector<vtkProp*> Peeled, Others;
  std::vector<int> Slots;
  std::vector<float> Low, High;
  vtkISRFrameKey::Key Key;

  // State between frames.
  vtkISRFrameKey::Key LastKey;
  std::vector<float> LastLow, LastHigh;
  bool Valid = false, Incomplete = false;

  // During a capture.
  bool Capturing = false;
  vtkTextureObject* PeelDepth = nullptr; ///< the layer in front's depth (bound for the first too)
  vtkTextureObject* PeelEnd = nullptr;
  bool PeelFirst = true;
  int NextLayer = 0; ///< of a capture spanning frames; 0: none under way
  int CaptureMaximum = 0;

  void EnsureStack(vtkOpenGLRenderWindow* window, int width, int height, int layers)
  {
    if (this->Stack && this->StackSize[0] == width && this->StackSize[1] == height &&
        this->StackSize[2] == layers)
      return;
    if (this->Stack)
      this->Stack->ReleaseGraphicsResources(window);
    this->Stack = vtkSmartPointer<vtkTextureObject>::New();
    this->Stack->SetContext(window);
    this->Stack->SetMinificationFilter(vtkTextureObject::Nearest);
    this->Stack->SetMagnificationFilter(vtkTextureObject::Nearest);
    this->Stack->SetInternalFormat(GL_RGBA32F);
    this->Stack->SetFormat(GL_RGBA);
    this->Stack->SetDataType(GL_FLOAT);
    this->Stack->Allocate3D(width, height, layers, 4, VTK_FLOAT);
    this->StackSize[0] = width;
    this->StackSize[1] = height;
    this->StackSize[2] = layers;
  }

  /// Fills this frame's props, slots and key; false when a layered frame cannot show it.
  bool Describe(const vtkRenderState* s, const int viewport[4])
  {
    this->Peeled.clear();
    this->Others.clear();
    this->Slots.clear();
    this->Low.assign(1, 0.0f);
    this->High.assign(1, 0.0f);
    this->Key.clear();
    // Image-based lighting reads state the key does not follow (environment orientation and
    // image, spherical harmonics).
    if (s->GetRenderer()->GetUseImageBasedLighting())
      return false;
    vtkISRFrameKey::AppendView(this->Key, s->GetRenderer(), viewport);
    for (int i = 0; i < s->GetPropArrayCount(); ++i)
    {
      vtkProp* prop = s->GetPropArray()[i];
      if (!IsPeelable(prop))
      {
        this->Others.push_back(prop);
        continue;
      }
      auto* actor = static_cast<vtkActor*>(prop);
      this->Peeled.push_back(prop);
      // Created now, not by the capture's PreRender: it would modify the actor, and the key.
      if (!actor->GetPropertyKeys())
        actor->SetPropertyKeys(vtkSmartPointer<vtkInformation>::New());
      vtkISRFrameKey::AppendActor(this->Key, actor, { "isrCutoffLow", "isrCutoffHigh" });
      float low, high;
      const bool cut = vtkISRColorMapping::GetCutoff(actor, low, high);
      if (cut && static_cast<int>(this->Low.size()) == MaximumSlots)
        return false;
      this->Slots.push_back(cut ? static_cast<int>(this->Low.size()) : 0);
      this->Key.push_back(static_cast<std::uint64_t>(this->Slots.back())); // baked into the layers
      if (cut)
      {
        this->Low.push_back(low);
        this->High.push_back(high);
      }
    }
    return !this->Peeled.empty();
  }

  /// Forgets the layers (not their storage).
  void Reset()
  {
    this->Valid = this->Incomplete = false;
    this->NextLayer = 0;
    this->LastKey.clear();
  }

  /// Frees the GPU storage; the state between frames stays.
  void ReleaseStorage(vtkWindow* window)
  {
    if (this->Stack)
      this->Stack->ReleaseGraphicsResources(window);
    this->Stack = nullptr;
    this->StackSize[0] = this->StackSize[1] = this->StackSize[2] = 0;
    this->Color.Release(window);
    this->Depth[0].Release(window);
    this->Depth[1].Release(window);
    this->End[0].Release(window);
    this->End[1].Release(window);
    this->CompositeQuad.reset();
    this->FrameBuffer->ReleaseGraphicsResources(window);
    if (this->Query)
    {
      glDeleteQueries(1, &this->Query);
      this->Query = 0;
    }
  }

  void Release(vtkWindow* window)
  {
    this->ReleaseStorage(window);
    this->Reset();
  }
};

vtkStandardNewMacro(vtkISRCutoffLayersPass);

vtkISRCutoffLayersPass::vtkISRCutoffLayersPass()
  : Internal(new Internals)
{
}

vtkISRCutoffLayersPass::~vtkISRCutoffLayersPass() = default;

std::size_t vtkISRCutoffLayersPass::GetStorageBytes() const
{
  const Internals& in = *this->Internal;
  if (!in.Stack)
    return 0;
  // The stack's RGBA32F slices, and per pixel the colour (RGBA8), two depths and two ends (RGBA32F).
  const std::size_t pixels =
    static_cast<std::size_t>(in.StackSize[0]) * static_cast<std::size_t>(in.StackSize[1]);
  return pixels * (16 * static_cast<std::size_t>(in.StackSize[2]) + 4 + 2 * 4 + 2 * 16);
}

bool vtkISRCutoffLayersPass::IsCapturing(vtkProp* prop)
{
  vtkInformation* info = prop ? prop->GetPropertyKeys() : nullptr;
  if (!info || !info->Has(vtkOpenGLRenderPass::RenderPasses()))
    return false;
  for (int i = 0; i < info->Length(vtkOpenGLRenderPass::RenderPasses()); ++i)
  {
    auto* pass = vtkISRCutoffLayersPass::SafeDownCast(info->Get(vtkOpenGLRenderPass::RenderPasses(), i));
    if (pass && pass->Internal->Capturing)
      return true;
  }
  return false;
}

void vtkISRCutoffLayersPass::RenderDelegateDirectly(const vtkRenderState* s)
{
  this->DelegatePass->Render(s);
  this->NumberOfRenderedProps += this->DelegatePass->GetNumberOfRenderedProps();
}

void vtkISRCutoffLayersPass::Render(const vtkRenderState* s)
{
  this->NumberOfRenderedProps = 0;
  this->LastFrameComposited = false;
  if (!this->DelegatePass)
  {
    vtkWarningMacro("vtkISRCutoffLayersPass has no delegate.");
    return;
  }
  Internals& in = *this->Internal;
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  int viewport[4], samples = 0;
  window->GetState()->vtkglGetIntegerv(GL_VIEWPORT, viewport);
  window->GetState()->vtkglGetIntegerv(GL_SAMPLES, &samples);
  // Layers hold one sample a pixel and 8-bit colours as a linear framebuffer stores them: a
  // multisampled or sRGB target would show composited frames unlike the others.
  if (renderer->GetSelector() || samples > 0 || window->GetUseSRGBColorSpace() || !in.Describe(s, viewport))
  {
    in.Reset();
    this->RenderDelegateDirectly(s);
    return;
  }
  const bool cutoffsMoved = in.Low != in.LastLow || in.High != in.LastHigh;
  in.LastLow = in.Low;
  in.LastHigh = in.High;
  if (in.Key != in.LastKey || (in.Valid && !in.Stack->GetHandle()))
  {
    // Something besides a cutoff changed: layers of the old scene would show a wrong picture.
    in.Reset();
    in.LastKey = in.Key;
    this->RenderDelegateDirectly(s);
    return;
  }
  if (!in.Valid)
  {
    // Capture only when a cutoff moves on a scene that stays: a camera drag never pays for it.
    if (in.Incomplete || (in.NextLayer == 0 && !cutoffsMoved))
    {
      this->RenderDelegateDirectly(s);
      return;
    }
    if (in.NextLayer == 0)
      ++this->Captures;
    const CaptureState state = this->Capture(s, viewport);
    // The props' renders may have brought something up to date (a texture's pipeline): then the
    // layers mix two scenes, and the capture starts again.
    const vtkISRFrameKey::Key before = in.Key;
    in.Describe(s, viewport);
    if (in.Key != before)
    {
      in.Reset();
      in.LastKey = in.Key;
      this->RenderDelegateDirectly(s);
      return;
    }
    in.Valid = state == CaptureState::Complete;
    in.Incomplete = state == CaptureState::Incomplete;
    // Layers that will not be composited are freed: besides their memory, on llvmpipe every later
    // frame drew about three times slower while they were kept (measured: the fallback frames of
    // docs/performance.md, `cutoff`, looking down the vessel).
    if (in.Incomplete)
      in.ReleaseStorage(window);
    if (!in.Valid)
    {
      // Still capturing (LayersPerFrame layers a frame) or too many layers: drawn as without.
      this->RenderDelegateDirectly(s);
      return;
    }
  }
  if (!this->Composite(s, viewport))
  {
    in.Valid = false;
    in.Incomplete = true;
    this->RenderDelegateDirectly(s);
    return;
  }
  this->LastFrameComposited = true;
  // Props that are not peeled (2D actors, imposters) draw as usual, depth-tested against it.
  vtkRenderState others(renderer);
  others.SetPropArrayAndCount(in.Others.data(), static_cast<int>(in.Others.size()));
  others.SetFrameBuffer(s->GetFrameBuffer());
  others.SetRequiredKeys(s->GetRequiredKeys());
  this->RenderDelegateDirectly(&others);
  this->NumberOfRenderedProps += static_cast<int>(in.Peeled.size());
}

vtkISRCutoffLayersPass::CaptureState vtkISRCutoffLayersPass::Capture(
  const vtkRenderState* s, const int viewport[4])
{
  Internals& in = *this->Internal;
  vtkRenderer* renderer = s->GetRenderer();
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  const int width = viewport[2], height = viewport[3];
  if (in.NextLayer == 0)
    in.CaptureMaximum = this->MaximumLayers; // fixed for the capture, which may span frames
  const int maximum = in.CaptureMaximum;
  in.EnsureStack(window, width, height, maximum);
  in.Color.Ensure(window, width, height, vtkISRPassUtilities::Texture::RGBA8);
  in.Depth[0].Ensure(window, width, height, vtkISRPassUtilities::Texture::Depth32F);
  in.Depth[1].Ensure(window, width, height, vtkISRPassUtilities::Texture::Depth32F);
  in.End[0].Ensure(window, width, height, vtkISRPassUtilities::Texture::RGBA32F);
  in.End[1].Ensure(window, width, height, vtkISRPassUtilities::Texture::RGBA32F);
  if (!in.Query)
    glGenQueries(1, &in.Query);

  vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
  vtkOpenGLState::ScopedglColorMask colorMaskSaver(state);
  vtkOpenGLState::ScopedglClearColor clearColorSaver(state);
  vtkOpenGLState::ScopedglViewport viewportSaver(state);
  vtkOpenGLState::ScopedglScissor scissorSaver(state);
  state->vtkglDisable(GL_BLEND);

  vtkRenderState peel(renderer);
  peel.SetPropArrayAndCount(in.Peeled.data(), static_cast<int>(in.Peeled.size()));
  peel.SetFrameBuffer(in.FrameBuffer);
  peel.SetRequiredKeys(s->GetRequiredKeys());
  in.FrameBuffer->SetContext(window);
  in.FrameBuffer->SaveCurrentBindingsAndBuffers();
  in.FrameBuffer->Bind();
  in.FrameBuffer->AddColorAttachment(0, in.Color.Get());
  in.Capturing = true;
  this->PreRender(&peel);
  // Layer `maximum` is a probe: drawn with colour writes off, it only tells whether any pixel
  // holds more fragments than the layers do.
  CaptureState result = CaptureState::InProgress;
  const int end = std::min(in.NextLayer + this->LayersPerFrame, maximum + 1);
  for (int k = in.NextLayer; k < end; ++k)
  {
    in.FrameBuffer->RemoveColorAttachment(1); // a new slice is attached only after a removal
    in.FrameBuffer->AddColorAttachment(1, in.Stack, static_cast<unsigned int>(std::min(k, maximum - 1)));
    in.FrameBuffer->AddColorAttachment(2, in.End[k % 2].Get());
    in.FrameBuffer->AddDepthAttachment(in.Depth[k % 2].Get());
    in.FrameBuffer->ActivateDrawBuffers(3);
    in.FrameBuffer->StartNonOrtho(width, height);
    // The renderer's viewport may not start at the window's corner; the layers do.
    state->vtkglViewport(0, 0, width, height);
    state->vtkglScissor(0, 0, width, height);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    state->vtkglClearColor(0.0, 0.0, 0.0, 0.0); // packed colour 0: no fragment
    state->vtkglDepthMask(GL_TRUE);
    state->vtkglClearDepth(1.0);
    state->vtkglClear(k < maximum ? GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT : GL_DEPTH_BUFFER_BIT);
    if (k == maximum)
      state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    // The first layer binds them too (not read): a sampler left on another unit could alias a
    // texture of another type.
    in.PeelFirst = k == 0;
    in.PeelDepth = in.Depth[(k + 1) % 2].Get();
    in.PeelEnd = in.End[(k + 1) % 2].Get();
    in.PeelDepth->Activate();
    in.PeelEnd->Activate();
    // A cap mask built inside the query would count as the probe's samples: built before it.
    for (vtkProp* prop : in.Peeled)
    {
      auto* actor = vtkActor::SafeDownCast(prop);
      auto* mapper = actor ? vtkISRCutoffMapper::SafeDownCast(actor->GetMapper()) : nullptr;
      if (mapper)
        mapper->PrepareCapMask(renderer, actor);
    }
    glBeginQuery(GL_ANY_SAMPLES_PASSED, in.Query);
    this->DelegatePass->Render(&peel);
    glEndQuery(GL_ANY_SAMPLES_PASSED);
    GLuint anySample = 0;
    glGetQueryObjectuiv(in.Query, GL_QUERY_RESULT, &anySample);
    in.PeelDepth->Deactivate();
    in.PeelEnd->Deactivate();
    if (!anySample)
    {
      result = CaptureState::Complete;
      this->CapturedLayers = k;
      break;
    }
    if (k == maximum)
    {
      result = CaptureState::Incomplete;
      this->CapturedLayers = maximum;
    }
  }
  in.NextLayer = result == CaptureState::InProgress ? end : 0;
  this->PostRender(&peel);
  in.Capturing = false;
  in.PeelDepth = in.PeelEnd = nullptr;
  in.FrameBuffer->RemoveColorAttachment(2);
  in.FrameBuffer->RemoveColorAttachment(1);
  in.FrameBuffer->RemoveDepthAttachment();
  in.FrameBuffer->ActivateDrawBuffers(1);
  in.FrameBuffer->UnBind();
  in.FrameBuffer->RestorePreviousBindingsAndBuffers();
  return result;
}

bool vtkISRCutoffLayersPass::Composite(const vtkRenderState* s, const int viewport[4])
{
  Internals& in = *this->Internal;
  auto* window = static_cast<vtkOpenGLRenderWindow*>(s->GetRenderer()->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  if (this->CapturedLayers == 0)
    return true; // no fragment anywhere: the cleared frame is the picture
  vtkShaderProgram* program =
    vtkISRPassUtilities::ReadyQuad(window, in.CompositeQuad, CompositeDeclarations, CompositeImplementation);
  if (!program)
  {
    vtkErrorMacro("Cannot build the cutoff layers' composite shader.");
    return false;
  }
  in.Stack->Activate();
  program->SetUniformi("isrLayers", in.Stack->GetTextureUnit());
  program->SetUniformi("isrLayerCount", this->CapturedLayers);
  std::vector<float> low(in.Low), high(in.High);
  low.resize(MaximumSlots, 0.0f);
  high.resize(MaximumSlots, 0.0f);
  program->SetUniform1fv("isrLow", MaximumSlots, low.data());
  program->SetUniform1fv("isrHigh", MaximumSlots, high.data());

  vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthSaver(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglDepthFunc depthFuncSaver(state);
  state->vtkglViewport(viewport[0], viewport[1], viewport[2], viewport[3]);
  state->vtkglDisable(GL_BLEND);
  state->vtkglEnable(GL_DEPTH_TEST);
  state->vtkglDepthFunc(GL_ALWAYS);
  state->vtkglDepthMask(GL_TRUE);
  in.CompositeQuad->Render();
  in.Stack->Deactivate();
  return true;
}

bool vtkISRCutoffLayersPass::PreReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp*)
{
  if (!vtkOpenGLPolyDataMapper::SafeDownCast(mapper))
    return true;
  const bool mapped = fragmentShader.find("isrValueVSOutput") != std::string::npos;
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::DepthPeeling::Dec", PeelDeclarations, false);
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::DepthPeeling::PreColor", PeelTest, false);
  // Last in main(): after VTK's own code has computed the colour.
  std::string output = PeelOutput;
  vtkShaderProgram::Substitute(output, "ISR_VALUE", mapped ? "isrValueVSOutput" : "0.0");
  vtkShaderProgram::Substitute(fragmentShader, "//VTK::Coincident::Impl", output, false);
  return true;
}

bool vtkISRCutoffLayersPass::PostReplaceShaderValues(
  std::string&, std::string&, std::string& fragmentShader, vtkAbstractMapper*, vtkProp*)
{
  // A shader that writes its own depth (VTK's coincident-topology shift, points as spheres,
  // lines as tubes) is depth-tested with it: the peel compares and stores that depth.
  const bool ownDepth = WritesDepth(fragmentShader);
  vtkShaderProgram::Substitute(
    fragmentShader, "ISR_DEPTH", ownDepth ? "gl_FragDepth" : "gl_FragCoord.z", true);
  return true;
}

bool vtkISRCutoffLayersPass::SetShaderParameters(
  vtkShaderProgram* program, vtkAbstractMapper*, vtkProp* prop, vtkOpenGLVertexArrayObject*)
{
  Internals& in = *this->Internal;
  if (!in.Capturing)
    return true;
  const auto found = std::find(in.Peeled.begin(), in.Peeled.end(), prop);
  const auto order = found - in.Peeled.begin(); // the opaque pass draws them in this order
  program->SetUniformf("isrLayerSlot", static_cast<float>(found == in.Peeled.end() ? 0 : in.Slots[order]));
  program->SetUniformf("isrDrawOrder", static_cast<float>(order));
  program->SetUniformi("isrPeelFirst", in.PeelFirst ? 1 : 0);
  program->SetUniformi("isrPeelDepth", in.PeelDepth->GetTextureUnit());
  program->SetUniformi("isrPeelEnd", in.PeelEnd->GetTextureUnit());
  // Every fragment is captured: the composite applies the cutoff.
  if (program->IsUniformUsed("isrCutoffLow"))
  {
    program->SetUniformf("isrCutoffLow", -std::numeric_limits<float>::infinity());
    program->SetUniformf("isrCutoffHigh", std::numeric_limits<float>::infinity());
  }
  if (vtkISRPassUtilities::IsBound(in.FrameBuffer))
    in.FrameBuffer->ActivateDrawBuffers(3);
  return true;
}

void vtkISRCutoffLayersPass::ReleaseGraphicsResources(vtkWindow* window)
{
  this->Superclass::ReleaseGraphicsResources(window);
  this->Internal->Release(window);
}

void vtkISRCutoffLayersPass::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MaximumLayers: " << this->MaximumLayers << ", LayersPerFrame: " << this->LayersPerFrame
     << "\n";
  os << indent << "CapturedLayers: " << this->CapturedLayers << ", Captures: " << this->Captures
     << ", LastFrameComposited: " << this->LastFrameComposited << "\n";
}
