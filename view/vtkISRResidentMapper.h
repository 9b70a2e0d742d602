/**
 * @class   vtkISRResidentMapper
 * @brief   An OpenGL polydata mapper whose buffers can be built before it draws.
 *
 * VTK builds a mapper's vertex and index buffers in the first frame that draws it, so showing a
 * new mesh costs that frame its whole upload (docs/performance.md, `scrub`). PrepareBuffers()
 * runs VTK's own render of the piece with only the draw call left out (so the buffers are
 * exactly those a draw would build, registered with the window like any other), at a moment the caller
 * chooses: the residency pool builds a few pieces per frame, ahead of the frames that show them.
 *
 * The build itself is made cheaper where VTK's general code is slow for our meshes (measured in
 * docs/performance.md, `scrub`): a mesh of triangles only, in 32-bit cell storage (what the BIN
 * readers produce), gets its index buffer uploaded straight from the connectivity array instead
 * of VTK's per-cell repacking into a new vector, and its bounds from its points rather than from
 * a walk over its cells. Anything else takes VTK's own path.
 *
 * It culls the triangles a colour-mapping cutoff hides, as its superclass vtkISRCutoffMapper does.
 *
 * The buffers are valid for one actor: VTK rebuilds them when the actor's property or the
 * input changes, so the pool gives each piece its own actor and never changes either.
 */
#ifndef vtkISRResidentMapper_h
#define vtkISRResidentMapper_h

#include "vtkISRCutoffMapper.h"
#include "vtkISRViewModule.h"

class vtkActor;
class vtkRenderer;

class VTKISRVIEW_EXPORT vtkISRResidentMapper : public vtkISRCutoffMapper
{
public:
  static vtkISRResidentMapper* New();
  vtkTypeMacro(vtkISRResidentMapper, vtkISRCutoffMapper);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// Builds (uploads) the buffers `actor` will draw with, if they are not current. The renderer's
  /// window must have a current OpenGL context (e.g. inside a render). Returns whether it built.
  bool PrepareBuffers(vtkRenderer* renderer, vtkActor* actor);

  /// Number of buffer builds (tests: a prepared piece does not build again when drawn).
  int GetBuildCount() const { return this->BuildCount; }

protected:
  vtkISRResidentMapper();
  ~vtkISRResidentMapper() override;

  void BuildBufferObjects(vtkRenderer* renderer, vtkActor* actor) override;
  void BuildIBO(vtkRenderer* renderer, vtkActor* actor, vtkPolyData* poly) override;
  void ComputeBounds() override;

public:
  void RenderPieceDraw(vtkRenderer* renderer, vtkActor* actor) override;

protected:
private:
  vtkISRResidentMapper(const vtkISRResidentMapper&) = delete;
  void operator=(const vtkISRResidentMapper&) = delete;

  /// The connectivity of `poly` when it is triangles only in 32-bit storage, else null.
  const int* TrianglesOnly(vtkPolyData* poly);
  vtkMTimeType CheckedTime = 0;
  bool CheckedTriangles = false;

  vtkMTimeType FastIndexTime = 0; ///< the polys' time when the fast index buffer was built

  bool Preparing = false;
  int BuildCount = 0;
};

#endif
