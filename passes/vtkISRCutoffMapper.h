/**
 * @class   vtkISRCutoffMapper
 * @brief   A polydata mapper that does not draw the triangles a colour-mapping cutoff hides.
 *
 * vtkISRColorMapping hides the surface outside [CutoffLow, CutoffHigh] per fragment (discard), so
 * a cutoff change costs one frame and no pipeline execution. That frame still processes every
 * triangle, and a software rasteriser spends most of a frame on geometry, not on pixels (the
 * frame time barely depends on the window size: docs/performance.md, `cutoff`). This mapper also skips
 * the triangles the discard would hide entirely, still without a pipeline execution:
 *
 * The value of a fragment is interpolated from its triangle's three vertex values, so it lies
 * between their minimum and maximum: a triangle whose maximum is below the low cutoff, or whose
 * minimum is above the high cutoff, shows no fragment. Two copies of the triangle index buffer
 * are kept on the GPU, one ordered by the triangles' minimum value (ascending), one by their
 * maximum (descending), each in value bands (Bands) with the mesh order kept inside a band: the
 * rasteriser reuses the shaded vertices of neighbouring triangles, and triangles ordered one by
 * one drew slower than the whole mesh in its own order. For a cutoff, a binary search over the
 * bands gives the prefix of the first copy that can have minimum <= high, and of the second that
 * can have maximum >= low; the shorter prefix is drawn, unless it keeps more than
 * MaximumCulledFraction of the triangles, where VTK's own buffer is the faster draw. Triangles a
 * prefix still holds are discarded per fragment as before, so the picture is the discard's (up
 * to the rounding of interpolated values at a cutoff); only the work differs.
 *
 * The copies are built at the first draw with a cutoff that hides part of the value range (a
 * counting sort of the triangles and two uploads, 24 bytes a triangle of GPU memory), again when
 * the polydata, its cells or the attribute change, and released when the actor has no cutoff.
 * vtkISRResidencyPool's memory accounting does not include them. VTK's own index buffer is drawn
 * whenever the culling does not apply: no cutoff, anything but a surface of triangles only
 * (edges, points, wireframe), cell data (looked up by primitive id, which the order would change)
 * and hardware selection (whose ids are primitive ids).
 *
 * The SSAO and shadow-cube passes render props through their mappers, so they draw the culled
 * set too (cut-off parts already cast no shadow).
 *
 * Clip planes (SetClipPlanes) clip in the fragment shader with planes set per draw
 * (vtkISRClipShader), not through VTK's mapper clipping planes, whose collection is part of the
 * mapper's time: adding one would rebuild and upload every mapper's buffers. Here neither a new
 * plane nor a moved one changes the mapper's time; a shader is rebuilt only when clipping or
 * capping starts or stops. With SetCapClipped, for an input that bounds a volume (alone or with
 * the other elements' surfaces: vtkISRSurfaceTopology, the caller's decision), an opaque surface
 * gets caps on its cuts; a translucent one (depth peeling compares the rasterised depth) does not.
 * With SetCapMask, the caps are drawn at the plane's depth where the mask's parity says the ray is
 * inside the surface's group there (vtkISRCapMask), which draws this mapper's triangles into it
 * (DrawIntoCapMask).
 */
#ifndef vtkISRCutoffMapper_h
#define vtkISRCutoffMapper_h

#include "vtkISRCapMask.h"
#include "vtkISRClipPlane.h"
#include "vtkISRPassesModule.h"
#include "vtkNew.h"
#include "vtkOpenGLPolyDataMapper.h"
#include "vtkSmartPointer.h"
#include "vtkWeakPointer.h"

#include <array>
#include <optional>
#include <vector>

class vtkCellArray;
class vtkDataArray;
class vtkOpenGLVertexArrayObject;
class vtkShaderProgram;
class vtkOpenGLIndexBufferObject;
class vtkOpenGLRenderWindow;

