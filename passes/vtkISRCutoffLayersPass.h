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
 * When: the layers are captured at the first frame in which only cutoffs changed since the last
 * frame (a scene key covers the camera, lights, viewport, props, their mappers, inputs,
 * properties, textures and custom uniforms, except the cutoff uniforms), and used until the key
 * changes. Frames that change anything else render through the delegate as without this pass,
 * so camera moves and time steps cost what they cost before. Capturing draws the scene once per
 * layer plus once to find the scene has no more layers (an occlusion query); when a pixel has
 * more than MaximumLayers fragments, or the scene holds what cannot be peeled (translucent
 * geometry, props that are not polydata actors, hardware selection), the delegate renders.
 *
 * Limits: fragments at exactly the depth of a fragment of the layer in front are peeled away
 * with it (coincident surfaces). Meant for the opaque slot of vtkISRRenderSteps without the SSAO
 * and shadow-cube passes, whose G-buffers need the props' own draws.
 */
#ifndef vtkISRCutoffLayersPass_h
#define vtkISRCutoffLayersPass_h

#include "vtkISRPassesModule.h"
#include "vtkImageProcessingPass.h"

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

  /// True while this pass captures layers on `prop`: vtkISRCutoffMapper draws every triangle then.
  static bool IsCapturing(vtkProp* prop);

  void Render(const vtkRenderState* s) override;
  void ReleaseGraphicsResources(vtkWindow* window) override;

  bool PreReplaceShaderValues(std::string& vertexShader, std::string& geometryShader,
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
