#include "vtkISRZeroCopy.h"

#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkInformation.h"
#include "vtkInformationInformationVectorKey.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkTypeInt32Array.h"

#include <mutex>
#include <stdexcept>
#include <unordered_map>

namespace
{
struct LentPointers
{
  std::mutex Mutex;
  std::unordered_multimap<const void*, std::shared_ptr<const void>> Owners;
};

LentPointers& Registry()
{
  // Never destroyed: VTK arrays in static objects may be freed after main returns.
  static LentPointers* registry = new LentPointers;
  return *registry;
}

void Lend(const void* pointer, const std::shared_ptr<const void>& owner)
{
  LentPointers& registry = Registry();
  std::lock_guard<std::mutex> lock(registry.Mutex);
  registry.Owners.emplace(pointer, owner);
}

void GiveBack(void* pointer)
{
  std::shared_ptr<const void> owner;
  {
    LentPointers& registry = Registry();
    std::lock_guard<std::mutex> lock(registry.Mutex);
    auto it = registry.Owners.find(pointer);
    if (it == registry.Owners.end())
    {
      return;
    }
    owner = std::move(it->second);
    registry.Owners.erase(it);
  }
  // `owner` is released here, outside the lock: unmapping can take a while.
}

template<typename ArrayT, typename ValueT>
void LendTo(ArrayT* array, const std::shared_ptr<const void>& owner, const ValueT* data, std::uint64_t count)
{
  if (count == 0)
  {
    return;
  }
  Lend(data, owner);
  array->SetArray(const_cast<ValueT*>(data), static_cast<vtkIdType>(count), 0,
    vtkAbstractArray::VTK_DATA_ARRAY_USER_DEFINED);
  array->SetArrayFreeFunction(&GiveBack);
}

/// Stores the ranges the file's Open() found as the array's cached ranges (the keys
/// vtkDataArray::GetRange and GetFiniteRange answer from), so nobody scans the array for them.
void SetKnownRanges(vtkFloatArray* array, const vtkISRBinFile& file, std::uint32_t slot)
{
  const vtkISRBinFile::ArrayRanges& ranges = file.GetRanges(slot);
  if (!ranges.Known || ranges.Components != array->GetNumberOfComponents())
  {
    return;
  }
  vtkInformation* info = array->GetInformation();
  for (vtkInformationInformationVectorKey* key :
    { vtkDataArray::PER_COMPONENT(), vtkDataArray::PER_FINITE_COMPONENT() })
  {
    vtkNew<vtkInformationVector> components;
    components->SetNumberOfInformationObjects(ranges.Components);
    for (int c = 0; c < ranges.Components; ++c)
    {
      components->GetInformationObject(c)->Set(vtkDataArray::COMPONENT_RANGE(), ranges.Component[c], 2);
    }
    info->Set(key, components);
  }
  if (ranges.Components > 1)
  {
    info->Set(vtkDataArray::L2_NORM_RANGE(), ranges.Magnitude, 2);
    info->Set(vtkDataArray::L2_NORM_FINITE_RANGE(), ranges.Magnitude, 2);
  }
}

/// A growing table of step * i, shared by every file: triangle offsets 0, 3, 6, ... are the same
/// for every mesh, and so are the offsets and points 0, 1, 2, ... of agents' vertex cells.
template<int Step>
std::shared_ptr<const std::vector<std::int32_t>> SharedTable(std::uint64_t entries)
{
  static std::mutex mutex;
  static std::shared_ptr<const std::vector<std::int32_t>> table;
  std::lock_guard<std::mutex> lock(mutex);
  if (!table || table->size() < entries)
  {
    auto grown = std::make_shared<std::vector<std::int32_t>>(std::max<std::uint64_t>(entries, 1024));
    for (std::size_t i = 0; i < grown->size(); ++i)
    {
      (*grown)[i] = static_cast<std::int32_t>(Step * i);
    }
    table = std::move(grown);
  }
  return table;
}

std::shared_ptr<const std::vector<std::int32_t>> TriangleOffsets(std::uint64_t triangles)
{
  return SharedTable<3>(triangles + 1);
}

std::shared_ptr<const std::vector<std::int32_t>> CountingTable(std::uint64_t entries)
{
  return SharedTable<1>(entries);
}
}

vtkSmartPointer<vtkFloatArray> vtkISRZeroCopy::WrapFloats(const std::shared_ptr<const void>& owner,
  const float* data, std::uint64_t tuples, int components, const char* name)
{
  auto array = vtkSmartPointer<vtkFloatArray>::New();
  array->SetNumberOfComponents(components);
  LendTo(array.Get(), owner, data, tuples * static_cast<std::uint64_t>(components));
  array->SetName(name);
  return array;
}

vtkSmartPointer<vtkTypeInt32Array> vtkISRZeroCopy::WrapInt32(
  const std::shared_ptr<const void>& owner, const std::int32_t* data, std::uint64_t count)
{
  auto array = vtkSmartPointer<vtkTypeInt32Array>::New();
  LendTo(array.Get(), owner, data, count);
  return array;
}

