#include "vtkISRElementFiles.h"

#include "vtkISRBinFile.h"
#include "vtkISRScene.h"
#include "vtkISRSceneRequests.h"

#include <algorithm>
#include <stdexcept>

namespace
{
/// The pinned file, or an empty pin when the mode allows no load and it is not in memory.
vtkISRCache::Pin PinOne(
  vtkISRCache& cache, const vtkISRCache::Request& request, vtkISRElementFiles::Mode mode)
{
  if (mode == vtkISRElementFiles::Mode::Load)
    return cache.Get(request);
  if (!cache.IsResident(request.Id))
    return {};
  return cache.TryGet(request); // empty when evicted in between
}
}

vtkISRElementFiles vtkISRElementFiles::Pin(vtkISRCache& cache, const vtkISRScene& scene,
  const Selection& selection, Mode mode, std::vector<std::string>& errors)
{
  const auto requests = vtkISRSceneRequests::ForElement(
    scene, selection.Variant, selection.Element, selection.TimeStep, selection.Proxy, selection.Attributes);
  if (mode == Mode::Resident &&
      !std::all_of(requests.begin(), requests.end(),
        [&cache](const vtkISRCache::Request& request) { return cache.IsResident(request.Id); }))
    return {};
  vtkISRElementFiles files;
  try
  {
    vtkISRCache::Pin mesh = PinOne(cache, requests.front(), mode);
    if (!mesh)
      return {};
    files.Mesh = mesh.GetFile();
    files.Pins.push_back(std::move(mesh));
  }
  catch (const std::exception& ex)
  {
    errors.emplace_back(ex.what());
    return {};
  }
  const std::string& element = scene.Elements[selection.Element].Name;
  for (std::size_t r = 1; r < requests.size(); ++r)
  {
    const int a = requests[r].Id.Attribute;
    const std::string& name = scene.Attributes[a].Name;
    try
    {
      vtkISRCache::Pin pin = PinOne(cache, requests[r], mode);
      if (!pin)
      {
        if (mode == Mode::Resident)
          return {}; // evicted since the check: the whole element later
        continue;
      }
      if (pin.GetFile()->IsAttribute())
        if (const std::string problem = pin.GetFile()->AttributeNameProblem(name); !problem.empty())
          throw std::runtime_error(problem);
      files.AttributeIndices.push_back(a);
      files.AttributeFiles.push_back(pin.GetFile());
      files.Pins.push_back(std::move(pin));
    }
    catch (const std::exception& ex)
    {
      errors.push_back(
        std::string(ex.what()) + " (" + element + " is shown without " + name + " at this time step)");
    }
  }
  return files;
}

std::vector<std::uint64_t> vtkISRElementFiles::GetGenerations() const
{
  std::vector<std::uint64_t> generations;
  for (const auto& pin : this->Pins)
    generations.push_back(pin.GetGeneration());
  return generations;
}
