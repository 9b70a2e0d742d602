/**
 * @brief   `isr-viewer --screenshot`, `--movie`, `--frames`: a scene rendered offscreen into files.
 *
 * No Qt: the same vtkISRSceneView as the window, on an offscreen render window of --size, so a
 * screenshot shows what the app shows for the same options.
 */
#ifndef isrHeadless_h
#define isrHeadless_h

#include <string>

struct vtkISRViewOptions;

namespace isrHeadless
{
/// Renders and writes options.Screenshot, .Movie or .Frames (every name checked before the scene
/// is read); returns the exit code, messages and the export's progress on stderr.
int Run(const vtkISRViewOptions& options);
/// --compare B with --screenshot (isrHeadlessCompare.cxx): the scene as A and B side by side, each
/// half the width; B at its step nearest A's time (its title says so when not at it), A's camera,
/// one colour range (both runs' joined). Throws on errors (Run reports them).
int CompareScreenshot(const vtkISRViewOptions& options);
/// The built-in demo scene: generated on first use into the user's cache directory.
std::string DemoScene();
}

#endif
