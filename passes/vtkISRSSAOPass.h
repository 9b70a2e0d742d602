/**
 * @class   vtkISRSSAOPass
 * @brief   Screen-space ambient occlusion as a render pass: the ISR Viewer algorithm on VTK.
 *
 * Local shadows make stent struts and neointima folds readable at a cost that depends on the
 * screen size only (Molenaar 2016, section 4.4, after Crytek's SSAO and the tutorials it cites:
 * J. Chapman, "SSAO Tutorial", 2013; J. de Vries, learnopengl.com, "SSAO").
 *
 * 1. The delegate (normally the opaque pass) renders into a G-buffer: colour, view-space normal
 *    (written by a shader replacement on every polydata mapper, from the mapper's own `normalVC`,
 *    so flat shading, missing normals and back faces are handled the way the mapper lights them)
 *    and depth. View-space positions are not stored: they are reconstructed from depth with rows
 *    of the projection (vtkISRSSAOShaders.h), which works for parallel and perspective cameras
 *    and halves the memory traffic of the sampling loop compared with a position buffer (VTK's
 *    vtkSSAOPass).
 * 2. A full-screen pass computes the occlusion, in one of two modes (SetMode). Horizon: in slices through the
 * view vector (HorizonSampling), rotated per pixel by a 4x4 tile, the highest horizon on either side within
 * the radius is found by stepping through the depth buffer, and the cosine-weighted visible arc is integrated
 * in closed form (Jimenez et al. 2016, "ground-truth AO"): the estimate is the quantity ray-traced AO
 * defines. Thesis (the default until the pictures of the tests are reviewed with the horizon mode): a
 * hemisphere kernel generated in spherical coordinates with the polar angle kept below 85 degrees, sample
 * distances lerp(0.1, 1, (i/N)^2), a 4x4 tiled noise texture of rotations about the normal, the tangent frame
 * by Gram-Schmidt; each sample projected to the screen, compared with the depth there (plus a bias), weighted
 * by the range check smoothstep(0, 1, r / |z - z_s|). `isr bench ao` measures both against ray tracing
 *    (docs/performance.md): the horizon mode follows it more closely at every radius tried.
 * 3. A separable blur: [1 2 2 2 1] / 8, which cancels the 4-texel tile exactly on smooth
 *    surfaces (no grid), convolved for BlurRadius > 1 with a Gaussian of sigma (BlurRadius - 1) / 2;
 *    in the horizon mode cross-bilateral, each tap weighted by its depth's distance from the
 *    centre's tangent plane (an edge key the occlusion stage stores beside the occlusion), so
 *    occlusion does not bleed across silhouettes or out of creases. Steps 2 and 3 run at
 *    ResolutionScale (default three quarters) of the viewport: the trade between following
 *    ray-traced AO (best at full resolution) and the cost against VTK's pass (docs/performance.md).
 * 4. The composite replaces the target with the colour times the upsampled occlusion (the
 *    G-buffer's colour started as a copy of the target, so the background is whatever the
 *    renderer or the delegate put there, never blended twice) and writes gl_FragDepth, so later
 *    translucent and overlay passes still depth-test.
 *
 * Invariants: the radius is relative to the diagonal of the scene's bounds (SetBounds) or of the
 * visible props, the bias relative to the radius plus the footprint of a pixel at the fragment's
 * depth, and positions come from the depth buffer through the inverse projection: the same
 * model scaled or moved anywhere gives the same occlusion (TestDepthCueInvariance).
 *
 * Kernel and noise come from a fixed seed: images are deterministic. Radius, bias, intensity and
 * blur are uniforms; only a new kernel size compiles a new shader. During hardware selection the
 * props go to the selector, as vtkRenderer would hand them (VTK's pass path alone loses the
 * per-prop ids), and no occlusion is computed. Put the pass in place of the opaque pass of a sequence
 * (vtkISRRenderSteps does it) so translucent geometry is not occluded, as in the thesis.
 */
#ifndef vtkISRSSAOPass_h
#define vtkISRSSAOPass_h

#include "vtkISROptionSchema.h"
#include "vtkISRPassesModule.h"
#include "vtkImageProcessingPass.h"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

class vtkOpenGLFramebufferObject;
class vtkOpenGLRenderWindow;
class vtkRenderer;
class vtkShaderProgram;
class vtkTextureObject;

