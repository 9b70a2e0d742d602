#include "vtkISRCutoffMapper.h"

#include "vtkISRCapMask.h"
#include "vtkISRClipShader.h"
#include "vtkISRColorMapping.h"
#include "vtkISRCutoffLayersPass.h"

#include "vtkActor.h"
#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkMatrix3x3.h"
#include "vtkMatrix4x4.h"
#include "vtkObjectFactory.h"
#include "vtkOpenGLActor.h"
#include "vtkOpenGLCamera.h"
#include "vtkOpenGLIndexBufferObject.h"
#include "vtkOpenGLRenderWindow.h"
#include "vtkOpenGLShaderCache.h"
#include "vtkOpenGLVertexArrayObject.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkOpenGLVertexBufferObjectGroup.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkShader.h"
#include "vtkShaderProgram.h"
#include "vtkTypeInt32Array.h"
#include "vtkTypeInt64Array.h"
#include "vtk_glew.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

vtkStandardNewMacro(vtkISRCutoffMapper);

namespace
{
/// What the orders are built from changes with the cells and the values.
vtkMTimeType OrderedDataTime(vtkCellArray* polys, vtkDataArray* values)
{
  return std::max(polys->GetMTime(), values->GetMTime());
}
}

vtkISRCutoffMapper::vtkISRCutoffMapper() = default;

vtkISRCutoffMapper::~vtkISRCutoffMapper()
{
  this->ReleaseOrders();
}

void vtkISRCutoffMapper::ReleaseOrders()
{
  // With the context they were made in current: a release can come from outside a render (an
  // actor removed, a mapper deleted) while another context, or none, is current.
  if (this->OrdersWindow)
    this->OrdersWindow->PushContext();
  this->ByMinimum->ReleaseGraphicsResources();
  this->ByMaximum->ReleaseGraphicsResources();
  if (this->OrdersWindow)
    this->OrdersWindow->PopContext();
  this->OrdersWindow = nullptr;
  this->OrderedInput = nullptr; // rebuilt (and uploaded) at the next culled draw
  this->OrderedPolys = nullptr;
  this->OrderedValues = nullptr;
  this->SortedMinima.clear();
  this->SortedMaxima.clear();
}

vtkDataArray* vtkISRCutoffMapper::CulledValues(
  vtkRenderer* renderer, vtkActor* actor, float& low, float& high)
{
  vtkPolyData* input = this->CurrentInput;
  vtkProperty* property = actor->GetProperty();
  if (!this->CullCutOffTriangles || !input || renderer->GetSelector() || this->HaveCellScalars ||
      this->HaveCellNormals || property->GetRepresentation() != VTK_SURFACE ||
      property->GetEdgeVisibility() || property->GetVertexVisibility() || input->GetNumberOfVerts() ||
      input->GetNumberOfLines() || input->GetNumberOfStrips() ||
      !vtkISRColorMapping::GetCutoff(actor, low, high) || vtkISRCutoffLayersPass::IsCapturing(actor))
  {
    return nullptr;
  }
  const auto mapping = this->ExtraAttributes.find(vtkISRColorMapping::GetValueAttributeName());
  if (mapping == this->ExtraAttributes.end() ||
      mapping->second.FieldAssociation != vtkDataObject::FIELD_ASSOCIATION_POINTS)
  {
    return nullptr;
  }
  vtkDataArray* values = input->GetPointData()->GetArray(mapping->second.DataArrayName.c_str());
  // The sorted buffers index the points as VTK's do: one vertex per point.
  if (!values || values->GetNumberOfComponents() != 1 ||
      values->GetNumberOfTuples() != input->GetNumberOfPoints() ||
      this->VBOs->GetNumberOfTuples("vertexMC") != static_cast<int>(input->GetNumberOfPoints()) ||
      this->Primitives[PrimitiveTris].IBO->IndexCount !=
        3 * static_cast<std::size_t>(input->GetNumberOfPolys()))
  {
    return nullptr;
  }
  // A cutoff around the whole range hides nothing: no need for the sorted copies.
  double range[2];
  values->GetRange(range);
  if (low <= range[0] && high >= range[1])
  {
    return nullptr;
  }
  return values;
}

