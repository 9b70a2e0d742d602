#include "isrISR3D.h"
#include "isrISR3DCheckpoint.h"

#include "vtkISRErrorCollector.h"

#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkFlyingEdges3D.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticPointLocator.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <regex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace fs = std::filesystem;

namespace
{
/// What a file of a run holds: an output (`<base>_<6 digits>.vtp`, ISR3D's vtkWriter) or a
/// checkpoint (`stage<N>.<base>_<6 digits>.dat`, its AgentContainer::writeFile: one agent a line).
enum class FileKind
{
  Output,
  Checkpoint
};

/// The base name, iteration and kind of a file ISR3D's createFileName named, or false. The
/// checkpoints' neighbour lists (`stage<N>.<base>_nb_<6 digits>.dat`) hold no agents: false.
bool ParseOutputName(const fs::path& path, std::string& base, std::int64_t& iteration, FileKind& kind)
{
  static const std::regex output(R"(^(.+)_([0-9]{6})\.vtp$)");
  static const std::regex checkpoint(R"(^stage[0-9]+\.(.+)_([0-9]{6})\.dat$)");
  std::smatch match;
  const std::string name = path.filename().string();
  if (std::regex_match(name, match, output))
    kind = FileKind::Output;
  else if (std::regex_match(name, match, checkpoint) &&
           !(match[1].length() >= 3 && match[1].str().compare(match[1].length() - 3, 3, "_nb") == 0))
    kind = FileKind::Checkpoint;
  else
    return false;
  base = match[1];
  iteration = std::stoll(match[2]);
  return true;
}

/// The run of these files, or nothing when one of them is not a file of the same run.
std::optional<isrISR3D::Run> RunOfFiles(const std::vector<fs::path>& files)
{
  std::map<std::int64_t, std::string> byIteration;
  isrISR3D::Run run;
  std::set<FileKind> kinds;
  for (const auto& file : files)
  {
    std::string base;
    std::int64_t iteration = 0;
    FileKind kind = FileKind::Output;
    if (!ParseOutputName(file, base, iteration, kind))
      return std::nullopt;
    if (!run.BaseName.empty() && (base != run.BaseName || file.parent_path() != fs::path(run.Folder)))
      return std::nullopt;
    kinds.insert(kind);
    run.BaseName = base;
    run.Folder = file.parent_path().string();
    byIteration[iteration] = file.string();
  }
  if (byIteration.empty())
    return std::nullopt;
  if (kinds.size() > 1)
    throw std::runtime_error(run.Folder + ": give the .vtp outputs or the .dat checkpoints of run \"" +
                             run.BaseName + "\", not both");
  run.Checkpoints = *kinds.begin() == FileKind::Checkpoint;
  for (const auto& [iteration, file] : byIteration)
  {
    run.Iterations.push_back(iteration);
    run.Files.push_back(file);
  }
  return run;
}

/// `smc.dt` of one .ymmsl file (a `key: value` line under `settings:`), 0 when absent.
double TimeStepOf(const fs::path& ymmsl)
{
  std::ifstream in(ymmsl);
  std::string line;
  while (std::getline(in, line))
  {
    const std::size_t start = line.find_first_not_of(" \t");
    if (start == std::string::npos || line.compare(start, 7, "smc.dt:") != 0)
      continue;
    std::istringstream value(line.substr(start + 7));
    value.imbue(std::locale::classic());
    double dt = 0;
    if (!(value >> dt) || !(dt > 0) || !std::isfinite(dt))
      throw std::runtime_error(ymmsl.string() + ": smc.dt is not a positive number");
    return dt;
  }
  return 0.0;
}

/// One output file's agents: centres, radii, types and the other scalar point arrays.
struct Agents
{
  vtkSmartPointer<vtkPolyData> Data;
  vtkDataArray* Radius = nullptr;
  vtkDataArray* Type = nullptr;
};

/// An output (.vtp) as VTK reads it; throws naming the file.
vtkSmartPointer<vtkPolyData> ReadOutput(const std::string& path)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(path.c_str());
  vtkISRErrorCollector errors;
  errors.Observe(reader);
  {
    vtkISRErrorCollector::CaptureThread capture(errors);
    reader->Update();
  }
  errors.ForgetAll();
  if (!errors.Empty())
    throw std::runtime_error(path + ": cannot read: " + errors.GetMessages().front());
  return reader->GetOutput();
}

