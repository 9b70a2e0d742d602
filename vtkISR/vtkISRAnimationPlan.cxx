#include "vtkISRAnimationPlan.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>

namespace
{
bool ToInteger(const std::string& text, long long& value)
{
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  return !text.empty() && result.ec == std::errc() && result.ptr == end;
}

/// "0, 5, 10 ... 95" style: the scene's indices, shortened when there are many.
std::string DescribeIndices(const std::vector<long long>& indices)
{
  std::string text;
  const std::size_t shown = std::min<std::size_t>(indices.size(), 6);
  for (std::size_t i = 0; i < shown; ++i)
    text += (i ? ", " : "") + std::to_string(indices[i]);
  if (indices.size() > shown)
    text += " ... " + std::to_string(indices.back());
  return text;
}

int PositionOf(const std::vector<long long>& indices, long long index, const char* end)
{
  const auto found = std::lower_bound(indices.begin(), indices.end(), index);
  if (found == indices.end() || *found != index)
    throw std::runtime_error("--timesteps: " + std::string(end) + " " + std::to_string(index) +
                             " is not a time step of the scene (its steps: " + DescribeIndices(indices) +
                             ")");
  return static_cast<int>(found - indices.begin());
}
}

std::string vtkISRAnimationPlan::ParseRange(const std::string& text, Range& range)
{
  const std::string syntax = "--timesteps: \"" + text + "\" is not FIRST:LAST[:STEP]";
  const std::size_t colon = text.find(':');
  if (colon == std::string::npos)
    return syntax + " (a colon is missing)";
  const std::size_t second = text.find(':', colon + 1);
  const std::string first = text.substr(0, colon);
  const std::string last =
    text.substr(colon + 1, second == std::string::npos ? std::string::npos : second - colon - 1);
  Range parsed;
  if (!first.empty() && !ToInteger(first, parsed.First))
    return syntax + " (FIRST is not an integer)";
  if (!last.empty() && !ToInteger(last, parsed.Last))
    return syntax + " (LAST is not an integer)";
  parsed.HasFirst = !first.empty();
  parsed.HasLast = !last.empty();
  if (second != std::string::npos)
  {
    long long stride = 0;
    if (!ToInteger(text.substr(second + 1), stride) || stride < 1 || stride > 1000000)
      return syntax + " (STEP is not an integer >= 1)";
    parsed.Stride = static_cast<int>(stride);
  }
  if (parsed.HasFirst && parsed.HasLast && parsed.First > parsed.Last)
    return "--timesteps: FIRST " + first + " comes after LAST " + last;
  range = parsed;
  return "";
}

std::string vtkISRAnimationPlan::FormatRange(const Range& range)
{
  return (range.HasFirst ? std::to_string(range.First) : "") + ":" +
         (range.HasLast ? std::to_string(range.Last) : "") + ":" + std::to_string(range.Stride);
}

std::vector<vtkISRAnimationPlan::Frame> vtkISRAnimationPlan::Frames(
  const std::vector<long long>& indices, const Range& range, double orbitDegrees)
{
  if (indices.empty())
    throw std::runtime_error("--timesteps: the scene has no time steps");
  const int first = range.HasFirst ? PositionOf(indices, range.First, "FIRST") : 0;
  const int last =
    range.HasLast ? PositionOf(indices, range.Last, "LAST") : static_cast<int>(indices.size()) - 1;
  if (first > last)
    throw std::runtime_error("--timesteps: FIRST " + std::to_string(indices[first]) + " comes after LAST " +
                             std::to_string(indices[last]));
  std::vector<Frame> frames;
  for (int position = first; position <= last; position += std::max(range.Stride, 1))
    frames.push_back({ position, 0.0 });
  const double count = static_cast<double>(frames.size());
  for (std::size_t k = 0; k < frames.size(); ++k)
    frames[k].Azimuth = orbitDegrees * static_cast<double>(k) / count;
  return frames;
}
