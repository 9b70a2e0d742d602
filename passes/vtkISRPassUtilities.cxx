#include "vtkISRPassUtilities.h"

#include "vtkOpenGLFramebufferObject.h"
#include "vtkOpenGLQuadHelper.h"
#include "vtkOpenGLRenderUtilities.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLState.h"
#include "vtkShaderProgram.h"
#include "vtkTextureObject.h"
#include "vtk_glew.h"

#include <map>

namespace vtkISRPassUtilities
{
bool Texture::Ensure(vtkOpenGLRenderWindow* window, int width, int height, Format format)
{
  if (this->Object && this->Object->GetContext() == window && this->Kind == format)
  {
    if (this->Width != width || this->Height != height)
    {
      this->Object->Resize(width, height);
      this->Width = width;
      this->Height = height;
    }
    return false;
  }
  this->Object = vtkSmartPointer<vtkTextureObject>::New();
  this->Object->SetContext(window);
  this->Object->SetWrapS(vtkTextureObject::ClampToEdge);
  this->Object->SetWrapT(vtkTextureObject::ClampToEdge);
  // Float formats: the internal format, its components and the filter.
  auto allocateFloat = [&](int internalFormat, int components, int filter)
  {
    this->Object->SetMinificationFilter(filter);
    this->Object->SetMagnificationFilter(filter);
    this->Object->SetInternalFormat(internalFormat);
    this->Object->SetFormat(components == 3 ? GL_RGB : GL_RGBA);
    this->Object->SetDataType(GL_FLOAT);
    this->Object->Allocate2D(width, height, components, VTK_FLOAT);
  };
  switch (format)
  {
    case RGBA8:
      this->Object->SetMinificationFilter(vtkTextureObject::Nearest);
      this->Object->SetMagnificationFilter(vtkTextureObject::Nearest);
      this->Object->Allocate2D(width, height, 4, VTK_UNSIGNED_CHAR);
      break;
    case RGB16F:
      allocateFloat(GL_RGB16F, 3, vtkTextureObject::Nearest);
      break;
    case R8:
      // Linear: the blur samples between texels are not used, but resizes stay smooth.
      this->Object->SetMinificationFilter(vtkTextureObject::Linear);
      this->Object->SetMagnificationFilter(vtkTextureObject::Linear);
      this->Object->Allocate2D(width, height, 1, VTK_UNSIGNED_CHAR);
      break;
    case RGBA8Linear:
      this->Object->SetMinificationFilter(vtkTextureObject::Linear);
      this->Object->SetMagnificationFilter(vtkTextureObject::Linear);
      this->Object->Allocate2D(width, height, 4, VTK_UNSIGNED_CHAR);
      break;
    case RGBA32F:
      allocateFloat(GL_RGBA32F, 4, vtkTextureObject::Nearest);
      break;
    case RGBA32FLinear:
      allocateFloat(GL_RGBA32F, 4, vtkTextureObject::Linear);
      break;
    case Depth32F:
      this->Object->SetMinificationFilter(vtkTextureObject::Nearest);
      this->Object->SetMagnificationFilter(vtkTextureObject::Nearest);
      this->Object->AllocateDepth(width, height, vtkTextureObject::Float32);
      break;
    case R32UI:
      this->Object->SetMinificationFilter(vtkTextureObject::Nearest);
      this->Object->SetMagnificationFilter(vtkTextureObject::Nearest);
      this->Object->SetInternalFormat(GL_R32UI);
      this->Object->SetFormat(GL_RED_INTEGER);
      this->Object->SetDataType(GL_UNSIGNED_INT);
      this->Object->Allocate2D(width, height, 1, VTK_UNSIGNED_INT);
      break;
  }
  this->Width = width;
  this->Height = height;
  this->Kind = format;
  return true;
}

void Texture::CreateNoise(vtkOpenGLRenderWindow* window, int size, const std::vector<float>& rgb)
{
  this->Object = vtkSmartPointer<vtkTextureObject>::New();
  this->Object->SetContext(window);
  this->Object->SetWrapS(vtkTextureObject::Repeat);
  this->Object->SetWrapT(vtkTextureObject::Repeat);
  this->Object->SetMinificationFilter(vtkTextureObject::Nearest);
  this->Object->SetMagnificationFilter(vtkTextureObject::Nearest);
  this->Object->SetInternalFormat(GL_RGB32F);
  this->Object->SetFormat(GL_RGB);
  this->Object->SetDataType(GL_FLOAT);
  this->Object->Create2DFromRaw(size, size, 3, VTK_FLOAT, const_cast<float*>(rgb.data()));
  this->Width = this->Height = size;
}

void Texture::Release(vtkWindow* window)
{
  if (this->Object)
  {
    this->Object->ReleaseGraphicsResources(window);
    this->Object = nullptr;
  }
  this->Width = this->Height = 0;
}

vtkShaderProgram* ReadyQuad(vtkOpenGLRenderWindow* window, std::unique_ptr<vtkOpenGLQuadHelper>& quad,
  const std::string& declarations, const std::string& implementation)
{
  if (!quad)
  {
    std::string fragment = vtkOpenGLRenderUtilities::GetFullScreenQuadFragmentShaderTemplate();
    vtkShaderProgram::Substitute(fragment, "//VTK::FSQ::Decl", declarations);
    vtkShaderProgram::Substitute(fragment, "//VTK::FSQ::Impl", implementation);
    quad.reset(new vtkOpenGLQuadHelper(
      window, vtkOpenGLRenderUtilities::GetFullScreenQuadVertexShader().c_str(), fragment.c_str(), ""));
  }
  else
  {
    window->GetShaderCache()->ReadyShaderProgram(quad->Program);
  }
  if (!quad->Program || !quad->Program->GetCompiled())
  {
    return nullptr;
  }
  return quad->Program;
}

bool IsBound(vtkOpenGLFramebufferObject* framebuffer)
{
  GLint bound = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &bound);
  return framebuffer && static_cast<unsigned int>(bound) == framebuffer->GetFBOIndex();
}
}
