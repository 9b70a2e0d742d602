#include "vtkISRRunDifference.h"

#include "vtkISRBinFile.h"
#include "vtkISRSurfaceProbe.h"
#include "vtkISRZeroCopy.h"

#include "vtkGenericCell.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <memory>

namespace
{
constexpr float NaN = std::numeric_limits<float>::quiet_NaN();

/// The nearest point of B's surface to each vertex of A, handed to `use` with A's vertex index.
void ForEachNearest(const vtkISRBinFile& a, const std::shared_ptr<vtkISRBinFile>& mesh,
  const std::function<void(std::uint64_t, const vtkISRSurfaceProbe::Sample&)>& use)
{
  const vtkISRBinFile& b = *mesh;
  // The locator needs polydata: B's arrays wrapped, not copied.
  auto surface = vtkISRZeroCopy::MakePolyData(mesh);
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  const float* positions = a.GetPositions();
  for (std::uint64_t v = 0; v < a.GetVertexCount(); ++v)
  {
    double point[3] = { positions[3 * v], positions[3 * v + 1], positions[3 * v + 2] };
    double closest[3], distance2 = 0;
    vtkIdType triangle = -1;
    int sub = 0;
    locator->FindClosestPoint(point, closest, cell, triangle, sub, distance2);
    if (triangle < 0)
      continue;
    // The exact point and its barycentric weights on that triangle, as the probe finds them.
    use(v, vtkISRSurfaceProbe::OnTriangle(b.GetPositions(), b.GetIndices(),
             static_cast<std::uint64_t>(triangle), { { point[0], point[1], point[2] } }));
  }
}
}

namespace vtkISRRunDifference
{
bool SameTopology(const vtkISRBinFile& a, const vtkISRBinFile& b)
{
  return a.GetVertexCount() == b.GetVertexCount() && a.GetTriangleCount() == b.GetTriangleCount() &&
         std::memcmp(a.GetIndices(), b.GetIndices(), 3 * sizeof(std::uint32_t) * a.GetTriangleCount()) == 0;
}

std::vector<float> Attribute(const vtkISRBinFile& a, const float* valuesA,
  const std::shared_ptr<vtkISRBinFile>& mesh, const float* valuesB)
{
  const vtkISRBinFile& b = *mesh;
  std::vector<float> difference(a.GetVertexCount(), NaN);
  auto set = [&](std::uint64_t v, double value)
  {
    const double d = value - valuesA[v];
    difference[v] = std::isfinite(d) ? static_cast<float>(d) : NaN;
  };
  if (SameTopology(a, b))
    for (std::uint64_t v = 0; v < a.GetVertexCount(); ++v)
      set(v, valuesB[v]);
  else if (b.GetTriangleCount() > 0)
    ForEachNearest(a, mesh,
      [&](std::uint64_t v, const vtkISRSurfaceProbe::Sample& nearest)
      { set(v, vtkISRSurfaceProbe::Interpolate(valuesB, nearest)); });
  return difference;
}

std::vector<float> SignedDistance(const vtkISRBinFile& a, const std::shared_ptr<vtkISRBinFile>& mesh)
{
  const vtkISRBinFile& b = *mesh;
  std::vector<float> distance(a.GetVertexCount(), NaN);
  const float* positions = a.GetPositions();
  const float* normals = a.GetNormals();
  auto set = [&](std::uint64_t v, const double other[3])
  {
    double d[3], along = 0, length2 = 0;
    for (int i = 0; i < 3; ++i)
    {
      d[i] = other[i] - positions[3 * v + i];
      along += d[i] * normals[3 * v + i];
      length2 += d[i] * d[i];
    }
    const double length = std::sqrt(length2);
    distance[v] = std::isfinite(length) ? static_cast<float>(along < 0 ? -length : length) : NaN;
  };
  if (SameTopology(a, b))
    for (std::uint64_t v = 0; v < a.GetVertexCount(); ++v)
    {
      // The displacement's component along the normal: a vertex that slid along an unchanged
      // surface has not moved the surface.
      double along = 0, length2 = 0;
      for (int i = 0; i < 3; ++i)
      {
        along += (b.GetPositions()[3 * v + i] - positions[3 * v + i]) * normals[3 * v + i];
        length2 += static_cast<double>(normals[3 * v + i]) * normals[3 * v + i];
      }
      const double d = length2 > 0 ? along / std::sqrt(length2) : NaN;
      distance[v] = std::isfinite(d) ? static_cast<float>(d) : NaN;
    }
  else if (b.GetTriangleCount() > 0)
    ForEachNearest(a, mesh,
      [&](std::uint64_t v, const vtkISRSurfaceProbe::Sample& nearest) { set(v, nearest.Position.data()); });
  return distance;
}

double LargestMagnitude(const std::vector<float>& values)
{
  double largest = 0;
  for (const float value : values)
    if (std::isfinite(value))
      largest = std::max(largest, static_cast<double>(std::fabs(value)));
  return largest;
}

Summary Summarize(const std::vector<float>& values)
{
  Summary summary;
  double sum = 0, magnitude = 0;
  summary.Minimum = std::numeric_limits<double>::infinity();
  summary.Maximum = -summary.Minimum;
  for (const float value : values)
    if (std::isfinite(value))
    {
      ++summary.Count;
      sum += value;
      magnitude += std::fabs(value);
      summary.Minimum = std::min(summary.Minimum, static_cast<double>(value));
      summary.Maximum = std::max(summary.Maximum, static_cast<double>(value));
    }
  if (summary.Count == 0)
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    summary.Mean = summary.Minimum = summary.Maximum = summary.MeanMagnitude = nan;
    return summary;
  }
  summary.Mean = sum / summary.Count;
  summary.MeanMagnitude = magnitude / summary.Count;
  return summary;
}
}
