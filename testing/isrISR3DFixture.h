/**
 * @brief   ISR3D outputs for tests, written as ISR3D's vtkWriter.hh writes them: agents by
 *          hand, a few at a time, and the run's .ymmsl.
 */
#ifndef isrISR3DFixture_h
#define isrISR3DFixture_h

#include <fstream>
#include <string>
#include <vector>

namespace isrTest
{
struct Agent
{
  double X, Y, Z, Radius;
  int Type;
  double Wss;
  double Extra = 0.0; ///< the value of the array named by WriteOutput's `extra`
};

/// An output file as ISR3D's vtkWriter.hh writes it (no format attribute, no cells).
/// `extra`: the name of one more array, of the agents' Extra values (NaN as ISR3D prints it).
inline void WriteOutput(const std::string& path, const std::vector<Agent>& agents, bool withType = true,
  const char* extra = nullptr)
{
  std::ofstream out(path);
  out.precision(9);
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      << "<PolyData>\n<Piece NumberOfPoints=\"" << agents.size()
      << "\" NumberOfVerts=\"0\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
      << "<Points>\n<DataArray type=\"Float64\" Name=\"position\" NumberOfComponents=\"3\">\n";
  for (const auto& a : agents)
    out << a.X << " " << a.Y << " " << a.Z << "\n";
  out << "</DataArray>\n</Points>\n<PointData Scalars=\"radius\">\n<DataArray type=\"Float64\" "
         "Name=\"radius\">\n";
  for (const auto& a : agents)
    out << a.Radius << " ";
  if (withType)
  {
    out << "\n</DataArray>\n<DataArray type=\"Float64\" Name=\"typeId\">\n";
    for (const auto& a : agents)
      out << a.Type << " ";
  }
  out << "\n</DataArray>\n<DataArray type=\"Float64\" Name=\"wssMax\">\n";
  for (const auto& a : agents)
    out << a.Wss << " ";
  if (extra)
  {
    out << "\n</DataArray>\n<DataArray type=\"Float64\" Name=\"" << extra << "\">\n";
    for (const auto& a : agents)
      out << a.Extra << " ";
  }
  out << "\n</DataArray>\n</PointData>\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

inline void WriteYmmsl(const std::string& folder, double dt)
{
  std::ofstream(folder + "/input_stage4.ymmsl")
    << "ymmsl_version: v0.1\nsettings:\n  smc.dt: " << dt << "\n  smc.run_vtk_iter: 240\n";
}

}

#endif