bool vtkISRCutoffMapper::OrdersCurrent(vtkDataArray* values) const
{
  vtkPolyData* input = this->CurrentInput;
  vtkCellArray* polys = input->GetPolys();
  return input == this->OrderedInput && polys == this->OrderedPolys && values == this->OrderedValues &&
         OrderedDataTime(polys, values) == this->OrderedTime && this->Bands == this->OrderedBands;
}

bool vtkISRCutoffMapper::UpdateOrders(vtkDataArray* values)
{
  vtkPolyData* input = this->CurrentInput;
  vtkCellArray* polys = input->GetPolys();
  if (this->OrdersCurrent(values))
  {
    return !this->SortedMinima.empty();
  }
  this->OrderedInput = input;
  this->OrderedPolys = polys;
  this->OrderedValues = values;
  this->OrderedTime = OrderedDataTime(polys, values);
  this->OrderedBands = this->Bands;
  this->SortedMinima.clear();
  this->SortedMaxima.clear();
  const vtkIdType triangles = polys->GetNumberOfCells();
  if (triangles == 0 || polys->IsHomogeneous() != 3)
  {
    return false;
  }

  // Each triangle's vertices and the extremes of its values, straight from the connectivity
  // (all cells are triangles) and the values (a large mesh has millions of triangles). A NaN value
  // is never discarded by the shader (comparisons with NaN are false), so its triangle always
  // stays in both prefixes.
  std::vector<std::uint32_t> corners(3 * static_cast<std::size_t>(triangles));
  if (polys->IsStorage64Bit())
  {
    const auto* ids = polys->GetConnectivityArray64()->GetPointer(0);
    std::transform(ids, ids + corners.size(), corners.begin(),
      [](vtkTypeInt64 id) { return static_cast<std::uint32_t>(id); });
  }
  else
  {
    const auto* ids = polys->GetConnectivityArray32()->GetPointer(0);
    std::transform(ids, ids + corners.size(), corners.begin(),
      [](vtkTypeInt32 id) { return static_cast<std::uint32_t>(id); });
  }
  std::vector<float> converted;
  const float* pointValues = nullptr;
  if (auto* floats = vtkFloatArray::SafeDownCast(values))
  {
    pointValues = floats->GetPointer(0);
  }
  else
  {
    converted.resize(static_cast<std::size_t>(values->GetNumberOfTuples()));
    for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
      converted[i] = static_cast<float>(values->GetComponent(i, 0));
    pointValues = converted.data();
  }
  std::vector<float> minima(triangles), maxima(triangles);
  for (vtkIdType t = 0; t < triangles; ++t)
  {
    const float a = pointValues[corners[3 * t]], b = pointValues[corners[3 * t + 1]],
                c = pointValues[corners[3 * t + 2]];
    const bool nan = std::isnan(a) || std::isnan(b) || std::isnan(c);
    minima[t] = nan ? -std::numeric_limits<float>::infinity() : std::min({ a, b, c });
    maxima[t] = nan ? std::numeric_limits<float>::infinity() : std::max({ a, b, c });
  }

  // The finite extremes, for the bands.
  float lowest = std::numeric_limits<float>::infinity(), highest = -lowest;
  for (vtkIdType i = 0; i < triangles; ++i)
  {
    if (std::isfinite(minima[i]))
      lowest = std::min(lowest, minima[i]);
    if (std::isfinite(maxima[i]))
      highest = std::max(highest, maxima[i]);
  }
  // Triangles in bands of their key, in mesh order inside a band (a counting sort): neighbours in
  // the mesh stay close, which the rasteriser's vertex reuse needs (triangles sorted one by one
  // by value drew slower than in bands). Each triangle's search key is the most inclusive key of
  // its band, so a prefix never leaves out a triangle that shows.
  const int bands = this->Bands;
  auto upload = [&](vtkOpenGLIndexBufferObject* buffer, const std::vector<float>& keys, bool ascending,
                  std::vector<float>& sorted)
  {
    const double scale = highest > lowest ? bands / (static_cast<double>(highest) - lowest) : 0.0;
    // Slot 0: the infinity a prefix always includes (NaN triangles have it in both orders);
    // slots 1 to bands: the finite keys; the last slot: the other infinity.
    const float first =
      ascending ? -std::numeric_limits<float>::infinity() : std::numeric_limits<float>::infinity();
    auto band = [&](float key) -> int
    {
      if (key == first)
        return 0;
      if (std::isinf(key))
        return bands + 1;
      const int b = std::min(bands - 1, static_cast<int>((static_cast<double>(key) - lowest) * scale));
      return 1 + (ascending ? b : bands - 1 - b);
    };
    std::vector<std::size_t> starts(bands + 3, 0);
    std::vector<float> bandKey(bands + 2,
      ascending ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity());
    std::vector<int> bandOf(static_cast<std::size_t>(triangles));
    for (vtkIdType i = 0; i < triangles; ++i)
    {
      const int b = band(keys[i]);
      bandOf[i] = b;
      ++starts[b + 1];
      bandKey[b] = ascending ? std::min(bandKey[b], keys[i]) : std::max(bandKey[b], keys[i]);
    }
    std::partial_sum(starts.begin(), starts.end(), starts.begin());
    std::vector<std::uint32_t> indices(corners.size());
    sorted.resize(static_cast<std::size_t>(triangles));
    for (vtkIdType i = 0; i < triangles; ++i)
    {
      const std::size_t slot = starts[bandOf[i]]++;
      sorted[slot] = bandKey[bandOf[i]];
      std::copy_n(corners.begin() + 3 * i, 3, indices.begin() + 3 * slot);
    }
    return buffer->Upload(indices, vtkOpenGLBufferObject::ElementArrayBuffer);
  };
  if (!upload(this->ByMinimum, minima, true, this->SortedMinima) ||
      !upload(this->ByMaximum, maxima, false, this->SortedMaxima))
  {
    this->SortedMinima.clear();
    this->SortedMaxima.clear();
    return false;
  }
  return true;
}

