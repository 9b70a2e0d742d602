/**
 * @brief   Models unlike the demo scene, for the invariance and exactness tests of the depth cues:
 *          generated in the test, triangles only, in reference units (diagonals of 2 to 7), and
 *          the same model scaled and moved with its points stored as 32-bit floats, as the BIN
 *          readers deliver them.
 */
#ifndef isrTestShapes_h
#define isrTestShapes_h

#include "vtkAppendPolyData.h"
#include "vtkBoundingBox.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataNormals.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace isrTestShapes
{
using Point = std::array<double, 3>;

/// A grid of (u, v) in [0, 1]^2 mapped through `surface`, as triangles; `keep` drops cells
/// (a hole) by their centre.
inline vtkSmartPointer<vtkPolyData> Grid(int nu, int nv, const std::function<Point(double, double)>& surface,
  const std::function<bool(double, double)>& keep = nullptr)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i)
    {
      const Point p = surface(static_cast<double>(i) / nu, static_cast<double>(j) / nv);
      points->InsertNextPoint(p.data());
    }
  auto triangles = vtkSmartPointer<vtkCellArray>::New();
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i)
    {
      if (keep && !keep((i + 0.5) / nu, (j + 0.5) / nv))
        continue;
      const vtkIdType a = j * (nu + 1) + i, b = a + 1, c = a + nu + 1, d = c + 1;
      const vtkIdType first[3] = { a, b, d }, second[3] = { a, d, c };
      triangles->InsertNextCell(3, first);
      triangles->InsertNextCell(3, second);
    }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(triangles);
  return data;
}

/// An axis-aligned box [lo, hi] as 12 triangles (closed, outward).
inline vtkSmartPointer<vtkPolyData> Box(const Point& lo, const Point& hi)
{
  auto points = vtkSmartPointer<vtkPoints>::New();
  for (int k = 0; k < 8; ++k)
    points->InsertNextPoint((k & 1) ? hi[0] : lo[0], (k & 2) ? hi[1] : lo[1], (k & 4) ? hi[2] : lo[2]);
  const vtkIdType faces[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
    { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
  auto triangles = vtkSmartPointer<vtkCellArray>::New();
  for (const auto& f : faces)
  {
    const vtkIdType a[3] = { f[0], f[1], f[2] }, b[3] = { f[0], f[2], f[3] };
    triangles->InsertNextCell(3, a);
    triangles->InsertNextCell(3, b);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(triangles);
  return data;
}

/// A cylinder of `radius` along z from z0 to z1 at (x, y), without caps (open) or with them.
inline vtkSmartPointer<vtkPolyData> Cylinder(
  double x, double y, double radius, double z0, double z1, int sides = 48, int rings = 16)
{
  constexpr double Pi = 3.14159265358979323846;
  return Grid(sides, rings,
    [=](double u, double v) -> Point {
      return { x + radius * std::cos(2 * Pi * u), y + radius * std::sin(2 * Pi * u), z0 + (z1 - z0) * v };
    });
}

inline vtkSmartPointer<vtkPolyData> Sphere(const Point& centre, double radius)
{
  vtkNew<vtkSphereSource> sphere;
  sphere->SetCenter(centre.data());
  sphere->SetRadius(radius);
  sphere->SetThetaResolution(64);
  sphere->SetPhiResolution(32);
  sphere->Update();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->DeepCopy(sphere->GetOutput());
  data->GetPointData()->SetNormals(nullptr);
  return data;
}

inline vtkSmartPointer<vtkPolyData> Append(const std::vector<vtkSmartPointer<vtkPolyData>>& parts)
{
  vtkNew<vtkAppendPolyData> append;
  for (const auto& part : parts)
    append->AddInputData(part);
  append->Update();
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->DeepCopy(append->GetOutput());
  return data;
}

/// The model: a sphere on a slab with a post beside it (closed parts, diagonal ~3.4).
inline vtkSmartPointer<vtkPolyData> SphereOnSlabWithPost()
{
  auto post = Cylinder(0.85, 0.55, 0.12, 0.1, 1.1);
  return Append({ Box({ -1.3, -1.0, 0.0 }, { 1.3, 1.0, 0.1 }), Sphere({ -0.1, -0.1, 0.6 }, 0.5), post,
    Sphere({ 0.85, 0.55, 1.1 }, 0.12) });
}

/// A stent-like ring of thin struts (square section `width`) zig-zagging around the z axis.
inline vtkSmartPointer<vtkPolyData> StrutRing(double width = 0.04)
{
  constexpr double Pi = 3.14159265358979323846;
  std::vector<vtkSmartPointer<vtkPolyData>> parts;
  const int struts = 8;
  for (int k = 0; k < struts; ++k)
  {
    // Each strut a box along x, rotated into place by hand: the corners of its eight vertices.
    const double a0 = 2 * Pi * k / struts, a1 = 2 * Pi * (k + 1) / struts;
    const Point p0 = { std::cos(a0), std::sin(a0), (k % 2) ? 0.8 : -0.8 };
    const Point p1 = { std::cos(a1), std::sin(a1), (k % 2) ? -0.8 : 0.8 };
    auto bar = Box({ 0, -0.5 * width, -0.5 * width }, { 1, 0.5 * width, 0.5 * width });
    const Point axis = { p1[0] - p0[0], p1[1] - p0[1], p1[2] - p0[2] };
    const double length = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    const Point e0 = { axis[0] / length, axis[1] / length, axis[2] / length };
    // A side direction perpendicular to the strut and to the ring's radius.
    const Point radial = { std::cos(0.5 * (a0 + a1)), std::sin(0.5 * (a0 + a1)), 0 };
    Point e1 = { e0[1] * radial[2] - e0[2] * radial[1], e0[2] * radial[0] - e0[0] * radial[2],
      e0[0] * radial[1] - e0[1] * radial[0] };
    const double n1 = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]);
    for (double& c : e1)
      c /= n1;
    const Point e2 = { e0[1] * e1[2] - e0[2] * e1[1], e0[2] * e1[0] - e0[0] * e1[2],
      e0[0] * e1[1] - e0[1] * e1[0] };
    vtkPoints* points = bar->GetPoints();
    for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i)
    {
      const double* q = points->GetPoint(i);
      const double s = q[0] * length;
      points->SetPoint(i, p0[0] + s * e0[0] + q[1] * e1[0] + q[2] * e2[0],
        p0[1] + s * e0[1] + q[1] * e1[1] + q[2] * e2[1], p0[2] + s * e0[2] + q[1] * e1[2] + q[2] * e2[2]);
    }
    parts.push_back(bar);
  }
  return Append(parts);
}

