#include "isrISR3DRun.h"

#include "vtkISRRandom.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace fs = std::filesystem;

namespace
{
constexpr double Pi = 3.14159265358979323846;
constexpr double AgentRadius = 0.015; // ISR3D's smc_mean_rad, mm

struct Agent
{
  double Position[3];
  double Radius;
  int Type;
  double State, Age, WssMax, NeoDist;
};

/// The vessel's shape: lumen radius, length, where the struts are and how far the neointima
/// has grown at a strut (it fades away between struts).
struct Vessel
{
  double LumenRadius, Length, StrutSpacing, Growth;

  /// How thick the neointima is at axial position x (0 at the start).
  double Neointima(double x) const
  {
    const double phase = std::fmod(x, this->StrutSpacing) / this->StrutSpacing - 0.5;
    return this->Growth * std::exp(-phase * phase * 18.0);
  }
};

/// One cylindrical layer of touching agents, at radius radiusAt(x) (NaN: no agents at x).
void AddLayer(std::vector<Agent>& agents, const Vessel& vessel, const std::function<double(double)>& radiusAt,
  int type, vtkISRRandom& random)
{
  const double spacing = 2 * AgentRadius * 0.95;
  const int rings = static_cast<int>(vessel.Length / spacing);
  for (int i = 0; i < rings; ++i)
  {
    const double x = (i + 0.5) * spacing;
    const double r = radiusAt(x);
    if (!std::isfinite(r))
      continue;
    const int around = std::max(6, static_cast<int>(2 * Pi * r / spacing));
    for (int j = 0; j < around; ++j)
    {
      const double angle = (j + 0.5 * (i % 2)) * 2 * Pi / around;
      Agent agent{};
      agent.Position[0] = x + random.Uniform(-0.1, 0.1) * AgentRadius;
      agent.Position[1] = r * std::cos(angle);
      agent.Position[2] = r * std::sin(angle);
      agent.Radius = AgentRadius * random.Uniform(0.9, 1.1);
      agent.Type = type;
      agent.State = type == 4 ? 1 : 0;
      agent.NeoDist = vessel.LumenRadius - r;
      agents.push_back(agent);
    }
  }
}

std::vector<Agent> AgentsAt(const Vessel& vessel, double growth, vtkISRRandom& random)
{
  std::vector<Agent> agents;
  const double d = 2 * AgentRadius * 0.95;
  const double R = vessel.LumenRadius;
  Vessel grown = vessel;
  grown.Growth = growth;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto at = [](double r) { return [r](double) { return r; }; };
  // The endothelium on top of the neointima, which fills layer by layer where it is thick enough.
  AddLayer(
    agents, vessel, [&](double x) { return R - grown.Neointima(x); }, 8, random);
  for (int layer = 1; layer * d < growth; ++layer)
    AddLayer(
      agents, vessel,
      [&, layer](double x)
      { return grown.Neointima(x) > layer * d ? R - grown.Neointima(x) + layer * d : nan; },
      4, random);
  AddLayer(agents, vessel, at(R + d), 5, random); // internal elastic lamina
  for (int layer = 2; layer <= 5; ++layer)
    AddLayer(agents, vessel, at(R + layer * d), 4, random); // media
  AddLayer(agents, vessel, at(R + 6 * d), 7, random);       // external elastic lamina
  // Stent struts: rings pressed into the wall, one strut wide.
  for (double x = vessel.StrutSpacing / 2; x < vessel.Length; x += vessel.StrutSpacing)
  {
    const int around = static_cast<int>(2 * Pi * (R + d / 2) / d);
    for (int j = 0; j < around; ++j)
      for (int k = -1; k <= 1; ++k)
      {
        const double angle = j * 2 * Pi / around;
        Agent strut{};
        strut.Position[0] = x + k * d;
        strut.Position[1] = (R + d / 2) * std::cos(angle);
        strut.Position[2] = (R + d / 2) * std::sin(angle);
        strut.Radius = AgentRadius;
        strut.Type = 6;
        agents.push_back(strut);
      }
  }
  for (auto& agent : agents)
  {
    const double r = std::hypot(agent.Position[1], agent.Position[2]);
    if (agent.Type == 8)
      agent.WssMax = 1.2 * std::pow(R / r, 3.0) + random.Uniform(-0.02, 0.02); // Pa: narrower, higher
    agent.Age = agent.Type == 4 ? growth * 1000 : 0;
    // As ISR3D's getScalarByName: NaN for a quantity the agent's type does not have.
    const double nan = std::numeric_limits<double>::quiet_NaN();
    if (agent.Type != 4 && agent.Type != 8)
      agent.State = agent.Age = nan;
    if (agent.Type == 6)
      agent.NeoDist = nan;
  }
  return agents;
}

/// ISR3D's writer (vtkWriter.hh): floats at the stream's default precision, no format attribute.
void WriteOutput(const std::string& path, const std::vector<Agent>& agents)
{
  std::ofstream out(path);
  out.imbue(std::locale::classic());
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<PolyData>\n<Piece NumberOfPoints=\"" << agents.size() << "\" "
      << "NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
      << "<Points>\n<DataArray type=\"Float64\" Name=\"position\" NumberOfComponents=\"3\">\n";
  for (const auto& a : agents)
    out << static_cast<float>(a.Position[0]) << " " << static_cast<float>(a.Position[1]) << " "
        << static_cast<float>(a.Position[2]) << "\n";
  out << "</DataArray>\n</Points>\n<PointData Scalars=\"radius\">\n";
  auto scalars = [&](const char* name, auto value)
  {
    out << "<DataArray type=\"Float64\" Name=\"" << name << "\">\n";
    for (const auto& a : agents)
      out << static_cast<float>(value(a)) << " ";
    out << "\n</DataArray>\n";
  };
  scalars("radius", [](const Agent& a) { return a.Radius; });
  scalars("typeId", [](const Agent& a) { return static_cast<double>(a.Type); });
  scalars("state", [](const Agent& a) { return a.State; });
  scalars("age", [](const Agent& a) { return a.Age; });
  scalars("wssMax", [](const Agent& a) { return a.WssMax; });
  scalars("neoDist", [](const Agent& a) { return a.NeoDist; });
  out << "<DataArray type=\"Float64\" Name=\"pos0\" NumberOfComponents=\"3\">\n";
  for (const auto& a : agents)
    out << a.Position[0] << " " << a.Position[1] << " " << a.Position[2] << " ";
  out << "\n</DataArray>\n</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
  if (!out)
    throw std::runtime_error(path + ": cannot write");
}

/// ISR3D's checkpoint (AgentContainer::writeFile, each type's print): a line an agent, numbers
/// at 8 significant digits followed by a tab, the fields of its type (isrISR3DCheckpoint.h).
void WriteCheckpoint(const std::string& path, const std::vector<Agent>& agents)
{
  std::ofstream out(path);
  out.imbue(std::locale::classic());
  out << std::setprecision(8);
  for (const auto& a : agents)
  {
    out << a.Type << " \t";
    for (int pass = 0; pass < 2; ++pass) // the position, then pos0 (the same here)
      for (const double c : a.Position)
        out << c << " \t";
    out << a.Radius << " \t" << 0.0 << " \t" << 0.0 << " \t" << a.WssMax << " \t"; // drugConc, wssOsi
    if (a.Type != 6)
      out << a.NeoDist << " \t";
    if (a.Type == 4 || a.Type == 8)
      out << a.Age << " \t0 \t0 \t0 \t0 \t"; // age, clock, lengthG1, baFlag, ciFlag
    if (a.Type == 4)
      out << "0 \t"; // selectedForNOFlag
    out << "\n";
  }
  if (!out)
    throw std::runtime_error(path + ": cannot write");
}
}

