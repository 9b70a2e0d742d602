/**
 * @class   vtkISRPassUtilities
 * @brief   Small pieces the ISR render passes share: textures that follow the viewport size,
 *          full-screen quad programs, a seeded random generator, framebuffer checks.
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
    Depth32F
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

/// SplitMix64: seedable, the same sequence on every platform (std distributions are not).
struct Random
{
  std::uint64_t State;
  std::uint64_t Next()
  {
    std::uint64_t z = (this->State += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double Uniform(double low, double high)
  {
    return low + (high - low) * static_cast<double>(this->Next() >> 11) * (1.0 / 9007199254740992.0);
  }
};
}

#endif
