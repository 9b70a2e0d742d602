/**
 * @class   vtkISRPrefetchPlan
 * @brief   Which time steps to prefetch around the current one, within a memory budget.
 *
 * The original viewer kept two neighbouring time steps on each side resident, and fewer when
 * fewer than five fitted (Molenaar 2016, section 3.4): a window that does not fit only makes the
 * cache thrash. Here the window shrinks to (steps that fit - 1) / 2, and the order follows the
 * playing direction: forward plays get the next steps first and only half the window behind.
 */
#ifndef vtkISRPrefetchPlan_h
#define vtkISRPrefetchPlan_h

#include "vtkISRCoreModule.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace vtkISRPrefetchPlan
{
/// The window actually used for a budget: min(window, (budget / stepBytes - 1) / 2).
VTKISRCORE_EXPORT int EffectiveWindow(int window, std::uint64_t stepBytes, std::uint64_t budget);

/**
 * Time steps to prefetch, most wanted first, never `current` itself.
 * `direction`: +1 playing forward, -1 backward, 0 unknown (nearest first, alternating sides).
 * `stepBytes`: bytes of the largest step of the selection (what one step costs in the cache).
 */
VTKISRCORE_EXPORT std::vector<int> Plan(
  int current, int direction, int count, int window, std::uint64_t stepBytes, std::uint64_t budget);
}

#endif