std::uint64_t isrISR3D::WriteSyntheticRun(const std::string& folder, const SyntheticRun& run)
{
  if (run.Outputs < 1 || run.IterationsPerOutput < 1 || !(run.TimeStepHours > 0) || !(run.Scale > 0))
    throw std::runtime_error("a synthetic ISR3D run needs outputs, iterations and a time step");
  fs::create_directories(folder);
  const Vessel vessel{ 0.3 * run.Scale, 0.6 * run.Scale, 0.2 * run.Scale, 0.0 };
  vtkISRRandom random{ run.Seed };
  std::uint64_t count = 0;
  for (int k = 0; k < run.Outputs; ++k)
  {
    const double growth = run.Outputs > 1 ? 0.1 * run.Scale * k / (run.Outputs - 1) : 0.0;
    const auto agents = AgentsAt(vessel, growth, random);
    std::ostringstream name;
    name << run.BaseName << "_" << std::setw(6) << std::setfill('0') << k * run.IterationsPerOutput << ".vtp";
    WriteOutput((fs::path(folder) / name.str()).string(), agents);
    if (run.Checkpoints)
    {
      std::ostringstream checkpoint, neighbours;
      checkpoint << "stage4." << run.BaseName << "_" << std::setw(6) << std::setfill('0')
                 << k * run.IterationsPerOutput << ".dat";
      WriteCheckpoint((fs::path(folder) / checkpoint.str()).string(), agents);
      // Beside each checkpoint ISR3D writes the agents' bonds, which are not agents.
      neighbours << "stage4." << run.BaseName << "_nb_" << std::setw(6) << std::setfill('0')
                 << k * run.IterationsPerOutput << ".dat";
      std::ofstream((fs::path(folder) / neighbours.str()).string()) << "0 \t1 \t2 \t\n";
    }
    count = agents.size();
  }
  std::ofstream ymmsl(fs::path(folder) / "input_stage4.ymmsl");
  ymmsl.imbue(std::locale::classic());
  ymmsl << "ymmsl_version: v0.1\nsettings:\n  smc.dt: " << run.TimeStepHours
        << "\n  smc.run_vtk_iter: " << run.IterationsPerOutput
        << "\n  smc.run_vtp_scalars: typeId/state/age/wssMax/neoDist\n  smc.run_vtp_vectors: pos0\n";
  if (!ymmsl)
    throw std::runtime_error((fs::path(folder) / "input_stage4.ymmsl").string() + ": cannot write");
  return count;
}
