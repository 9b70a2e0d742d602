/**
 * @class   vtkISRCapMask
 * @brief   Per pixel, which capped volumes the view ray is inside of where it enters the region the
 *          clip planes keep: what puts a cap at the plane's depth (vtkISRClipShader).
 *
 * A cap is drawn by the back faces behind the cut (vtkISRClipShader). At the depth of those faces
 * it loses the depth test to any surface between the plane and them, so a neighbour that
 * interpenetrates the cut volume (ISR3D's tissue surfaces overlap) shows through the cut face. A
 * solid cut puts the cap at the plane, but only where the ray is inside the volume there, which
 * the back faces alone cannot tell: the ray is inside a closed surface at a point when it crosses
 * the surface an odd number of times behind that point.
 *
 * The mask holds that parity for each group of surfaces that closes one volume (bit `group % 32`
 * of an unsigned integer texture the size of the viewport). It is built once per render, at the
 * first capped draw (Prepare), by drawing the triangles of every visible actor whose
 * vtkISRCutoffMapper caps with this mask, with a logic-op XOR of the group's bit and no depth
 * test. A fragment counts when it lies behind the point where its ray enters the kept side of
 * every plane the ray enters; planes the ray leaves are not applied, so the count runs to the far
 * end of the ray and gives the parity at the entry point. Cap fragments whose bit is set are drawn
 * at the entry point's depth; back faces whose bit is clear are drawn as back faces.
 *
 * Invariants: the mask applies to draws with the camera that was active when the render started
 * (the view's) and a viewport of the size it was built for; any other draw (the shadow cube's
 * bakes with their own cameras) gets the caps at the faces' depth, whose silhouettes are the same.
 * The pixel of a draw is looked up relative to its viewport's corner, so the SSAO pass's G-buffer
 * and the window share one build.
 *
 * In a parallel render where each process draws a piece of the surfaces (ParaView's ranks), a
 * process's crossings are only its own: SetCombiner gives a function that combines the texels
 * across processes with XOR at every build, which makes the build collective (every process
 * must build exactly once per render; vtkISRPVRenderView makes sure it does).
 */
#ifndef vtkISRCapMask_h
#define vtkISRCapMask_h

#include "vtkISRPassesModule.h"
#include "vtkObject.h"
#include "vtkWeakPointer.h"

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

class vtkCamera;
class vtkRenderer;
class vtkShaderProgram;
class vtkWindow;

class VTKISRPASSES_EXPORT vtkISRCapMask : public vtkObject
{
public:
  /// Groups 0 to MaximumGroups - 1 have a bit; surfaces of other groups are capped at their
  /// faces' depth, as without a mask.
  static constexpr int MaximumGroups = 32;

  static vtkISRCapMask* New();
  vtkTypeMacro(vtkISRCapMask, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The renderer whose renders the mask follows (it observes its start of render); null detaches.
  void SetRenderer(vtkRenderer* renderer);
  vtkRenderer* GetRenderer() const;

  /// Called by a capped mapper before it draws in `renderer` (OpenGL context current): builds the
  /// mask if this render has none for the current camera and viewport size. Returns whether the
  /// mask applies to the draw.
  bool Prepare(vtkRenderer* renderer);

  /// Binds the mask and sets a capped mapper's uniforms for its draw (`applies`: Prepare's answer).
  void SetUniforms(vtkShaderProgram* program, bool applies, int group);
  /// Unbinds the texture after the draw.
  void FinishDraw();

  /// Called at every build with the mask's texels (rows bottom up) to replace them by their XOR
  /// over the processes of a parallel render; null (default): one process.
  using Combiner = std::function<void(std::vector<std::uint32_t>& texels)>;
  void SetCombiner(Combiner combiner);

  /// How many times the mask was built (tests: once per render, shared by passes).
  int GetBuildCount() const { return this->BuildCount; }

  /// Frees the texture; the capped mappers call it with theirs (the window's finalization, an
  /// actor's removal), and the next capped draw builds the mask again.
  void ReleaseGraphicsResources(vtkWindow* window);

protected:
  vtkISRCapMask();
  ~vtkISRCapMask() override;

private:
  vtkISRCapMask(const vtkISRCapMask&) = delete;
  void operator=(const vtkISRCapMask&) = delete;

  static void RenderStarts(vtkObject* renderer, unsigned long, void* self, void*);
  /// Draws the mask for the current camera into a texture of `width` x `height`; false when its
  /// program does not compile (the caps then stay at the faces' depth).
  bool Build(vtkRenderer* renderer, int width, int height);

  struct Resources;
  std::unique_ptr<Resources> GL;
  vtkWeakPointer<vtkRenderer> Renderer;
  unsigned long StartTag = 0;
  vtkWeakPointer<vtkCamera> RenderCamera; ///< active when the render started
  bool Built = false;                     ///< for this render
  bool Usable = false;                    ///< the build drew (its program compiled)
  std::array<double, 18> Key{};           ///< camera matrix and viewport size of the build
  std::array<int, 2> DrawOrigin{};        ///< corner of the viewport of the current draw
  int BuildCount = 0;
  Combiner CombineTexels;
};

#endif
