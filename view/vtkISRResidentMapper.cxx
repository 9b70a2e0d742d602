#include "vtkISRResidentMapper.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLIndexBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkTypeInt32Array.h"

vtkStandardNewMacro(vtkISRResidentMapper);

vtkISRResidentMapper::vtkISRResidentMapper() = default;
vtkISRResidentMapper::~vtkISRResidentMapper() = default;

bool vtkISRResidentMapper::PrepareBuffers(vtkRenderer* renderer, vtkActor* actor)
{
  auto* window = vtkOpenGLRenderWindow::SafeDownCast(renderer ? renderer->GetRenderWindow() : nullptr);
  vtkPolyData* input = this->GetInput();
  if (!window || !actor || !input || !input->GetPoints())
    return false;
  // VTK's own render of the piece with the draw left out: the resources are registered with
  // the window (so they are freed with its context) and the buffers built as a draw would.
  const int before = this->BuildCount;
  this->Preparing = true;
  this->RenderPiece(renderer, actor);
  this->Preparing = false;
  return this->BuildCount != before;
}

void vtkISRResidentMapper::RenderPieceDraw(vtkRenderer* renderer, vtkActor* actor)
{
  if (!this->Preparing)
    this->Superclass::RenderPieceDraw(renderer, actor);
}

void vtkISRResidentMapper::BuildBufferObjects(vtkRenderer* renderer, vtkActor* actor)
{
  this->Superclass::BuildBufferObjects(renderer, actor);
  ++this->BuildCount;
}

const int* vtkISRResidentMapper::TrianglesOnly(vtkPolyData* poly)
{
  vtkCellArray* polys = poly->GetPolys();
  if (!polys || poly->GetNumberOfVerts() || poly->GetNumberOfLines() || poly->GetNumberOfStrips() ||
      polys->IsStorage64Bit())
    return nullptr;
  if (polys->GetMTime() == this->CheckedTime)
    return this->CheckedTriangles ? polys->GetConnectivityArray32()->GetPointer(0) : nullptr;
  const vtkIdType cells = polys->GetNumberOfCells();
  const auto* offsets = polys->GetOffsetsArray32()->GetPointer(0);
  // One sequential pass over the offsets (4 bytes a triangle) proves every cell is a triangle.
  bool triangles = cells > 0;
  for (vtkIdType i = 0; triangles && i <= cells; ++i)
    triangles = offsets[i] == 3 * i;
  this->CheckedTime = polys->GetMTime();
  this->CheckedTriangles = triangles;
  return triangles ? polys->GetConnectivityArray32()->GetPointer(0) : nullptr;
}

void vtkISRResidentMapper::BuildIBO(vtkRenderer* renderer, vtkActor* actor, vtkPolyData* poly)
{
  vtkProperty* property = actor->GetProperty();
  const int* triangles = property->GetRepresentation() == VTK_SURFACE && !property->GetEdgeVisibility() &&
                             !property->GetVertexVisibility() &&
                             !poly->GetPointData()->GetAttribute(vtkDataSetAttributes::EDGEFLAG)
                           ? TrianglesOnly(poly)
                           : nullptr;
  if (!triangles)
  {
    this->FastIndexTime = 0;
    this->Superclass::BuildIBO(renderer, actor, poly);
    return;
  }
  const vtkMTimeType time = poly->GetPolys()->GetMTime();
  if (time == this->FastIndexTime)
    return;
  // The readers checked every index against the vertex count (below INT32_MAX), so the 32-bit
  // signed connectivity is the unsigned index buffer GL draws, bit for bit.
  const std::size_t count = static_cast<std::size_t>(3 * poly->GetPolys()->GetNumberOfCells());
  vtkOpenGLIndexBufferObject* ibo = this->Primitives[PrimitiveTris].IBO;
  ibo->Upload(
    reinterpret_cast<const unsigned int*>(triangles), count, vtkOpenGLBufferObject::ElementArrayBuffer);
  ibo->IndexCount = count;
  for (const int primitive : { PrimitivePoints, PrimitiveLines, PrimitiveTriStrips, PrimitiveVertices })
    this->Primitives[primitive].IBO->IndexCount = 0;
  this->EdgeValues.clear();
  this->FastIndexTime = time;
}

void vtkISRResidentMapper::ComputeBounds()
{
  vtkPolyData* input = this->GetInput();
  // The points' bounds hold the cells' bounds, and equal them when every point is used (as in a
  // chunk, compacted, and in any mesh the converter writes): no walk over the cells.
  if (input && input->GetPoints() && TrianglesOnly(input))
    input->GetPoints()->GetBounds(this->Bounds);
  else
    this->Superclass::ComputeBounds();
}

void vtkISRResidentMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "BuildCount: " << this->BuildCount << "\n";
}
