#include "vtkISRDemoScene.h"

#include "vtkISRBinWriter.h"
#include "vtkISRMeshBuffer.h"
#include "vtkISRRandom.h"
#include "vtkISRScene.h"
#include "vtkISRStagingFolder.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <vector>

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double TwoPi = 2.0 * Pi;

// Geometry in millimetres.
constexpr double VesselLength = 16.0;
constexpr double LumenRadius = 1.5; // R0, also the radius of the strut centrelines
constexpr double WallThickness = 0.5;
constexpr double StentStart = 3.0;
constexpr double StentEnd = 13.0;
constexpr double StrutRadius = 0.06;
constexpr int StrutsPerFamily = 8;
constexpr double HelixTwist = 0.436; // rad/mm: diamond cells about 1.8 mm long
constexpr double SeriesDays = 180.0;
constexpr double GrowthDays = 60.0;

// Flow: blood viscosity (Pa s) and a resting coronary flow rate (m^3/s, about 72 ml/min).
constexpr double Viscosity = 3.5e-3;
constexpr double FlowRate = 1.2e-6;

struct Resolution
{
  int Around;        // lumen and wall samples around the circumference (full vessel)
  int AlongLumen;    // lumen samples along z
  int AlongWall;     // wall samples along z
  int TubeSides;     // strut cross-section sides
  double StrutPerMm; // strut centreline samples per mm
};

Resolution GetResolution(vtkISRDemoScene::Size size, bool proxy)
{
  Resolution r{};
  switch (size)
  {
    case vtkISRDemoScene::Size::Small:
      r = { 64, 128, 43, 6, 8.0 };
      break;
    case vtkISRDemoScene::Size::Medium:
      r = { 192, 480, 160, 8, 20.0 };
      break;
    case vtkISRDemoScene::Size::Large:
      r = { 768, 1280, 427, 12, 40.0 };
      break;
  }
  if (proxy)
  {
    r.Around = std::max(16, r.Around / 8);
    r.AlongLumen = std::max(16, r.AlongLumen / 8);
    r.AlongWall = std::max(6, r.AlongWall / 8);
    r.TubeSides = 4;
    r.StrutPerMm = std::max(1.5, r.StrutPerMm / 8);
  }
  return r;
}

/// A smooth, periodic-in-theta field in [-1, 1]: a few random waves.
struct NoiseField
{
  struct Wave
  {
    int M;
    double K, Phase, Amplitude;
  };
  std::vector<Wave> Waves;

  explicit NoiseField(std::uint64_t seed)
  {
    vtkISRRandom random{ seed };
    double total = 0;
    for (int i = 0; i < 6; ++i)
    {
      Wave w{ 1 + static_cast<int>(random.Next() % 6), random.Uniform(0.4, 2.5), random.Uniform(0, TwoPi),
        random.Uniform(0.5, 1.0) };
      total += w.Amplitude;
      this->Waves.push_back(w);
    }
    for (auto& w : this->Waves)
      w.Amplitude /= total;
  }

  double operator()(double theta, double z) const
  {
    double value = 0;
    for (const auto& w : this->Waves)
      value += w.Amplitude * std::sin(w.M * theta + w.K * z + w.Phase);
    return value;
  }
};

/// The biology of one time step: neointima thickness and wall shear stress as functions.
struct Model
{
  double Growth; // 0 at implantation, saturating towards 1
  const NoiseField* Noise;

  static double WrappedDistance(double u, double period)
  {
    u = std::fmod(u, period);
    if (u < 0)
      u += period;
    return std::min(u, period - u);
  }

