/**
 * @brief   Vessels with known answers for the probe and quantity tests: a tube whose radius
 *          narrows by a cosine over the stented segment, a thin stent shell around that segment,
 *          placed along any axis, at any scale and far from the origin, written as an ISR scene.
 */
#ifndef isrVesselFixture_h
#define isrVesselFixture_h

#include "vtkISRBinWriter.h"
#include "vtkISRMeshBuffer.h"
#include "vtkISRScene.h"

#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace isrVessel
{
using Vec = std::array<double, 3>;

/// The vessel in its own frame: along z from 0 to Length, radius R0 but in the stented segment
/// [Centre - HalfWidth, Centre + HalfWidth], where it narrows by Depth at the centre.
struct Shape
{
  double R0 = 1.0;
  double Length = 12.0;
  double Centre = 6.0;
  double HalfWidth = 3.0;
  double Depth = 0.3;
  double StentThickness = 0.04; ///< the stent shell spans R0 -/+ half of it
  int Around = 256;
  int Along = 240;

  double Radius(double z) const
  {
    const double u = (z - this->Centre) / this->HalfWidth;
    return std::fabs(u) >= 1 ? this->R0 : this->R0 - this->Depth * 0.5 * (1 + std::cos(M_PI * u));
  }
  /// A polygon of `Around` sides inscribed in a circle of radius r has this area.
  double PolygonArea(double r) const
  {
    return 0.5 * this->Around * r * r * std::sin(2 * M_PI / this->Around);
  }
  /// Integral of f over [a, b] by Simpson's rule on 20000 intervals.
  static double Integral(const std::function<double(double)>& f, double a, double b)
  {
    const int n = 20000;
    const double h = (b - a) / n;
    double sum = f(a) + f(b);
    for (int i = 1; i < n; ++i)
      sum += f(a + i * h) * (i % 2 ? 4 : 2);
    return sum * h / 3;
  }
  double LumenVolume() const
  {
    return Integral([this](double z) { return this->PolygonArea(this->Radius(z)); }, 0, this->Length);
  }
  double NeointimaVolume() const
  {
    return Integral([this](double z)
      { return this->PolygonArea(this->R0) - this->PolygonArea(this->Radius(z)); },
      this->Centre - this->HalfWidth, this->Centre + this->HalfWidth);
  }
};

/// Where the vessel is put: its z axis along Axis (unit), scaled by Scale, its origin at Offset.
struct Placement
{
  Vec Axis{ { 0, 0, 1 } };
  double Scale = 1.0;
  Vec Offset{ { 0, 0, 0 } };

  /// Two unit vectors across the axis.
  std::array<Vec, 2> Across() const
  {
    const Vec helper = std::fabs(this->Axis[0]) < 0.9 ? Vec{ { 1, 0, 0 } } : Vec{ { 0, 1, 0 } };
    Vec u{ { this->Axis[1] * helper[2] - this->Axis[2] * helper[1],
      this->Axis[2] * helper[0] - this->Axis[0] * helper[2],
      this->Axis[0] * helper[1] - this->Axis[1] * helper[0] } };
    const double n = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (double& c : u)
      c /= n;
    const Vec v{ { this->Axis[1] * u[2] - this->Axis[2] * u[1], this->Axis[2] * u[0] - this->Axis[0] * u[2],
      this->Axis[0] * u[1] - this->Axis[1] * u[0] } };
    return { { u, v } };
  }
  Vec Map(double x, double y, double z) const
  {
    const auto [u, v] = this->Across();
    Vec p{};
    for (int i = 0; i < 3; ++i)
      p[i] = this->Offset[i] + this->Scale * (x * u[i] + y * v[i] + z * this->Axis[i]);
    return p;
  }
};

/// A tube of radius(z) over [z0, z1] with rings at `along` stations (optionally a half, y >= 0,
/// and optionally closed at its ends by fans); `value` gives each vertex an attribute.
inline vtkISRMeshBuffer Tube(const Shape& shape, const Placement& where,
  const std::function<double(double)>& radius, double z0, double z1, int along, bool inward,
  bool half = false)
{
  vtkISRMeshBuffer mesh;
  const int around = half ? shape.Around / 2 + 1 : shape.Around;
  for (int j = 0; j <= along; ++j)
  {
    const double z = z0 + (z1 - z0) * j / along;
    for (int i = 0; i < around; ++i)
    {
      const double phi = 2 * M_PI * i / shape.Around;
      const Vec p = where.Map(radius(z) * std::cos(phi), radius(z) * std::sin(phi), z);
      mesh.AddVertex(p[0], p[1], p[2]);
    }
  }
  const int columns = half ? around - 1 : around;
  for (int j = 0; j < along; ++j)
    for (int i = 0; i < columns; ++i)
    {
      const auto a = static_cast<std::uint32_t>(j * around + i);
      const auto b = static_cast<std::uint32_t>(j * around + (i + 1) % around);
      const auto c = b + around, d = a + around;
      if (inward)
        mesh.AddQuad(a, d, c, b);
      else
        mesh.AddQuad(a, b, c, d);
    }
  mesh.ComputeNormals();
  return mesh;
}

/// Closes a full tube made by Tube() at both ends with a fan to a centre vertex each.
inline void CloseEnds(vtkISRMeshBuffer& mesh, const Shape& shape, const Placement& where, int along)
{
  for (int end = 0; end < 2; ++end)
  {
    const double z = end ? shape.Length : 0.0;
    const Vec c = where.Map(0, 0, z);
    const std::uint32_t centre = mesh.AddVertex(c[0], c[1], c[2]);
    const std::uint32_t ring = end ? static_cast<std::uint32_t>(along * shape.Around) : 0;
    for (int i = 0; i < shape.Around; ++i)
    {
      const std::uint32_t a = ring + i, b = ring + (i + 1) % shape.Around;
      if (end)
        mesh.AddTriangle(centre, a, b);
      else
        mesh.AddTriangle(centre, b, a);
    }
  }
  mesh.ComputeNormals();
}

struct SceneOptions
{
  bool Stent = true;
  bool WriteAxis = true;
  bool Half = false;   ///< the lumen cut in half along its length (open sections)
  bool Closed = false; ///< the lumen closed at its ends (a cast)
  int TimeSteps = 1;
  /// The narrowing at step t is Depth * (t + 1) / TimeSteps.
};

/// The vertex's own z (position along the vessel, in its frame) as an attribute "z".
inline std::vector<float> AlongValues(const vtkISRMeshBuffer& mesh, const Placement& where)
{
  std::vector<float> values;
  for (std::size_t v = 0; v < mesh.Positions.size(); v += 3)
  {
    double s = 0;
    for (int i = 0; i < 3; ++i)
      s += (mesh.Positions[v + i] - where.Offset[i]) * where.Axis[i];
    values.push_back(static_cast<float>(s / where.Scale));
  }
  return values;
}

/// Writes `directory`/scene.isr: elements lumen (attribute "z") and, optionally, stent.
inline std::string WriteScene(
  const std::string& directory, const Shape& base, const Placement& where, const SceneOptions& options)
{
  vtkISRScene scene;
  scene.Name = "vessel";
  scene.LengthUnit = "mm";
  scene.Variants = { "full" };
  scene.Elements.push_back({ "lumen", { { 0.8, 0.4, 0.4 } }, 0.3, 30.0 });
  if (options.Stent)
    scene.Elements.push_back({ "stent", { { 0.7, 0.7, 0.7 } }, 0.3, 30.0 });
  if (options.WriteAxis)
    scene.Axis = where.Axis;
  vtkISRScene::Attribute z;
  z.Name = "z";
  z.Elements = { "lumen" };
  scene.Attributes.push_back(z);
  scene.MeshPattern = "{element}_{timestep:02}.bin";
  scene.Directory = directory;
  std::filesystem::create_directories(directory);
  for (int t = 0; t < options.TimeSteps; ++t)
  {
    scene.TimeSteps.push_back({ t, 10.0 * t });
    Shape shape = base;
    shape.Depth = base.Depth * (t + 1) / options.TimeSteps;
    vtkISRMeshBuffer lumen = Tube(
      shape, where, [&](double s) { return shape.Radius(s); }, 0, shape.Length, shape.Along, true,
      options.Half);
    if (options.Closed)
      CloseEnds(lumen, shape, where, shape.Along);
    vtkISRBinWriter::WriteMesh(scene.MeshPath(0, 0, t), lumen.View());
    const std::vector<float> values = AlongValues(lumen, where);
    vtkISRBinWriter::WriteAttribute(
      vtkISRScene::AttributePath(scene.MeshPath(0, 0, t), "z"), "z", values.data(), values.size());
    if (options.Stent)
    {
      const double z0 = shape.Centre - shape.HalfWidth, z1 = shape.Centre + shape.HalfWidth;
      const int along = shape.Along / 4;
      vtkISRMeshBuffer stent = Tube(
        shape, where, [&](double) { return shape.R0 - 0.5 * shape.StentThickness; }, z0, z1, along, true);
      stent.Append(Tube(
        shape, where, [&](double) { return shape.R0 + 0.5 * shape.StentThickness; }, z0, z1, along, false));
      vtkISRBinWriter::WriteMesh(scene.MeshPath(0, 1, t), stent.View());
    }
  }
  const std::string path = directory + "/scene.isr";
  scene.Save(path);
  return path;
}
}

#endif
