#include "vtkISRVesselQuantities.h"

#include "vtkISRBinFile.h"
#include "vtkISRCache.h"
#include "vtkISRElementFiles.h"
#include "vtkISRPointHistory.h"
#include "vtkISRScene.h"
#include "vtkISRSurfaceTopology.h"
#include "vtkISRZeroCopy.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkMassProperties.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkTriangle.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

namespace
{
using Vec = std::array<double, 3>;
constexpr double NaN = std::numeric_limits<double>::quiet_NaN();

double ClosedVolume(vtkPolyData* surface)
{
  vtkNew<vtkMassProperties> mass;
  mass->SetInputData(surface);
  mass->Update();
  return std::fabs(mass->GetVolume());
}

/// [lo, hi] of the surface's points along the unit axis.
std::pair<double, double> Extent(vtkPolyData* surface, const Vec& axis)
{
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (vtkIdType i = 0; i < surface->GetNumberOfPoints(); ++i)
  {
    const double s = vtkMath::Dot(surface->GetPoint(i), axis.data());
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return { lo, hi };
}

/// Distances from the section's centre, across the axis, of the stent points in each slab.
std::vector<std::vector<double>> StentDistances(
  vtkPolyData* stent, const vtkISRVesselSections::Sections& sections)
{
  const int count = static_cast<int>(sections.List.size());
  std::vector<std::vector<double>> distances(count);
  for (vtkIdType i = 0; i < stent->GetNumberOfPoints(); ++i)
  {
    const double* p = stent->GetPoint(i);
    const double s = vtkMath::Dot(p, sections.Axis.data());
    const int k = static_cast<int>(std::floor((s - sections.Start) / sections.SlabLength));
    if (k < 0 || k >= count || std::isnan(sections.List[k].Area))
      continue;
    Vec d{ {} };
    for (int j = 0; j < 3; ++j)
      d[j] = p[j] - sections.List[k].Centre[j];
    const double along = vtkMath::Dot(d.data(), sections.Axis.data());
    for (int j = 0; j < 3; ++j)
      d[j] -= along * sections.Axis[j];
    distances[k].push_back(vtkMath::Norm(d.data()));
  }
  return distances;
}

/// The stent's mid-surface radius per slab (rule in the header); a slab in the stented segment
/// without stent points (between a strut's vertices, in a cell of the mesh) takes the nearest
/// slab's that has some.
std::vector<double> StentRadii(vtkPolyData* stent, const vtkISRVesselSections::Sections& sections)
{
  const auto distances = StentDistances(stent, sections);
  const int count = static_cast<int>(distances.size());
  std::vector<double> radii(count, NaN);
  for (int k = 0; k < count; ++k)
    if (!distances[k].empty())
    {
      const auto [inner, outer] = std::minmax_element(distances[k].begin(), distances[k].end());
      radii[k] = 0.5 * (*inner + *outer);
    }
  std::vector<double> filled = radii;
  for (int k = 0; k < count; ++k)
    for (int d = 1; std::isnan(filled[k]) && d < count; ++d)
    {
      if (k - d >= 0 && !std::isnan(radii[k - d]))
        filled[k] = radii[k - d];
      else if (k + d < count && !std::isnan(radii[k + d]))
        filled[k] = radii[k + d];
    }
  return filled;
}

double DerivedNeointimaVolume(
  vtkPolyData* stent, const vtkISRVesselSections::Sections& sections, double stentLo, double stentHi)
{
  const std::vector<double> radii = StentRadii(stent, sections);
  double volume = 0;
  bool measured = false;
  for (std::size_t k = 0; k < sections.List.size(); ++k)
  {
    const auto& section = sections.List[k];
    if (section.Position < stentLo || section.Position > stentHi)
      continue;
    if (std::isnan(section.Area) || std::isnan(radii[k]))
      return NaN; // an open section in the stented segment: the area inside is not known
    volume += std::max(0.0, vtkMath::Pi() * radii[k] * radii[k] - section.Area) * sections.SlabLength;
    measured = true;
  }
  return measured ? volume : NaN;
}

void MeasureStenosis(vtkISRVesselQuantities::Step& step, double lo, double hi, bool haveStent)
{
  double minimum = std::numeric_limits<double>::infinity(), where = NaN;
  double proximal = 0, distal = 0;
  int proximalCount = 0, distalCount = 0;
  for (const auto& section : step.Sections.List)
  {
    if (std::isnan(section.Area))
      continue;
    if (section.Position < lo)
      proximal += section.Area, ++proximalCount;
    else if (section.Position > hi)
      distal += section.Area, ++distalCount;
    else if (section.Area < minimum)
      minimum = section.Area, where = section.Position;
  }
  step.MinimumArea = std::isinf(minimum) ? NaN : minimum;
  step.MinimumAreaPosition = where;
  if (!haveStent || (proximalCount == 0 && distalCount == 0))
    step.ReferenceArea = NaN;
  else if (proximalCount && distalCount)
    step.ReferenceArea = 0.5 * (proximal / proximalCount + distal / distalCount);
  else
    step.ReferenceArea = proximalCount ? proximal / proximalCount : distal / distalCount;
  step.AreaStenosisPercent = 100.0 * (1.0 - step.MinimumArea / step.ReferenceArea);
}

vtkSmartPointer<vtkPolyData> PinSurface(vtkISRCache& cache, const vtkISRScene& scene, int variant,
  int element, int step, const std::vector<int>& attributes, std::vector<std::string>& errors,
  vtkISRElementFiles& files)
{
  if (element < 0)
    return nullptr;
  vtkISRElementFiles::Selection selection;
  selection.Variant = variant;
  selection.Element = element;
  selection.TimeStep = step;
  selection.Attributes = attributes;
  files = vtkISRElementFiles::Pin(cache, scene, selection, vtkISRElementFiles::Mode::Load, errors);
  return files ? vtkISRZeroCopy::MakePolyData(files.GetMesh()) : nullptr;
}

}

namespace vtkISRVesselQuantities
{
std::array<double, 3> ChooseAxis(const std::array<double, 3>& given, const std::array<double, 3>& scene,
  vtkPolyData* lumen, std::string& source)
{
  auto any = [](const Vec& v) { return v[0] != 0 || v[1] != 0 || v[2] != 0; };
  auto finite = [](const Vec& v)
  { return std::isfinite(v[0]) && std::isfinite(v[1]) && std::isfinite(v[2]); };
  if (any(given))
  {
    const Vec axis = vtkISRVesselSections::Normalized(given);
    source = "query";
    return axis;
  }
  if (any(scene) && finite(scene))
  {
    source = "scene";
    return vtkISRVesselSections::Normalized(scene);
  }
  const Vec axis = vtkISRVesselSections::PrincipalAxis(lumen);
  source = "lumen principal axis";
  return axis;
}

AttributeStatistics Statistics(vtkPolyData* surface, const float* values)
{
  AttributeStatistics statistics;
  const vtkIdType n = surface->GetNumberOfPoints();
  std::vector<double> weight(n, 0.0);
  auto cells = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    cells->GetCurrentCell(size, ids);
    if (size != 3)
      continue;
    double a[3], b[3], c[3];
    surface->GetPoint(ids[0], a);
    surface->GetPoint(ids[1], b);
    surface->GetPoint(ids[2], c);
    const double third = vtkTriangle::TriangleArea(a, b, c) / 3.0;
    for (int i = 0; i < 3; ++i)
      weight[ids[i]] += third;
  }
  std::vector<std::pair<double, double>> sorted;
  double total = 0, sum = 0;
  for (vtkIdType i = 0; i < n; ++i)
    if (weight[i] > 0 && std::isfinite(values[i]))
    {
      sorted.emplace_back(values[i], weight[i]);
      total += weight[i];
      sum += weight[i] * values[i];
    }
  if (!(total > 0))
  {
    statistics.Mean = statistics.P05 = statistics.P50 = statistics.P95 = NaN;
    return statistics;
  }
  std::sort(sorted.begin(), sorted.end());
  statistics.Mean = sum / total;
  double* targets[3] = { &statistics.P05, &statistics.P50, &statistics.P95 };
  const double fractions[3] = { 0.05, 0.5, 0.95 };
  double cumulative = 0;
  std::size_t next = 0;
  for (const auto& [value, w] : sorted)
  {
    cumulative += w;
    while (next < 3 && cumulative >= fractions[next] * total)
      *targets[next++] = value;
  }
  while (next < 3)
    *targets[next++] = sorted.back().first;
  return statistics;
}

Step Measure(const Surfaces& surfaces, const Vec& axis, int sections)
{
  Step step;
  vtkPolyData* lumen = surfaces.Lumen;
  step.Sections = vtkISRVesselSections::Cut(lumen, axis, sections);
  const auto& list = step.Sections.List;
  if (vtkISRSurfaceTopology::IsClosed(lumen))
    step.LumenVolume = ClosedVolume(lumen);
  else
  {
    step.LumenVolume = list.empty() ? NaN : 0.0;
    for (const auto& section : list)
      step.LumenVolume += section.Area * step.Sections.SlabLength;
  }
  const bool haveStent = surfaces.Stent && surfaces.Stent->GetNumberOfPoints() > 0;
  const auto [lo, hi] = haveStent ? Extent(surfaces.Stent, step.Sections.Axis)
                                  : std::pair<double, double>(-std::numeric_limits<double>::infinity(),
                                      std::numeric_limits<double>::infinity());
  MeasureStenosis(step, lo, hi, haveStent);
  if (surfaces.StentUnreadable)
    step.MinimumArea = step.MinimumAreaPosition = step.ReferenceArea = step.AreaStenosisPercent = NaN;
  vtkPolyData* neointima = surfaces.Neointima;
  if (surfaces.NeointimaUnreadable)
    step.NeointimaVolume = NaN;
  else if (neointima && neointima->GetNumberOfPolys() == 0)
    step.NeointimaVolume = 0.0; // none yet (ISR3D: no SMC inside the IEL at this step)
  else if (neointima && vtkISRSurfaceTopology::IsClosed(neointima))
    step.NeointimaVolume = ClosedVolume(neointima);
  else if (haveStent && !surfaces.StentUnreadable)
    step.NeointimaVolume = DerivedNeointimaVolume(surfaces.Stent, step.Sections, lo, hi);
  else
    step.NeointimaVolume = NaN;
  return step;
}

Step Unmeasured(int timeStep)
{
  Step missing;
  missing.TimeStep = timeStep;
  missing.LumenVolume = missing.MinimumArea = missing.MinimumAreaPosition = missing.ReferenceArea =
    missing.AreaStenosisPercent = missing.NeointimaVolume = NaN;
  return missing;
}

namespace
{

/// Appends the problems of `more` that `errors` does not have yet (a file pinned twice in a step).
void AddNew(std::vector<std::string>& errors, const std::vector<std::string>& more)
{
  for (const auto& error : more)
    if (std::find(errors.begin(), errors.end(), error) == errors.end())
      errors.push_back(error);
}

/// Each element's attributes' statistics at a step (attribute files that do not fit their mesh
/// are left out, with an error).
void MeasureAttributes(vtkISRCache& cache, const vtkISRScene& scene, int variant, int timeStep,
  const std::vector<int>& attributes, std::vector<std::string>& errors, Step& step)
{
  std::vector<std::string> problems;
  for (int e = 0; e < static_cast<int>(scene.Elements.size()); ++e)
  {
    vtkISRElementFiles files;
    const auto mesh = PinSurface(cache, scene, variant, e, timeStep, attributes, problems, files);
    for (std::size_t a = 0; mesh && a < files.GetAttributeIndices().size(); ++a)
    {
      const vtkISRBinFile& values = *files.GetAttributeFiles()[a];
      const int attribute = files.GetAttributeIndices()[a];
      if (values.GetVertexCount() != files.GetMesh()->GetVertexCount())
      {
        problems.push_back(vtkISRPointHistory::CountProblem(scene, variant, e, timeStep, attribute,
          values.GetVertexCount(), files.GetMesh()->GetVertexCount()));
        continue;
      }
      AttributeStatistics statistics = Statistics(mesh, values.GetValues());
      statistics.Element = e;
      statistics.Attribute = attribute;
      step.Attributes.push_back(statistics);
    }
  }
  AddNew(errors, problems);
}

Step MeasureStep(vtkISRCache& cache, const vtkISRScene& scene, const Query& query, int timeStep,
  const std::vector<int>& attributes, std::vector<std::string>& errors, Result& result)
{
  const int lumenElement = scene.FindElement("lumen");
  const int stentElement = scene.FindElement("stent"), neointimaElement = scene.FindElement("neointima");
  std::vector<vtkISRElementFiles> pinned(scene.Elements.size());
  auto surface = [&](int element)
  { return PinSurface(cache, scene, query.Variant, element, timeStep, {}, errors, pinned[element]); };
  const auto lumen = surface(lumenElement);
  if (!lumen || lumen->GetNumberOfPoints() < 2)
    return Unmeasured(timeStep); // the axis, when found from the lumen, waits for a step with one
  if (result.AxisSource.empty())
    result.Axis = ChooseAxis(query.Axis, scene.Axis, lumen, result.AxisSource);
  Surfaces surfaces;
  surfaces.Lumen = lumen;
  const auto stent = stentElement >= 0 ? surface(stentElement) : nullptr;
  surfaces.Stent = stent;
  surfaces.StentUnreadable = stentElement >= 0 && !stent;
  const auto neointima = neointimaElement >= 0 ? surface(neointimaElement) : nullptr;
  surfaces.Neointima = neointima;
  surfaces.NeointimaUnreadable = neointimaElement >= 0 && !neointima;
  Step step = Measure(surfaces, result.Axis, query.Sections);
  step.TimeStep = timeStep;
  MeasureAttributes(cache, scene, query.Variant, timeStep, attributes, errors, step);
  return step;
}
}

Result Compute(vtkISRCache& cache, const vtkISRScene& scene, const Query& query,
  std::vector<std::string>& errors, const std::function<void(double)>& progress,
  const std::function<bool()>& cancelled)
{
  const int lumenElement = scene.FindElement("lumen");
  if (lumenElement < 0)
    throw std::runtime_error("the scene has no element named \"lumen\": the quantities are measured on it");
  if (query.Variant < 0 || query.Variant >= static_cast<int>(scene.Variants.size()))
    throw std::runtime_error("no such variant");
  if (query.Sections < 1)
    throw std::runtime_error("the number of sections must be at least 1");
  for (const int a : query.Attributes)
    if (a < 0 || a >= static_cast<int>(scene.Attributes.size()))
      throw std::runtime_error("no such attribute");
  for (const int t : query.TimeSteps)
    if (t < 0 || t >= static_cast<int>(scene.TimeSteps.size()))
      throw std::runtime_error("no such time step");
  std::vector<int> attributes = query.Attributes;
  if (attributes.empty())
    for (int a = 0; a < static_cast<int>(scene.Attributes.size()); ++a)
      attributes.push_back(a);
  std::vector<int> steps = query.TimeSteps;
  if (steps.empty())
    for (int t = 0; t < static_cast<int>(scene.TimeSteps.size()); ++t)
      steps.push_back(t);
  Result result;
  for (std::size_t k = 0; k < steps.size() && !(cancelled && cancelled()); ++k)
  {
    if (progress)
      progress(static_cast<double>(k) / steps.size());
    try
    {
      result.Steps.push_back(MeasureStep(cache, scene, query, steps[k], attributes, errors, result));
    }
    catch (const std::exception& e)
    {
      // A file the cache read but that cannot be made polydata (another kind): that step only.
      errors.push_back(e.what());
      result.Steps.push_back(Unmeasured(steps[k]));
    }
  }
  if (progress)
    progress(1.0);
  return result;
}
}
