#include "vtkISRStepPairing.h"

#include <algorithm>
#include <cmath>

namespace vtkISRStepPairing
{
int Nearest(const std::vector<double>& times, double time)
{
  if (times.empty())
    return -1;
  const auto after = std::lower_bound(times.begin(), times.end(), time);
  if (after == times.begin())
    return 0;
  if (after == times.end())
    return static_cast<int>(times.size()) - 1;
  const auto before = after - 1;
  // The earlier on a tie.
  return static_cast<int>((time - *before <= *after - time ? before : after) - times.begin());
}

std::vector<StepPair> Align(const std::vector<double>& timesA, const std::vector<double>& timesB)
{
  std::vector<double> all(timesA);
  all.insert(all.end(), timesB.begin(), timesB.end());
  std::sort(all.begin(), all.end());
  // Relative to the spans, and to the times themselves for runs of one step each.
  double scale = 0;
  for (const auto* times : { &timesA, &timesB })
    if (!times->empty())
      scale = std::max(
        { scale, times->back() - times->front(), std::fabs(times->front()), std::fabs(times->back()) });
  const double tolerance = 1e-9 * scale;
  std::vector<StepPair> pairs;
  for (const double time : all)
  {
    if (!pairs.empty() && time - pairs.back().Time <= tolerance)
      continue;
    StepPair pair;
    pair.Time = time;
    pair.StepA = Nearest(timesA, time);
    pair.StepB = Nearest(timesB, time);
    pair.AtTimeA = pair.StepA >= 0 && std::fabs(timesA[pair.StepA] - time) <= tolerance;
    pair.AtTimeB = pair.StepB >= 0 && std::fabs(timesB[pair.StepB] - time) <= tolerance;
    pairs.push_back(pair);
  }
  return pairs;
}
}