void vtkISRCutoffMapper::SetClipPlanes(const std::vector<vtkISRClipPlane>& planes)
{
  const std::string problem = vtkISRClipPlane::CheckAll(planes);
  if (!problem.empty())
  {
    vtkErrorMacro(<< "SetClipPlanes: " << problem << "; the planes are not changed");
    return;
  }
  this->SetClipSetting(this->ClipPlanes, planes);
}

void vtkISRCutoffMapper::SetCapClipped(bool cap)
{
  this->SetClipSetting(this->CapClipped, cap);
}

void vtkISRCutoffMapper::SetCapAllowed(bool allowed)
{
  this->SetClipSetting(this->CapAllowed, allowed);
}

void vtkISRCutoffMapper::SetCapFrontFaces(bool front)
{
  this->SetClipSetting(this->CapFrontFaces, front);
}

void vtkISRCutoffMapper::SetCapColor(const std::array<double, 3>& color)
{
  this->SetClipSetting(this->CapColor, color);
}

void vtkISRCutoffMapper::SetCapMask(vtkISRCapMask* mask, int group)
{
  this->SetClipSetting(this->CapMask, vtkSmartPointer<vtkISRCapMask>(mask));
  this->SetClipSetting(this->CapGroup, group);
}

bool vtkISRCutoffMapper::InCapGroup(vtkActor* actor) const
{
  return !this->ClipPlanes.empty() && this->CapClipped && this->CapAllowed &&
         actor->GetProperty()->GetRepresentation() == VTK_SURFACE;
}

