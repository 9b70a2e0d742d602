/**
 * @class   vtkISRPVRenderView
 * @brief   ParaView's render view with the ISR passes: ambient occlusion and the shadow cube.
 *
 * The Eye-Dome-Lighting pattern (vtkPVRenderViewWithEDL): a vtkPVRenderView subclass whose
 * constructor hands passes to its synchronized renderers; the "ISR View" proxy (ISRView.xml)
 * derives from ParaView's RenderView, so everything else of the render view stays.
 *
 * Where each pass runs, so that parallel images have no seams at piece boundaries:
 * - SSAO after compositing (the image-processing slot, with the composited depth): occlusion
 *   then sees every rank's geometry. Normals come from the depth buffer there
 *   (vtkISRSSAOPass::NormalsFromDepth), and the radius from the view's global bounds, so serial
 *   and parallel images agree.
 * - The scene's element colours are the blocks' default colours (vtkISRElementMaterials), set
 *   before each render where no colour was chosen.
 * - The shadow cube before compositing, on every rank (the render-pass slot): each rank bakes
 *   its piece, the coverage maps are combined with an all-reduce (maximum) so every rank's walls
 *   carry the whole model's shadow, and the box is the view's global bounds (or the scene's
 *   series bounds, from the ISRSeriesBounds field array of the ISR scene reader, when present).
 */
#ifndef vtkISRPVRenderView_h
#define vtkISRPVRenderView_h

#include "vtkISRClipPlane.h"
#include "vtkISROptionSchema.h"
#include "vtkISRParaViewViewModule.h"
#include "vtkNew.h"
#include "vtkPVRenderView.h"
#include "vtkSmartPointer.h"

#include <memory>
#include <string>
#include <vector>

class vtkISRCapMask;
class vtkISRElementMaterials;
class vtkOpenGLFXAAPass;
class vtkPlaneCollection;
class vtkProp;
class vtkRenderPass;
class vtkISRSSAOPass;
class vtkISRShadowCubePass;

class VTKISRPARAVIEWVIEW_EXPORT vtkISRPVRenderView : public vtkPVRenderView
{
public:
  static vtkISRPVRenderView* New();
  vtkTypeMacro(vtkISRPVRenderView, vtkPVRenderView);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// ISR ambient occlusion. Radius in world units; 0: a fraction of the scene's diagonal.
  void SetISRSSAO(bool on);
  vtkGetMacro(ISRSSAO, bool);
  void SetISRSSAORadius(double radius);
  vtkGetMacro(ISRSSAORadius, double);
  void SetISRSSAORelativeRadius(double fraction);
  void SetISRSSAOKernelSize(int size);
  void SetISRSSAOBlur(int radius);
  void SetISRSSAOResolution(double scale);
  void SetISRSSAOMode(int mode); ///< vtkISRSSAOPass::Modes: the position in the schema's choices
  void SetISRSSAOIntensity(double intensity);
  ///@}

  ///@{
  /// The shadow projection cube.
  void SetISRShadowCube(bool on);
  vtkGetMacro(ISRShadowCube, bool);
  void SetISRShadowCubePadding(double padding);
  void SetISRShadowCubeResolution(int texels);
  void SetISRShadowCubeStrength(double strength);
  void SetISRShadowCubeElementColors(bool on);
  ///@}