  /// Distance on the cylinder surface (mm) from (theta, z) to the nearest strut centreline.
  static double StrutDistance(double theta, double z)
  {
    const double spacing = TwoPi / StrutsPerFamily;
    const double hoops = std::min(std::abs(z - StentStart), std::abs(z - StentEnd));
    if (z < StentStart || z > StentEnd)
      return hoops;
    const double slope = std::sqrt(1.0 + LumenRadius * LumenRadius * HelixTwist * HelixTwist);
    const double dz = z - StentStart;
    const double up = WrappedDistance(theta - HelixTwist * dz, spacing) * LumenRadius / slope;
    const double down = WrappedDistance(theta + HelixTwist * dz, spacing) * LumenRadius / slope;
    return std::min(hoops, std::min(up, down));
  }

  /// Injury envelope: the stented segment, with more growth at its edges, fading outside.
  static double Envelope(double z)
  {
    double inside;
    if (z < StentStart)
      inside = std::exp(-std::pow((StentStart - z) / 1.2, 2));
    else if (z > StentEnd)
      inside = std::exp(-std::pow((z - StentEnd) / 1.2, 2));
    else
      inside = 1.0;
    const double edges =
      0.35 * (std::exp(-std::pow((z - StentStart) / 0.6, 2)) + std::exp(-std::pow((z - StentEnd) / 0.6, 2)));
    return inside + edges;
  }

  double Thickness(double theta, double z) const
  {
    const double d = StrutDistance(theta, z);
    const double local = 0.16 + 0.22 * std::exp(-std::pow(d / 0.2, 2)) + 0.05 * (*this->Noise)(theta, z);
    return std::max(0.0, this->Growth * Envelope(z) * local);
  }

  double LumenRadiusAt(double theta, double z) const { return LumenRadius - this->Thickness(theta, z); }

  double OuterRadiusAt(double z) const
  {
    return LumenRadius + WallThickness + 0.12 * this->Growth * std::min(1.0, Envelope(z));
  }

  double ShearStress(double theta, double z) const
  {
    const double h = this->Thickness(theta, z);
    const double r = (LumenRadius - h) * 1e-3; // metres
    double tau = 4.0 * Viscosity * FlowRate / (Pi * r * r * r);
    // Recirculation behind struts that still stand in the flow lowers the shear.
    if (z >= StentStart - 0.2 && z <= StentEnd + 0.2)
    {
      const double exposure = std::clamp(1.0 - h / (2.0 * StrutRadius), 0.0, 1.0);
      const double d = StrutDistance(theta, z);
      tau *= 1.0 - 0.7 * exposure * std::exp(-std::pow(d / 0.15, 2));
    }
    return tau;
  }
};

struct Cylinder
{
  bool Clipped;
  int Around; // full-vessel samples around

  int Columns() const { return this->Clipped ? this->Around / 2 + 1 : this->Around; }
  double Theta(int i) const { return TwoPi * i / this->Around; }
  int Next(int i) const { return this->Clipped ? i + 1 : (i + 1) % this->Around; }
  int Quads() const { return this->Clipped ? this->Columns() - 1 : this->Columns(); }
};

double ZAt(int j, int samples)
{
  return VesselLength * j / (samples - 1);
}

struct LumenMesh
{
  vtkISRMeshBuffer Mesh;
  std::vector<float> Wss, Thickness;
};

LumenMesh MakeLumen(const Model& model, const Resolution& res, bool clipped)
{
  LumenMesh out;
  const Cylinder cyl{ clipped, res.Around };
  const int columns = cyl.Columns();
  for (int j = 0; j < res.AlongLumen; ++j)
  {
    const double z = ZAt(j, res.AlongLumen);
    for (int i = 0; i < columns; ++i)
    {
      const double theta = cyl.Theta(i);
      const double r = model.LumenRadiusAt(theta, z);
      out.Mesh.AddVertex(r * std::cos(theta), r * std::sin(theta), z);
      out.Wss.push_back(static_cast<float>(model.ShearStress(theta, z)));
      out.Thickness.push_back(static_cast<float>(model.Thickness(theta, z)));
    }
  }
  for (int j = 0; j + 1 < res.AlongLumen; ++j)
  {
    for (int i = 0; i < cyl.Quads(); ++i)
    {
      const auto a = static_cast<std::uint32_t>(j * columns + i);
      const auto b = static_cast<std::uint32_t>(j * columns + cyl.Next(i));
      const auto c = b + static_cast<std::uint32_t>(columns);
      const auto d = a + static_cast<std::uint32_t>(columns);
      out.Mesh.AddQuad(a, d, c, b); // normals face the axis: the blood side
    }
  }
  out.Mesh.ComputeNormals();
  return out;
}