class VTKISRPASSES_EXPORT vtkISRCutoffMapper : public vtkOpenGLPolyDataMapper
{
public:
  static vtkISRCutoffMapper* New();
  vtkTypeMacro(vtkISRCutoffMapper, vtkOpenGLPolyDataMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Skip the triangles a cutoff hides entirely (on by default; off: VTK's draw).
  vtkSetMacro(CullCutOffTriangles, bool);
  vtkGetMacro(CullCutOffTriangles, bool);
  vtkBooleanMacro(CullCutOffTriangles, bool);

  /// Value bands the triangles are ordered by (a cutoff culls all but its boundary bands).
  vtkSetClampMacro(Bands, int, 1, 4096);
  vtkGetMacro(Bands, int);

  /// Culled draws are used while they keep at most this fraction of the triangles; above it VTK's
  /// own draw in mesh order is faster (measured in docs/performance.md, `cutoff`).
  vtkSetClampMacro(MaximumCulledFraction, double, 0.0, 1.0);
  vtkGetMacro(MaximumCulledFraction, double);

  /// The orders are built at the BuildAfterDraws-th draw of the same input with a cutoff (the
  /// draws before it use VTK's buffer): pieces shown briefly while scrubbing through time are not
  /// worth the build (it grows with the mesh: docs/performance.md, `cutoff`).
  vtkSetClampMacro(BuildAfterDraws, int, 1, 1 << 20);
  vtkGetMacro(BuildAfterDraws, int);

  /// Triangles the last draw of the surface submitted (tests and benchmarks).
  vtkGetMacro(LastDrawnTriangles, vtkIdType);

  ///@{
  /// Clip planes in world coordinates (at most vtkISRClipPlane::MaximumCount, each usable:
  /// vtkISRClipPlane::CheckAll; others are ignored with an error). Neither changes the mapper's time.
  void SetClipPlanes(const std::vector<vtkISRClipPlane>& planes);
  const std::vector<vtkISRClipPlane>& GetClipPlanes() const { return this->ClipPlanes; }
  /// Fill the cuts of the surface, which must bound a volume (default off): opaque surfaces only.
  void SetCapClipped(bool cap);
  bool GetCapClipped() const { return this->CapClipped; }
  /// Whether this mapper's input may be capped at all, whatever SetCapClipped says (default on;
  /// off for inputs that are not the element's real surface, such as the GPU pool's proxies).
  void SetCapAllowed(bool allowed);
  bool GetCapAllowed() const { return this->CapAllowed; }
  /// The caps' colour (default: the actor's own): a cut through surfaces that bound one volume
  /// together is one material.
  void SetCapColor(const std::array<double, 3>& color);
  const std::optional<std::array<double, 3>>& GetCapColor() const { return this->CapColor; }
  /// The surface's winding points into the volume it bounds: its front faces show the inside.
  void SetCapFrontFaces(bool front);
  bool GetCapFrontFaces() const { return this->CapFrontFaces; }
  /// The mask that puts the caps at the plane's depth (vtkISRCapMask; null: at the depth of the
  /// surface behind the cut) and the group of surfaces closing one volume this input belongs to.
  void SetCapMask(vtkISRCapMask* mask, int group);
  vtkISRCapMask* GetCapMask() const { return this->CapMask; }
  int GetCapGroup() const { return this->CapGroup; }
  /// Draws this mapper's triangles for `actor` into the cap mask being built (vtkISRCapMask, with
  /// its program bound), if the actor's draw caps its cuts; VTK's buffers are brought up to date
  /// for the input as the draw would. Returns whether it drew.
  bool DrawIntoCapMask(vtkRenderer* renderer, vtkActor* actor, vtkShaderProgram* program);
  /// Builds the cap mask now if `actor`'s draw in `renderer` would (for a pass that must not have
  /// the build inside its own draws, such as an occlusion query around them).
  void PrepareCapMask(vtkRenderer* renderer, vtkActor* actor);
  /// When the planes or the capping last changed (frame keys of passes that cache a frame).
  vtkMTimeType GetClipTime() const { return this->ClipTime.GetMTime(); }
  /// Whether the last draw capped its cuts.
  bool GetLastDrawCapped() const { return this->CapsCompiled; }
  ///@}

  void RenderPieceDraw(vtkRenderer* renderer, vtkActor* actor) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

protected:
  vtkISRCutoffMapper();
  ~vtkISRCutoffMapper() override;

  void ReplaceShaderValues(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* renderer, vtkActor* actor) override;
  void ReplaceShaderPositionVC(
    std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* renderer, vtkActor* actor) override;
  bool GetNeedToRebuildShaders(vtkOpenGLHelper& cellBO, vtkRenderer* renderer, vtkActor* actor) override;
  void SetCameraShaderParameters(vtkOpenGLHelper& cellBO, vtkRenderer* renderer, vtkActor* actor) override;

private:
  vtkISRCutoffMapper(const vtkISRCutoffMapper&) = delete;
  void operator=(const vtkISRCutoffMapper&) = delete;

  /// The attribute values the cutoff applies to, or null when culling does not apply.
  vtkDataArray* CulledValues(vtkRenderer* renderer, vtkActor* actor, float& low, float& high);
  bool OrdersCurrent(vtkDataArray* values) const;
  /// The draw of the triangles (culled by a cutoff where that applies), VTK's otherwise.
  void DrawPiece(vtkRenderer* renderer, vtkActor* actor);
  /// Sorts and uploads the two orders for the current input and `values`, if not current.
  bool UpdateOrders(vtkDataArray* values);
  /// Frees the sorted copies (in the context they were uploaded in).
  void ReleaseOrders();
  /// Sets a clip or cap setting; a change is a new clip time (the frame keys of passes see it).
  template<typename T, typename V>
  void SetClipSetting(T& setting, const V& value)
  {
    if (!(setting == value))
    {
      setting = value;
      this->ClipTime.Modified();
    }
  }
  /// Whether `actor`'s surface bounds its cap group's volume (planes, capping allowed, a surface,
  /// at any opacity), so that the cap mask counts it.
  bool InCapGroup(vtkActor* actor) const;
  /// Whether a draw of `actor` caps its cuts (in its group, and opaque).
  bool CapsFor(vtkActor* actor) const;
  /// Whether the cap mask serves draws in `renderer` (its renderer, a group it has a bit for).
  bool MaskedIn(vtkRenderer* renderer) const;
  /// Whether this draw clips and caps; marks the shaders for a rebuild when that changed.
  void UpdateClipState(vtkRenderer* renderer, vtkActor* actor);

  std::vector<vtkISRClipPlane> ClipPlanes;
  bool CapClipped = false;
  bool CapFrontFaces = false;
  bool CapAllowed = true;
  std::optional<std::array<double, 3>> CapColor;
  vtkTimeStamp ClipTime;
  vtkTimeStamp ClipShaderTime; ///< when clipping or capping started or stopped
  bool ClipWanted = false, CapsWanted = false, MaskWanted = false; ///< for the shaders built next
  bool CapsCompiled = false;
  vtkSmartPointer<vtkISRCapMask> CapMask;
  int CapGroup = 0;
  bool CapMaskApplies = false;   ///< for the draw under way
  bool PreparingCapMask = false; ///< RenderPiece without the draw, for DrawIntoCapMask
  vtkNew<vtkOpenGLVertexArrayObject> CapMaskArrays;
  int CapMaskProgram = 0; ///< the program CapMaskArrays was set up for

  bool CullCutOffTriangles = true;
  int Bands = 64;
  double MaximumCulledFraction = 0.6;
  int BuildAfterDraws = 10;
  vtkPolyData* SettlingInput = nullptr; ///< identity only
  int SettlingDraws = 0;
  vtkIdType LastDrawnTriangles = 0;

  vtkNew<vtkOpenGLIndexBufferObject> ByMinimum, ByMaximum;
  vtkWeakPointer<vtkOpenGLRenderWindow> OrdersWindow; ///< where they were uploaded
  std::vector<float> SortedMinima;                    ///< ascending, one per triangle of ByMinimum
  std::vector<float> SortedMaxima;                    ///< descending, one per triangle of ByMaximum
  vtkPolyData* OrderedInput = nullptr;                ///< identities only, never dereferenced
  vtkCellArray* OrderedPolys = nullptr;
  vtkDataArray* OrderedValues = nullptr;
  vtkMTimeType OrderedTime = 0;
  int OrderedBands = 0;
};

#endif