class VTKISRPASSES_EXPORT vtkISRSSAOPass : public vtkImageProcessingPass
{
public:
  static vtkISRSSAOPass* New();
  vtkTypeMacro(vtkISRSSAOPass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* w) override;

  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* vao = nullptr) override;

  ///@{
  /// Hemisphere radius in world units; 0 (default): RelativeRadius times the diagonal of the
  /// bounds given with SetBounds() (a scene's series bounds, so that the radius stays the same
  /// at every time step), else of the visible props' bounds. The default thus suits any scale.
  vtkSetClampMacro(
    Radius, double, vtkISROptionSchema::ssao_radius::Minimum, vtkISROptionSchema::ssao_radius::Maximum);
  vtkGetMacro(Radius, double);
  vtkSetClampMacro(RelativeRadius, double, vtkISROptionSchema::ssao_relative_radius::Minimum,
    vtkISROptionSchema::ssao_relative_radius::Maximum);
  vtkGetMacro(RelativeRadius, double);
  void SetBounds(const double bounds[6]);
  void ClearBounds();
  ///@}

  /// Depth bias as a fraction of the radius (against self-occlusion of flat surfaces).
  vtkSetClampMacro(Bias, double, 0.0, 1.0);
  vtkGetMacro(Bias, double);

  /**
   * The estimator. Horizon (Jimenez et al. 2016): horizons found in screen-space slices, the
   * cosine-weighted visible arc integrated in closed form, so the darkening follows ray-traced
   * ambient occlusion; KernelSize depth samples a pixel (HorizonSampling), and the colour is
   * multiplied by AO^(Intensity / 2) (the default intensity 2: the estimate itself). Thesis
   * (Molenaar 2016): the fraction of hemisphere samples behind the depth buffer, the colour times
   * 1 - Intensity * that fraction. docs/performance.md (`ao`) compares both with ray tracing.
   * Changing the mode compiles a new shader.
   */
  enum Modes ///< in the order of the schema's choices for --ssao-mode
  {
    Horizon = 0,
    Thesis = 1
  };
  vtkSetClampMacro(Mode, int, Horizon, Thesis);
  vtkGetMacro(Mode, int);
  /// The schema's name of a mode ("horizon", "thesis"), and the mode of a name (unknown: horizon).
  static const char* ModeName(int mode);
  static int ModeNamed(const std::string& name);

  /// Horizon mode: slices and steps per side of a kernel size: slices = floor(sqrt(size / 2)) (at
  /// least 1), steps = size / (2 slices), so a pixel takes about `size` depth samples (32: 4 x 4 x 2).
  static std::pair<int, int> HorizonSampling(int kernelSize);

  /// Number of kernel samples (8..128). Changing it compiles a new shader.
  vtkSetClampMacro(KernelSize, int, vtkISROptionSchema::ssao_kernel_size::Minimum,
    vtkISROptionSchema::ssao_kernel_size::Maximum);
  vtkGetMacro(KernelSize, int);

  /// Blur: 0 none (the 4x4 tile shows as grain), 1 (default) the tile's own filter [1 2 2 2 1] / 8,
  /// 2 to 4 that filter convolved with a Gaussian of sigma (radius - 1) / 2 (half-width radius + 1
  /// occlusion texels). Wider blurs smooth noise and also the contact shadows of thin struts.
  vtkSetClampMacro(
    BlurRadius, int, vtkISROptionSchema::ssao_blur::Minimum, vtkISROptionSchema::ssao_blur::Maximum);
  vtkGetMacro(BlurRadius, int);

  /// Resolution of the occlusion buffers relative to the viewport (default 0.75, upsampled
  /// bilinearly by the composite; 1 keeps contact lines a pixel wide and costs about VTK's pass
  /// on a software rasteriser, 0.5 a quarter of the pixels and blurrier contact shadows).
  vtkSetClampMacro(ResolutionScale, double, vtkISROptionSchema::ssao_resolution::Minimum,
    vtkISROptionSchema::ssao_resolution::Maximum);
  vtkGetMacro(ResolutionScale, double);

  /// Strength: the colour is multiplied by 1 - Intensity * occlusion (clamped to [0, 1]).
  vtkSetClampMacro(Intensity, double, vtkISROptionSchema::ssao_intensity::Minimum,
    vtkISROptionSchema::ssao_intensity::Maximum);
  vtkGetMacro(Intensity, double);

  /**
   * Normals reconstructed from the depth buffer instead of written by the mappers. For a pass
   * whose delegate draws an image rather than props: after parallel compositing (ParaView's
   * image-processing slot) only colour and depth exist, and occlusion computed there sees every
   * rank's geometry, so it has no seams at piece boundaries. Off by default: the mapper's normal
   * is exact at silhouettes and on thin struts, where differences of depth are not.
   */
  vtkSetMacro(NormalsFromDepth, bool);
  vtkGetMacro(NormalsFromDepth, bool);
  vtkBooleanMacro(NormalsFromDepth, bool);
  /**
   * Tiled renders (the window's TileScale above 1: vtkWindowToImageFilter with a scale,
   * ParaView's screenshots larger than the view) render each tile with a guard band: the
   * G-buffer extends GuardBandPixels() beyond the tile on each side that has a neighbouring tile
   * (none at the image's own edges), with all the visible props (the renderer culled them
   * against the tile's frustum), through a camera whose
   * projection is widened for the time of the G-buffer and the occlusion (its UserTransform
   * scaled), so the samples and blur taps of pixels at the tile's border read the neighbouring
   * tile's geometry and the tiles join without seams. It needs a delegate that draws props
   * (any camera pass among them takes its viewport from the framebuffer it is given); a
   * delegate that draws an image of the tile's size (parallel compositing) cannot draw the
   * band: turn it off there (the tiles then show their borders). On by default.
   */
  vtkSetMacro(TiledGuardBand, bool);
  vtkGetMacro(TiledGuardBand, bool);
  vtkBooleanMacro(TiledGuardBand, bool);
  /**
   * The guard band's width in pixels on each side of a tile: the radius projected at the
   * geometry's nearest distance (`radiusPixels`), plus the blur's half-width (BlurRadius + 1
   * occlusion texels) in pixels, plus 2 (the depth differences of normals from depth), rounded up
   * to the first multiple of 4 that is also a multiple of 4 occlusion texels (times
   * `resolutionScale`: the occlusion texels keep their places and the 4x4 noise tile its phase
   * across the tiles; 16 at 0.75), else, when none is within 64 pixels, to a multiple of 4; at
   * most `limit` rounded down to a multiple of 4.
   */
  static int GuardBandPixels(double radiusPixels, int blurRadius, double resolutionScale, int limit);
  /// The widest side of the last frame's guard band (0: not tiled, or off); a side of the tile
  /// that is an edge of the image has none (the tiles see what an untiled render would).
  int GetLastGuardBand() const;
  /// The radius the last frame used (world units).
  vtkGetMacro(EffectiveRadius, double);

  /**
   * Stage timing for benchmarks: when on, Render() waits for the GPU (glFinish) before and after
   * each stage and records its wall time, which serialises the pipeline (frames get slower);
   * off by default. The times are those of the last frame, in milliseconds.
   */
  vtkSetMacro(MeasureStages, bool);
  vtkGetMacro(MeasureStages, bool);
  struct StageTimes
  {
    double GBuffer = 0, Occlusion = 0, Blur = 0, Composite = 0;
  };
  const StageTimes& GetLastStageTimes() const { return this->LastStageTimes; }

  /// How many times the occlusion shader was compiled (tests: parameters must not recompile).
  vtkGetMacro(ShaderBuilds, int);

  /// The kernel: 3 floats per sample, tangent space (z along the normal), deterministic.
  static std::vector<float> GenerateKernel(int size, std::uint64_t seed = 0x15A0);
  /// The 4x4 noise: 3 floats per texel, unit rotation vectors with z = 0.
  static std::vector<float> GenerateNoise(std::uint64_t seed = 0x15A1);