vtkSmartPointer<vtkFloatArray> vtkISRZeroCopy::MakeAttributeArray(
  const std::shared_ptr<vtkISRBinFile>& attribute)
{
  const std::string name = attribute->GetAttributeName();
  auto values =
    WrapFloats(attribute->GetMapping(), attribute->GetValues(), attribute->GetVertexCount(), 1, name.c_str());
  SetKnownRanges(values, *attribute, vtkISRBinFormat::SlotValues);
  return values;
}

vtkSmartPointer<vtkPolyData> vtkISRZeroCopy::MakePolyData(
  const std::shared_ptr<vtkISRBinFile>& mesh, const std::vector<std::shared_ptr<vtkISRBinFile>>& attributes)
{
  if (!mesh->IsMesh())
  {
    throw std::runtime_error(mesh->GetPath() +
                             ": kind: " + vtkISRBinFormat::KindName(mesh->GetHeader().Kind) +
                             ", where a mesh was expected");
  }
  const std::uint64_t vertices = mesh->GetVertexCount();
  const std::uint64_t triangles = mesh->GetTriangleCount();
  const auto& mapping = mesh->GetMapping();

  auto positions = WrapFloats(mapping, mesh->GetPositions(), vertices, 3, "Points");
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(positions);
  // After SetData, which resets the array's cached ranges.
  SetKnownRanges(positions, *mesh, vtkISRBinFormat::SlotPositions);

  auto offsetsTable = TriangleOffsets(triangles);
  auto offsets = WrapInt32(offsetsTable, offsetsTable->data(), triangles + 1);
  auto connectivity = WrapInt32(
    mesh->GetIndicesOwner(), reinterpret_cast<const std::int32_t*>(mesh->GetIndices()), triangles * 3);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, connectivity);

  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(points);
  output->SetPolys(polys);
  auto normals = WrapFloats(mapping, mesh->GetNormals(), vertices, 3, "Normals");
  SetKnownRanges(normals, *mesh, vtkISRBinFormat::SlotNormals);
  output->GetPointData()->SetNormals(normals);

  for (const auto& attribute : attributes)
  {
    if (!attribute->IsAttribute())
    {
      throw std::runtime_error(attribute->GetPath() + ": kind: a mesh file where an attribute was expected");
    }
    if (attribute->GetVertexCount() != vertices)
    {
      throw std::runtime_error(
        attribute->GetPath() + ": vertex count: " + std::to_string(attribute->GetVertexCount()) +
        " values for a mesh of " + std::to_string(vertices) + " vertices (" + mesh->GetPath() + ")");
    }
    output->GetPointData()->AddArray(MakeAttributeArray(attribute));
  }
  return output;
}

vtkSmartPointer<vtkPolyData> vtkISRZeroCopy::MakeAgentsPolyData(
  const std::shared_ptr<vtkISRBinFile>& agents, const std::vector<std::shared_ptr<vtkISRBinFile>>& attributes)
{
  if (!agents->IsAgents())
  {
    throw std::runtime_error(agents->GetPath() +
                             ": kind: " + vtkISRBinFormat::KindName(agents->GetHeader().Kind) +
                             ", where agents were expected");
  }
  const std::uint64_t count = agents->GetVertexCount();
  const auto& mapping = agents->GetMapping();
  auto centers = WrapFloats(mapping, agents->GetPositions(), count, 3, "Points");
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(centers);
  SetKnownRanges(centers, *agents, vtkISRBinFormat::SlotPositions);
  // A vertex cell per agent (what ParaView draws points by), over one shared table 0, 1, 2, ...:
  // offset i is i and so is the point of cell i. The table is shared by every agents dataset:
  // its cells must not be edited in place (VTK's filters make new cell arrays).
  auto identity = CountingTable(count + 1);
  auto vertices = vtkSmartPointer<vtkCellArray>::New();
  vertices->SetData(
    WrapInt32(identity, identity->data(), count + 1), WrapInt32(identity, identity->data(), count));
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(points);
  output->SetVerts(vertices);
  auto radii = WrapFloats(mapping, agents->GetValues(), count, 1, "radius");
  SetKnownRanges(radii, *agents, vtkISRBinFormat::SlotValues);
  output->GetPointData()->AddArray(radii);
  for (const auto& attribute : attributes)
  {
    // The radii are validated above 0 on open; an attribute may not stand in for them.
    if (attribute->IsAttribute() && attribute->GetAttributeName() == "radius")
      throw std::runtime_error(attribute->GetPath() + ": attribute name: \"radius\" is the agents' radii (" +
                               agents->GetPath() + "), not an attribute");
    if (!attribute->IsAttribute() || attribute->GetVertexCount() != count)
    {
      throw std::runtime_error(
        attribute->GetPath() + ": " +
        (attribute->IsAttribute()
            ? "vertex count: " + std::to_string(attribute->GetVertexCount()) + " values for " +
                std::to_string(count) + " agents (" + agents->GetPath() + ")"
            : std::string("kind: not an attribute file")));
    }
    output->GetPointData()->AddArray(MakeAttributeArray(attribute));
  }
  return output;
}

