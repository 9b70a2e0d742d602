#include "vtkISRVertexClustering.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <unordered_map>
#include <unordered_set>

namespace
{
constexpr int KeyBits = 21; // three axes in one 64-bit key
constexpr double MaxCubesPerAxis = static_cast<double>((1u << KeyBits) - 2);

struct TriangleKey
{
  std::array<std::uint32_t, 3> Sorted;
  bool operator==(const TriangleKey& other) const { return this->Sorted == other.Sorted; }
};

struct TriangleKeyHash
{
  std::size_t operator()(const TriangleKey& key) const
  {
    std::uint64_t h = key.Sorted[0];
    h = h * 0x9E3779B97F4A7C15ull ^ key.Sorted[1];
    h = h * 0x9E3779B97F4A7C15ull ^ key.Sorted[2];
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

std::array<double, 3> Minimum(const vtkISRMeshBuffer& mesh, double& largestExtent)
{
  std::array<double, 3> low{ { std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
    std::numeric_limits<double>::max() } };
  std::array<double, 3> high{ { -low[0], -low[1], -low[2] } };
  for (std::size_t i = 0; i + 2 < mesh.Positions.size(); i += 3)
    for (int k = 0; k < 3; ++k)
    {
      low[k] = std::min<double>(low[k], mesh.Positions[i + k]);
      high[k] = std::max<double>(high[k], mesh.Positions[i + k]);
    }
  largestExtent = std::max({ high[0] - low[0], high[1] - low[1], high[2] - low[2], 0.0 });
  return low;
}

/// Groups vertices by cube: `cluster` per vertex, clusters in the order of their first member.
std::vector<std::uint32_t> AssignClusters(
  const vtkISRMeshBuffer& mesh, double binSize, const std::array<double, 3>& origin, std::uint32_t& count)
{
  const std::uint32_t n = mesh.GetVertexCount();
  std::vector<std::uint32_t> cluster(n);
  std::unordered_map<std::uint64_t, std::uint32_t> byKey;
  byKey.reserve(n / 4 + 16);
  count = 0;
  for (std::uint32_t v = 0; v < n; ++v)
  {
    std::uint64_t key = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double cell = std::floor((mesh.Positions[3 * v + k] - origin[k]) / binSize);
      const auto index = static_cast<std::uint64_t>(std::clamp(cell, 0.0, MaxCubesPerAxis));
      key |= index << (KeyBits * k);
    }
    const auto inserted = byKey.emplace(key, count);
    count += inserted.second;
    cluster[v] = inserted.first->second;
  }
  return cluster;
}

/// Per cluster, the member nearest to the members' mean (the first of equals).
std::vector<std::uint32_t> Representatives(
  const vtkISRMeshBuffer& mesh, const std::vector<std::uint32_t>& cluster, std::uint32_t count)
{
  std::vector<std::array<double, 3>> sum(count, { { 0.0, 0.0, 0.0 } });
  std::vector<std::uint32_t> members(count, 0);
  for (std::uint32_t v = 0; v < cluster.size(); ++v)
  {
    for (int k = 0; k < 3; ++k)
      sum[cluster[v]][k] += mesh.Positions[3 * v + k];
    ++members[cluster[v]];
  }
  std::vector<std::uint32_t> best(count, 0);
  std::vector<double> bestDistance(count, std::numeric_limits<double>::infinity());
  for (std::uint32_t v = 0; v < cluster.size(); ++v)
  {
    const std::uint32_t c = cluster[v];
    double d = 0;
    for (int k = 0; k < 3; ++k)
    {
      const double delta = mesh.Positions[3 * v + k] - sum[c][k] / members[c];
      d += delta * delta;
    }
    if (d < bestDistance[c])
    {
      bestDistance[c] = d;
      best[c] = v;
    }
  }
  return best;
}
}

double vtkISRVertexClustering::SurfaceArea(const vtkISRMeshBuffer& mesh)
{
  double area = 0;
  const float* p = mesh.Positions.data();
  for (std::size_t t = 0; t + 2 < mesh.Indices.size(); t += 3)
  {
    const float* a = p + 3 * mesh.Indices[t];
    const float* b = p + 3 * mesh.Indices[t + 1];
    const float* c = p + 3 * mesh.Indices[t + 2];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double x = u[1] * w[2] - u[2] * w[1], y = u[2] * w[0] - u[0] * w[2], z = u[0] * w[1] - u[1] * w[0];
    area += 0.5 * std::sqrt(x * x + y * y + z * z);
  }
  return area;
}

vtkISRVertexClustering::Result vtkISRVertexClustering::ReduceWithBinSize(
  const vtkISRMeshBuffer& mesh, double binSize)
{
  Result result;
  double extent = 0;
  const std::array<double, 3> origin = Minimum(mesh, extent);
  result.BinSize = std::max(binSize, extent / MaxCubesPerAxis);
  if (!(result.BinSize > 0) || !std::isfinite(result.BinSize))
    result.BinSize = 1.0; // a single point (or none): one cube holds everything
  std::uint32_t count = 0;
  const std::vector<std::uint32_t> cluster = AssignClusters(mesh, result.BinSize, origin, count);
  result.Sources = Representatives(mesh, cluster, count);
  result.Mesh.Positions.reserve(3 * std::size_t{ count });
  result.Mesh.Normals.reserve(3 * std::size_t{ count });
  for (const std::uint32_t v : result.Sources)
    for (int k = 0; k < 3; ++k)
    {
      result.Mesh.Positions.push_back(mesh.Positions[3 * v + k]);
      result.Mesh.Normals.push_back(mesh.Normals[3 * v + k]);
    }
  std::unordered_set<TriangleKey, TriangleKeyHash> kept;
  for (std::size_t t = 0; t + 2 < mesh.Indices.size(); t += 3)
  {
    const std::uint32_t a = cluster[mesh.Indices[t]], b = cluster[mesh.Indices[t + 1]],
                        c = cluster[mesh.Indices[t + 2]];
    if (a == b || b == c || a == c)
      continue;
    TriangleKey key{ { a, b, c } };
    std::sort(key.Sorted.begin(), key.Sorted.end());
    if (kept.insert(key).second)
      result.Mesh.AddTriangle(a, b, c);
  }
  return result;
}

vtkISRVertexClustering::Result vtkISRVertexClustering::Reduce(const vtkISRMeshBuffer& mesh, double fraction)
{
  const double target = std::max(1.0, fraction * static_cast<double>(mesh.GetTriangleCount()));
  double binSize = std::sqrt(TrianglesPerBinArea * SurfaceArea(mesh) / target);
  Result result = ReduceWithBinSize(mesh, binSize);
  const double kept = static_cast<double>(result.Mesh.GetTriangleCount());
  if (kept > 0 && std::abs(std::log(kept / target)) > std::log(1.25))
    result = ReduceWithBinSize(mesh, result.BinSize * std::sqrt(kept / target));
  return result;
}
