#include "vtkISRUploadBudget.h"

#include <algorithm>
#include <cmath>

namespace
{
constexpr std::size_t OrdinaryFrames = 15;
constexpr std::uint64_t MeasurableBytes = 256 << 10; // smaller uploads drown in frame noise
}

void vtkISRUploadBudget::AddFrame(double workMs, double renderMs, std::uint64_t bytes)
{
  ++this->FramesSinceChange;
  if (bytes == 0)
  {
    if (this->Ordinary.size() < OrdinaryFrames)
      this->Ordinary.push_back(renderMs);
    else
      this->Ordinary[this->Next++ % OrdinaryFrames] = renderMs;
    return;
  }
  const double ordinary = this->GetOrdinaryFrameMs();
  if (bytes < MeasurableBytes || ordinary <= 0)
    return;
  const double cost = std::max(0.0, workMs + renderMs - ordinary) / static_cast<double>(bytes);
  this->MsPerByte = this->MsPerByte > 0 ? 0.7 * this->MsPerByte + 0.3 * cost : cost;
}

void vtkISRUploadBudget::StepChanged()
{
  // Only plausible playing intervals: a pause (or a first step) says nothing about the speed.
  if (this->FramesSinceChange >= 1 && this->FramesSinceChange <= 120)
  {
    this->FramesPerStep = this->Changed ? 0.7 * this->FramesPerStep + 0.3 * this->FramesSinceChange
                                        : static_cast<double>(this->FramesSinceChange);
    this->Changed = true;
  }
  this->FramesSinceChange = 0;
}

double vtkISRUploadBudget::GetOrdinaryFrameMs() const
{
  if (this->Ordinary.empty())
    return 0.0;
  std::vector<double> sorted = this->Ordinary;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  return sorted[sorted.size() / 2];
}

std::uint64_t vtkISRUploadBudget::Budget(
  std::uint64_t stepBytes, std::uint64_t minimum, std::uint64_t cap, double fraction) const
{
  const double keepUp = static_cast<double>(stepBytes) / std::max(1.0, 0.6 * this->FramesPerStep);
  double budget = keepUp;
  const double ordinary = this->GetOrdinaryFrameMs();
  if (this->MsPerByte > 0 && ordinary > 0)
    budget = std::min(budget, fraction * ordinary / this->MsPerByte);
  budget = std::min(std::max(budget, static_cast<double>(minimum)), static_cast<double>(cap));
  return static_cast<std::uint64_t>(budget);
}
