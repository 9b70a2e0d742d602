/**
 * @class   vtkISRShadowCubePass
 * @brief   The shadow projection cube: the model's orthographic projections on three far walls.
 *
 * In the original ISR Viewer an axis-aligned box around the model shows the model's shadows on
 * its walls, one orthographic projection per axis (Molenaar 2016, section 4.3): looking
 * perpendicular to a clip plane, the user still sees where things are in depth. Shadow mapping
 * with three "lights" at infinity along the axes; the shadow maps' viewports follow from the box,
 * which the thesis sizes from the whole series' limits so that it does not jump between steps.
 *
 * - The box is the bounds given with SetBounds() (the scene's series bounds), else the visible
 *   props' bounds, plus Padding (a fraction of the diagonal). It is drawn as three pairs of
 *   outward-facing quads with front-face culling: whatever the view direction, only the three
 *   walls facing away from the camera remain.
 * - Three depth maps (DepthResolution squared, default 1024) are rendered from the props with an
 *   orthographic camera along each axis, explicit aspect ratio for the face, and the walls
 *   excluded (they are not renderer props). They are re-baked only when what the props' depth
 *   depends on changes (data, transform, visibility, clipping, cutoff uniforms) or the box does,
 *   not when the camera moves (nor when ParaView touches a mapper on every render).
 * - At bake time each depth map becomes a coverage map (depth below the far plane, with a bias
 *   against acne), one row of an atlas (DepthResolution x 3 DepthResolution). Each wall samples
 *   its axis's row in its own shader (a replacement on the walls' actor; nothing else is
 *   touched), with the face, row and map coordinates decided per vertex: one linear fetch per
 *   wall fragment gives 2x2 percentage-closer filtering, soft edges over one texel. The colour
 *   goes towards ShadowColor by ShadowStrength, or towards each prop's own colour
 *   (ElementColors, the thesis's per-element variant).
 * - Translucent props are baked after the opaque ones, their opacity blended over what is there
 *   (coverage, or premultiplied colour depth-tested against the nearest opaque one): each layer
 *   lets 1 - opacity of the light through, so a closed surface of opacity a covers 1 - (1 - a)^2
 *   and an invisible one casts nothing.
 *
 * Invariants (what is relative to what), so the same model scaled or moved anywhere gives the
 * same picture (TestDepthCueInvariance): the padding and a least box thickness are fractions of
 * the bounds' diagonal; the map cameras sit half a box extent outside the box with the box in
 * the middle of their depth range, so "covered" is any depth below the cleared far value; the
 * walls' map coordinates are per-vertex attributes (0 and 1 at the corners), never positions,
 * which VTK shifts and scales in the vertex buffer when a box is large, small or far from the
 * origin. Each map is the orthographic projection of the props' triangles sampled at its texel
 * centres, the rasteriser's rule (TestDepthCueInvariance compares it with the CPU's).
 *
 * Put it in the opaque slot (vtkISRRenderSteps), alone or with vtkISRSSAOPass in either order.
 * During hardware selection the props go to the selector (as vtkRenderer would hand them) and the
 * walls are not drawn. A thin outline marks the edges of the drawn walls (Outline, default on),
 * drawn by the walls' own shader (a band a pixel wide along each face's edges), so it cannot
 * depth-fight them.
 * In parallel views each rank bakes its piece and the coverage maps are combined across ranks
 * (SetCoverageCombiner), so every rank draws the whole model's shadows and compositing shows no
 * seams. The walls go through the same passes' shader hooks as the props and give an enclosing
 * SSAO pass their own normal (VTK computes none for unlit actors).
 */
#ifndef vtkISRShadowCubePass_h
#define vtkISRShadowCubePass_h

#include "vtkISROptionSchema.h"
#include "vtkISRPassesModule.h"
#include "vtkImageProcessingPass.h"

#include <array>
#include <functional>
#include <memory>
#include <vector>

class vtkActor;
class vtkRenderer;

class vtkInformationIntegerKey;

class VTKISRPASSES_EXPORT vtkISRShadowCubePass : public vtkImageProcessingPass
{
public:
  static vtkISRShadowCubePass* New();

