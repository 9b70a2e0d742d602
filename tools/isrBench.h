/**
 * @brief   The `isr bench` harness: suites print figures as JSON lines or a table.
 *
 * Absolute times on a shared machine are noisy, so every suite measures its subject and its
 * baseline in the same process, on the same data, repeatedly, and reports medians and ratios.
 */
#ifndef isrBench_h
#define isrBench_h

#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <array>
#include <chrono>
#include <functional>
#include <string>
#include <vector>

struct isrBenchContext
{
  bool Json = false;
  std::string Size; ///< demo scene size; empty: the suite's default
  int Repeats = 5;
  int Changes = 0;            ///< soak: number of changes; 0: the suite's default
  std::string WorkDirectory;  ///< scratch space, removed afterwards unless --keep
  std::string ImageDirectory; ///< where suites that take screenshots write them (--images)
  bool Pool = true;           ///< soak: the GPU residency pool on (as isr-viewer runs) or off (--pool off)
  std::string View = "app";   ///< cutoff: "app" (isr-viewer's first view) or "axis" (VTK's ResetCamera)

  /// Prints one figure: {"suite":..,"metric":..,"value":..,"unit":..}.
  void Report(
    const std::string& suite, const std::string& metric, double value, const std::string& unit) const;
};

class vtkCamera;
class vtkISRScene;

/// The demo scene of a suite: `steps` time steps of --size (or `fallbackSize`) in the work folder.
std::string isrBenchDemo(const isrBenchContext& context, int steps, const char* fallbackSize, bool proxies);
/// What one time step of a variant costs the cache: every mesh and every attribute file.
double isrBenchStepBytes(const vtkISRScene& scene, int variant, int step);

/// The median of `values` (the upper one of an even count).
double isrMedian(std::vector<double> values);
/// Median wall time in milliseconds of `repeats` runs of `run` (after one warm-up run).
double isrMedianMs(int repeats, const std::function<void()>& run);

/// One curve of a frame-time distribution plot.
struct isrPlotSeries
{
  std::string Name;
  std::vector<double> Milliseconds;
  unsigned char Color[3] = { 0, 0, 0 };
  bool Dashed = false;
};
/// Fraction of frames within a frame time, per series, as a PNG (the thesis's figure 3.4).
void isrWritePercentilePlot(
  const std::string& path, const std::string& title, const std::vector<isrPlotSeries>& series);

/// A surface of a suite's scene and the colour it is drawn in.
struct isrBenchSurface
{
  vtkSmartPointer<vtkPolyData> Mesh;
  std::array<double, 3> Color{};
};
/// The clipped variant of a demo scene's last time step, in the SSAO suites' element colours.
std::vector<isrBenchSurface> isrBenchClippedVessel(const std::string& scene);
/// The SSAO suites' view of it: through the cut, a 30-degree perspective.
void isrBenchClippedVesselView(vtkCamera* camera);

int isrBenchRead(const isrBenchContext& context);
int isrBenchAO(const isrBenchContext& context);
int isrBenchCache(const isrBenchContext& context);
int isrBenchSSAO(const isrBenchContext& context);
int isrBenchShadowCube(const isrBenchContext& context);
int isrBenchCutoff(const isrBenchContext& context);
class vtkRenderWindow;
/// RGB of the window's last frame, rows bottom to top.
std::vector<unsigned char> isrBenchPixels(vtkRenderWindow* window);
/// The cutoff suite's drag in isr-viewer's own view (vtkISRSceneView) of the scene at `path`.
void isrBenchCutoffSceneView(const isrBenchContext& context, const std::string& path, int frames);
int isrBenchSoak(const isrBenchContext& context);
int isrBenchParaView(const isrBenchContext& context);
int isrBenchExport(const isrBenchContext& context);
int isrBenchProbe(const isrBenchContext& context);
/// Runs tools/paraview/SCRIPT in pvpython with the plugin: PLUGIN ISR WORKDIR SIZE REPEATS JSON
/// EXTRA... (the scripts print their figures); throws when it fails.
int isrRunParaViewBenchScript(
  const isrBenchContext& context, const std::string& script, const std::vector<std::string>& extra);
int isrBenchClip(const isrBenchContext& context);
int isrBenchScrub(const isrBenchContext& context);
int isrBenchConvert(const isrBenchContext& context);
int isrBenchISR3D(const isrBenchContext& context);
int isrBenchAgents(const isrBenchContext& context);
/// One ISR3D output's agents drawn as impostors, glyphs and point Gaussians (`suite`'s figures).
void isrBenchAgentFrames(const isrBenchContext& context, const std::string& suite, const std::string& file);

#endif