/// A flat sheet on z = 0, 3 x 1.2, with a round hole: an unrolled map, open, zero thickness.
inline vtkSmartPointer<vtkPolyData> FlatSheetWithHole()
{
  return Grid(
    90, 36,
    [](double u, double v) -> Point {
      return { 3.0 * u, 1.2 * v, 0.0 };
    },
    [](double u, double v)
    {
      const double x = 3.0 * u - 1.0, y = 1.2 * v - 0.6;
      return x * x + y * y > 0.3 * 0.3;
    });
}

/// An open tube six times longer than wide, along x (a vessel segment without caps).
inline vtkSmartPointer<vtkPolyData> OpenTube()
{
  constexpr double Pi = 3.14159265358979323846;
  return Grid(96, 48,
    [=](double u, double v) -> Point {
      return { 6.0 * u, 0.5 * std::cos(2 * Pi * v), 0.5 * std::sin(2 * Pi * v) };
    });
}

struct Placement
{
  double Scale = 1.0;
  double Offset = 0.0; ///< distance of the model's centre from the origin, in model diagonals
  std::string Name() const
  {
    char text[64];
    std::snprintf(text, sizeof(text), "scale %g, %g diagonals away", this->Scale, this->Offset);
    return text;
  }
};

/// The direction the placements move a model in (not along an axis).
inline Point OffsetDirection()
{
  const double n = std::sqrt(0.6 * 0.6 + 0.48 * 0.48 + 0.64 * 0.64);
  return { 0.6 / n, -0.48 / n, 0.64 / n };
}

/// p' = scale * p + offset * diagonal' * direction, rounded to float as a BIN file stores it;
/// the normals are the reference model's (a uniform scale and a translation keep them).
inline vtkSmartPointer<vtkPolyData> Placed(vtkPolyData* model, const Placement& placement)
{
  vtkNew<vtkPolyDataNormals> normals;
  normals->SetInputData(model);
  normals->SplittingOff();
  normals->ConsistencyOff();
  normals->AutoOrientNormalsOff();
  normals->ComputeCellNormalsOff();
  normals->Update();
  const double diagonal = vtkBoundingBox(model->GetBounds()).GetDiagonalLength();
  const Point direction = OffsetDirection();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToFloat();
  points->SetNumberOfPoints(model->GetNumberOfPoints());
  for (vtkIdType i = 0; i < model->GetNumberOfPoints(); ++i)
  {
    const double* p = model->GetPoint(i);
    double q[3];
    for (int c = 0; c < 3; ++c)
      q[c] = placement.Scale * p[c] + placement.Offset * placement.Scale * diagonal * direction[c];
    points->SetPoint(i, q);
  }
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  data->SetPolys(model->GetPolys());
  data->GetPointData()->SetNormals(normals->GetOutput()->GetPointData()->GetNormals());
  return data;
}
}

#endif
