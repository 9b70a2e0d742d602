#include "vtkISRVesselSections.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCutter.h"
#include "vtkDataArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPlane.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStripper.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace
{
using Vec = std::array<double, 3>;

/// One polyline of the cut: closed when it returns to its first point.
struct Loop
{
  bool Closed = false;
  double Area = 0.0; ///< unsigned
  Vec Mean{ {} };
  std::vector<std::array<double, 2>> Outline; ///< in the plane, relative to the section's origin
};

Loop MeasureLoop(vtkPoints* points, vtkIdType count, const vtkIdType* ids, const Vec& axis,
  const std::array<Vec, 2>& across, const Vec& origin)
{
  Loop loop;
  loop.Closed = count >= 4 && ids[0] == ids[count - 1];
  if (!loop.Closed)
    return loop;
  Vec normal{ {} }, first{ {} };
  points->GetPoint(ids[0], first.data());
  for (vtkIdType k = 0; k + 1 < count; ++k)
  {
    Vec a{ {} }, b{ {} };
    points->GetPoint(ids[k], a.data());
    points->GetPoint(ids[k + 1], b.data());
    Vec fromOrigin{ {} };
    for (int i = 0; i < 3; ++i)
    {
      fromOrigin[i] = a[i] - origin[i];
      // Relative to the first point, so that far from the origin the sum keeps its precision.
      a[i] -= first[i];
      b[i] -= first[i];
      loop.Mean[i] += a[i] + first[i];
    }
    loop.Outline.push_back({ { vtkMath::Dot(fromOrigin.data(), across[0].data()),
      vtkMath::Dot(fromOrigin.data(), across[1].data()) } });
    Vec cross{ {} };
    vtkMath::Cross(a.data(), b.data(), cross.data());
    for (int i = 0; i < 3; ++i)
      normal[i] += cross[i];
  }
  for (int i = 0; i < 3; ++i)
    loop.Mean[i] /= static_cast<double>(count - 1);
  loop.Area = 0.5 * std::fabs(vtkMath::Dot(normal.data(), axis.data()));
  return loop;
}

/// Whether a point lies inside a closed outline (crossings of a ray along +u).
bool Inside(const std::array<double, 2>& point, const std::vector<std::array<double, 2>>& outline)
{
  bool inside = false;
  for (std::size_t i = 0, j = outline.size() - 1; i < outline.size(); j = i++)
  {
    const auto& a = outline[i];
    const auto& b = outline[j];
    if ((a[1] > point[1]) != (b[1] > point[1]) &&
        point[0] < a[0] + (point[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]))
      inside = !inside;
  }
  return inside;
}

/// A section's area and centre from its closed loops: a loop inside an odd number of others is
/// a hole (an island of tissue or a strut inside the lumen), its area subtracted.
void Combine(vtkISRVesselSections::Section& section, const std::vector<Loop>& loops)
{
  double area = 0;
  Vec centre{ {} };
  for (std::size_t i = 0; i < loops.size(); ++i)
  {
    int depth = 0;
    for (std::size_t j = 0; j < loops.size(); ++j)
      if (j != i && !loops[i].Outline.empty() && Inside(loops[i].Outline.front(), loops[j].Outline))
        ++depth;
    const double signedArea = depth % 2 ? -loops[i].Area : loops[i].Area;
    area += signedArea;
    for (int k = 0; k < 3; ++k)
      centre[k] += signedArea * loops[i].Mean[k];
  }
  section.Area = area;
  if (area > 0)
    for (int k = 0; k < 3; ++k)
      section.Centre[k] = centre[k] / area;
}

/// Two unit vectors across the unit axis.
std::array<Vec, 2> Across(const Vec& axis)
{
  const Vec helper = std::fabs(axis[0]) < 0.9 ? Vec{ { 1, 0, 0 } } : Vec{ { 0, 1, 0 } };
  Vec u{ {} }, v{ {} };
  vtkMath::Cross(axis.data(), helper.data(), u.data());
  vtkMath::Normalize(u.data());
  vtkMath::Cross(axis.data(), u.data(), v.data());
  return { { u, v } };
}
}