Agents ReadAgents(const std::string& path)
{
  if (!fs::is_regular_file(path))
    throw std::runtime_error(path + ": no such file");
  Agents agents;
  agents.Data = fs::path(path).extension() == ".dat" ? isrISR3D::ReadCheckpoint(path) : ReadOutput(path);
  vtkPointData* arrays = agents.Data->GetPointData();
  agents.Radius = arrays->GetArray("radius");
  agents.Type = arrays->GetArray("typeId");
  if (!agents.Radius || agents.Radius->GetNumberOfComponents() != 1)
    throw std::runtime_error(path + ": no point array \"radius\" (ISR3D writes the agents' radii there)");
  if (!agents.Type || agents.Type->GetNumberOfComponents() != 1)
    throw std::runtime_error(path + ": no point array \"typeId\" (add typeId to the run's run_vtp_scalars: "
                                    "the agents' types become the scene's elements)");
  for (vtkIdType i = 0; i < agents.Data->GetNumberOfPoints(); ++i)
  {
    const double r = agents.Radius->GetComponent(i, 0);
    double p[3];
    agents.Data->GetPoint(i, p);
    if (!(r > 0) || !std::isfinite(r) || !std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      throw std::runtime_error(
        path + ": agent " + std::to_string(i) +
        " has a radius that is not a positive number or a position that is not finite");
  }
  return agents;
}

/// The grid a type's distance field lives on: spacing relative to the radii, bounds padded so
/// that the surface never touches the border.
struct Grid
{
  double Spacing = 0;
  std::array<double, 3> Origin{};
  std::array<int, 3> Size{};
};

Grid MakeGrid(const Agents& agents, const std::vector<vtkIdType>& members,
  const isrISR3D::SurfaceOptions& options, const std::string& path, const std::string& element,
  isrMeshImport::Notices* notices)
{
  std::vector<double> radii;
  double low[3] = { 1e300, 1e300, 1e300 }, high[3] = { -1e300, -1e300, -1e300 };
  double largest = 0;
  for (const vtkIdType i : members)
  {
    const double r = agents.Radius->GetComponent(i, 0) * options.RadiusScale;
    radii.push_back(r);
    largest = std::max(largest, r);
    double p[3];
    agents.Data->GetPoint(i, p);
    for (int c = 0; c < 3; ++c)
    {
      low[c] = std::min(low[c], p[c]);
      high[c] = std::max(high[c], p[c]);
    }
  }
  std::nth_element(radii.begin(), radii.begin() + radii.size() / 2, radii.end());
  Grid grid;
  grid.Spacing = radii[radii.size() / 2] / options.RadiusScale * options.SpacingOfRadius;
  auto voxels = [&](double h)
  {
    double count = 1;
    for (int c = 0; c < 3; ++c)
      count *= std::ceil((high[c] - low[c] + 2 * largest + 4 * h) / h) + 1;
    return count;
  };
  const double wanted = grid.Spacing;
  while (voxels(grid.Spacing) > static_cast<double>(options.MaxVoxels))
    grid.Spacing *= 1.25;
  if (grid.Spacing != wanted && notices)
    notices->push_back({ "coarse grid " + element,
      path + ": the surface of " + element + " is computed on a grid of spacing " +
        std::to_string(grid.Spacing) + " (wanted " + std::to_string(wanted) + ": more than " +
        std::to_string(options.MaxVoxels) + " voxels)" });
  for (int c = 0; c < 3; ++c)
  {
    grid.Origin[c] = low[c] - largest - 2 * grid.Spacing;
    grid.Size[c] =
      static_cast<int>(std::ceil((high[c] - low[c] + 2 * largest + 4 * grid.Spacing) / grid.Spacing)) + 1;
  }
  return grid;
}

/// Signed distance to the union of the members' scaled spheres (negative inside), exact within
/// two voxels of each sphere and clamped beyond.
vtkSmartPointer<vtkImageData> DistanceField(
  const Agents& agents, const std::vector<vtkIdType>& members, const Grid& grid, double radiusScale)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(grid.Size.data());
  image->SetOrigin(grid.Origin.data());
  image->SetSpacing(grid.Spacing, grid.Spacing, grid.Spacing);
  vtkNew<vtkFloatArray> field;
  field->SetName("distance");
  const vtkIdType count = static_cast<vtkIdType>(grid.Size[0]) * grid.Size[1] * grid.Size[2];
  field->SetNumberOfValues(count);
  const float far = static_cast<float>(2 * grid.Spacing);
  std::fill(field->GetPointer(0), field->GetPointer(0) + count, far);
  float* values = field->GetPointer(0);
  const double h = grid.Spacing;
  for (const vtkIdType i : members)
  {
    const double r = agents.Radius->GetComponent(i, 0) * radiusScale;
    double p[3];
    agents.Data->GetPoint(i, p);
    int from[3], to[3];
    for (int c = 0; c < 3; ++c)
    {
      // Clamped before the conversion: an agent far outside this grid (the lumen's) is no int.
      from[c] = static_cast<int>(std::clamp(
        std::floor((p[c] - r - 2 * h - grid.Origin[c]) / h), 0.0, static_cast<double>(grid.Size[c])));
      to[c] = static_cast<int>(
        std::clamp(std::ceil((p[c] + r + 2 * h - grid.Origin[c]) / h), -1.0, grid.Size[c] - 1.0));
    }
    for (int z = from[2]; z <= to[2]; ++z)
      for (int y = from[1]; y <= to[1]; ++y)
        for (int x = from[0]; x <= to[0]; ++x)
        {
          const double dx = grid.Origin[0] + x * h - p[0], dy = grid.Origin[1] + y * h - p[1],
                       dz = grid.Origin[2] + z * h - p[2];
          const float d = static_cast<float>(std::sqrt(dx * dx + dy * dy + dz * dz) - r);
          float& v = values[(static_cast<vtkIdType>(z) * grid.Size[1] + y) * grid.Size[0] + x];
          v = std::min(v, d);
        }
  }
  image->GetPointData()->SetScalars(field);
  return image;
}

