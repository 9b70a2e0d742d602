#include "vtkISRSurfaceTopology.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <unordered_map>

namespace
{
using Position = std::array<double, 3>;

struct PositionHash
{
  std::size_t operator()(const Position& p) const
  {
    std::size_t seed = 0;
    for (double v : p)
      seed ^= std::hash<double>()(v) + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2);
    return seed;
  }
};

/// One use of a side by a polygon: its (smaller, larger) welded ids in one key, its surface, and
/// whether the polygon runs from the larger id to the smaller.
struct SideUse
{
  std::uint64_t Key;
  std::uint32_t Surface;
  bool Reversed;
  bool operator<(const SideUse& o) const { return Key < o.Key; }
};

struct Welded
{
  std::unordered_map<Position, std::uint32_t, PositionHash> Ids;
  std::vector<Position> Positions;
};

/// The sides of the polygons of `surface` (number `index`), and its signed volume (times 6).
double AddSides(vtkPolyData* surface, std::uint32_t index, Welded& welded, std::vector<SideUse>& uses)
{
  vtkPoints* points = surface->GetPoints();
  std::vector<std::uint32_t> ids(static_cast<std::size_t>(points->GetNumberOfPoints()));
  for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
  {
    Position p;
    points->GetPoint(i, p.data());
    for (double& v : p)
      v = v == 0.0 ? 0.0 : v; // -0 and +0 are one position
    const auto inserted = welded.Ids.emplace(p, static_cast<std::uint32_t>(welded.Positions.size()));
    if (inserted.second)
      welded.Positions.push_back(p);
    ids[i] = inserted.first->second;
  }
  double volume = 0.0;
  auto cells = vtk::TakeSmartPointer(surface->GetPolys()->NewIterator());
  for (cells->GoToFirstCell(); !cells->IsDoneWithTraversal(); cells->GoToNextCell())
  {
    vtkIdType count;
    const vtkIdType* corners;
    cells->GetCurrentCell(count, corners);
    for (vtkIdType i = 0; i < count; ++i)
    {
      const std::uint64_t a = ids[corners[i]], b = ids[corners[(i + 1) % count]];
      uses.push_back({ a < b ? (a << 32) | b : (b << 32) | a, index, a > b });
    }
    // A fan from the first corner: the volume under the surface (divergence theorem).
    const Position& o = welded.Positions[ids[corners[0]]];
    for (vtkIdType i = 1; i + 1 < count; ++i)
    {
      const Position& p = welded.Positions[ids[corners[i]]];
      const Position& q = welded.Positions[ids[corners[i + 1]]];
      volume += o[0] * (p[1] * q[2] - p[2] * q[1]) - o[1] * (p[0] * q[2] - p[2] * q[0]) +
                o[2] * (p[0] * q[1] - p[1] * q[0]);
    }
  }
  return volume;
}
}

std::vector<vtkISRSurfaceTopology::Closure> vtkISRSurfaceTopology::ClosedTogether(
  const std::vector<vtkPolyData*>& surfaces)
{
  const std::size_t n = surfaces.size();
  Welded welded;
  std::vector<SideUse> uses;
  std::vector<double> volume(n, 0.0);
  std::vector<bool> present(n, false);
  for (std::size_t s = 0; s < n; ++s)
  {
    vtkPolyData* surface = surfaces[s];
    if (!surface || !surface->GetPoints() || !surface->GetPolys() || surface->GetNumberOfPolys() == 0)
      continue;
    present[s] = true;
    volume[s] = AddSides(surface, static_cast<std::uint32_t>(s), welded, uses);
  }
  std::sort(uses.begin(), uses.end());

  // Closed: every side of the surface used an even number of times. Joined: a side used by exactly
  // two surfaces links them, wound alike when it runs opposite ways in the two.
  std::vector<bool> open(n, false);
  std::vector<std::vector<std::pair<std::size_t, bool>>> links(n); // (other, wound alike)
  for (std::size_t i = 0; i < uses.size();)
  {
    std::size_t j = i + 1;
    while (j < uses.size() && uses[j].Key == uses[i].Key)
      ++j;
    if ((j - i) % 2 != 0)
      for (std::size_t k = i; k < j; ++k)
        open[uses[k].Surface] = true;
    else if (j - i == 2 && uses[i].Surface != uses[i + 1].Surface)
    {
      const bool alike = uses[i].Reversed != uses[i + 1].Reversed;
      links[uses[i].Surface].emplace_back(uses[i + 1].Surface, alike);
      links[uses[i + 1].Surface].emplace_back(uses[i].Surface, alike);
    }
    i = j;
  }

  std::vector<Closure> result(n);
  std::vector<int> group(n, -1);
  for (std::size_t first = 0; first < n; ++first)
  {
    if (!present[first] || group[first] >= 0)
      continue;
    // The group of `first`, wound as `first` is; then turned so that its volume is positive.
    std::vector<std::size_t> members{ first };
    group[first] = static_cast<int>(first);
    double total = 0.0;
    for (std::size_t m = 0; m < members.size(); ++m)
    {
      const std::size_t s = members[m];
      total += result[s].Inverted ? -volume[s] : volume[s];
      for (const auto& [other, alike] : links[s])
        if (group[other] < 0)
        {
          group[other] = static_cast<int>(first);
          result[other].Inverted = alike ? result[s].Inverted : !result[s].Inverted;
          members.push_back(other);
        }
    }
    std::size_t outer = first;
    for (std::size_t s : members)
      outer = std::abs(volume[s]) > std::abs(volume[outer]) ? s : outer;
    for (std::size_t s : members)
    {
      if (total < 0)
        result[s].Inverted = !result[s].Inverted;
      result[s].Closed = !open[s];
      result[s].Outer = static_cast<int>(outer);
    }
  }
  return result;
}

bool vtkISRSurfaceTopology::IsClosed(vtkPolyData* surface)
{
  return ClosedTogether({ surface }).front().Closed;
}