namespace vtkISRVesselSections
{
Vec Normalized(const Vec& axis)
{
  // Scaled by the largest component first: 1e200 components do not overflow the length.
  const double largest = std::max({ std::fabs(axis[0]), std::fabs(axis[1]), std::fabs(axis[2]) });
  if (!(largest > 0) || !std::isfinite(largest))
    throw std::invalid_argument("the axis must be a finite direction, not zero");
  const Vec scaled{ { axis[0] / largest, axis[1] / largest, axis[2] / largest } };
  const double length =
    largest * std::sqrt(scaled[0] * scaled[0] + scaled[1] * scaled[1] + scaled[2] * scaled[2]);
  if (!(length > 0) || !std::isfinite(length))
    throw std::invalid_argument("the axis must be a finite direction, not zero");
  return { { axis[0] / length, axis[1] / length, axis[2] / length } };
}

/// Of a slab's length: far below any mesh's feature, far above a double's rounding there.
constexpr double PlaneNudge = 1e-7;

Sections Cut(vtkPolyData* surface, const Vec& direction, int count)
{
  Sections result;
  result.Axis = Normalized(direction);
  const vtkIdType n = surface ? surface->GetNumberOfPoints() : 0;
  if (n == 0 || count < 1)
    return result;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double s = vtkMath::Dot(surface->GetPoint(i), result.Axis.data());
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  result.Start = lo;
  result.SlabLength = (hi - lo) / count;
  if (!(result.SlabLength > 0)) // flat across the axis: no extent to cut along
    return result;
  vtkNew<vtkPlane> plane;
  plane->SetOrigin(0, 0, 0);
  plane->SetNormal(result.Axis.data());
  vtkNew<vtkCutter> cutter;
  cutter->SetInputData(surface);
  cutter->SetCutFunction(plane);
  cutter->GenerateCutScalarsOn();
  for (int k = 0; k < count; ++k)
  {
    Section section;
    section.Position = lo + (k + 0.5) * result.SlabLength;
    // Cut a hair past the centre: a plane exactly through a ring of vertices (a regular mesh in
    // doubles, rings at round numbers) gives degenerate, open contours.
    cutter->SetValue(k, section.Position + PlaneNudge * result.SlabLength);
    result.List.push_back(section);
  }
  vtkNew<vtkStripper> stripper;
  stripper->SetInputConnection(cutter->GetOutputPort());
  stripper->JoinContiguousSegmentsOn();
  stripper->SetMaximumLength(100000); // VTK's limit: a loop of up to that many segments stays whole
  stripper->Update();
  vtkPolyData* cut = stripper->GetOutput();
  vtkDataArray* values = cut->GetPointData()->GetScalars();
  std::vector<bool> open(count, false);
  std::vector<std::vector<Loop>> loops(count);
  const std::array<Vec, 2> across = Across(result.Axis);
  Vec origin{ {} };
  surface->GetPoint(0, origin.data());
  vtkIdType size = 0;
  const vtkIdType* ids = nullptr;
  auto lines = vtk::TakeSmartPointer(cut->GetLines()->NewIterator());
  for (lines->GoToFirstCell(); !lines->IsDoneWithTraversal(); lines->GoToNextCell())
  {
    lines->GetCurrentCell(size, ids);
    if (size < 2 || !values)
      continue;
    const double s = values->GetTuple1(ids[0]);
    const int k = std::clamp(static_cast<int>(std::lround((s - lo) / result.SlabLength - 0.5)), 0, count - 1);
    Loop loop = MeasureLoop(cut->GetPoints(), size, ids, result.Axis, across, origin);
    open[k] = open[k] || !loop.Closed;
    result.List[k].Loops += 1;
    loops[k].push_back(std::move(loop));
  }
  for (int k = 0; k < count; ++k)
  {
    Section& section = result.List[k];
    if (open[k] || section.Loops == 0)
      section.Area = std::numeric_limits<double>::quiet_NaN();
    else
      Combine(section, loops[k]);
  }
  return result;
}

Vec PrincipalAxis(vtkPolyData* surface)
{
  const vtkIdType n = surface ? surface->GetNumberOfPoints() : 0;
  if (n < 2)
    throw std::invalid_argument("a principal axis needs at least two points");
  Vec mean{ {} };
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double* p = surface->GetPoint(i);
    for (int j = 0; j < 3; ++j)
      mean[j] += p[j] / static_cast<double>(n);
  }
  double covariance[3][3] = {};
  for (vtkIdType i = 0; i < n; ++i)
  {
    const double* p = surface->GetPoint(i);
    const double d[3] = { p[0] - mean[0], p[1] - mean[1], p[2] - mean[2] };
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        covariance[a][b] += d[a] * d[b];
  }
  double* rows[3] = { covariance[0], covariance[1], covariance[2] };
  double eigenvalues[3], vectors[3][3];
  double* columns[3] = { vectors[0], vectors[1], vectors[2] };
  vtkMath::Jacobi(rows, eigenvalues, columns); // sorted by decreasing eigenvalue, as columns
  Vec axis{ { vectors[0][0], vectors[1][0], vectors[2][0] } };
  const int largest = static_cast<int>(std::max_element(axis.begin(), axis.end(),
                                         [](double a, double b) { return std::fabs(a) < std::fabs(b); }) -
                                       axis.begin());
  if (axis[largest] < 0)
    for (double& c : axis)
      c = -c;
  return Normalized(axis);
}
}