vtkSmartPointer<vtkPolyData> vtkISRZeroCopy::MakePolyDataSlice(
  vtkPolyData* whole, const std::shared_ptr<vtkISRBinFile>& mesh, std::uint64_t first, std::uint64_t count)
{
  const std::uint64_t triangles = mesh->GetTriangleCount();
  if (first > triangles || count > triangles - first || !whole ||
      static_cast<std::uint64_t>(whole->GetNumberOfPoints()) != mesh->GetVertexCount())
  {
    throw std::runtime_error(mesh->GetPath() + ": triangle range " + std::to_string(first) + "+" +
                             std::to_string(count) + " outside the mesh's " + std::to_string(triangles) +
                             " triangles");
  }
  auto offsetsTable = TriangleOffsets(count);
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(WrapInt32(offsetsTable, offsetsTable->data(), count + 1),
    WrapInt32(mesh->GetIndicesOwner(), reinterpret_cast<const std::int32_t*>(mesh->GetIndices()) + 3 * first,
      3 * count));
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(whole->GetPoints());
  output->GetPointData()->ShallowCopy(whole->GetPointData());
  output->SetPolys(polys);
  return output;
}

vtkSmartPointer<vtkPolyData> vtkISRZeroCopy::MakePolyDataSubset(const std::shared_ptr<vtkISRBinFile>& mesh,
  const std::vector<std::shared_ptr<vtkISRBinFile>>& attributes, std::uint64_t first, std::uint64_t count)
{
  const std::uint64_t triangles = mesh->GetTriangleCount();
  if (first > triangles || count > triangles - first)
  {
    throw std::runtime_error(mesh->GetPath() + ": triangle range " + std::to_string(first) + "+" +
                             std::to_string(count) + " outside the mesh's " + std::to_string(triangles) +
                             " triangles");
  }
  for (const auto& attribute : attributes)
  {
    if (attribute->GetVertexCount() != mesh->GetVertexCount())
    {
      throw std::runtime_error(attribute->GetPath() +
                               ": vertex count: " + std::to_string(attribute->GetVertexCount()) +
                               " values for a mesh of " + std::to_string(mesh->GetVertexCount()) +
                               " vertices (" + mesh->GetPath() + ")");
    }
  }
  const std::uint32_t* indices = mesh->GetIndices() + 3 * first;
  std::vector<std::int32_t> remap(mesh->GetVertexCount(), -1);
  std::vector<std::uint32_t> used;
  auto connectivity = vtkSmartPointer<vtkTypeInt32Array>::New();
  connectivity->SetNumberOfValues(static_cast<vtkIdType>(3 * count));
  for (std::uint64_t i = 0; i < 3 * count; ++i)
  {
    std::int32_t& id = remap[indices[i]];
    if (id < 0)
    {
      id = static_cast<std::int32_t>(used.size());
      used.push_back(indices[i]);
    }
    connectivity->SetValue(static_cast<vtkIdType>(i), id);
  }
  auto offsets = vtkSmartPointer<vtkTypeInt32Array>::New();
  offsets->SetNumberOfValues(static_cast<vtkIdType>(count + 1));
  for (std::uint64_t i = 0; i <= count; ++i)
    offsets->SetValue(static_cast<vtkIdType>(i), static_cast<std::int32_t>(3 * i));

  auto gather = [&](const float* source, int components, const char* name)
  {
    auto array = vtkSmartPointer<vtkFloatArray>::New();
    array->SetNumberOfComponents(components);
    array->SetNumberOfTuples(static_cast<vtkIdType>(used.size()));
    array->SetName(name);
    float* target = array->GetPointer(0);
    for (std::size_t i = 0; i < used.size(); ++i)
      for (int c = 0; c < components; ++c)
        target[components * i + c] = source[static_cast<std::size_t>(components) * used[i] + c];
    return array;
  };
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetData(gather(mesh->GetPositions(), 3, "Points"));
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  polys->SetData(offsets, connectivity);
  auto output = vtkSmartPointer<vtkPolyData>::New();
  output->SetPoints(points);
  output->SetPolys(polys);
  output->GetPointData()->SetNormals(gather(mesh->GetNormals(), 3, "Normals"));
  for (const auto& attribute : attributes)
  {
    const std::string name = attribute->GetAttributeName();
    output->GetPointData()->AddArray(gather(attribute->GetValues(), 1, name.c_str()));
  }
  return output;
}

std::size_t vtkISRZeroCopy::GetLentCount()
{
  LentPointers& registry = Registry();
  std::lock_guard<std::mutex> lock(registry.Mutex);
  return registry.Owners.size();
}