/// A flat strip between two radius profiles; separate vertices give it hard edges.
template<typename InnerFn, typename OuterFn, typename PointFn>
vtkISRMeshBuffer MakeStrip(int samples, InnerFn inner, OuterFn outer, PointFn point, bool flip)
{
  vtkISRMeshBuffer strip;
  for (int k = 0; k < samples; ++k)
  {
    double p[3];
    point(k, inner(k), p);
    strip.AddVertex(p[0], p[1], p[2]);
    point(k, outer(k), p);
    strip.AddVertex(p[0], p[1], p[2]);
  }
  for (int k = 0; k + 1 < samples; ++k)
  {
    const auto in0 = static_cast<std::uint32_t>(2 * k), out0 = in0 + 1, in1 = in0 + 2, out1 = in0 + 3;
    if (flip)
      strip.AddQuad(in0, in1, out1, out0);
    else
      strip.AddQuad(in0, out0, out1, in1);
  }
  strip.ComputeNormals();
  return strip;
}

vtkISRMeshBuffer MakeWall(const Model& model, const Resolution& res, bool clipped)
{
  vtkISRMeshBuffer wall;
  const Cylinder cyl{ clipped, res.Around };
  const int columns = cyl.Columns();
  for (int j = 0; j < res.AlongWall; ++j)
  {
    const double z = ZAt(j, res.AlongWall);
    const double r = model.OuterRadiusAt(z);
    for (int i = 0; i < columns; ++i)
    {
      const double theta = cyl.Theta(i);
      wall.AddVertex(r * std::cos(theta), r * std::sin(theta), z);
    }
  }
  for (int j = 0; j + 1 < res.AlongWall; ++j)
  {
    for (int i = 0; i < cyl.Quads(); ++i)
    {
      const auto a = static_cast<std::uint32_t>(j * columns + i);
      const auto b = static_cast<std::uint32_t>(j * columns + cyl.Next(i));
      wall.AddQuad(a, b, b + static_cast<std::uint32_t>(columns), a + static_cast<std::uint32_t>(columns));
    }
  }
  wall.ComputeNormals();

  // End rings close the tissue at both vessel ends, sampled like the lumen so their inner edges
  // meet it exactly.
  const int ringSamples = clipped ? columns : res.Around + 1;
  for (const double z : { 0.0, VesselLength })
  {
    auto theta = [&](int k) { return cyl.Theta(k % res.Around); };
    wall.Append(MakeStrip(
      ringSamples, [&](int k) { return model.LumenRadiusAt(theta(k), z); },
      [&](int) { return model.OuterRadiusAt(z); },
      [&](int k, double r, double* p)
      {
        p[0] = r * std::cos(theta(k));
        p[1] = r * std::sin(theta(k));
        p[2] = z;
      },
      z == 0.0));
  }
  if (clipped)
  {
    // The two cut faces in the plane y = 0 (theta = 0 and theta = pi), facing -y.
    for (const double theta : { 0.0, Pi })
    {
      const double sign = theta == 0.0 ? 1.0 : -1.0;
      wall.Append(MakeStrip(
        res.AlongLumen, [&](int k) { return model.LumenRadiusAt(theta, ZAt(k, res.AlongLumen)); },
        [&](int k) { return model.OuterRadiusAt(ZAt(k, res.AlongLumen)); },
        [&](int k, double r, double* p)
        {
          p[0] = sign * r;
          p[1] = 0.0;
          p[2] = ZAt(k, res.AlongLumen);
        },
        theta != 0.0));
    }
  }
  return wall;
}

