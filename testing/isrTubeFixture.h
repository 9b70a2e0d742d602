// A thick-walled tube as one closed triangle surface, wound outwards, for the clip and cap tests.
#ifndef isrTubeFixture_h
#define isrTubeFixture_h

#include "vtkCellArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <array>
#include <cmath>

namespace isrTest
{
/// Radii `inner` and `outer`, z in [0, length], `around` sides, every point scaled by `scale`
/// and moved by `offset`: outer side, inner side and both end rings, sharing their points.
inline vtkSmartPointer<vtkPolyData> ThickTube(double inner = 0.6, double outer = 1.0, double length = 4.0,
  int around = 96, double scale = 1.0, const std::array<double, 3>& offset = { { 0, 0, 0 } })
{
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  // Point (ring, k): ring 0 outer z = 0, 1 outer z = length, 2 inner z = 0, 3 inner z = length.
  for (int ring = 0; ring < 4; ++ring)
    for (int k = 0; k < around; ++k)
    {
      const double theta = 2 * vtkMath::Pi() * k / around, radius = ring < 2 ? outer : inner;
      points->InsertNextPoint(offset[0] + scale * radius * std::cos(theta),
        offset[1] + scale * radius * std::sin(theta), offset[2] + scale * (ring % 2 ? length : 0.0));
    }
  auto at = [around](int ring, int k) { return static_cast<vtkIdType>(ring * around + (k % around)); };
  vtkNew<vtkCellArray> triangles;
  auto quad = [&](vtkIdType a, vtkIdType b, vtkIdType c, vtkIdType d)
  {
    const vtkIdType first[3] = { a, b, c }, second[3] = { a, c, d };
    triangles->InsertNextCell(3, first);
    triangles->InsertNextCell(3, second);
  };
  for (int k = 0; k < around; ++k)
  {
    quad(at(0, k), at(0, k + 1), at(1, k + 1), at(1, k)); // outer side, facing out
    quad(at(2, k), at(3, k), at(3, k + 1), at(2, k + 1)); // inner side, facing the axis
    quad(at(0, k), at(2, k), at(2, k + 1), at(0, k + 1)); // end ring at z = 0, facing -z
    quad(at(1, k), at(1, k + 1), at(3, k + 1), at(3, k)); // end ring at z = length, facing +z
  }
  auto tube = vtkSmartPointer<vtkPolyData>::New();
  tube->SetPoints(points);
  tube->SetPolys(triangles);
  return tube;
}
}

#endif
