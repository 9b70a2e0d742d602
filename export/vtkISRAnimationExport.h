/**
 * @brief   Draws the frames of an animation plan with a scene view and hands them to an output.
 *
 * Every front end exports through this one loop (isr-viewer's File > Export Animation, its
 * headless --movie and --frames, `isr bench export`), so a movie shows what the view shows. Each
 * frame: the plan's time step and camera turn, then renders until the view shows that step in full
 * (the GPU pool may stand in proxies for a step still uploading; those frames are never kept),
 * then the frame read back from the window goes to the output. The window's own render loop is
 * used, so SSAO, the shadow cube, cutoffs and the pool act as on screen; the reader's prefetch
 * runs ahead in the playing direction as it does while playing.
 *
 * The GPU pool uploads a step whole in the frame that shows it (its per-frame budget is for frames a
 * user watches being drawn), so each exported frame is one render. The camera and the pool's
 * budget are restored afterwards. Nothing is committed here: the caller commits the output
 * when Run returns "" (so a cancelled or failed export leaves nothing under the final names).
 */
#ifndef vtkISRAnimationExport_h
#define vtkISRAnimationExport_h

#include "vtkISRAnimationPlan.h"
#include "vtkISRExportModule.h"

#include <functional>
#include <string>
#include <vector>

class vtkISRFrameOutput;
class vtkISRSceneView;
class vtkRenderWindow;

namespace vtkISRAnimationExport
{
/// Called after each frame with (frames done, frames in all); false cancels the export.
using Progress = std::function<bool(int done, int total)>;

/// Where an export's time went (wall clock, milliseconds): the first frame apart (it compiles
/// the shaders and fills the caches), the others summed.
struct Timing
{
  int Frames = 0;
  double FirstFrameMs = 0.0;
  int Renders = 0;         ///< after the first frame: renders until each step was shown in full
  double RenderMs = 0.0;   ///< after the first frame: updates and renders (reads, uploads, drawing)
  double ReadBackMs = 0.0; ///< after the first frame: frames read back from the window
  double WriteMs = 0.0;    ///< after the first frame: encoding and writing by the output
  /// "20 frames: the first 420 ms, then render 42.1 ms, read-back 1.0 ms, write 6.5 ms a frame
  /// (1.00 renders)".
  std::string Summary() const;
};

/// The most renders a frame may take to be shown in full before the export fails (a pool whose
/// uploads cannot complete, e.g. a budget too small for one step).
constexpr int MaximumRendersPerFrame = 1000;

/// Exports `frames`; returns "" when every frame went to `output`, "cancelled" when `progress`
/// said so, else the error (reader errors name their file). Throws nothing. `timing`, when
/// given, receives where the time went.
VTKISREXPORT_EXPORT std::string Run(vtkISRSceneView* view, vtkRenderWindow* window,
  const std::vector<vtkISRAnimationPlan::Frame>& frames, vtkISRFrameOutput& output, bool transparent,
  const Progress& progress, Timing* timing = nullptr);
}

#endif
