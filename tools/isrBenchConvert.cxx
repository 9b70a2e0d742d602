// `isr bench convert`: what proxies add to a conversion. A .pvd series of 10 spheres with a
// point array (sizes: small 200x200, medium 400x400, large 800x800 points), converted by `isr
// convert` with the default proxies and with --proxy-fraction 0, in separate processes as a
// user runs it. proxy_share = (with - without) / with; the goal is at most 1/3.
#include "isrBench.h"

#include "vtkISRBinFile.h"
#include "vtkISRScene.h"

#include "vtkElevationFilter.h"
#include "vtkNew.h"
#include "vtkSphereSource.h"
#include "vtkXMLPolyDataWriter.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace fs = std::filesystem;

namespace
{
constexpr int SeriesSteps = 10;

int ResolutionFor(const std::string& size)
{
  if (size.empty() || size == "medium")
    return 400;
  if (size == "small")
    return 200;
  if (size == "large")
    return 800;
  throw std::runtime_error("--size: \"" + size + "\" is not small, medium or large");
}

std::string WriteSeries(const std::string& folder, int resolution)
{
  fs::create_directories(folder);
  const std::string pvdPath = folder + "/lumen.pvd";
  std::ofstream pvd(pvdPath);
  pvd << "<VTKFile type=\"Collection\"><Collection>\n";
  for (int t = 0; t < SeriesSteps; ++t)
  {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetThetaResolution(resolution);
    sphere->SetPhiResolution(resolution);
    sphere->SetRadius(1.0 + 0.05 * t);
    vtkNew<vtkElevationFilter> elevation;
    elevation->SetInputConnection(sphere->GetOutputPort());
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetInputConnection(elevation->GetOutputPort());
    const std::string file = "step" + std::to_string(t) + ".vtp";
    writer->SetFileName((folder + "/" + file).c_str());
    if (!writer->Write())
      throw std::runtime_error(folder + "/" + file + ": cannot write");
    pvd << "<DataSet timestep=\"" << t << "\" file=\"" << file << "\"/>\n";
  }
  pvd << "</Collection></VTKFile>\n";
  if (!pvd)
    throw std::runtime_error(pvdPath + ": cannot write");
  return pvdPath;
}

std::string SelfPath()
{
  return fs::read_symlink("/proc/self/exe").string();
}

void Convert(const std::string& pvd, const std::string& output, const std::string& extra)
{
  fs::remove_all(output);
  const std::string command =
    "'" + SelfPath() + "' convert '" + pvd + "' -o '" + output + "' " + extra + " >/dev/null 2>&1";
  if (std::system(command.c_str()) != 0)
    throw std::runtime_error("isr convert failed: " + command);
}
}

int isrBenchConvert(const isrBenchContext& context)
{
  const std::string pvd = WriteSeries(context.WorkDirectory + "/series", ResolutionFor(context.Size));
  const std::string output = context.WorkDirectory + "/converted";
  // Alternated in one loop so that both see the same machine load.
  std::vector<double> with, without;
  for (int r = 0; r < context.Repeats + 1; ++r)
  {
    for (const bool proxies : { true, false })
    {
      const auto start = std::chrono::steady_clock::now();
      Convert(pvd, output, proxies ? "" : "--proxy-fraction 0");
      const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      if (r > 0) // the first round warms the page cache
        (proxies ? with : without).push_back(ms);
    }
  }
  Convert(pvd, output, "");
  const vtkISRScene scene = vtkISRScene::Load(output + "/scene.isr");
  double kept = 0;
  for (int t = 0; t < SeriesSteps; ++t)
    kept += static_cast<double>(vtkISRBinFile::ReadHeader(scene.ProxyPath(0, 0, t)).TriangleCount) /
            static_cast<double>(vtkISRBinFile::ReadHeader(scene.MeshPath(0, 0, t)).TriangleCount);
  const double withMs = isrMedian(with), withoutMs = isrMedian(without);
  context.Report("convert", "convert_ms", withMs, "ms");
  context.Report("convert", "convert_without_proxies_ms", withoutMs, "ms");
  context.Report("convert", "proxy_share", (withMs - withoutMs) / withMs, "ratio");
  context.Report("convert", "proxy_triangle_fraction", kept / SeriesSteps, "ratio");
  return 0;
}
