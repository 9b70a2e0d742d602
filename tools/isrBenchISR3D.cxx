// `isr bench isr3d`: converting ISR3D runs. A synthetic run (isr demo --isr3d; --size small,
// medium or large: about 1.4e4, 2.7e5 and 1.1e6 agents an output) of two outputs, converted by
// `isr convert` in a process of its own as a user runs it: convert_s_per_step (all tissues, both
// variants, proxies) and the process's peak_rss_mb. Then one output's tissue surfaces in this
// process, ours (isrISR3D::TissueSurfaces, both variants) against VTK's generic route at the same
// grid spacing (per agent type vtkThresholdPoints, vtkGaussianSplatter, vtkFlyingEdges3D; the
// full variant only): speedup_vs_vtk_surfaces, goal >= 5. Last, that output's agents drawn as
// impostors against glyphs and point Gaussians (isrBenchAgents.cxx): speedup_vs_glyphs, goal >= 10,
// and ratio_to_point_gaussian, goal <= 1.
#include "isrBench.h"
#include "isrISR3D.h"
#include "isrISR3DRun.h"

#include "vtkFlyingEdges3D.h"
#include "vtkGaussianSplatter.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkThresholdPoints.h"
#include "vtkXMLPolyDataReader.h"

#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <sys/resource.h>

namespace fs = std::filesystem;

namespace
{
double ScaleFor(const std::string& size)
{
  if (size.empty() || size == "medium")
    return 4.0;
  if (size == "small")
    return 1.0;
  if (size == "large")
    return 8.0;
  throw std::runtime_error("--size: \"" + size + "\" is not small, medium or large");
}

/// VTK's generic route to the same surfaces: a Gaussian splat of each type's agents on a grid of
/// the same spacing as ours, contoured where one agent's splat falls to its radius.
void VtkSurfaces(const std::string& file, const isrISR3D::SurfaceOptions& options)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  vtkPolyData* agents = reader->GetOutput();
  vtkDataArray* types = agents->GetPointData()->GetArray("typeId");
  vtkDataArray* radii = agents->GetPointData()->GetArray("radius");
  if (!types || !radii)
    throw std::runtime_error(file + ": not an ISR3D output");
  std::set<int> present;
  double radius = 0;
  for (vtkIdType i = 0; i < agents->GetNumberOfPoints(); ++i)
  {
    present.insert(static_cast<int>(types->GetComponent(i, 0)));
    radius = std::max(radius, radii->GetComponent(i, 0));
  }
  agents->GetPointData()->SetActiveScalars("typeId");
  for (const int type : present)
  {
    vtkNew<vtkThresholdPoints> select;
    select->SetInputData(agents);
    select->ThresholdBetween(type - 0.5, type + 0.5);
    select->Update();
    double bounds[6];
    select->GetOutput()->GetBounds(bounds);
    const double reach = radius * options.RadiusScale, spacing = radius * options.SpacingOfRadius;
    int dimensions[3];
    double length = 0;
    for (int c = 0; c < 3; ++c)
    {
      bounds[2 * c] -= 2 * reach;
      bounds[2 * c + 1] += 2 * reach;
      dimensions[c] = static_cast<int>((bounds[2 * c + 1] - bounds[2 * c]) / spacing) + 1;
      length = std::max(length, bounds[2 * c + 1] - bounds[2 * c]);
    }
    vtkNew<vtkGaussianSplatter> splat;
    splat->SetInputConnection(select->GetOutputPort());
    splat->SetModelBounds(bounds);
    splat->SetSampleDimensions(dimensions);
    splat->SetRadius(2 * reach / length); // a fraction of the longest side
    splat->SetExponentFactor(-4.0);       // exp(-4 (d / 2 reach)^2): exp(-1) at d = reach
    splat->ScalarWarpingOff();
    splat->NormalWarpingOff();
    vtkNew<vtkFlyingEdges3D> contour;
    contour->SetInputConnection(splat->GetOutputPort());
    contour->SetValue(0, std::exp(-1.0));
    contour->ComputeNormalsOn();
    contour->Update();
  }
}

std::string SelfPath()
{
  return fs::read_symlink("/proc/self/exe").string();
}
}

int isrBenchISR3D(const isrBenchContext& context)
{
  isrISR3D::SyntheticRun synthetic;
  synthetic.Outputs = 2;
  synthetic.Scale = ScaleFor(context.Size);
  const std::string run = context.WorkDirectory + "/isr3d-run";
  const std::uint64_t agents = isrISR3D::WriteSyntheticRun(run, synthetic);
  context.Report("isr3d", "agents_per_step", static_cast<double>(agents), "agents");

  // As a user runs it (with the lumen), and without the lumen; the peak is the larger run's.
  for (const bool lumen : { true, false })
  {
    const std::string output = context.WorkDirectory + "/isr3d-scene";
    fs::remove_all(output);
    const std::string command = "'" + SelfPath() + "' convert '" + run + "' -o '" + output + "'" +
                                (lumen ? "" : " --no-lumen") + " >/dev/null 2>&1";
    const auto start = std::chrono::steady_clock::now();
    if (std::system(command.c_str()) != 0)
      throw std::runtime_error("isr convert failed: " + command);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    context.Report("isr3d", lumen ? "convert_s_per_step" : "convert_s_per_step_no_lumen",
      seconds / synthetic.Outputs, "s");
  }
  rusage usage{};
  getrusage(RUSAGE_CHILDREN, &usage); // the largest child's peak (kilobytes on Linux)
  context.Report("isr3d", "peak_rss_mb", static_cast<double>(usage.ru_maxrss) / 1024.0, "MB");

  // VTK's route makes the tissues' surfaces: ours are compared without the lumen.
  const std::string file = run + "/vessel_000240.vtp";
  isrISR3D::SurfaceOptions options;
  options.Lumen = false;
  const int repeats = std::max(1, context.Repeats / 2);
  const double oursMs = isrMedianMs(repeats, [&] { isrISR3D::TissueSurfaces(file, options); });
  const double vtkMs = isrMedianMs(repeats, [&] { VtkSurfaces(file, options); });
  context.Report("isr3d", "surfaces_ms", oursMs, "ms");
  context.Report("isr3d", "vtk_surfaces_ms", vtkMs, "ms");
  context.Report("isr3d", "speedup_vs_vtk_surfaces", vtkMs / oursMs, "ratio");
  isrBenchAgentFrames(context, "isr3d", file);
  return 0;
}
