/**
 * @brief   Which frames an animation export draws: time steps and camera turns, before any GL.
 *
 * The rule: `--timesteps FIRST:LAST[:STEP]` names the scene's own time step indices (as
 * `--timestep` and the file names do); FIRST and LAST, when given, must each be a step of the scene
 * (an empty FIRST is the first step, an empty LAST the last), FIRST must not come after LAST, and
 * every STEP-th step from FIRST on is drawn (LAST itself only when the stride lands on it). Without
 * a range every step is drawn. `--orbit DEGREES` turns the camera by DEGREES over the whole export:
 * frame k of n is turned by DEGREES * k / n, so a 360-degree orbit loops without a repeated frame.
 */
#ifndef vtkISRAnimationPlan_h
#define vtkISRAnimationPlan_h

#include "vtkISRCoreModule.h"

#include <string>
#include <vector>

namespace vtkISRAnimationPlan
{
struct Range
{
  bool HasFirst = false;
  bool HasLast = false;
  long long First = 0;
  long long Last = 0;
  int Stride = 1; ///< >= 1
};

struct Frame
{
  int TimeStep = 0;     ///< position in the scene's time steps
  double Azimuth = 0.0; ///< degrees, added to the export's starting camera
};

/// Reads "FIRST:LAST[:STEP]" (either end may be empty, STEP >= 1); "" or what is wrong with it.
VTKISRCORE_EXPORT std::string ParseRange(const std::string& text, Range& range);
/// "FIRST:LAST:STEP" as ParseRange reads it.
VTKISRCORE_EXPORT std::string FormatRange(const Range& range);

/// The frames for a scene whose steps have the indices `indices` (increasing). Throws
/// std::runtime_error saying which end is not a step of the scene, with the scene's indices,
/// or that FIRST comes after LAST.
VTKISRCORE_EXPORT std::vector<Frame> Frames(
  const std::vector<long long>& indices, const Range& range, double orbitDegrees);
}

#endif