  /// Set in a prop's PropertyKeys while it is drawn only to prepare it (the GPU residency pool
  /// draws uploaded pieces once with a degenerate transform, so VTK builds their shaders ahead of
  /// the frame that shows them): such a prop does not count as a change of the model, so it
  /// triggers no re-bake.
  static vtkInformationIntegerKey* PREPARING();
  vtkTypeMacro(vtkISRShadowCubePass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  /// While the element colours are baked, the props write their base colour (see ElementColors).
  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;

  /// Fixed bounds for the box (e.g. the whole series'); without them the visible props' bounds.
  void SetBounds(const double bounds[6]);
  void ClearBounds();

  /// Space between the model and the walls, as a fraction of the bounds' diagonal (a flat model's
  /// box is at least a thousandth of the diagonal thick whatever the padding).
  vtkSetClampMacro(Padding, double, vtkISROptionSchema::shadow_padding::Minimum,
    vtkISROptionSchema::shadow_padding::Maximum);
  vtkGetMacro(Padding, double);

  /// Side of each square depth map in texels (at most 4096: the atlas is three maps high).
  vtkSetClampMacro(DepthResolution, int, vtkISROptionSchema::shadow_resolution::Minimum,
    vtkISROptionSchema::shadow_resolution::Maximum);
  vtkGetMacro(DepthResolution, int);

  /// 0: no shadow, 1: ShadowColor where the model projects.
  vtkSetClampMacro(ShadowStrength, double, vtkISROptionSchema::shadow_strength::Minimum,
    vtkISROptionSchema::shadow_strength::Maximum);
  vtkGetMacro(ShadowStrength, double);
  vtkSetVector3Macro(ShadowColor, double);
  vtkGetVector3Macro(ShadowColor, double);
  vtkSetVector3Macro(WallColor, double);
  vtkGetVector3Macro(WallColor, double);

  /// Each part's shadow in its own base colour, darkened (the colour its mapper computes before
  /// lighting: the material, a composite mapper's block colour, scalar or ISR colour mapping)
  /// instead of ShadowColor; where projections overlap, what is nearest the map's side (the
  /// +axis side) shows. The same one render per axis. Default off.
  vtkSetMacro(ElementColors, bool);
  vtkGetMacro(ElementColors, bool);
  vtkBooleanMacro(ElementColors, bool);

  /// A thin outline of the edges of the walls that are drawn (default on).
  vtkSetMacro(Outline, bool);
  vtkGetMacro(Outline, bool);
  vtkBooleanMacro(Outline, bool);

  ///@{
  /**
   * Parallel views (one piece of the model per rank, composited afterwards): every frame the
   * synchronizer gets this rank's "the maps are stale" and returns whether any rank's are (all
   * ranks must then bake); after a bake the combiner gets the atlas of the three maps (3 x
   * DepthResolution^2 texels, one byte each, 0 or 255; four, RGBA, with ElementColors) and must
   * leave their union over the ranks in it (a maximum per byte). Without
   * them each rank's walls would show only its own piece's shadow.
   */
  void SetBakeSynchronizer(std::function<bool(bool)> synchronizer)
  {
    this->BakeSynchronizer = std::move(synchronizer);
  }
  void SetCoverageCombiner(std::function<void(std::vector<unsigned char>&)> combiner)
  {
    this->CoverageCombiner = std::move(combiner);
  }
  ///@}

  /// How many times the maps were rendered (tests: the camera alone must not re-bake).
  vtkGetMacro(BakeCount, int);

  /// The box of the last frame: xmin, xmax, ymin, ymax, zmin, zmax.
  std::array<double, 6> GetBox() const { return this->Box; }

protected:
  vtkISRShadowCubePass();
  ~vtkISRShadowCubePass() override;

private:
  vtkISRShadowCubePass(const vtkISRShadowCubePass&) = delete;
  void operator=(const vtkISRShadowCubePass&) = delete;

  bool ComputeBox(vtkRenderer* renderer);
  void Bake(const vtkRenderState* s);
  void RenderWalls(const vtkRenderState* s);
  /// The faces the camera sees from inside (bit 2 * axis + side), which the walls draw.
  int DrawnFaces(vtkRenderer* renderer) const;
  void BakeAxis(const vtkRenderState* s, int axis);
  /// Translucent props into the axis's row set up by BakeAxis, as light as they are translucent.
  void BakeTranslucent(const vtkRenderState* s);

  bool HasBounds = false;
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
  double Padding = vtkISROptionSchema::shadow_padding::Default; // defaults and ranges: the schema's
  int DepthResolution = vtkISROptionSchema::shadow_resolution::Default;
  double ShadowStrength = vtkISROptionSchema::shadow_strength::Default;
  double ShadowColor[3] = { 0.25, 0.27, 0.32 };
  double WallColor[3] = { 0.95, 0.95, 0.96 };
  bool Outline = true;
  bool ElementColors = false;
  int BakeCount = 0;
  std::function<bool(bool)> BakeSynchronizer;
  std::function<void(std::vector<unsigned char>&)> CoverageCombiner;
  std::array<double, 6> Box{ {} };

  struct Resources;
  std::unique_ptr<Resources> GL;
};

#endif