bool vtkISRCutoffMapper::CapsFor(vtkActor* actor) const
{
  return this->InCapGroup(actor) && actor->GetProperty()->GetOpacity() >= 1.0;
}

bool vtkISRCutoffMapper::MaskedIn(vtkRenderer* renderer) const
{
  return this->CapMask && this->CapMask->GetRenderer() == renderer && this->CapGroup >= 0 &&
         this->CapGroup < vtkISRCapMask::MaximumGroups;
}

void vtkISRCutoffMapper::UpdateClipState(vtkRenderer* renderer, vtkActor* actor)
{
  const bool clip = !this->ClipPlanes.empty();
  const bool cap = this->CapsFor(actor);
  const bool masked = cap && this->MaskedIn(renderer);
  if (clip != this->ClipWanted || cap != this->CapsWanted || masked != this->MaskWanted)
  {
    this->ClipWanted = clip;
    this->CapsWanted = cap;
    this->MaskWanted = masked;
    this->ClipShaderTime.Modified();
  }
}

void vtkISRCutoffMapper::PrepareCapMask(vtkRenderer* renderer, vtkActor* actor)
{
  if (this->CapsFor(actor) && this->MaskedIn(renderer))
    this->CapMask->Prepare(renderer);
}

bool vtkISRCutoffMapper::DrawIntoCapMask(vtkRenderer* renderer, vtkActor* actor, vtkShaderProgram* program)
{
  // A translucent surface draws no cap but still bounds its group's volume.
  if (!this->InCapGroup(actor) || !this->MaskedIn(renderer) || !this->GetInput())
    return false;
  // VTK's render of the piece without its draw: the buffers this render's draw of the actor
  // will use (a new time step's mesh included), registered with the window as any draw's are.
  this->PreparingCapMask = true;
  this->RenderPiece(renderer, actor);
  this->PreparingCapMask = false;
  if (!this->CurrentInput || !this->CurrentInput->GetPoints() || this->CurrentInput->GetNumberOfPolys() == 0)
    return false;
  static_cast<vtkOpenGLRenderWindow*>(renderer->GetRenderWindow())
    ->GetShaderCache()
    ->ReadyShaderProgram(program);
  vtkOpenGLVertexBufferObject* positions = this->VBOs->GetVBO("vertexMC");
  vtkOpenGLIndexBufferObject* triangles = this->Primitives[PrimitiveTris].IBO;
  if (!positions || triangles->IndexCount == 0)
    return false;

  // The matrices of SetCameraShaderParameters: the buffer's shift and scale, the actor's matrix.
  auto* camera = static_cast<vtkOpenGLCamera*>(renderer->GetActiveCamera());
  vtkMatrix4x4 *worldToView, *viewToDisplay, *worldToDisplay;
  vtkMatrix3x3* normals;
  camera->GetKeyMatrices(renderer, worldToView, normals, viewToDisplay, worldToDisplay);
  vtkNew<vtkMatrix4x4> toWorld, toView, toDisplay;
  if (positions->GetCoordShiftAndScaleEnabled())
    toWorld->DeepCopy(this->VBOShiftScale);
  if (!actor->GetIsIdentity())
  {
    vtkMatrix4x4* modelToWorld;
    vtkMatrix3x3* actorNormals;
    static_cast<vtkOpenGLActor*>(actor)->GetKeyMatrices(modelToWorld, actorNormals);
    vtkMatrix4x4::Multiply4x4(toWorld, modelToWorld, toWorld);
  }
  vtkMatrix4x4::Multiply4x4(toWorld, worldToView, toView);
  vtkMatrix4x4::Multiply4x4(toWorld, worldToDisplay, toDisplay);
  program->SetUniformMatrix("MCVCMatrix", toView);
  program->SetUniformMatrix("MCDCMatrix", toDisplay);
  vtkISRClipShader::SetPlaneUniforms(program, renderer, actor, this->ClipPlanes);
  program->SetUniformi("isrCapGroup", this->CapGroup);

  if (this->CapMaskProgram != static_cast<int>(program->GetHandle()))
  {
    this->CapMaskArrays->ShaderProgramChanged();
    this->CapMaskProgram = static_cast<int>(program->GetHandle());
  }
  this->CapMaskArrays->Bind();
  this->CapMaskArrays->AddAttributeArray(program, positions, "vertexMC", 0, false);
  triangles->Bind();
  glDrawRangeElements(GL_TRIANGLES, 0, static_cast<GLuint>(positions->GetNumberOfTuples() - 1),
    static_cast<GLsizei>(triangles->IndexCount), GL_UNSIGNED_INT, nullptr);
  triangles->Release();
  this->CapMaskArrays->Release();
  return true;
}