/// A strut centreline on the cylinder: theta and z linear in the parameter.
struct StrutPath
{
  double Theta0, Theta1, Z0, Z1;
};

std::vector<StrutPath> StentPaths()
{
  std::vector<StrutPath> paths;
  const double length = StentEnd - StentStart;
  for (int k = 0; k < StrutsPerFamily; ++k)
  {
    const double theta = TwoPi * k / StrutsPerFamily;
    paths.push_back({ theta, theta + HelixTwist * length, StentStart, StentEnd });
    paths.push_back({ theta, theta - HelixTwist * length, StentStart, StentEnd });
  }
  paths.push_back({ 0.0, TwoPi, StentStart, StentStart });
  paths.push_back({ 0.0, TwoPi, StentEnd, StentEnd });
  return paths;
}

/// Parameter intervals of a path that lie in the kept half (theta mod 2 pi in [0, pi]).
std::vector<std::pair<double, double>> KeptIntervals(const StrutPath& path, bool clipped)
{
  if (!clipped)
    return { { 0.0, 1.0 } };
  std::vector<double> cuts{ 0.0, 1.0 };
  const double lo = std::min(path.Theta0, path.Theta1), hi = std::max(path.Theta0, path.Theta1);
  for (double m = std::ceil(lo / Pi); m * Pi <= hi; m += 1.0)
  {
    const double u = (m * Pi - path.Theta0) / (path.Theta1 - path.Theta0);
    if (u > 0.0 && u < 1.0)
      cuts.push_back(u);
  }
  std::sort(cuts.begin(), cuts.end());
  std::vector<std::pair<double, double>> kept;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
  {
    const double mid = 0.5 * (cuts[i] + cuts[i + 1]);
    double theta = std::fmod(path.Theta0 + mid * (path.Theta1 - path.Theta0), TwoPi);
    if (theta < 0)
      theta += TwoPi;
    if (theta <= Pi && cuts[i + 1] - cuts[i] > 1e-9)
      kept.emplace_back(cuts[i], cuts[i + 1]);
  }
  return kept;
}

