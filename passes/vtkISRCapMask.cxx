#include "vtkISRCapMask.h"

#include "vtkISRCutoffMapper.h"
#include "vtkISRPassUtilities.h"

#include "vtkActor.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkPropCollection.h"
#include "vtkRenderer.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

vtkStandardNewMacro(vtkISRCapMask);

namespace
{
const char* MaskVertexShader = R"(//VTK::System::Dec
in vec4 vertexMC;
uniform mat4 MCDCMatrix;
uniform mat4 MCVCMatrix;
out vec4 vertexVCVSOutput;
void main()
{
  vertexVCVSOutput = MCVCMatrix * vertexMC;
  gl_Position = MCDCMatrix * vertexMC;
}
)";

// A fragment in front of the point where its ray enters a plane's kept side is not counted; a
// plane the ray leaves (or runs along) is not applied. The ray is vtkISRClipShader's.
const char* MaskFragmentShader = R"(//VTK::System::Dec
in vec4 vertexVCVSOutput;
uniform int isrClipCount;
uniform vec4 isrClipPlanesVC[6];
uniform int isrClipParallel;
uniform int isrCapGroup;
out uvec4 isrMaskOutput;
void main()
{
  vec3 origin = isrClipParallel == 1 ? vec3(vertexVCVSOutput.xy, 0.0) : vec3(0.0);
  vec3 ray = vertexVCVSOutput.xyz - origin;
  for (int plane = 0; plane < isrClipCount; ++plane)
  {
    if (dot(isrClipPlanesVC[plane].xyz, ray) > 0.0 &&
        dot(isrClipPlanesVC[plane], vec4(vertexVCVSOutput.xyz, 1.0)) < 0.0)
      discard;
  }
  isrMaskOutput = uvec4(1u << uint(isrCapGroup), 0u, 0u, 0u);
}
)";
}

struct vtkISRCapMask::Resources
{
  vtkISRPassUtilities::Texture Mask; // R32UI: one bit per group
  vtkNew<vtkOpenGLFramebufferObject> Framebuffer;
};

vtkISRCapMask::vtkISRCapMask()
  : GL(new Resources)
{
}

vtkISRCapMask::~vtkISRCapMask()
{
  this->SetRenderer(nullptr);
}

void vtkISRCapMask::SetRenderer(vtkRenderer* renderer)
{
  if (renderer == this->Renderer)
    return;
  if (this->Renderer)
    this->Renderer->RemoveObserver(this->StartTag);
  this->Renderer = renderer;
  this->Built = false;
  if (renderer)
  {
    vtkNew<vtkCallbackCommand> starts;
    starts->SetCallback(&vtkISRCapMask::RenderStarts);
    starts->SetClientData(this);
    this->StartTag = renderer->AddObserver(vtkCommand::StartEvent, starts);
  }
  this->Modified();
}

vtkRenderer* vtkISRCapMask::GetRenderer() const
{
  return this->Renderer;
}

void vtkISRCapMask::RenderStarts(vtkObject* renderer, unsigned long, void* self, void*)
{
  auto* mask = static_cast<vtkISRCapMask*>(self);
  // The props, the camera and the planes may all have changed since the last render.
  mask->Built = false;
  mask->RenderCamera = static_cast<vtkRenderer*>(renderer)->GetActiveCamera();
}

void vtkISRCapMask::SetCombiner(Combiner combiner)
{
  this->CombineTexels = std::move(combiner);
}

bool vtkISRCapMask::Prepare(vtkRenderer* renderer)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  vtkCamera* camera = renderer->GetActiveCamera();
  if (!window || renderer != this->Renderer || !camera || camera != this->RenderCamera)
    return false;
  GLint viewport[4];
  window->GetState()->vtkglGetIntegerv(GL_VIEWPORT, viewport);
  if (viewport[2] <= 0 || viewport[3] <= 0)
    return false;
  this->DrawOrigin = { viewport[0], viewport[1] };
  vtkMatrix4x4 *worldToView, *viewToDisplay, *worldToDisplay;
  vtkMatrix3x3* normals;
  static_cast<vtkOpenGLCamera*>(camera)->GetKeyMatrices(
    renderer, worldToView, normals, viewToDisplay, worldToDisplay);
  std::array<double, 18> key;
  std::copy_n(worldToDisplay->GetData(), 16, key.begin());
  key[16] = viewport[2];
  key[17] = viewport[3];
  if (!this->Built || key != this->Key)
  {
    this->Usable = this->Build(renderer, viewport[2], viewport[3]);
    this->Key = key;
    this->Built = true;
  }
  return this->Usable;
}

