/**
 * @class   vtkISRGPUFrameTimes
 * @brief   GPU time of each frame of a renderer (OpenGL timer queries), where the driver has them.
 *
 * CPU frame times (vtkISRFrameTimes around a render) include waiting and the driver's work; what
 * the GPU spends drawing is a different figure, and on a real GPU the one that says whether a
 * frame is bound by drawing. A pair of timestamp queries brackets the renderer's render (its
 * StartEvent and EndEvent, where the context is current) and the result is read back a frame
 * later, without waiting for it (VTK's reusable vtkOpenGLRenderTimer). On Mesa's llvmpipe the
 * "GPU" is the CPU rasterizer, so the figure is its share of the frame.
 *
 * Detach() (with the window still alive) before the window goes: the queries belong to its
 * OpenGL context.
 */
#ifndef vtkISRGPUFrameTimes_h
#define vtkISRGPUFrameTimes_h

#include "vtkISRFrameTimes.h"
#include "vtkISRViewModule.h"
#include "vtkNew.h"
#include "vtkWeakPointer.h"

#include <memory>

class vtkCallbackCommand;
class vtkOpenGLRenderTimer;
class vtkRenderer;

class VTKISRVIEW_EXPORT vtkISRGPUFrameTimes
{
public:
  explicit vtkISRGPUFrameTimes(std::size_t capacity = 240);
  ~vtkISRGPUFrameTimes();
  vtkISRGPUFrameTimes(const vtkISRGPUFrameTimes&) = delete;
  vtkISRGPUFrameTimes& operator=(const vtkISRGPUFrameTimes&) = delete;

  void Attach(vtkRenderer* renderer);
  /// Releases the queries (making the window's context current) and stops observing.
  void Detach();
  /// Known after the first frame: false when the driver has no timer queries.
  bool IsSupported() const { return this->Supported; }
  const vtkISRFrameTimes& GetTimes() const { return this->Times; }
  void Clear() { this->Times.Clear(); }

private:
  void Start();
  void Stop();

  vtkWeakPointer<vtkRenderer> Renderer;
  vtkNew<vtkCallbackCommand> StartObserver;
  vtkNew<vtkCallbackCommand> EndObserver;
  unsigned long StartTag = 0;
  unsigned long EndTag = 0;
  std::unique_ptr<vtkOpenGLRenderTimer> Timer;
  vtkISRFrameTimes Times;
  bool Checked = false;
  bool Supported = false;
};

#endif
