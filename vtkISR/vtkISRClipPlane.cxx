#include "vtkISRClipPlane.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>

namespace
{
/// The shortest text that reads back as `value` (C locale).
std::string Shortest(double value)
{
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}
}

std::string vtkISRClipPlane::Parse(const std::string& text, vtkISRClipPlane& plane)
{
  std::array<double, 6> values{};
  std::size_t start = 0;
  for (int i = 0; i < 6; ++i)
  {
    const std::size_t comma = text.find(',', start);
    if ((i < 5) != (comma != std::string::npos))
      return "six numbers OX,OY,OZ,NX,NY,NZ (an origin, then a normal)";
    const std::string field = text.substr(start, i < 5 ? comma - start : std::string::npos);
    char* end = nullptr;
    values[i] = std::strtod(field.c_str(), &end);
    if (field.empty() || end != field.c_str() + field.size())
      return "six numbers OX,OY,OZ,NX,NY,NZ (an origin, then a normal); \"" + field + "\" is not a number";
    start = comma + 1;
  }
  vtkISRClipPlane parsed;
  parsed.Origin = { { values[0], values[1], values[2] } };
  parsed.Normal = { { values[3], values[4], values[5] } };
  std::string problem = parsed.Problem();
  if (problem.empty())
    plane = parsed;
  return problem;
}

std::string vtkISRClipPlane::Format() const
{
  std::string text;
  for (double value : { Origin[0], Origin[1], Origin[2], Normal[0], Normal[1], Normal[2] })
    text += (text.empty() ? "" : ",") + Shortest(value);
  return text;
}

std::string vtkISRClipPlane::Problem() const
{
  for (double value : Origin)
    if (!std::isfinite(value))
      return "the origin must be finite";
  for (double value : Normal)
    if (!std::isfinite(value))
      return "the normal must be finite";
  // The length in a form that neither overflows nor underflows for any finite normal.
  const double largest = std::max({ std::abs(Normal[0]), std::abs(Normal[1]), std::abs(Normal[2]) });
  if (largest == 0.0)
    return "the normal must not be zero";
  return "";
}

std::array<double, 4> vtkISRClipPlane::Equation() const
{
  const double largest = std::max({ std::abs(Normal[0]), std::abs(Normal[1]), std::abs(Normal[2]) });
  std::array<double, 3> unit{ { Normal[0] / largest, Normal[1] / largest, Normal[2] / largest } };
  const double length = std::sqrt(unit[0] * unit[0] + unit[1] * unit[1] + unit[2] * unit[2]);
  for (double& value : unit)
    value /= length;
  const double d = -(unit[0] * Origin[0] + unit[1] * Origin[1] + unit[2] * Origin[2]);
  return { { unit[0], unit[1], unit[2], d } };
}

bool vtkISRClipPlane::KeepsAll(const double bounds[6]) const
{
  const auto e = this->Equation();
  // The corner of the box farthest against the normal decides.
  double lowest = e[3];
  for (int axis = 0; axis < 3; ++axis)
    lowest += e[axis] * (e[axis] >= 0 ? bounds[2 * axis] : bounds[2 * axis + 1]);
  return lowest >= 0.0;
}

std::string vtkISRClipPlane::CheckAll(const std::vector<vtkISRClipPlane>& planes)
{
  if (planes.size() > static_cast<std::size_t>(MaximumCount))
    return "at most " + std::to_string(MaximumCount) + " clip planes (" + std::to_string(planes.size()) +
           " given)";
  for (std::size_t i = 0; i < planes.size(); ++i)
  {
    const std::string problem = planes[i].Problem();
    if (!problem.empty())
      return "clip plane " + std::to_string(i + 1) + ": " + problem;
  }
  return "";
}