void SweepTube(vtkISRMeshBuffer& out, const StrutPath& path, double u0, double u1, const Resolution& res)
{
  const double dTheta = (path.Theta1 - path.Theta0) * (u1 - u0);
  const double dZ = (path.Z1 - path.Z0) * (u1 - u0);
  const double length = std::sqrt(std::pow(LumenRadius * dTheta, 2) + dZ * dZ);
  const int samples = std::max(2, static_cast<int>(std::ceil(length * res.StrutPerMm)) + 1);
  const int sides = res.TubeSides;
  vtkISRMeshBuffer tube;
  // Tangent direction is constant in the (theta, z) frame; the radial direction is the normal.
  const double dsTheta = LumenRadius * (path.Theta1 - path.Theta0), dsZ = path.Z1 - path.Z0;
  const double norm = std::sqrt(dsTheta * dsTheta + dsZ * dsZ);
  const double tTheta = dsTheta / norm, tZ = dsZ / norm;
  std::vector<std::array<double, 3>> centres, tangents, radials, binormals;
  for (int s = 0; s < samples; ++s)
  {
    const double u = u0 + (u1 - u0) * s / (samples - 1);
    const double theta = path.Theta0 + u * (path.Theta1 - path.Theta0);
    const double z = path.Z0 + u * (path.Z1 - path.Z0);
    const std::array<double, 3> radial{ { std::cos(theta), std::sin(theta), 0.0 } };
    const std::array<double, 3> around{ { -std::sin(theta), std::cos(theta), 0.0 } };
    const std::array<double, 3> tangent{ { tTheta * around[0], tTheta * around[1], tZ } };
    // binormal = tangent x radial
    const std::array<double, 3> binormal{ { tangent[1] * radial[2] - tangent[2] * radial[1],
      tangent[2] * radial[0] - tangent[0] * radial[2], tangent[0] * radial[1] - tangent[1] * radial[0] } };
    centres.push_back({ { LumenRadius * radial[0], LumenRadius * radial[1], z } });
    tangents.push_back(tangent);
    radials.push_back(radial);
    binormals.push_back(binormal);
    for (int k = 0; k < sides; ++k)
    {
      const double phi = TwoPi * k / sides;
      const double c = std::cos(phi) * StrutRadius, sn = std::sin(phi) * StrutRadius;
      tube.AddVertex(centres.back()[0] + c * radial[0] + sn * binormal[0],
        centres.back()[1] + c * radial[1] + sn * binormal[1],
        centres.back()[2] + c * radial[2] + sn * binormal[2]);
    }
  }
  for (int s = 0; s + 1 < samples; ++s)
  {
    for (int k = 0; k < sides; ++k)
    {
      const auto a = static_cast<std::uint32_t>(s * sides + k);
      const auto b = static_cast<std::uint32_t>(s * sides + (k + 1) % sides);
      tube.AddQuad(a, b, b + static_cast<std::uint32_t>(sides), a + static_cast<std::uint32_t>(sides));
    }
  }
  tube.ComputeNormals();
  out.Append(tube);

  // Flat caps with their own vertices.
  for (const int end : { 0, samples - 1 })
  {
    vtkISRMeshBuffer cap;
    const auto& c0 = centres[end];
    const std::uint32_t centre = cap.AddVertex(c0[0], c0[1], c0[2]);
    for (int k = 0; k < sides; ++k)
    {
      const float* p = &tube.Positions[3 * static_cast<std::size_t>(end * sides + k)];
      cap.AddVertex(p[0], p[1], p[2]);
    }
    for (int k = 0; k < sides; ++k)
    {
      const auto ring = static_cast<std::uint32_t>(1 + k),
                 next = static_cast<std::uint32_t>(1 + (k + 1) % sides);
      if (end == 0)
        cap.AddTriangle(centre, next, ring);
      else
        cap.AddTriangle(centre, ring, next);
    }
    cap.ComputeNormals();
    out.Append(cap);
  }
}

vtkISRMeshBuffer MakeStent(const Resolution& res, bool clipped)
{
  vtkISRMeshBuffer stent;
  for (const StrutPath& path : StentPaths())
  {
    for (const auto& interval : KeptIntervals(path, clipped))
    {
      SweepTube(stent, path, interval.first, interval.second, res);
    }
  }
  return stent;
}

vtkISRScene MakeSceneDescription(const vtkISRDemoScene::Options& options, bool proxies)
{
  vtkISRScene scene;
  scene.Name = std::string("Demo stented coronary artery (") + vtkISRDemoScene::SizeName(options.MeshSize) +
               ", seed " + std::to_string(options.Seed) + ")";
  scene.LengthUnit = "mm";
  scene.TimeUnit = "days";
  scene.Axis = { { 0.0, 0.0, 1.0 } };
  scene.Variants = { "full", "clipped" };
  vtkISRScene::Element stent{ "stent", { { 0.72, 0.73, 0.78 } }, 0.9, 80.0 };
  vtkISRScene::Element lumen{ "lumen", { { 0.86, 0.42, 0.40 } }, 0.25, 20.0 };
  vtkISRScene::Element wall{ "wall", { { 0.93, 0.80, 0.68 } }, 0.1, 10.0 };
  scene.Elements = { stent, lumen, wall };
  for (int t = 0; t < options.TimeSteps; ++t)
  {
    const double time = options.TimeSteps > 1 ? SeriesDays * t / (options.TimeSteps - 1) : 0.0;
    scene.TimeSteps.push_back({ t, time });
  }
  vtkISRScene::Attribute wss;
  wss.Name = "wss";
  wss.Unit = "Pa";
  wss.Elements = { "lumen" };
  vtkISRScene::Attribute thickness;
  thickness.Name = "thickness";
  thickness.Unit = "mm";
  thickness.Elements = { "lumen" };
  scene.Attributes = { wss, thickness };
  scene.MeshPattern = "{variant}/{element}/{element}_{timestep:04}.bin";
  if (proxies)
    scene.ProxyPattern = "{variant}/{element}/{element}_{timestep:04}.proxy.bin";
  return scene;
}

