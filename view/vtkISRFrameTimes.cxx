#include "vtkISRFrameTimes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

vtkISRFrameTimes::vtkISRFrameTimes(std::size_t capacity)
  : Capacity(std::max<std::size_t>(capacity, 1))
{
}

void vtkISRFrameTimes::Add(double milliseconds)
{
  if (!std::isfinite(milliseconds) || milliseconds < 0)
    return;
  this->Last = milliseconds;
  if (this->Samples.size() < this->Capacity)
    this->Samples.push_back(milliseconds);
  else
    this->Samples[this->Next] = milliseconds;
  this->Next = (this->Next + 1) % this->Capacity;
}

void vtkISRFrameTimes::Clear()
{
  this->Samples.clear();
  this->Next = 0;
  this->Last = 0.0;
}

double vtkISRFrameTimes::GetLast() const
{
  return this->Samples.empty() ? 0.0 : this->Last;
}

double vtkISRFrameTimes::GetPercentile(double p) const
{
  if (this->Samples.empty())
    return 0.0;
  std::vector<double> sorted = this->Samples;
  std::sort(sorted.begin(), sorted.end());
  const double clamped = std::min(100.0, std::max(0.0, p));
  const auto rank = static_cast<std::size_t>(std::ceil(clamped / 100.0 * sorted.size()));
  return sorted[rank == 0 ? 0 : rank - 1];
}

double vtkISRFrameTimes::GetMaximum() const
{
  return this->Samples.empty() ? 0.0 : *std::max_element(this->Samples.begin(), this->Samples.end());
}

std::string vtkISRFrameTimes::Format(double milliseconds)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.1f", milliseconds);
  return text;
}

std::string vtkISRFrameTimes::Summary() const
{
  char text[96];
  std::snprintf(text, sizeof(text), "%.1f ms  p50 %.1f  p99 %.1f", this->GetLast(), this->GetPercentile(50),
    this->GetPercentile(99));
  return text;
}