void vtkISRCutoffMapper::ReplaceShaderValues(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* renderer, vtkActor* actor)
{
  std::string fragment = shaders[vtkShader::Fragment]->GetSource();
  vtkISRClipShader::InsertTags(fragment);
  shaders[vtkShader::Fragment]->SetSource(fragment);
  this->Superclass::ReplaceShaderValues(shaders, renderer, actor);
  fragment = shaders[vtkShader::Fragment]->GetSource();
  vtkISRClipShader::ResolveSurfaceDepth(fragment);
  shaders[vtkShader::Fragment]->SetSource(fragment);
}

void vtkISRCutoffMapper::ReplaceShaderPositionVC(
  std::map<vtkShader::Type, vtkShader*> shaders, vtkRenderer* renderer, vtkActor* actor)
{
  this->Superclass::ReplaceShaderPositionVC(shaders, renderer, actor);
  // Here, not after all replacements: the passes' own replacements that follow (the cutoff
  // layers') must see whether the shader writes its depth.
  std::string fragment = shaders[vtkShader::Fragment]->GetSource();
  this->CapsCompiled =
    vtkISRClipShader::ResolveTags(fragment, this->ClipWanted, this->CapsWanted, this->MaskWanted);
  shaders[vtkShader::Fragment]->SetSource(fragment);
}

bool vtkISRCutoffMapper::GetNeedToRebuildShaders(
  vtkOpenGLHelper& cellBO, vtkRenderer* renderer, vtkActor* actor)
{
  const bool rebuild = this->Superclass::GetNeedToRebuildShaders(cellBO, renderer, actor);
  return rebuild || cellBO.ShaderSourceTime < this->ClipShaderTime;
}

void vtkISRCutoffMapper::SetCameraShaderParameters(
  vtkOpenGLHelper& cellBO, vtkRenderer* renderer, vtkActor* actor)
{
  this->Superclass::SetCameraShaderParameters(cellBO, renderer, actor);
  vtkISRClipShader::SetUniforms(cellBO.Program, renderer, actor, this->ClipPlanes, this->CapFrontFaces,
    this->CapColor ? this->CapColor->data() : nullptr);
  if (this->CapMask)
    this->CapMask->SetUniforms(cellBO.Program, this->CapMaskApplies, this->CapGroup);
}

void vtkISRCutoffMapper::RenderPieceDraw(vtkRenderer* renderer, vtkActor* actor)
{
  if (this->PreparingCapMask)
    return;
  this->UpdateClipState(renderer, actor);
  // Before VTK's draw binds its program: building the mask draws with another.
  this->CapMaskApplies = this->MaskWanted && this->CapMask->Prepare(renderer);
  this->DrawPiece(renderer, actor);
  if (this->MaskWanted)
    this->CapMask->FinishDraw();
}