vtkISRScene::Limits ToLimits(const vtkISRMeshBuffer& mesh)
{
  const vtkISRBinFormat::Header header = vtkISRBinWriter::MakeMeshHeader(mesh.View());
  vtkISRScene::Limits limits;
  std::copy(header.Bounds, header.Bounds + 6, limits.Bounds.begin());
  limits.Vertices = header.VertexCount;
  limits.Triangles = header.TriangleCount;
  return limits;
}

struct RangeAccumulator
{
  double Low = std::numeric_limits<double>::infinity();
  double High = -std::numeric_limits<double>::infinity();
  double SmallestPositive = std::numeric_limits<double>::infinity();
  void Add(const std::vector<float>& values)
  {
    for (const float v : values)
    {
      this->Low = std::min(this->Low, static_cast<double>(v));
      this->High = std::max(this->High, static_cast<double>(v));
      if (v > 0)
        this->SmallestPositive = std::min(this->SmallestPositive, static_cast<double>(v));
    }
  }
  void Merge(const RangeAccumulator& other)
  {
    this->Low = std::min(this->Low, other.Low);
    this->High = std::max(this->High, other.High);
    this->SmallestPositive = std::min(this->SmallestPositive, other.SmallestPositive);
  }
  double SmallestPositiveOrZero() const
  {
    return std::isfinite(this->SmallestPositive) ? this->SmallestPositive : 0.0;
  }
};
}

bool vtkISRDemoScene::ParseSize(const std::string& text, Size& size)
{
  if (text == "small")
    size = Size::Small;
  else if (text == "medium")
    size = Size::Medium;
  else if (text == "large")
    size = Size::Large;
  else
    return false;
  return true;
}

const char* vtkISRDemoScene::SizeName(Size size)
{
  switch (size)
  {
    case Size::Small:
      return "small";
    case Size::Medium:
      return "medium";
    case Size::Large:
      return "large";
  }
  return "small";
}

const char* vtkISRDemoScene::SceneFileName()
{
  return "scene.isr";
}