/// The contour of the field with outward normals and, per vertex, the nearest member's values.
/// Whether a scalar of the run is one of these agents' quantities: ISR3D writes NaN for a
/// quantity an agent type does not have (the stent's age), so NaN at every agent of the type
/// means the quantity is not its element's attribute. NaN at some of them is left to the
/// import's rule (an error naming the attribute, or --nan).
bool AppliesTo(vtkDataArray* array, const std::vector<vtkIdType>& members)
{
  for (const vtkIdType i : members)
    for (int c = 0; c < array->GetNumberOfComponents(); ++c)
      if (std::isfinite(array->GetComponent(i, c)))
        return true;
  return false;
}

vtkSmartPointer<vtkPolyData> Contour(
  vtkImageData* field, const Agents& agents, const std::vector<vtkIdType>& members)
{
  // Negated, tissue positive: vtkFlyingEdges3D's normals point towards lower values, so out of
  // the tissue, and its triangles wind with them. No grid value is exactly the contour value
  // (a grid point on a sphere would give coincident points and zero-area triangles).
  float* values = vtkFloatArray::SafeDownCast(field->GetPointData()->GetScalars())->GetPointer(0);
  const vtkIdType count = field->GetNumberOfPoints();
  const float nudge = static_cast<float>(field->GetSpacing()[0] * 1e-4);
  for (vtkIdType i = 0; i < count; ++i)
    values[i] = values[i] == 0.0f ? -nudge : -values[i];
  field->GetPointData()->GetScalars()->Modified();
  vtkNew<vtkFlyingEdges3D> contour;
  contour->SetInputData(field);
  contour->SetValue(0, 0.0);
  contour->ComputeNormalsOn();
  contour->ComputeGradientsOff();
  contour->ComputeScalarsOff();
  contour->Update();
  vtkSmartPointer<vtkPolyData> surface = contour->GetOutput();
  if (surface->GetNumberOfPolys() == 0)
    return surface;

  vtkNew<vtkPoints> centres;
  centres->SetDataTypeToDouble();
  for (const vtkIdType i : members)
    centres->InsertNextPoint(agents.Data->GetPoint(i));
  vtkNew<vtkPolyData> cloud;
  cloud->SetPoints(centres);
  vtkNew<vtkStaticPointLocator> locator;
  locator->SetDataSet(cloud);
  locator->BuildLocator();
  std::vector<vtkIdType> nearest(surface->GetNumberOfPoints());
  for (vtkIdType v = 0; v < surface->GetNumberOfPoints(); ++v)
    nearest[v] = members[locator->FindClosestPoint(surface->GetPoint(v))];
  vtkPointData* from = agents.Data->GetPointData();
  for (int a = 0; a < from->GetNumberOfArrays(); ++a)
  {
    vtkDataArray* array = from->GetArray(a);
    if (!array || !array->GetName() || array == agents.Type || !AppliesTo(array, members))
      continue;
    vtkNew<vtkFloatArray> values;
    values->SetName(array->GetName());
    values->SetNumberOfComponents(array->GetNumberOfComponents());
    values->SetNumberOfTuples(surface->GetNumberOfPoints());
    for (vtkIdType v = 0; v < surface->GetNumberOfPoints(); ++v)
      for (int c = 0; c < array->GetNumberOfComponents(); ++c)
        values->SetComponent(v, c, array->GetComponent(nearest[v], c));
    surface->GetPointData()->AddArray(values);
  }
  return surface;
}