protected:
  vtkISRSSAOPass();
  ~vtkISRSSAOPass() override;

private:
  vtkISRSSAOPass(const vtkISRSSAOPass&) = delete;
  void operator=(const vtkISRSSAOPass&) = delete;

  ///@{
  /// The steps of Render(), in order; each owns its targets and GL state.
  void AllocateTargets(vtkRenderer* renderer);
  void RenderGBuffer(const vtkRenderState* s);
  /// RenderGBuffer's delegate in a tiled render with a guard band (see TiledGuardBand).
  void RenderDelegateWithBand(const vtkRenderState* s);
  bool ComputeOcclusion(vtkRenderer* renderer);
  void BlurOcclusion(vtkOpenGLRenderWindow* window);
  void Composite(vtkRenderer* renderer, bool occluded, vtkTextureObject* occlusion);
  ///@}
  double ComputeRadius(vtkRenderer* renderer);
  /// The bounds the radius is relative to (SetBounds, else the visible props'); false if empty.
  bool SceneBounds(vtkRenderer* renderer, double bounds[6]) const;
  /// This frame's guard band, left, right, bottom, top: GuardBandPixels on the sides with a
  /// neighbouring tile, 0 on the others (all 0 when not tiled or off).
  std::array<int, 4> ComputeGuardBand(vtkRenderer* renderer, int width, int height);
  vtkShaderProgram* ReadyOcclusionShader(vtkOpenGLRenderWindow* window);
  void SetOcclusionUniforms(vtkShaderProgram* program);

  bool HasBounds = false;
  double Bounds[6] = { 0, 0, 0, 0, 0, 0 };
  // Defaults and ranges of the options are the schema's (vtkISR/isrOptions.json).
  double Radius = vtkISROptionSchema::ssao_radius::Default;
  double RelativeRadius = vtkISROptionSchema::ssao_relative_radius::Default;
  double Bias = 0.025;
  int Mode = vtkISROptionSchema::ssao_mode::DefaultIndex;
  int KernelSize = vtkISROptionSchema::ssao_kernel_size::Default;
  int BlurRadius = vtkISROptionSchema::ssao_blur::Default;
  double Intensity = vtkISROptionSchema::ssao_intensity::Default;
  double ResolutionScale = vtkISROptionSchema::ssao_resolution::Default;
  double EffectiveRadius = 0.0;
  bool NormalsFromDepth = false;
  bool TiledGuardBand = true;
  int ShaderBuilds = 0;
  bool MeasureStages = false;
  StageTimes LastStageTimes;

  struct Resources;
  std::unique_ptr<Resources> GL;
};

#endif
