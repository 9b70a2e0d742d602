/**
 * @brief   `isr-viewer --screenshot`, `--movie`, `--frames`: a scene rendered offscreen into files.
 *
 * No Qt: the same vtkISRSceneView as the window, on an offscreen render window of --size, so a
 * screenshot shows what the app shows for the same options.
 */
#ifndef isrHeadless_h
#define isrHeadless_h

#include "vtkISRFrameOutput.h"
#include "vtkISRSceneView.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <array>
#include <chrono>
#include <string>

struct vtkISRViewOptions;

namespace isrHeadless
{
/// An offscreen window of `size` with its renderer and a scene view on it, `scene` opened and
/// the options applied (colormap warnings on stderr): what Run and CompareScreenshot draw with.
/// One frame has nothing to prefetch or spread, so no GPU pool (the view's default); an
/// `animation` plays through the pool and the prefetching cache as the window does.
struct OffscreenView
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkISRSceneView> View;

  OffscreenView(const vtkISRViewOptions& options, const std::string& scene, const std::array<int, 2>& size,
    bool animation);
  /// Brings the view up to date; throws the reader's errors (each names its file).
  void Update();
};

/// The output of --movie or --frames.
vtkISRFrameOutput::Settings OutputSettings(const vtkISRViewOptions& options);

/// "frame K/N, S s left" on the terminal: rewritten in place on a terminal, else a line at each
/// tenth of the export (logs stay short).
class ProgressLine
{
public:
  explicit ProgressLine(const std::string& output);
  bool operator()(int done, int total);

private:
  using Clock = std::chrono::steady_clock;
  std::string Output;
  bool Terminal;
  int LastTenth = -1;
  Clock::time_point Start = Clock::now();
};

/// Renders and writes options.Screenshot, .Movie or .Frames (every name checked before the scene
/// is read); returns the exit code, messages and the export's progress on stderr.
int Run(const vtkISRViewOptions& options);
/// --compare B with --screenshot (isrHeadlessCompare.cxx): the scene as A and B side by side, each
/// half the width; B at its step nearest A's time (its title says so when not at it), A's camera,
/// one colour range (both runs' joined). Throws on errors (Run reports them).
int CompareScreenshot(const vtkISRViewOptions& options);
/// --compare B with --movie or --frames: a frame at every time of either run (vtkISRStepPairing),
/// each run at its step nearest it (a title says when only nearest), drawn as CompareScreenshot
/// draws; --timesteps and --orbit are refused. Throws on errors; a failed export leaves no file.
int CompareAnimation(const vtkISRViewOptions& options);
/// The built-in demo scene: generated on first use into the user's cache directory.
std::string DemoScene();
}

#endif
