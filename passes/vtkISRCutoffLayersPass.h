/**
 * @class   vtkISRCutoffLayersPass
 * @brief   Moves a colour-mapping cutoff at the cost of a full-screen pass: the opaque scene is
 *          captured once in depth-peeled layers, and a cutoff change only picks a layer per pixel.
 *
 * With vtkISRColorMapping a cutoff hides fragments by their interpolated attribute value
 * (discard). The pixel a frame shows is then the nearest fragment, over all opaque surfaces,
 * whose value passes its actor's cutoff. Lighting and colour of a fragment do not depend on the
 * cutoff, so every fragment a pixel could show is known once the scene is rendered without it:
 * this pass captures the opaque geometry in depth-peeled layers (C. Everitt, "Interactive
 * Order-Independent Transparency", NVIDIA 2001): layer k holds, per pixel, the k-th nearest
 * fragment's lit colour, its attribute value, which actor's cutoff applies to it, and its depth.
 * A cutoff change then costs one full-screen pass whatever the size of the meshes: per pixel, the
 * first layer whose value passes its cutoff (the same float comparison the discard makes) gives
 * the colour and the depth (translucent and overlay passes after it depth-test as usual).
 *
 * Order: layers rank fragments as the ordinary frame's depth test does (GL_LEQUAL): nearer
 * first, and at equal depth the later drawn actor first, so coincident surfaces of different
 * actors show as without the pass. The depth compared and stored is the one the shader writes
 * when it writes one (VTK's coincident-topology offsets). A pixel's layers end at its first
 * fragment without a cutoff: nothing behind it can show.
 *
 * When: the capture starts at the first frame in which only cutoffs changed since the last frame
 * (vtkISRFrameKey covers the camera, lights, viewport, the props, their mappers, inputs,
 * properties, textures and custom uniforms, except the cutoff uniforms), and draws
 * LayersPerFrame layers a frame on top of the ordinary frame, plus a last one that finds no
 * more (an occlusion query); from then on frames are composited until the key changes. Frames
 * that change anything else render through the delegate as without this pass, so camera moves
 * and time steps cost what they cost before. Props the layers cannot hold (2D actors, imposter
 * mappers, composite data, translucent actors) are drawn after the composite as usual, depth-
 * tested against it. The delegate renders the whole frame when a pixel needs more than
 * MaximumLayers layers, during hardware selection, into multisampled or sRGB framebuffers
 * (composited frames would look unlike the others), with image-based lighting, or with more
 * than 31 actors with cutoffs.
 *
 * Limits and costs: fragments of one actor at exactly one depth are peeled together (a mesh
 * overlapping itself). Memory: 16 bytes a pixel and layer plus 44 a pixel, allocated at the
 * first capture (159 MB for 8 layers at 1280x720). Meant for the opaque slot of
 * vtkISRRenderSteps without the SSAO and shadow-cube passes, whose G-buffers need the props' own
 * draws.
 */
#ifndef vtkISRCutoffLayersPass_h
#define vtkISRCutoffLayersPass_h

#include "vtkISRPassesModule.h"
#include "vtkImageProcessingPass.h"

#include <cstddef>
#include <memory>

class vtkProp;

class VTKISRPASSES_EXPORT vtkISRCutoffLayersPass : public vtkImageProcessingPass
{
public:
  static vtkISRCutoffLayersPass* New();
  vtkTypeMacro(vtkISRCutoffLayersPass, vtkImageProcessingPass);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Layers captured at most (each is a draw of the scene and 16 bytes a pixel).
  vtkSetClampMacro(MaximumLayers, int, 2, 32);
  vtkGetMacro(MaximumLayers, int);

  /// Layers captured in one frame: a capture of N layers spans (N + 1) / LayersPerFrame frames,
  /// each drawn as without the pass plus its layers, so no frame costs the whole capture.
  vtkSetClampMacro(LayersPerFrame, int, 1, 33);
  vtkGetMacro(LayersPerFrame, int);

  /// Whether the last frame was composited from the layers (tests and benchmarks).
  vtkGetMacro(LastFrameComposited, bool);
  /// Layers of the current capture (0: none).
  vtkGetMacro(CapturedLayers, int);
  /// Captures made so far.
  vtkGetMacro(Captures, int);
  /// GPU memory the layers hold now (0 when none are allocated).
  std::size_t GetStorageBytes() const;

  /// True while this pass captures layers on `prop`: vtkISRCutoffMapper draws every triangle then.
  static bool IsCapturing(vtkProp* prop);

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool PostReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
    std::string& fragmentShader, vtkAbstractMapper* mapper, vtkProp* prop) override;
  bool SetShaderParameters(vtkShaderProgram* program, vtkAbstractMapper* mapper, vtkProp* prop,
    vtkOpenGLVertexArrayObject* vao) override;

protected:
  vtkISRCutoffLayersPass();
  ~vtkISRCutoffLayersPass() override;

private:
  vtkISRCutoffLayersPass(const vtkISRCutoffLayersPass&) = delete;
  void operator=(const vtkISRCutoffLayersPass&) = delete;

  struct Internals;
  enum class CaptureState
  {
    InProgress,
    Complete,
    Incomplete ///< more fragments in a pixel than MaximumLayers
  };
  /// Peels the next LayersPerFrame layers.
  CaptureState Capture(const vtkRenderState* s, const int viewport[4]);
  /// Draws the nearest passing fragment of each pixel; false if the shader does not build.
  bool Composite(const vtkRenderState* s, const int viewport[4]);
  void RenderDelegateDirectly(const vtkRenderState* s);

  int MaximumLayers = 8;
  int LayersPerFrame = 1;
  bool LastFrameComposited = false;
  int CapturedLayers = 0;
  int Captures = 0;
  std::unique_ptr<Internals> Internal;
};

#endif