void vtkISRCutoffMapper::DrawPiece(vtkRenderer* renderer, vtkActor* actor)
{
  float low = 0, high = 0;
  vtkDataArray* values = this->CulledValues(renderer, actor, low, high);
  vtkOpenGLIndexBufferObject* own = this->Primitives[PrimitiveTris].IBO;
  if (!values && !this->SortedMinima.empty() && !vtkISRColorMapping::GetCutoff(actor, low, high))
  {
    // No cutoff any more: the sorted copies' GPU memory goes back.
    this->ReleaseOrders();
  }
  if (values)
  {
    // A piece shown only briefly (scrubbing through time steps) is not worth the build: the
    // orders are built once the same input has been drawn BuildAfterDraws times.
    if (this->CurrentInput != this->SettlingInput)
    {
      this->SettlingInput = this->CurrentInput;
      this->SettlingDraws = 0;
    }
    ++this->SettlingDraws;
    if (this->SettlingDraws < this->BuildAfterDraws && !this->OrdersCurrent(values))
      values = nullptr;
  }
  if (values && !this->OrdersWindow)
    this->OrdersWindow = vtkOpenGLRenderWindow::SafeDownCast(renderer->GetRenderWindow());
  if (!values || !this->UpdateOrders(values))
  {
    this->LastDrawnTriangles = static_cast<vtkIdType>(own->IndexCount / 3);
    this->Superclass::RenderPieceDraw(renderer, actor);
    return;
  }
  // Visible fragments need minimum <= high and maximum >= low: each sorted copy has the
  // triangles meeting one of the two as a prefix.
  const std::size_t byMinimum = std::partition_point(this->SortedMinima.begin(), this->SortedMinima.end(),
                                  [high](float key) { return key <= high; }) -
                                this->SortedMinima.begin();
  const std::size_t byMaximum = std::partition_point(this->SortedMaxima.begin(), this->SortedMaxima.end(),
                                  [low](float key) { return key >= low; }) -
                                this->SortedMaxima.begin();
  // Drawn in bands, a triangle costs more than in mesh order (less vertex reuse): when a cutoff
  // hides little, VTK's own buffer with the discard alone is the faster frame.
  if (static_cast<double>(std::min(byMinimum, byMaximum)) >
      this->MaximumCulledFraction * static_cast<double>(this->SortedMinima.size()))
  {
    this->LastDrawnTriangles = static_cast<vtkIdType>(own->IndexCount / 3);
    this->Superclass::RenderPieceDraw(renderer, actor);
    return;
  }
  vtkOpenGLIndexBufferObject* chosen = byMinimum <= byMaximum ? this->ByMinimum : this->ByMaximum;
  chosen->IndexCount = 3 * std::min(byMinimum, byMaximum);
  this->LastDrawnTriangles = static_cast<vtkIdType>(chosen->IndexCount / 3);
  // VTK draws Primitives[PrimitiveTris].IBO's first IndexCount indices: the prefix, for this draw.
  this->Primitives[PrimitiveTris].IBO = chosen;
  this->Superclass::RenderPieceDraw(renderer, actor);
  this->Primitives[PrimitiveTris].IBO = own;
}

void vtkISRCutoffMapper::ReleaseGraphicsResources(vtkWindow* window)
{
  this->ReleaseOrders();
  this->CapMaskArrays->ReleaseGraphicsResources();
  this->CapMaskProgram = 0;
  if (this->CapMask)
    this->CapMask->ReleaseGraphicsResources(window);
  this->Superclass::ReleaseGraphicsResources(window);
}

void vtkISRCutoffMapper::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "CullCutOffTriangles: " << this->CullCutOffTriangles << "\n";
  os << indent << "Bands: " << this->Bands << ", MaximumCulledFraction: " << this->MaximumCulledFraction
     << ", BuildAfterDraws: " << this->BuildAfterDraws << "\n";
  os << indent << "LastDrawnTriangles: " << this->LastDrawnTriangles << "\n";
  os << indent << "ClipPlanes: " << this->ClipPlanes.size() << ", CapClipped: " << this->CapClipped << "\n";
}
