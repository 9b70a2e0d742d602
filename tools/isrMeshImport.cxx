#include "isrMeshImport.h"

#include "vtkISRErrorCollector.h"
#include "vtkISRVertexClustering.h"

#include "vtkCallbackCommand.h"
#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkCellDataToPointData.h"
#include "vtkCellTypes.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkGenericDataObjectReader.h"
#include "vtkImageData.h"
#include "vtkOBJReader.h"
#include "vtkPLYReader.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkRectilinearGrid.h"
#include "vtkSTLReader.h"
#include "vtkStructuredGrid.h"
#include "vtkTriangleFilter.h"
#include "vtkUnstructuredGrid.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"
#include "vtkXMLGenericDataObjectReader.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <stdexcept>

namespace
{
std::string Lowercase(std::string s)
{
  std::transform(
    s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// The first error `object` or anything it uses reported on this thread while `run` ran:
/// VTK's own words for the cause, one line, without its preamble (vtkISRErrorCollector).
template<typename Run>
std::string FirstError(vtkObject* object, Run run)
{
  vtkISRErrorCollector errors;
  errors.Observe(object);
  {
    vtkISRErrorCollector::CaptureThread capture(errors);
    run();
  }
  errors.ForgetAll();
  return errors.Empty() ? std::string() : errors.GetMessages().front();
}

vtkSmartPointer<vtkAlgorithm> MakeReader(const std::string& path)
{
  const std::string ext = Lowercase(std::filesystem::path(path).extension().string());
  if (ext == ".vtp" || ext == ".vtu" || ext == ".vts" || ext == ".vtr" || ext == ".vti")
  {
    auto reader = vtkSmartPointer<vtkXMLGenericDataObjectReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (ext == ".vtk")
  {
    auto reader = vtkSmartPointer<vtkGenericDataObjectReader>::New();
    reader->SetFileName(path.c_str());
    reader->ReadAllScalarsOn();
    reader->ReadAllVectorsOn();
    reader->ReadAllNormalsOn();
    reader->ReadAllFieldsOn();
    return reader;
  }
  if (ext == ".stl")
  {
    auto reader = vtkSmartPointer<vtkSTLReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (ext == ".ply")
  {
    auto reader = vtkSmartPointer<vtkPLYReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  if (ext == ".obj")
  {
    auto reader = vtkSmartPointer<vtkOBJReader>::New();
    reader->SetFileName(path.c_str());
    return reader;
  }
  throw std::runtime_error(path + ": unsupported extension \"" + ext +
                           "\" (supported: .vtp .vtu .vts .vtr .vti .vtk .stl .ply .obj, and .pvd series)");
}

template<typename Filter>
void Run(Filter* filter, const std::string& path, const char* what)
{
  const std::string error = FirstError(filter, [&] { filter->Update(); });
  if (!error.empty())
    throw std::runtime_error(path + ": " + what + ": " + error);
}

bool IsInternalArray(const char* name)
{
  if (!name)
    return false;
  const std::string n = name;
  return n == "vtkGhostType" || n == "vtkValidPointMask" || n == "vtkOriginalPointIds" ||
         n == "vtkOriginalCellIds" || n == "Normals";
}

std::string Dimensions(const int dims[3])
{
  return std::to_string(dims[0]) + "x" + std::to_string(dims[1]) + "x" + std::to_string(dims[2]);
}

/// Image data and rectilinear grids spanning three dimensions: their surface is a box.
void RefuseBoxVolumes(vtkDataSet* data, const std::string& path)
{
  int dims[3] = { 1, 1, 1 };
  const char* kind = nullptr;
  if (auto* image = vtkImageData::SafeDownCast(data))
  {
    image->GetDimensions(dims);
    kind = "image data";
  }
  else if (auto* grid = vtkRectilinearGrid::SafeDownCast(data))
  {
    grid->GetDimensions(dims);
    kind = "a rectilinear grid";
  }
  if (kind && dims[0] > 1 && dims[1] > 1 && dims[2] > 1)
    throw std::runtime_error(path + ": a volume (" + kind + ", " + Dimensions(dims) +
                             " points): its surface would be its bounding box. Extract a surface "
                             "first (ParaView: Contour or Extract Surface of a threshold; VTK: "
                             "vtkFlyingEdges3D) and convert that");
}

/// Curvilinear and unstructured volume meshes: the outer surface is the shape (a vessel wall
/// meshed for CFD), so it is taken, and said.
void NoteVolumeMeshes(vtkDataSet* data, const std::string& path, isrMeshImport::Notices* notices)
{
  vtkIdType solidCells = 0;
  if (auto* grid = vtkStructuredGrid::SafeDownCast(data))
  {
    int dims[3];
    grid->GetDimensions(dims);
    if (dims[0] > 1 && dims[1] > 1 && dims[2] > 1)
      solidCells = grid->GetNumberOfCells();
  }
  else if (auto* mesh = vtkUnstructuredGrid::SafeDownCast(data))
  {
    for (vtkIdType c = 0; c < mesh->GetNumberOfCells(); ++c)
      solidCells += vtkCellTypes::GetDimension(static_cast<unsigned char>(mesh->GetCellType(c))) == 3;
  }
  if (solidCells > 0 && notices)
    notices->push_back({ "volume", path + ": a volume mesh (" + std::to_string(solidCells) +
                                     " solid cells): its outer surface is converted" });
}

/// Replaces the cell arrays of `data` by point arrays holding, at each point, the mean over the
/// cells that use it (vtkCellDataToPointData). A name a point array already has gets "_cells".
void CellDataToPointData(vtkDataSet* data, const std::string& path, isrMeshImport::Notices* notices)
{
  vtkCellData* cells = data->GetCellData();
  vtkSmartPointer<vtkDataSet> carrier = vtk::TakeSmartPointer(data->NewInstance());
  carrier->CopyStructure(data);
  std::string names;
  for (int a = 0; a < cells->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = cells->GetArray(a);
    if (!array || array == cells->GetNormals() || !array->GetName() || IsInternalArray(array->GetName()))
      continue;
    vtkSmartPointer<vtkDataArray> copy = vtk::TakeSmartPointer(array->NewInstance());
    copy->ShallowCopy(array);
    std::string name = array->GetName();
    if (data->GetPointData()->GetAbstractArray(name.c_str()))
      name += "_cells";
    copy->SetName(name.c_str());
    carrier->GetCellData()->AddArray(copy);
    names += (names.empty() ? "" : ", ") + name;
  }
  if (names.empty())
    return;
  vtkNew<vtkCellDataToPointData> convert;
  convert->SetInputData(carrier);
  convert->PassCellDataOff();
  Run(convert.Get(), path, "cell data to point data");
  vtkPointData* converted = convert->GetOutput()->GetPointData();
  for (int a = 0; a < converted->GetNumberOfArrays(); ++a)
    data->GetPointData()->AddArray(converted->GetArray(a));
  cells->Initialize();
  if (notices)
    notices->push_back({ "cell-data", path +
                                        ": cell data converted to point data (each point takes the mean "
                                        "of its cells): " +
                                        names + ". --cell-data skip leaves them out" });
}

/// NaN or infinite values in an attribute: an error saying how many and where the first is,
/// or (with a replacement) a notice saying the same.
void HandleNonFinite(vtkPolyData* surface, const std::string& source, const std::string& attribute,
  vtkIdType count, vtkIdType first, const isrMeshImport::ImportOptions& options,
  isrMeshImport::Notices* notices)
{
  double p[3];
  surface->GetPoint(first, p);
  char where[160];
  std::snprintf(where, sizeof(where), "the first at point %lld (%.6g, %.6g, %.6g)",
    static_cast<long long>(first), p[0], p[1], p[2]);
  const std::string what = source + ": attribute \"" + attribute + "\" has " + std::to_string(count) +
                           " of " + std::to_string(surface->GetNumberOfPoints()) +
                           " values NaN or infinite, " + where;
  if (!options.ReplaceNonFinite)
    throw std::runtime_error(what + " (--nan VALUE replaces them)");
  if (notices)
  {
    char replacement[64];
    std::snprintf(replacement, sizeof(replacement), "%g", options.NonFiniteReplacement);
    notices->push_back({ "nan:" + attribute, what + ": replaced by " + replacement });
  }
}

}

std::string isrMeshImport::SanitizeName(const std::string& name)
{
  std::string out;
  for (const char c : name)
  {
    const bool bad = c == '/' || c == '\\' || c == '{' || c == '}' || c == '.' || c == ' ' ||
                     static_cast<unsigned char>(c) < 0x20;
    out += bad ? '_' : c;
  }
  if (out.size() > 63)
    out.resize(63);
  if (out.empty())
    out = "attribute";
  if (out == "proxy") // would collide with the proxy mesh's file name
    out = "proxy_";
  return out;
}

vtkSmartPointer<vtkPolyData> isrMeshImport::ReadSurface(
  const std::string& path, const ImportOptions& options, Notices* notices)
{
  if (!std::filesystem::is_regular_file(path))
    throw std::runtime_error(path + ": no such file");
  auto reader = MakeReader(path);
  const std::string error = FirstError(reader, [&] { reader->Update(); });
  if (!error.empty())
    throw std::runtime_error(path + ": cannot read: " + error);
  vtkDataObject* data = reader->GetOutputDataObject(0);
  auto* dataSet = vtkDataSet::SafeDownCast(data);
  if (!dataSet)
    throw std::runtime_error(path + ": not a single data set (multiblock data: convert each block)");
  if (dataSet->GetNumberOfPoints() == 0)
    throw std::runtime_error(path + ": the file holds no points");
  RefuseBoxVolumes(dataSet, path);
  NoteVolumeMeshes(dataSet, path, notices);
  if (options.CellDataToPoints)
    CellDataToPointData(dataSet, path, notices);
  else
    dataSet->GetCellData()->Initialize();

  vtkSmartPointer<vtkPolyData> surface = vtkPolyData::SafeDownCast(dataSet);
  if (!surface)
  {
    vtkNew<vtkDataSetSurfaceFilter> extract;
    extract->SetInputData(dataSet);
    Run(extract.Get(), path, "surface extraction");
    surface = extract->GetOutput();
  }
  vtkNew<vtkTriangleFilter> triangulate;
  triangulate->SetInputData(surface);
  triangulate->PassVertsOff();
  triangulate->PassLinesOff();
  Run(triangulate.Get(), path, "triangulation");
  vtkSmartPointer<vtkPolyData> triangles = triangulate->GetOutput();
  if (triangles->GetNumberOfPolys() == 0)
    throw std::runtime_error(path + ": no surface triangles (lines or points only)");

  vtkDataArray* normals = triangles->GetPointData()->GetNormals();
  if (normals && normals->GetNumberOfComponents() == 3)
  {
    return triangles;
  }
  vtkNew<vtkPolyDataNormals> computeNormals;
  computeNormals->SetInputData(triangles);
  computeNormals->SplittingOff();
  computeNormals->ConsistencyOn();
  computeNormals->ComputePointNormalsOn();
  computeNormals->ComputeCellNormalsOff();
  Run(computeNormals.Get(), path, "normal computation");
  return computeNormals->GetOutput();
}

isrMeshImport::ImportedMesh isrMeshImport::ToBuffers(
  vtkPolyData* surface, const std::string& source, const ImportOptions& options, Notices* notices)
{
  ImportedMesh out;
  const vtkIdType n = surface->GetNumberOfPoints();
  if (n > static_cast<vtkIdType>(vtkISRBinFormat::MaxVertexCount))
    throw std::runtime_error(source + ": too many vertices for a BIN file");
  out.Mesh.Positions.resize(3 * static_cast<std::size_t>(n));
  out.Mesh.Normals.resize(3 * static_cast<std::size_t>(n));
  vtkDataArray* normals = surface->GetPointData()->GetNormals();
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3], nrm[3] = { 0, 0, 1 };
    surface->GetPoint(i, p);
    if (normals)
      normals->GetTuple(i, nrm);
    const double length = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
    for (int c = 0; c < 3; ++c)
    {
      if (!std::isfinite(p[c]))
        throw std::runtime_error(source + ": point " + std::to_string(i) + " has a non-finite coordinate");
      out.Mesh.Positions[3 * i + c] = static_cast<float>(p[c]);
      out.Mesh.Normals[3 * i + c] =
        length > 0 && std::isfinite(length) ? static_cast<float>(nrm[c] / length) : (c == 2 ? 1.0f : 0.0f);
    }
  }
  vtkCellArray* polys = surface->GetPolys();
  out.Mesh.Indices.reserve(3 * static_cast<std::size_t>(polys->GetNumberOfCells()));
  auto it = vtk::TakeSmartPointer(polys->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType size;
    const vtkIdType* ids;
    it->GetCurrentCell(size, ids);
    if (size != 3)
      continue; // the triangle filter leaves none, but never write a wrong topology
    for (int k = 0; k < 3; ++k)
      out.Mesh.Indices.push_back(static_cast<std::uint32_t>(ids[k]));
  }

  vtkPointData* pd = surface->GetPointData();
  for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = pd->GetArray(a);
    if (!array || array == normals || IsInternalArray(array->GetName()))
      continue;
    const std::string base = SanitizeName(array->GetName() ? array->GetName() : "array_" + std::to_string(a));
    const int components = array->GetNumberOfComponents();
    auto add = [&](const std::string& name, auto value)
    {
      Attribute attribute;
      attribute.Name = SanitizeName(name);
      attribute.Values.resize(static_cast<std::size_t>(n));
      vtkIdType nonFinite = 0, first = -1;
      for (vtkIdType i = 0; i < n; ++i)
      {
        // Checked after the conversion to float: a double beyond float's range is infinite.
        float v = static_cast<float>(value(i));
        if (!std::isfinite(v))
        {
          first = nonFinite++ == 0 ? i : first;
          v = options.NonFiniteReplacement;
        }
        attribute.Values[static_cast<std::size_t>(i)] = v;
      }
      if (nonFinite > 0)
        HandleNonFinite(surface, source, attribute.Name, nonFinite, first, options, notices);
      out.Attributes.push_back(std::move(attribute));
    };
    if (components == 1)
    {
      add(base, [&](vtkIdType i) { return array->GetComponent(i, 0); });
      continue;
    }
    for (int c = 0; c < components; ++c)
      add(base + "_" + std::to_string(c), [&](vtkIdType i) { return array->GetComponent(i, c); });
    add(base + "_magnitude",
      [&](vtkIdType i)
      {
        double sum = 0;
        for (int c = 0; c < components; ++c)
          sum += array->GetComponent(i, c) * array->GetComponent(i, c);
        return std::sqrt(sum);
      });
  }
  for (std::size_t i = 0; i < out.Attributes.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (out.Attributes[i].Name == out.Attributes[j].Name)
        throw std::runtime_error(
          source + ": two point arrays map to the attribute name \"" + out.Attributes[i].Name + "\"");
  return out;
}

isrMeshImport::ImportedMesh isrMeshImport::MakeProxy(const ImportedMesh& full, double fraction)
{
  // Tiny meshes are their own proxies: reducing them gains nothing and can collapse them.
  if (full.Mesh.GetTriangleCount() < 200 || fraction >= 1.0)
    return full;
  vtkISRVertexClustering::Result reduced = vtkISRVertexClustering::Reduce(full.Mesh, fraction);
  if (reduced.Mesh.GetTriangleCount() == 0)
    return full; // everything fell into one cube: the mesh is its own proxy
  ImportedMesh proxy;
  proxy.Mesh = std::move(reduced.Mesh);
  for (const Attribute& attribute : full.Attributes)
  {
    Attribute mapped{ attribute.Name, {} };
    mapped.Values.reserve(reduced.Sources.size());
    for (const std::uint32_t v : reduced.Sources)
      mapped.Values.push_back(attribute.Values[v]);
    proxy.Attributes.push_back(std::move(mapped));
  }
  return proxy;
}

std::vector<isrMeshImport::CollectionEntry> isrMeshImport::ReadCollection(const std::string& pvdPath)
{
  if (!std::filesystem::is_regular_file(pvdPath))
    throw std::runtime_error(pvdPath + ": no such file");
  vtkNew<vtkXMLDataParser> parser;
  parser->SetFileName(pvdPath.c_str());
  bool parsed = false;
  const std::string error = FirstError(parser, [&] { parsed = parser->Parse() != 0; });
  if (!parsed || !error.empty())
    throw std::runtime_error(pvdPath + ": not a valid XML collection" + (error.empty() ? "" : ": " + error));
  vtkXMLDataElement* root = parser->GetRootElement();
  if (!root || std::string(root->GetName()) != "VTKFile" || !root->GetAttribute("type") ||
      std::string(root->GetAttribute("type")) != "Collection")
    throw std::runtime_error(pvdPath + ": not a VTKFile of type Collection");
  vtkXMLDataElement* collection = root->FindNestedElementWithName("Collection");
  if (!collection)
    throw std::runtime_error(pvdPath + ": no <Collection> element");
  const std::filesystem::path folder = std::filesystem::path(pvdPath).parent_path();
  std::vector<CollectionEntry> entries;
  for (int i = 0; i < collection->GetNumberOfNestedElements(); ++i)
  {
    vtkXMLDataElement* dataSet = collection->GetNestedElement(i);
    if (std::string(dataSet->GetName()) != "DataSet")
      continue;
    const char* file = dataSet->GetAttribute("file");
    if (!file)
      throw std::runtime_error(pvdPath + ": DataSet " + std::to_string(i) + " has no file attribute");
    CollectionEntry entry{ 0.0, 0, (folder / file).lexically_normal().string() };
    double time = 0;
    if (dataSet->GetScalarAttribute("timestep", time))
      entry.Time = time;
    int part = 0;
    if (dataSet->GetScalarAttribute("part", part))
      entry.Part = part;
    if (!std::isfinite(entry.Time))
      throw std::runtime_error(pvdPath + ": DataSet " + std::to_string(i) + " has a non-finite timestep");
    entries.push_back(entry);
  }
  if (entries.empty())
    throw std::runtime_error(pvdPath + ": the collection lists no data sets");
  return entries;
}