/// The intersection of the tissue with the half-space y >= cut: the cut face is flat.
void KeepAboveCut(vtkImageData* field, const Grid& grid, double cut)
{
  float* values = vtkFloatArray::SafeDownCast(field->GetPointData()->GetScalars())->GetPointer(0);
  for (int z = 0; z < grid.Size[2]; ++z)
    for (int y = 0; y < grid.Size[1]; ++y)
    {
      const float below = static_cast<float>(cut - (grid.Origin[1] + y * grid.Spacing));
      float* row = values + (static_cast<vtkIdType>(z) * grid.Size[1] + y) * grid.Size[0];
      for (int x = 0; x < grid.Size[0]; ++x)
        row[x] = std::max(row[x], below);
    }
}

/// The free lumen as a field negative inside it: the connected free voxels (outside every
/// agent's scaled sphere) reached from the vessel's axis (the centre of each x layer's agents)
/// without leaving the agents' extent along x, so that the fill cannot go round the vessel's
/// open ends to the outside. Its boundary is the tissue's inner surface, at the distance field's
/// zero, and flat at the two ends. False when no axis voxel is free (an occluded vessel).
bool LumenField(vtkImageData* field, const Agents& agents, const Grid& grid)
{
  float* values = vtkFloatArray::SafeDownCast(field->GetPointData()->GetScalars())->GetPointer(0);
  const int nx = grid.Size[0], ny = grid.Size[1], nz = grid.Size[2];
  auto index = [&](int x, int y, int z) { return (static_cast<vtkIdType>(z) * ny + y) * nx + x; };
  std::vector<std::array<double, 3>> layer(nx, { 0.0, 0.0, 0.0 }); // sum of y, sum of z, count
  int first = nx, last = -1;
  for (vtkIdType i = 0; i < agents.Data->GetNumberOfPoints(); ++i)
  {
    double p[3];
    agents.Data->GetPoint(i, p);
    const int x =
      static_cast<int>(std::clamp(std::round((p[0] - grid.Origin[0]) / grid.Spacing), 0.0, nx - 1.0));
    layer[x] = { layer[x][0] + p[1], layer[x][1] + p[2], layer[x][2] + 1 };
    first = std::min(first, x);
    last = std::max(last, x);
  }
  std::vector<unsigned char> lumen(static_cast<std::size_t>(nx) * ny * nz, 0);
  std::vector<vtkIdType> front;
  for (int x = first; x <= last; ++x)
  {
    if (layer[x][2] == 0)
      continue;
    // The layer's centre as a voxel, -1 when it lies off the grid.
    auto voxel = [&](double coordinate, int c, int size)
    {
      const double i = std::round((coordinate - grid.Origin[c]) / grid.Spacing);
      return i >= 0 && i < size ? static_cast<int>(i) : -1;
    };
    const int y = voxel(layer[x][0] / layer[x][2], 1, ny), z = voxel(layer[x][1] / layer[x][2], 2, nz);
    if (y >= 0 && y < ny && z >= 0 && z < nz && values[index(x, y, z)] > 0 && !lumen[index(x, y, z)])
    {
      lumen[index(x, y, z)] = 1;
      front.push_back(index(x, y, z));
    }
  }
  if (front.empty())
    return false;
  while (!front.empty()) // 6-connected flood fill over free voxels
  {
    const vtkIdType i = front.back();
    front.pop_back();
    const int x = static_cast<int>(i % nx), y = static_cast<int>((i / nx) % ny),
              z = static_cast<int>(i / nx / ny);
    const int neighbours[6][3] = { { x - 1, y, z }, { x + 1, y, z }, { x, y - 1, z }, { x, y + 1, z },
      { x, y, z - 1 }, { x, y, z + 1 } };
    for (const auto& n : neighbours)
    {
      // Not the grid's outer layer either: where a gap in the tissue lets the fill through, the
      // lumen still closes (flat, at the grid's side).
      if (n[0] < first || n[0] > last || n[1] < 1 || n[1] >= ny - 1 || n[2] < 1 || n[2] >= nz - 1)
        continue;
      const vtkIdType j = index(n[0], n[1], n[2]);
      if (!lumen[j] && values[j] > 0)
      {
        lumen[j] = 1;
        front.push_back(j);
      }
    }
  }
  // Tissue keeps its distance (the boundary stays at the field's zero); other free space (the
  // vessel's outside, beyond its ends) is a voxel away.
  const float outside = static_cast<float>(grid.Spacing);
  for (std::size_t i = 0; i < lumen.size(); ++i)
    values[i] = lumen[i] || values[i] <= 0 ? -values[i] : outside;
  field->GetPointData()->GetScalars()->Modified();
  return true;
}