std::string vtkISRDemoScene::Generate(const std::string& directory, const Options& options)
{
  if (options.TimeSteps < 1 || options.TimeSteps > 100000)
  {
    throw std::runtime_error("time steps: must lie in 1..100000");
  }
  vtkISRScene scene = MakeSceneDescription(options, options.Proxies);
  // Written into a staging folder and moved into place at the end, the scene file last
  // (vtkISRStagingFolder): a demo written over an open one replaces it whole or not at all.
  vtkISRStagingFolder staging(directory);
  scene.Directory = staging.GetPath();
  scene.ResetLimits();
  const NoiseField noise(options.Seed);
  for (const auto& variant : scene.Variants)
  {
    for (const auto& element : scene.Elements)
    {
      std::filesystem::create_directories(scene.Directory + "/" + variant + "/" + element.Name);
    }
  }

  const int stent = scene.FindElement("stent"), lumen = scene.FindElement("lumen"),
            wall = scene.FindElement("wall");
  std::mutex mutex;
  RangeAccumulator wssRange, thicknessRange;
  std::atomic<int> nextStep{ 0 }, done{ 0 };
  std::string firstError;
  std::atomic<bool> failed{ false };

  auto work = [&]()
  {
    RangeAccumulator wssLocal, thicknessLocal;
    for (int t = nextStep++; t < options.TimeSteps; t = nextStep++)
    {
      try
      {
        const double days = scene.TimeSteps[t].Time;
        const Model model{ 1.0 - std::exp(-days / GrowthDays), &noise };
        for (int v = 0; v < static_cast<int>(scene.Variants.size()); ++v)
        {
          const bool clipped = scene.Variants[v] == "clipped";
          for (const bool proxy : { false, true })
          {
            if (proxy && !options.Proxies)
              continue;
            const Resolution res = GetResolution(options.MeshSize, proxy);
            auto pathOf = [&](int e) { return proxy ? scene.ProxyPath(v, e, t) : scene.MeshPath(v, e, t); };

            const vtkISRMeshBuffer stentMesh = MakeStent(res, clipped);
            vtkISRBinWriter::WriteMesh(pathOf(stent), stentMesh.View());
            const LumenMesh lumenMesh = MakeLumen(model, res, clipped);
            const std::string lumenPath = pathOf(lumen);
            vtkISRBinWriter::WriteMesh(lumenPath, lumenMesh.Mesh.View());
            vtkISRBinWriter::WriteAttribute(vtkISRScene::AttributePath(lumenPath, "wss"), "wss",
              lumenMesh.Wss.data(), lumenMesh.Wss.size());
            vtkISRBinWriter::WriteAttribute(vtkISRScene::AttributePath(lumenPath, "thickness"), "thickness",
              lumenMesh.Thickness.data(), lumenMesh.Thickness.size());
            const vtkISRMeshBuffer wallMesh = MakeWall(model, res, clipped);
            vtkISRBinWriter::WriteMesh(pathOf(wall), wallMesh.View());
            if (!proxy)
            {
              wssLocal.Add(lumenMesh.Wss);
              thicknessLocal.Add(lumenMesh.Thickness);
              std::lock_guard<std::mutex> lock(mutex);
              scene.SetLimits(v, stent, t, ToLimits(stentMesh));
              scene.SetLimits(v, lumen, t, ToLimits(lumenMesh.Mesh));
              scene.SetLimits(v, wall, t, ToLimits(wallMesh));
            }
          }
        }
      }
      catch (const std::exception& e)
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (firstError.empty())
          firstError = e.what();
        failed = true;
        nextStep = options.TimeSteps;
      }
      ++done;
    }
    std::lock_guard<std::mutex> lock(mutex);
    wssRange.Merge(wssLocal);
    thicknessRange.Merge(thicknessLocal);
  };

  int threads = options.Threads > 0 ? options.Threads : static_cast<int>(std::thread::hardware_concurrency());
  threads = std::max(1, std::min(threads, options.TimeSteps));
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i)
    pool.emplace_back(work);
  if (options.Progress)
  {
    // The calling thread reports progress while the pool works.
    std::thread worker(work);
    while (done < options.TimeSteps && !failed)
    {
      options.Progress(static_cast<double>(done) / options.TimeSteps);
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    worker.join();
  }
  else
  {
    work();
  }
  for (auto& thread : pool)
    thread.join();
  if (!firstError.empty())
    throw std::runtime_error(staging.Translate(firstError));
  if (options.Progress)
    options.Progress(1.0);

  scene.Attributes[0].HasRange = true;
  scene.Attributes[0].Range = { { wssRange.Low, wssRange.High } };
  scene.Attributes[0].SmallestPositive = wssRange.SmallestPositiveOrZero();
  scene.Attributes[1].HasRange = true;
  scene.Attributes[1].Range = { { thicknessRange.Low, thicknessRange.High } };
  scene.Attributes[1].SmallestPositive = thicknessRange.SmallestPositiveOrZero();
  scene.Save(scene.Directory + "/" + SceneFileName());
  staging.Commit(SceneFileName());
  return directory + "/" + SceneFileName();
}
