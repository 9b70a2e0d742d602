/**
 * @brief   One timeline in physical time for two runs whose outputs are at different times (run B
 *          written every 12 hours, run A every 24): which step of each to show at each time.
 *
 * The rule: the common times are the union of both series' times, in order (two times closer
 * than 1e-9 of the largest span or time count as one, the earlier kept). At each common time each
 * run shows its step nearest to it (the earlier on a tie), and says whether that step is at the
 * common time or only nearest to it. Series are in increasing time (as vtkISRScene validates); an
 * empty series has no steps to show (its index is -1 everywhere).
 */
#ifndef vtkISRStepPairing_h
#define vtkISRStepPairing_h

#include "vtkISRAnalysisModule.h"

#include <vector>

namespace vtkISRStepPairing
{
struct StepPair
{
  double Time = 0.0;
  int StepA = -1, StepB = -1;
  bool AtTimeA = false, AtTimeB = false; ///< the run's step is at this time (not only nearest)
};

VTKISRANALYSIS_EXPORT std::vector<StepPair> Align(
  const std::vector<double>& timesA, const std::vector<double>& timesB);

/// The step of a series nearest `time` (the earlier on a tie); -1 for an empty series.
VTKISRANALYSIS_EXPORT int Nearest(const std::vector<double>& times, double time);
}

#endif