/// Each agent's element type: its ISR3D type, but NeointimaType for smooth muscle cells inside
/// the IEL. The IEL's local centre (y, z) and radius come from slabs along x a few cells thick.
std::vector<int> ElementTypes(const Agents& agents)
{
  const vtkIdType n = agents.Data->GetNumberOfPoints();
  std::vector<int> types(n);
  double bounds[6];
  agents.Data->GetBounds(bounds);
  double largest = 0;
  for (vtkIdType i = 0; i < n; ++i)
  {
    types[i] = static_cast<int>(std::lround(agents.Type->GetComponent(i, 0)));
    largest = std::max(largest, agents.Radius->GetComponent(i, 0));
  }
  const double width = 8 * largest;
  const int slabs = std::max(1, static_cast<int>(std::ceil((bounds[1] - bounds[0]) / width)));
  auto slabOf = [&](const double* p)
  { return std::min(slabs - 1, static_cast<int>((p[0] - bounds[0]) / width)); };
  std::vector<std::array<double, 3>> centre(slabs, { { 0, 0, 0 } }); // sum y, sum z, count
  std::vector<std::vector<double>> radii(slabs);
  for (vtkIdType i = 0; i < n; ++i)
    if (types[i] == 5)
    {
      const double* p = agents.Data->GetPoint(i);
      auto& c = centre[slabOf(p)];
      c = { { c[0] + p[1], c[1] + p[2], c[2] + 1 } };
    }
  for (vtkIdType i = 0; i < n; ++i)
    if (types[i] == 5)
    {
      const double* p = agents.Data->GetPoint(i);
      const int s = slabOf(p);
      radii[s].push_back(std::hypot(p[1] - centre[s][0] / centre[s][2], p[2] - centre[s][1] / centre[s][2]));
    }
  std::vector<double> iel(slabs, -1.0);
  for (int s = 0; s < slabs; ++s)
    if (!radii[s].empty())
    {
      std::nth_element(radii[s].begin(), radii[s].begin() + radii[s].size() / 2, radii[s].end());
      iel[s] = radii[s][radii[s].size() / 2];
    }
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double* p = agents.Data->GetPoint(i);
    const int s = slabOf(p);
    if (types[i] == 4 && iel[s] > 0 &&
        std::hypot(p[1] - centre[s][0] / centre[s][2], p[2] - centre[s][1] / centre[s][2]) < iel[s])
      types[i] = isrISR3D::NeointimaType;
  }
  return types;
}
}

