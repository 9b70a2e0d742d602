#include "vtkISRPointHistory.h"

#include "vtkISRBinFile.h"
#include "vtkISRCache.h"
#include "vtkISRElementFiles.h"
#include "vtkISRScene.h"
#include "vtkISRSceneRequests.h"

#include <cstddef>
#include <limits>
#include <stdexcept>

namespace
{
/// How many steps ahead are prefetched: enough to keep both IO threads reading while one step is
/// scanned, few enough to stay far inside the cache's budget.
constexpr std::size_t PrefetchDepth = 4;

std::vector<vtkISRCache::Request> StepRequests(const vtkISRScene& scene,
  const vtkISRPointHistory::Query& query, const std::vector<int>& elements, int step)
{
  std::vector<vtkISRCache::Request> requests;
  for (const int element : elements)
  {
    std::vector<int> attributes;
    if (query.Attribute >= 0 && scene.ElementHasAttribute(element, query.Attribute))
      attributes.push_back(query.Attribute);
    for (auto& request :
      vtkISRSceneRequests::ForElement(scene, query.Variant, element, step, false, attributes))
      requests.push_back(std::move(request));
  }
  return requests;
}

vtkISRPointHistory::Row ProbeStep(vtkISRCache& cache, const vtkISRScene& scene,
  const vtkISRPointHistory::Query& query, const std::vector<int>& elements, int step,
  std::vector<std::string>& errors)
{
  vtkISRPointHistory::Row row;
  row.TimeStep = step;
  row.Value = std::numeric_limits<double>::quiet_NaN();
  for (const int element : elements)
  {
    vtkISRElementFiles::Selection selection;
    selection.Variant = query.Variant;
    selection.Element = element;
    selection.TimeStep = step;
    if (query.Attribute >= 0)
      selection.Attributes = { query.Attribute };
    const vtkISRElementFiles files =
      vtkISRElementFiles::Pin(cache, scene, selection, vtkISRElementFiles::Mode::Load, errors);
    if (!files)
      continue;
    const vtkISRBinFile& mesh = *files.GetMesh();
    const auto sample = vtkISRSurfaceProbe::Nearest(
      mesh.GetPositions(), mesh.GetIndices(), mesh.GetTriangleCount(), query.Point);
    if (!sample.Found || (row.Found && sample.Distance >= row.Sample.Distance))
      continue;
    row.Found = true;
    row.Element = element;
    row.Sample = sample;
    row.Value = std::numeric_limits<double>::quiet_NaN();
    if (!files.GetAttributeFiles().empty())
    {
      const vtkISRBinFile& values = *files.GetAttributeFiles().front();
      if (values.GetVertexCount() == mesh.GetVertexCount())
        row.Value = vtkISRSurfaceProbe::Interpolate(values.GetValues(), sample);
      else
        errors.push_back(vtkISRPointHistory::CountProblem(scene, query.Variant, element, step,
          query.Attribute, values.GetVertexCount(), mesh.GetVertexCount()));
    }
  }
  return row;
}
}

namespace vtkISRPointHistory
{
std::vector<int> ElementsWith(const vtkISRScene& scene, int attribute)
{
  std::vector<int> elements;
  for (int e = 0; e < static_cast<int>(scene.Elements.size()); ++e)
    if (attribute < 0 || scene.ElementHasAttribute(e, attribute))
      elements.push_back(e);
  return elements;
}

std::string CountProblem(const vtkISRScene& scene, int variant, int element, int step, int attribute,
  std::uint64_t values, std::uint64_t vertices)
{
  return vtkISRScene::AttributePath(
           scene.MeshPath(variant, element, step), scene.Attributes[attribute].Name) +
         ": " + std::to_string(values) + " values for the mesh's " + std::to_string(vertices) +
         " vertices: not read";
}

std::vector<Row> Compute(vtkISRCache& cache, const vtkISRScene& scene, const Query& query,
  std::vector<std::string>& errors, const std::function<bool()>& cancelled)
{
  auto inside = [](int index, std::size_t count)
  { return index >= 0 && static_cast<std::size_t>(index) < count; };
  if (!inside(query.Variant, scene.Variants.size()))
    throw std::invalid_argument("the point history's variant is not one of the scene's");
  if (query.Attribute >= 0 && !inside(query.Attribute, scene.Attributes.size()))
    throw std::invalid_argument("the point history's attribute is not one of the scene's");
  for (const int element : query.Elements)
    if (!inside(element, scene.Elements.size()))
      throw std::invalid_argument("the point history's element is not one of the scene's");
  for (const int step : query.TimeSteps)
    if (!inside(step, scene.TimeSteps.size()))
      throw std::invalid_argument("the point history's time step is not one of the scene's");
  std::vector<int> steps = query.TimeSteps;
  if (steps.empty())
    for (int t = 0; t < static_cast<int>(scene.TimeSteps.size()); ++t)
      steps.push_back(t);
  const std::vector<int> elements = query.Elements.empty() ? ElementsWith(scene, -1) : query.Elements;
  std::vector<Row> rows;
  rows.reserve(steps.size());
  for (std::size_t k = 0; k < steps.size(); ++k)
  {
    if (cancelled && cancelled())
      break;
    if (query.PrefetchAhead)
    {
      std::vector<vtkISRCache::Request> ahead;
      for (std::size_t j = k + 1; j < steps.size() && j <= k + PrefetchDepth; ++j)
        for (auto& request : StepRequests(scene, query, elements, steps[j]))
          ahead.push_back(std::move(request));
      if (!ahead.empty())
        cache.Prefetch(ahead);
    }
    rows.push_back(ProbeStep(cache, scene, query, elements, steps[k], errors));
  }
  return rows;
}
}
