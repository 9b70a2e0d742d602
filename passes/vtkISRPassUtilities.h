/**
 * @class   vtkISRPassUtilities
 * @brief   Small pieces the ISR render passes share: textures that follow the viewport size,
 *          full-screen quad programs, framebuffer checks.
 *
 * Kept out of the passes so that each pass file holds its algorithm only.
 */
#ifndef vtkISRPassUtilities_h
#define vtkISRPassUtilities_h

#include "vtkISRPassesModule.h"

#include "vtkSmartPointer.h"

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

class vtkOpenGLFramebufferObject;
class vtkOpenGLQuadHelper;
class vtkOpenGLRenderWindow;
class vtkShaderProgram;
class vtkTextureObject;
class vtkWindow;

namespace vtkISRPassUtilities
{
/// A texture (re)allocated to a size and format on demand.
class VTKISRPASSES_EXPORT Texture
{
public:
  enum Format
  {
    RGBA8,
    RGB16F,
    R8,
    RGBA8Linear,   ///< colours sampled between texels
    RGBA32F,       ///< exact floats, sampled without filtering
    RGBA32FLinear, ///< floats, sampled between texels (resizes stay smooth)
    Depth32F,
    R32UI ///< unsigned integers (read with texelFetch; never filtered)
  };
  /// Allocates or resizes; returns true when the storage is new.
  bool Ensure(vtkOpenGLRenderWindow* window, int width, int height, Format format);
  /// A small float RGB texture that repeats, sampled without filtering.
  void CreateNoise(vtkOpenGLRenderWindow* window, int size, const std::vector<float>& rgb);
  vtkTextureObject* Get() const { return this->Object; }
  void Release(vtkWindow* window);

private:
  vtkSmartPointer<vtkTextureObject> Object;
  int Width = 0, Height = 0;
  Format Kind = RGBA8;
};

/**
 * Builds (when `quad` is empty) or readies a full-screen quad whose fragment shader is VTK's
 * template with `declarations` at //VTK::FSQ::Decl and `implementation` at //VTK::FSQ::Impl.
 * A caller whose source changes resets `quad` first. Returns nullptr if it does not compile.
 */
VTKISRPASSES_EXPORT vtkShaderProgram* ReadyQuad(vtkOpenGLRenderWindow* window,
  std::unique_ptr<vtkOpenGLQuadHelper>& quad, const std::string& declarations,
  const std::string& implementation);

/// True when `framebuffer` is the one bound for drawing.
VTKISRPASSES_EXPORT bool IsBound(vtkOpenGLFramebufferObject* framebuffer);

}

#endif
