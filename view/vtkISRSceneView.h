/**
 * @class   vtkISRSceneView
 * @brief   An ISR scene on a renderer: one actor per element, colour mapping, passes, camera.
 *
 * What every front end that shows a scene needs and should not re-implement: the app's window,
 * its headless screenshots and the benchmarks all drive this class, so they show the same picture
 * for the same options. It owns a vtkISRSceneReader (and through it the prefetching cache) and
 * keeps one actor per element of the scene for the scene's lifetime: switching time steps changes
 * the actors' input data, never the actors, because removing a prop from a renderer releases its
 * GPU buffers (docs/architecture.md).
 *
 * - Open() validates the new scene (scene file and its first time step) in a new reader before it
 *   replaces the current one: on failure it throws std::runtime_error with the reader's messages
 *   (which name the file) and the previous scene stays shown.
 * - Elements: visibility (hidden elements are not read) and per-element colour mapping (off: the
 *   element's own colour from the scene).
 * - Colour: attribute, colormap, scale, range mode (the whole series' range from the scene file,
 *   the current step's from the attribute files' headers, or manual) and cutoffs, which only move
 *   two uniforms (vtkISRColorMapping).
 * - Passes: SSAO and the shadow cube (vtkISRRenderSteps); the cube uses the series bounds of the
 *   variant so it does not jump between time steps. With both off the renderer's plain path runs.
 * - Camera: a default view from the series bounds (looking along +y at the vessel, whose axis lies
 *   horizontally), views along each axis, and azimuth/elevation/zoom relative to the default.
 *
 * Errors while reading a later time step are collected (GetErrors()) instead of going to the
 * output window, so the app can show them and the headless mode can fail with them.
 */
#ifndef vtkISRSceneView_h
#define vtkISRSceneView_h

#include "vtkISRClipPlane.h"
#include "vtkISRColorMaps.h"
#include "vtkISRViewModule.h"
#include "vtkObject.h"
#include "vtkSmartPointer.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

class vtkActor;
class vtkISRResidencyPool;
class vtkISRSceneReader;
class vtkISRShadowCubePass;
class vtkISRCutoffLayersPass;
class vtkISRSSAOPass;
class vtkRenderer;
class vtkISRScene;
struct vtkISRViewOptions;

