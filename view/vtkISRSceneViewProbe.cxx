// vtkISRSceneView: the probe under the cursor (vtkISRSurfaceProbe on the shown elements' files).
#include "vtkISRSceneView.h"

#include "vtkISRSceneViewInternals.h"

#include "vtkISRBinFile.h"
#include "vtkISRElementFiles.h"
#include "vtkISRSceneRequests.h"
#include "vtkISRSurfaceProbe.h"

#include "vtkMath.h"
#include "vtkRenderer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

bool vtkISRSceneView::DrawnPoint(int x, int y, std::array<double, 3>& point, double* tolerance)
{
  Internals& in = *this->Internal;
  if (!in.Renderer || !in.Renderer->GetRenderWindow() || !this->IsOpen())
    return false;
  // The depth of the last frame: 1 is the far plane, where nothing was drawn.
  const double depth = in.Renderer->GetZ(x, y);
  if (!(depth < 1.0))
    return false;
  auto toWorld = [&](double dx, double dy, double z)
  {
    // The pixel's depth is its centre's.
    in.Renderer->SetDisplayPoint(x + 0.5 + dx, y + 0.5 + dy, z);
    in.Renderer->DisplayToWorld();
    double world[4];
    in.Renderer->GetWorldPoint(world);
    const double w = world[3] != 0.0 ? world[3] : 1.0;
    return std::array<double, 3>{ { world[0] / w, world[1] / w, world[2] / w } };
  };
  point = toWorld(0, 0, depth);
  if (tolerance)
  {
    // A pixel across, plus a few steps of the 24-bit depth along the ray.
    constexpr double depthSteps = 8.0 / 16777216.0;
    auto distance = [&](const std::array<double, 3>& other)
    { return std::sqrt(vtkMath::Distance2BetweenPoints(point.data(), other.data())); };
    *tolerance = distance(toWorld(1, 0, depth)) + distance(toWorld(0, 1, depth)) +
                 distance(toWorld(0, 0, std::min(1.0, depth + depthSteps)));
  }
  return true;
}

vtkISRSceneView::ProbeResult vtkISRSceneView::Probe(int x, int y)
{
  std::array<double, 3> drawn;
  double tolerance = 0.0;
  if (!this->DrawnPoint(x, y, drawn, &tolerance))
    return ProbeResult();
  // Farther than the tolerance from every element, the pixel shows something that is not one
  // (the shadow cube's walls, the app's markers).
  ProbeResult result = this->ProbePoint(drawn);
  if (result.Found && result.Distance > tolerance)
    return ProbeResult();
  return result;
}

vtkISRSceneView::ProbeResult vtkISRSceneView::ProbePoint(const std::array<double, 3>& point)
{
  Internals& in = *this->Internal;
  ProbeResult result;
  const vtkISRScene* scene = in.Scene();
  if (!scene)
    return result;
  result.TimeStep = in.TimeStep;
  result.Attribute = in.Attribute;
  result.Value = std::numeric_limits<double>::quiet_NaN();
  const int variant = std::max(0, scene->FindVariant(this->GetVariant()));
  const int attribute = in.Attribute.empty() ? -1 : scene->FindAttribute(in.Attribute);
  vtkISRCache& cache = *in.Reader->GetCache();
  std::vector<vtkISRCache::Request> missing;
  std::vector<std::string> errors; // Resident never reads: nothing to report
  for (int e = 0; e < static_cast<int>(scene->Elements.size()); ++e)
  {
    if (!in.Visible[e] || in.Opacity[e] <= 0.0)
      continue;
    vtkISRElementFiles::Selection selection;
    selection.Variant = variant;
    selection.Element = e;
    selection.TimeStep = in.TimeStep;
    if (attribute >= 0)
      selection.Attributes = { attribute };
    const auto files =
      vtkISRElementFiles::Pin(cache, *scene, selection, vtkISRElementFiles::Mode::Resident, errors);
    if (!files)
    {
      for (auto& request :
        vtkISRSceneRequests::ForElement(*scene, variant, e, in.TimeStep, false, selection.Attributes))
        missing.push_back(std::move(request));
      continue;
    }
    const vtkISRBinFile& mesh = *files.GetMesh();
    const auto sample =
      vtkISRSurfaceProbe::Nearest(mesh.GetPositions(), mesh.GetIndices(), mesh.GetTriangleCount(), point);
    if (!sample.Found || (result.Found && sample.Distance >= result.Distance))
      continue;
    result.Found = true;
    result.Element = e;
    result.Position = sample.Position;
    result.Distance = sample.Distance;
    result.Value = std::numeric_limits<double>::quiet_NaN();
    // An attribute file that does not fit the mesh is not read (the renderer refuses it too).
    if (!files.GetAttributeFiles().empty() &&
        files.GetAttributeFiles().front()->GetVertexCount() == mesh.GetVertexCount())
      result.Value = vtkISRSurfaceProbe::Interpolate(files.GetAttributeFiles().front()->GetValues(), sample);
  }
  if (!missing.empty())
  {
    // Ask for what is missing (ahead of prefetches, without replacing the reader's prefetch set)
    // so that the next probe finds it; this one cannot say which is nearest.
    for (const auto& request : missing)
      cache.TryGet(request);
    result = ProbeResult();
    result.Pending = true;
  }
  return result;
}

std::string vtkISRSceneView::DescribeProbe(const ProbeResult& result) const
{
  const vtkISRScene* scene = this->GetScene();
  if (!result.Found || !scene)
    return std::string();
  auto number = [](double value)
  {
    char text[32];
    std::snprintf(text, sizeof(text), "%.4g", value);
    return std::string(text);
  };
  std::string text = scene->Elements[result.Element].Name + ":";
  if (!result.Attribute.empty())
  {
    text += " " + result.Attribute + " ";
    if (std::isnan(result.Value))
      text += "-";
    else
    {
      const int a = scene->FindAttribute(result.Attribute);
      text += number(result.Value);
      if (a >= 0 && !scene->Attributes[a].Unit.empty())
        text += " " + scene->Attributes[a].Unit;
    }
  }
  text += " at (" + number(result.Position[0]) + ", " + number(result.Position[1]) + ", " +
          number(result.Position[2]) + ")";
  if (!scene->LengthUnit.empty())
    text += " " + scene->LengthUnit;
  text += ", t = " + number(scene->TimeSteps[result.TimeStep].Time);
  if (!scene->TimeUnit.empty())
    text += " " + scene->TimeUnit;
  text +=
    " (step " + std::to_string(result.TimeStep + 1) + " of " + std::to_string(scene->TimeSteps.size()) + ")";
  return text;
}