std::optional<isrISR3D::Run> isrISR3D::Recognise(const std::vector<std::string>& inputs)
{
  if (inputs.size() == 1 && fs::is_directory(inputs[0]))
  {
    std::map<std::string, std::vector<fs::path>> byBase[2]; // outputs, checkpoints
    for (const auto& entry : fs::directory_iterator(inputs[0]))
    {
      std::string base;
      std::int64_t iteration = 0;
      FileKind kind = FileKind::Output;
      if (entry.is_regular_file() && ParseOutputName(entry.path(), base, iteration, kind))
        byBase[kind == FileKind::Checkpoint][base].push_back(entry.path());
    }
    // The outputs when there are any: they carry the run's vtp scalars.
    const bool checkpoints = byBase[0].empty();
    const auto& found = byBase[checkpoints];
    if (found.empty())
      throw std::runtime_error(inputs[0] + ": a folder without ISR3D output (files <base>_<iteration>.vtp, "
                                           "or checkpoints stage4.<base>_<iteration>.dat)");
    if (found.size() > 1)
    {
      std::string bases;
      for (const auto& [base, files] : found)
        bases += (bases.empty() ? "" : ", ") + base;
      throw std::runtime_error(
        inputs[0] + ": holds the output of several runs (" + bases + "): give the files of one");
    }
    std::optional<Run> run = RunOfFiles(found.begin()->second);
    if (run && !checkpoints && byBase[1].count(run->BaseName))
      run->CheckpointsBeside = byBase[1].at(run->BaseName).size();
    return run;
  }
  std::vector<fs::path> files(inputs.begin(), inputs.end());
  return RunOfFiles(files);
}

double isrISR3D::ReadTimeStep(const Run& run, std::string* source)
{
  double dt = 0;
  std::string from;
  for (const fs::path& folder : { fs::path(run.Folder), fs::path(run.Folder).parent_path() })
  {
    if (folder.empty() || !fs::is_directory(folder))
      continue;
    std::vector<fs::path> ymmsl;
    for (const auto& entry : fs::directory_iterator(folder))
      if (entry.is_regular_file() && entry.path().extension() == ".ymmsl")
        ymmsl.push_back(entry.path());
    std::sort(ymmsl.begin(), ymmsl.end());
    for (const auto& file : ymmsl)
    {
      const double found = TimeStepOf(file);
      if (found > 0 && dt > 0 && found != dt)
        throw std::runtime_error(from + " and " + file.string() + " give different smc.dt: give --dt HOURS");
      if (found > 0 && dt == 0)
      {
        dt = found;
        from = file.string();
      }
    }
    if (dt > 0)
      break;
  }
  if (source)
    *source = from;
  return dt;
}

isrISR3D::AgentType isrISR3D::TypeOf(int id)
{
  static const AgentType types[] = { { 1, "smc_2d", { { 0.85, 0.45, 0.45 } }, 0.2 },
    { 2, "iel_2d", { { 0.95, 0.85, 0.55 } }, 0.2 }, { 3, "stent_2d", { { 0.72, 0.74, 0.78 } }, 0.8 },
    { 4, "media", { { 0.85, 0.45, 0.45 } }, 0.2 }, { 5, "iel", { { 0.95, 0.85, 0.55 } }, 0.2 },
    { 6, "stent", { { 0.72, 0.74, 0.78 } }, 0.8 }, { 7, "eel", { { 0.6, 0.7, 0.9 } }, 0.2 },
    { 8, "endothelium", { { 0.95, 0.65, 0.75 } }, 0.3 }, { 9, "ecm", { { 0.7, 0.85, 0.6 } }, 0.2 },
    { NeointimaType, "neointima", { { 0.95, 0.55, 0.35 } }, 0.2 },
    { LumenType, "lumen", { { 0.8, 0.25, 0.25 } }, 0.4 } };
  for (const auto& type : types)
    if (type.Id == id)
      return type;
  return { id, "type_" + std::to_string(id), { { 0.8, 0.8, 0.8 } }, 0.3 };
}

const std::vector<std::string>& isrISR3D::Variants()
{
  static const std::vector<std::string> variants{ "full", "clipped" };
  return variants;
}