  ///@{
  /// Clip planes (the ISRClipPlanes property: an origin and a normal, six numbers a plane, at most
  /// vtkISRClipPlane::MaximumCount), on every actor of the view as VTK's mapper clipping planes:
  /// the shaders clip, so a moved plane re-renders and re-executes nothing, on every rank. A plane
  /// with a zero or non-finite normal is refused with an error and left out. The pieces of an
  /// ISR Surface drawn from the GPU pool clip in their own shaders (vtkISRCutoffMapper) and, with
  /// ISRClipCaps (default on, as isr-viewer's --caps), fill the cut faces of closed elements
  /// (vtkISRPlaybackRepresentation::SetClipping), also in parallel: each rank draws its pieces
  /// into its cap mask and the masks are combined with XOR (an all-reduce at the mask's build,
  /// which every rank makes once a render: see CapMaskTrigger); ParaView's own actors (a filter
  /// in between, another representation) draw the cut open.
  void AddISRClipPlane(double ox, double oy, double oz, double nx, double ny, double nz);
  void RemoveAllISRClipPlanes();
  void SetISRClipCaps(bool on);
  /// Elements (by name) the planes leave whole on the pool's pieces (ISRUnclippedElements).
  void AddISRUnclippedElement(const char* name);
  void RemoveAllISRUnclippedElements();
  vtkGetMacro(ISRClipCaps, bool);
  /// The planes the next render clips with.
  const std::vector<vtkISRClipPlane>& GetISRClipPlanes() const { return this->ClipPlanes; }
  ///@}

  /// The passes (tests).
  vtkISRSSAOPass* GetSSAOPass();
  vtkISRShadowCubePass* GetShadowCubePass();

  /// ParaView's update, then every rank renders while the shadow cube is on (see the .cxx).
  void Update() override;

protected:
  vtkISRPVRenderView();
  ~vtkISRPVRenderView() override;

  void AboutToRenderOnLocalProcess(bool interactive) override;

private:
  vtkISRPVRenderView(const vtkISRPVRenderView&) = delete;
  void operator=(const vtkISRPVRenderView&) = delete;

  void InstallPasses();
  /// The planes onto every actor's mapper (VTK's collection updated in place when only positions
  /// changed, so no mapper rebuilds its buffers).
  void ApplyClipPlanes();
  void RenderWithoutCompositing(bool local);
  /// Whether an ISR Surface this frame fills a cut (the ranks build the cap mask together).
  bool CapsShown();
  bool SceneBounds(double bounds[6]);

  // Until ParaView applies the properties' defaults (ISRView.xml, checked against the schema).
  bool ISRSSAO = vtkISROptionSchema::ssao::ParaViewDefault;
  double ISRSSAORadius = vtkISROptionSchema::ssao_radius::Default;
  double ISRSSAORelativeRadius = vtkISROptionSchema::ssao_relative_radius::Default;
  bool ISRShadowCube = vtkISROptionSchema::shadow_cube::ParaViewDefault;
  bool ISRClipCaps = vtkISROptionSchema::caps::ParaViewDefault;
  bool RenderingTogether = false; ///< every rank renders the current frame (distributed rendering)
  vtkNew<vtkISRSSAOPass> SSAO;
  vtkNew<vtkISRShadowCubePass> ShadowCube;
  vtkSmartPointer<vtkRenderPass> Steps;
  ///@{
  /// The chain for a frame that the first rank renders alone in a parallel run (see the .cxx),
  /// and what it replaced.
  bool RenderingAlone = false;
  vtkSmartPointer<vtkRenderPass> AloneCamera;
  vtkSmartPointer<vtkRenderPass> AloneScene;
  vtkNew<vtkOpenGLFXAAPass> AloneFXAA;
  vtkSmartPointer<vtkRenderPass> CompositedChain;
  vtkSmartPointer<vtkRenderPass> CompositedSSAODelegate;
  ///@}
  vtkSmartPointer<vtkProp> BoxProp;                  ///< the cube's box as bounds (see the .cxx)
  std::unique_ptr<vtkISRElementMaterials> Materials; ///< element colours as default block colours
  unsigned long MaterialsObserver = 0;
  std::vector<vtkISRClipPlane> ClipPlanes;
  vtkNew<vtkPlaneCollection> ClipCollection;
  std::vector<std::string> Unclipped;
  std::string UnknownReported;         ///< the unclipped names last reported as matching no element
  vtkNew<vtkISRCapMask> CapMask;       ///< the caps at the plane's depth, for the view's camera
  vtkSmartPointer<vtkProp> CapTrigger; ///< every rank builds the mask (see the .cxx)
};

#endif