class VTKISRVIEW_EXPORT vtkISRSceneView : public vtkObject
{
public:
  static vtkISRSceneView* New();
  vtkTypeMacro(vtkISRSceneView, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum class RangeMode
  {
    Series,
    Current,
    Manual
  };

  /// The renderer the actors go into (set before Open).
  void SetRenderer(vtkRenderer* renderer);
  vtkRenderer* GetRenderer() const;

  /// Reader settings used by the next Open (cache budget, prefetch window, IO threads).
  void SetReaderSettings(double cacheBudgetMB, int prefetchWindow, int ioThreads);

  ///@{
  /// The GPU residency pool (vtkISRResidencyPool): time steps around the current one stay on the
  /// GPU, uploads are spread over frames, proxies stand in for a step still uploading. Off: each
  /// step's data is set on one mapper per element, and uploaded in the frame that shows it.
  void SetGPUPool(bool on);
  bool GetGPUPool() const;
  vtkISRResidencyPool* GetResidencyPool() const;
  /// False while the pool shows proxies (or nothing) for the current step.
  bool IsShownInFull() const;
  ///@}

  /// Opens a scene; throws std::runtime_error (naming the file) and keeps the previous one.
  void Open(const std::string& path);
  bool IsOpen() const;
  /// Reads the open scene's file again (a conversion added time steps or elements) and shows it
  /// as before: the variant, each element's visibility, colouring, opacity and clip planes (by
  /// name), the colouring, cutoffs, planes, passes and camera, and the time step of the same
  /// index (else the nearest in time; with `newestIfAtLast`, the newest when the last was shown:
  /// following a running simulation). Throws std::runtime_error naming the file, the scene as it
  /// was still shown. Returns how many time steps the scene gained (negative: lost).
  int Reload(bool newestIfAtLast = false);
  const std::string& GetFileName() const;
  const vtkISRScene* GetScene() const;
  vtkISRSceneReader* GetReader() const;

  ///@{
  int GetNumberOfTimeSteps() const;
  double GetTime(int timeStep) const;
  /// Clamped to the scene's steps; negative counts from the end.
  void SetTimeStep(int timeStep);
  int GetTimeStep() const;
  ///@}

  std::vector<std::string> GetVariants() const;
  /// Throws std::runtime_error for an unknown name; the current variant stays.
  void SetVariant(const std::string& name);
  std::string GetVariant() const;

  ///@{
  int GetNumberOfElements() const;
  std::string GetElementName(int element) const;
  void SetElementVisible(int element, bool visible);
  bool GetElementVisible(int element) const;
  void SetElementColorMapped(int element, bool mapped);
  bool GetElementColorMapped(int element) const;
  /// Opacity in [0, 1] (clamped), default 1. Below 1 the element is drawn with order-independent
  /// transparency (VTK's dual depth peeling); SSAO leaves it out (it neither receives nor casts
  /// occlusion) and the shadow cube gives it a shadow as light as it is translucent.
  void SetElementOpacity(int element, double opacity);
  double GetElementOpacity(int element) const;
  /// The actor of an element (tests, and the app's picking).
  vtkActor* GetElementActor(int element) const;
  ///@}

  ///@{
  /// Colour mapping. Names are checked (std::runtime_error); "" as attribute: no mapping.
  std::vector<std::string> GetAttributes() const;
  void SetAttribute(const std::string& name);
  const std::string& GetAttribute() const;
  void SetColorMap(const std::string& name);
  const std::string& GetColorMap() const;
  void SetScale(const std::string& name);
  const std::string& GetScale() const;
  void SetRangeMode(RangeMode mode);
  RangeMode GetRangeMode() const;
  void SetManualRange(double low, double high);
  /// The range colours are spread over now ([0, 1] when there is no attribute).
  std::array<double, 2> GetColorRange() const;
  /// Visible values; outside are discarded. Two uniforms: no pipeline update.
  void SetCutoff(double low, double high);
  void ClearCutoff();
  std::array<double, 2> GetCutoff() const;
  bool HasCutoff() const;
  const vtkISRColorMaps::Registry& GetRegistry() const;
  /// Adds the colormaps and scales of a JSON file (docs/colormaps.md); throws naming the file.
  void LoadColorMapFile(const std::string& path);
  /// The user's colormap folder (vtkISRColorMaps::Registry::UserDirectory) is read on
  /// construction; its bad files are reported here (one message each) and skipped.
  const std::vector<std::string>& GetColorMapWarnings() const;
  /// What the legend's range does not say by itself (a log scale starting above the data's
  /// minimum, vtkISRColorRange); empty otherwise. Set by Update().
  const std::string& GetColorRangeNote() const;
  /// A scalar bar for the mapped attribute (default on).
  void SetScalarBarVisible(bool visible);
  ///@}

  ///@{
  /// Annotations (vtkISRViewAnnotations): a title at the top, and the time label at the top left
  /// from a template (vtkISRTimeLabel; SetTimeFormat throws std::runtime_error for a bad one).
  /// With the time label on, the legend's title no longer repeats the time.
  void SetTitle(const std::string& title);
  const std::string& GetTitle() const;
  void SetTimeLabel(bool on);
  bool GetTimeLabel() const;
  void SetTimeFormat(const std::string& format);
  /// The time label's text as of the last Update ("" when it is off).
  std::string GetTimeLabelText() const;
  /// Where the legend goes (vtkISRViewAnnotations::Placement, default at the right); the next
  /// camera fit leaves its strip free.
  void SetLegendPlacement(int placement);
  int GetLegendPlacement() const;
  /// The --legend option: "off" hides the legend, another name shows it there (throws
  /// std::runtime_error for an unknown one).
  void SetLegend(const std::string& name);
  ///@}

  ///@{
  /// Clip planes (vtkISRClipPlane: the side the normal points to is kept), clipping in the
  /// elements' fragment shaders: a new or moved plane costs one frame, no upload, and time steps
  /// keep playing through the GPU pool. Throws std::runtime_error for more than
  /// vtkISRClipPlane::MaximumCount planes or an unusable one (the planes stay as they were).
  void SetClipPlanes(const std::vector<vtkISRClipPlane>& planes);
  const std::vector<vtkISRClipPlane>& GetClipPlanes() const;
  /// Which planes clip an element: bit i for plane i (default all; 0: the element stays whole).
  void SetElementClipMask(int element, unsigned int mask);
  unsigned int GetElementClipMask(int element) const;
  /// Fill the cuts of closed, opaque elements with their material colour (default on;
  /// vtkISRClipShader). Open elements are never capped.
  void SetClipCaps(bool on);
  bool GetClipCaps() const;
  ///@}

  ///@{
  void SetSSAO(bool on);
  bool GetSSAO() const;
  void SetShadowCube(bool on);
  bool GetShadowCube() const;
  vtkISRSSAOPass* GetSSAOPass() const;
  vtkISRShadowCubePass* GetShadowCubePass() const;
  /// Cutoff changes composited from depth-peeled layers (vtkISRCutoffLayersPass, default on);
  /// used while neither SSAO nor the shadow cube is.
  void SetCutoffLayers(bool on);
  bool GetCutoffLayers() const;
  vtkISRCutoffLayersPass* GetCutoffLayersPass() const;
  ///@}

  ///@{
  /// The default view of the series bounds.
  void ResetCamera();
  /// From the default view: azimuth and elevation in degrees about the centre, then a dolly by
  /// `zoom` (> 1: closer). Not a field-of-view change. The fit leaves the legend's part of the
  /// viewport (when an attribute is mapped) and the annotations' (title, time label) free.
  void SetCameraView(double azimuth, double elevation, double zoom);
  /// Turns the camera by `azimuth` degrees about the axis through the model's centre along the
  /// view up, at the same distance: an orbit (SetCameraView would fit the model again each turn),
  /// which keeps the model where the fit put it, beside the legend.
  void OrbitCamera(double azimuth);
  /// Looking along +axis (positive) or -axis, axis 0..2, the whole scene in view.
  void ViewAlongAxis(int axis, bool positive);
  ///@}

  /// Shows what `other` shows, for a second view of the same scene (an export at another size):
  /// its variant, per-element visibility, colour mapping, opacity and clip planes, the clip planes
  /// and caps, colouring, range, cutoffs,
  /// passes and their settings, annotations and legend, its time step, and its camera. Open the
  /// same scene first; throws std::runtime_error when the scenes differ in their elements.
  void CopyPresentation(const vtkISRSceneView* other);
  /// Applies the options that describe the picture (not the file or size): throws on bad names.
  void Apply(const vtkISRViewOptions& options);
  /// The passes' parameters of `options` only (SSAO and shadow cube settings; Apply does this too).
  void ApplyPassSettings(const vtkISRViewOptions& options);

  ///@{
  /// What is under a pixel, for the probe under the cursor: the element, the point on it, the
  /// time step and the mapped attribute's value there (vtkISRSurfaceProbe: interpolated on the
  /// triangle as drawn). The drawn point comes from the depth buffer of the last frame, so it is
  /// what is seen with SSAO, the shadow cube, cutoffs (a discarded fragment shows what is behind)
  /// and the GPU pool; the nearest point of the shown elements' full meshes at the current step
  /// then names the element and gives the value (proxies on screen are not what is measured).
  /// Not Found over the background or while the step's full meshes are not in memory (Pending).
  struct ProbeResult
  {
    bool Found = false;
    bool Pending = false; ///< the step's full meshes are still being read: ask again
    int Element = -1;
    std::array<double, 3> Position{ {} };
    double Distance = 0.0; ///< from the point asked about to the surface
    int TimeStep = 0;
    std::string Attribute; ///< the mapped attribute ("": none mapped)
    double Value = 0.0;    ///< NaN when none is mapped or the element lacks it
  };
  /// (x, y) in display pixels of the render window (origin at the bottom left).
  ProbeResult Probe(int x, int y);
  /// The world point the last frame drew at display pixel (x, y), from its depth (false where
  /// nothing was drawn), and how far from it the surface it was drawn from can be (a pixel's
  /// footprint plus a few depth steps).
  bool DrawnPoint(int x, int y, std::array<double, 3>& point, double* tolerance = nullptr);
  /// The same for a point in world coordinates (the nearest shown surface to it).
  ProbeResult ProbePoint(const std::array<double, 3>& point);
  /// "lumen: wss 1.23 Pa at (0.1, 2.3, 4.5) mm, t = 9.47 days (step 2 of 20)": for the status bar
  /// and the in-view label; "" when not found.
  std::string DescribeProbe(const ProbeResult& result) const;
  ///@}

  /// Brings the reader and the actors up to date; call before rendering.
  void Update();

  /// Reader errors since the last ClearErrors (each names its file).
  const std::vector<std::string>& GetErrors() const;
  void ClearErrors();

protected:
  vtkISRSceneView();
  ~vtkISRSceneView() override;

private:
  vtkISRSceneView(const vtkISRSceneView&) = delete;
  void operator=(const vtkISRSceneView&) = delete;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