bool vtkISRCapMask::Build(vtkRenderer* renderer, int width, int height)
{
  auto* window = static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow());
  vtkOpenGLState* state = window->GetState();
  Resources& gl = *this->GL;
  gl.Mask.Ensure(window, width, height, vtkISRPassUtilities::Texture::R32UI);
  ++this->BuildCount;

  vtkOpenGLState::ScopedglViewport viewportSaver(state);
  vtkOpenGLState::ScopedglScissor scissorSaver(state);
  vtkOpenGLState::ScopedglColorMask colorMaskSaver(state);
  vtkOpenGLState::ScopedglEnableDisable blendSaver(state, GL_BLEND);
  vtkOpenGLState::ScopedglEnableDisable depthSaver(state, GL_DEPTH_TEST);
  vtkOpenGLState::ScopedglEnableDisable cullSaver(state, GL_CULL_FACE);
  vtkOpenGLState::ScopedglEnableDisable scissorTestSaver(state, GL_SCISSOR_TEST);
  gl.Framebuffer->SetContext(window);
  gl.Framebuffer->SaveCurrentBindingsAndBuffers();
  gl.Framebuffer->Bind();
  gl.Framebuffer->AddColorAttachment(0, gl.Mask.Get());
  gl.Framebuffer->ActivateDrawBuffers(1);
  state->vtkglViewport(0, 0, width, height);
  state->vtkglDisable(GL_SCISSOR_TEST);
  state->vtkglDisable(GL_BLEND);
  state->vtkglDisable(GL_DEPTH_TEST); // every crossing counts, not the nearest
  state->vtkglDisable(GL_CULL_FACE);
  state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  const GLuint outside[4] = { 0, 0, 0, 0 };
  glClearBufferuiv(GL_COLOR, 0, outside);

  vtkShaderProgram* program =
    window->GetShaderCache()->ReadyShaderProgram(MaskVertexShader, MaskFragmentShader, "");
  if (program)
  {
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    vtkPropCollection* props = renderer->GetViewProps();
    vtkCollectionSimpleIterator it;
    props->InitTraversal(it);
    while (vtkProp* prop = props->GetNextProp(it))
    {
      auto* actor = vtkActor::SafeDownCast(prop);
      auto* mapper = actor ? vtkISRCutoffMapper::SafeDownCast(actor->GetMapper()) : nullptr;
      if (mapper && actor->GetVisibility() && mapper->GetCapMask() == this)
        mapper->DrawIntoCapMask(renderer, actor, program);
    }
    glLogicOp(GL_COPY);
    glDisable(GL_COLOR_LOGIC_OP);
  }
  // Collective: every process combines, whether its program compiled or not.
  if (this->CombineTexels)
  {
    std::vector<std::uint32_t> texels(static_cast<std::size_t>(width) * height);
    // Rows of 32-bit texels need no alignment other than VTK's (1), which is left as it is.
    state->vtkglReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, width, height, GL_RED_INTEGER, GL_UNSIGNED_INT, texels.data());
    this->CombineTexels(texels);
    gl.Mask.Get()->Activate();
    glTexSubImage2D(GL_TEXTURE_2D, 0, 0, 0, width, height, GL_RED_INTEGER, GL_UNSIGNED_INT, texels.data());
    gl.Mask.Get()->Deactivate();
  }
  gl.Framebuffer->RemoveColorAttachment(0);
  gl.Framebuffer->RestorePreviousBindingsAndBuffers();
  return program != nullptr;
}

void vtkISRCapMask::SetUniforms(vtkShaderProgram* program, bool applies, int group)
{
  if (!program->IsUniformUsed("isrCapMask"))
    return;
  Resources& gl = *this->GL;
  // The sampler is bound even when the mask does not apply: an integer sampler left on a unit
  // that holds a float texture fails the draw.
  // (Mappers compile the mask's sampler only for draws in its renderer: MaskedIn.)
  auto* window =
    this->Renderer ? vtkOpenGLRenderWindow::SafeDownCast(this->Renderer->GetRenderWindow()) : nullptr;
  if (!window)
    return;
  if (!gl.Mask.Get() || gl.Mask.Get()->GetContext() != window)
  {
    gl.Mask.Ensure(window, 1, 1, vtkISRPassUtilities::Texture::R32UI);
    applies = false; // released since it was built
  }
  gl.Mask.Get()->Activate();
  program->SetUniformi("isrCapMask", gl.Mask.Get()->GetTextureUnit());
  program->SetUniformi("isrCapMaskValid", applies ? 1 : 0);
  program->SetUniformi("isrCapGroup", group);
  const int origin[2] = { this->DrawOrigin[0], this->DrawOrigin[1] };
  program->SetUniform2i("isrCapMaskOrigin", origin);
}

void vtkISRCapMask::FinishDraw()
{
  if (vtkTextureObject* mask = this->GL->Mask.Get())
    mask->Deactivate();
}

void vtkISRCapMask::ReleaseGraphicsResources(vtkWindow* window)
{
  Resources& gl = *this->GL;
  // Only with the window it was made in (a mapper drawn in another window releases its own).
  if (gl.Mask.Get() && gl.Mask.Get()->GetContext() != window)
    return;
  gl.Mask.Release(window);
  gl.Framebuffer->ReleaseGraphicsResources(window);
  this->Built = false;
}

void vtkISRCapMask::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BuildCount: " << this->BuildCount << "\n";
}
