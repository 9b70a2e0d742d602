#include "vtkISRPrefetchPlan.h"

#include <algorithm>

int vtkISRPrefetchPlan::EffectiveWindow(int window, std::uint64_t stepBytes, std::uint64_t budget)
{
  if (window <= 0)
    return 0;
  if (stepBytes == 0)
    return window;
  const std::uint64_t fits = budget / stepBytes;
  if (fits <= 1)
    return 0;
  return static_cast<int>(std::min<std::uint64_t>(static_cast<std::uint64_t>(window), (fits - 1) / 2));
}

std::vector<int> vtkISRPrefetchPlan::Plan(
  int current, int direction, int count, int window, std::uint64_t stepBytes, std::uint64_t budget)
{
  const int w = EffectiveWindow(window, stepBytes, budget);
  std::vector<int> steps;
  auto add = [&](int t)
  {
    if (t >= 0 && t < count && t != current)
      steps.push_back(t);
  };
  if (direction == 0)
  {
    for (int d = 1; d <= w; ++d)
    {
      add(current + d);
      add(current - d);
    }
    return steps;
  }
  const int ahead = w;
  const int behind = w > 0 ? std::max(1, w / 2) : 0;
  for (int d = 1; d <= ahead; ++d)
    add(current + direction * d);
  for (int d = 1; d <= behind; ++d)
    add(current - direction * d);
  return steps;
}