double isrISR3D::CutOf(const std::string& firstOutput)
{
  const Agents agents = ReadAgents(firstOutput);
  double bounds[6];
  agents.Data->GetBounds(bounds);
  return (bounds[2] + bounds[3]) / 2;
}

namespace
{
/// The lumen's surfaces (LumenField) into both variants, with the values of the nearest
/// endothelial agents (of any agents when there are none).
void AddLumen(const Agents& agents, const std::string& path, const isrISR3D::SurfaceOptions& options,
  isrMeshImport::Notices* notices, std::vector<isrISR3D::Surfaces>& surfaces)
{
  std::vector<vtkIdType> all(static_cast<std::size_t>(agents.Data->GetNumberOfPoints())), lining;
  std::iota(all.begin(), all.end(), vtkIdType{ 0 });
  for (const vtkIdType i : all)
    if (agents.Type->GetComponent(i, 0) == 8)
      lining.push_back(i);
  const std::string element = isrISR3D::TypeOf(isrISR3D::LumenType).Element;
  // The lumen lies inside the lining: a grid over the endothelium and a few cells beyond (the
  // next layers close a gap in it) costs a fraction of one over the whole vessel.
  Grid grid = MakeGrid(agents, lining.empty() ? all : lining, options, path, element, notices);
  if (!lining.empty())
  {
    const int pad = static_cast<int>(
      std::ceil(4 * options.RadiusScale * agents.Radius->GetComponent(lining[0], 0) / grid.Spacing));
    for (int c = 1; c < 3; ++c) // across the vessel (x, along it, already spans the lining)
    {
      grid.Origin[c] -= pad * grid.Spacing;
      grid.Size[c] += 2 * pad;
    }
  }
  vtkSmartPointer<vtkImageData> field = DistanceField(agents, all, grid, options.RadiusScale);
  if (!LumenField(field, agents, grid))
    return;
  auto clipped = vtkSmartPointer<vtkImageData>::New();
  clipped->DeepCopy(field);
  KeepAboveCut(clipped, grid, options.CutY);
  const vtkSmartPointer<vtkImageData> fields[] = { field, clipped };
  for (std::size_t v = 0; v < surfaces.size(); ++v)
  {
    vtkSmartPointer<vtkPolyData> surface = Contour(fields[v], agents, lining.empty() ? all : lining);
    if (surface->GetNumberOfPolys() > 0)
      surfaces[v][element] = isrMeshImport::ToBuffers(surface, path, options.Import, notices);
  }
}
}

std::vector<isrISR3D::Surfaces> isrISR3D::TissueSurfaces(
  const std::string& path, const SurfaceOptions& options, isrMeshImport::Notices* notices)
{
  const Agents agents = ReadAgents(path);
  const std::vector<int> types = ElementTypes(agents);
  std::map<int, std::vector<vtkIdType>> byType;
  for (vtkIdType i = 0; i < agents.Data->GetNumberOfPoints(); ++i)
    byType[types[i]].push_back(i);
  // One field per type serves both variants: the clipped one is its intersection with the
  // half-space above the cut.
  std::vector<Surfaces> surfaces(Variants().size());
  for (const auto& [type, members] : byType)
  {
    const std::string element = TypeOf(type).Element;
    const Grid grid = MakeGrid(agents, members, options, path, element, notices);
    vtkSmartPointer<vtkImageData> field = DistanceField(agents, members, grid, options.RadiusScale);
    auto clipped = vtkSmartPointer<vtkImageData>::New();
    clipped->DeepCopy(field);
    KeepAboveCut(clipped, grid, options.CutY);
    const vtkSmartPointer<vtkImageData> fields[] = { field, clipped };
    for (std::size_t v = 0; v < Variants().size(); ++v)
    {
      vtkSmartPointer<vtkPolyData> surface = Contour(fields[v], agents, members);
      if (surface->GetNumberOfPolys() == 0)
        continue; // agents too small for the grid, or all below the cut
      surfaces[v][element] = isrMeshImport::ToBuffers(surface, path, options.Import, notices);
    }
  }
  if (options.Lumen)
    AddLumen(agents, path, options, notices, surfaces);
  return surfaces;
}
