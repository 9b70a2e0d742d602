/**
 * @class   vtkISRPlaybackRepresentation
 * @brief   ParaView's surface representation of an ISR scene, drawn from GPU-resident time steps:
 *          "ISR Surface".
 *
 * Playing a series in ParaView rebuilds and uploads every block's buffers on every time step
 * (one vtkCompositePolyDataMapper2, whose input changes), so a step costs far more than a frame.
 * This representation keeps everything of ParaView's surface representation (its properties,
 * colouring, lookup tables, block colours and visibilities, selection, the delivered data) and
 * draws the scene through a vtkISRResidencyPool instead, the GPU pool of isr-viewer: the current
 * step and its prefetched neighbours stay resident on the GPU, uploaded within a per-frame
 * budget, so a step change is a switch of which actors are visible.
 *
 * When the pool draws (rule, PoolCanDraw()): the representation's input comes straight from a
 * vtkISRSceneReader on this process (builtin sessions, pvbatch, and the server of a client-server
 * session when it renders), it shows surfaces, and in a parallel run every rank renders its own
 * piece (the pool then holds this rank's share, cut as the reader cuts it). Otherwise (a filter
 * in between, rendering on the client, a parallel frame rendered on one rank, a selection
 * render) ParaView's own actor draws the delivered data, as the plain Surface representation.
 *
 * Each element's pieces share the representation's vtkProperty (a kept copy per element with a
 * block colour or opacity, as the ISR View's element colours give every element) and the
 * mapper's colouring (array, lookup table, scalar mode), so every change in the GUI applies to
 * them; they are restyled only when one of these changes by value (a new property or colouring
 * makes VTK rebuild a piece's buffers). Hidden blocks stay resident, hidden. Only the array being
 * coloured by is uploaded. The proxies of the scene are not used: every frame shows the step
 * ParaView asked for, and the reader's Use Proxies leaves drawing to ParaView's actor.
 */
#ifndef vtkISRPlaybackRepresentation_h
#define vtkISRPlaybackRepresentation_h

#include "vtkGeometryRepresentationWithFaces.h"
#include "vtkISRClipPlane.h"
#include "vtkISRParaViewViewModule.h"

#include <memory>
#include <string>
#include <vector>

class vtkActor;
class vtkCompositeDataDisplayAttributes;
class vtkISRCapMask;
class vtkISRResidencyPool;
class vtkISRSceneReader;

class VTKISRPARAVIEWVIEW_EXPORT vtkISRPlaybackRepresentation : public vtkGeometryRepresentationWithFaces
{
public:
  static vtkISRPlaybackRepresentation* New();
  vtkTypeMacro(vtkISRPlaybackRepresentation, vtkGeometryRepresentationWithFaces);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int ProcessViewRequest(
    vtkInformationRequestKey* request, vtkInformation* inInfo, vtkInformation* outInfo) override;
  void SetVisibility(bool visible) override;

  /// The pool (tests and benchmarks: its counts and budget).
  vtkISRResidencyPool* GetResidencyPool();
  /// Whether the pool drew the last frame (else ParaView's own actor did).
  bool GetPoolDrawing() const { return this->PoolDrawing; }
  /// The pool's buffer builds so far (tests: showing resident steps adds none).
  int GetPoolBufferBuilds();

  /**
   * The ISR View's clip planes and caps for the pool's pieces (the view gives ParaView's own
   * actor VTK's clipping planes). The pieces clip in their shaders (vtkISRCutoffMapper); with
   * `caps`, the cut faces of the shown elements that bound a volume, alone or together
   * (vtkISRSurfaceTopology::ClosedTogether over the step's whole meshes from the reader's cache
   * and the elements every rank shows, so every rank of a parallel run finds the same; found
   * again when the variant or the shown elements change, or a mesh could not be read), are filled at the
   * plane's depth through `mask`, in the colour of the group's outer element, as isr-viewer does (in parallel
   * the view combines the ranks' masks). Elements named in `unclipped` are left whole.
   */
  void SetClipping(const std::vector<vtkISRClipPlane>& planes, bool caps, vtkISRCapMask* mask,
    const std::vector<std::string>& unclipped = {});
  /// Whether the scene drawn has an element of that name (false before the first frame).
  bool HasElement(const std::string& name);
  /// Elements whose cut faces the pieces fill (tests).
  std::vector<int> GetCappedElements() const;

  ///@{
  /// The most the pool uploads in one frame (MB, default 64) and its share of a frame's time
  /// (default 0.3; 0: the cap is the budget).
  void SetUploadBudgetMB(double megabytes);
  void SetUploadFraction(double fraction);
  ///@}

protected:
  vtkISRPlaybackRepresentation();
  ~vtkISRPlaybackRepresentation() override;

  bool AddToView(vtkView* view) override;
  bool RemoveFromView(vtkView* view) override;

private:
  vtkISRPlaybackRepresentation(const vtkISRPlaybackRepresentation&) = delete;
  void operator=(const vtkISRPlaybackRepresentation&) = delete;

  /// The reader feeding this representation directly, on this process; nullptr otherwise.
  vtkISRSceneReader* FindReader();
  bool PoolCanDraw(vtkISRSceneReader* reader, bool lod);
  /// Brings the pool up to date for the frame about to be rendered (REQUEST_RENDER); `lod`: an
  /// interactive frame.
  void PrepareFrame(bool lod);
  /// The renderer's StartEvent: a selection render draws ParaView's own actor.
  void OnRenderStart();
  /// The pieces' style (property, colouring, block colours, transform), when it changed.
  void Restyle();
  /// Which shown elements bound a volume (for the caps), when the variant or shown set changed.
  void UpdateClosedElements();
  /// The planes and caps of element `element` on a piece's mapper.
  void ApplyClipping(int element, vtkActor* piece);
  vtkCompositeDataDisplayAttributes* DisplayAttributes();

  struct Internals;
  std::unique_ptr<Internals> Internal;
  bool Visible = true;
  bool PoolDrawing = false;
};

#endif
