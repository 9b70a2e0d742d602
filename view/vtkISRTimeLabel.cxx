#include "vtkISRTimeLabel.h"

#include <cstdio>

namespace
{
/// Expands the placeholder `name` (the text between the braces) into `out`; false when unknown.
bool Expand(const std::string& name, const vtkISRTimeLabel::Values& values, std::string& out)
{
  char text[64];
  if (name == "time")
    std::snprintf(text, sizeof(text), "%.4g", values.Time);
  else if (name == "unit")
    return out += values.Unit, true;
  else if (name == "index")
    std::snprintf(text, sizeof(text), "%lld", values.Index);
  else if (name == "step")
    std::snprintf(text, sizeof(text), "%d", values.Step);
  else if (name == "count")
    std::snprintf(text, sizeof(text), "%d", values.Count);
  else if (name.size() >= 8 && name.compare(0, 6, "time:.") == 0 &&
           (name.back() == 'f' || name.back() == 'g'))
  {
    const std::string digits = name.substr(6, name.size() - 7);
    if (digits.empty() || digits.size() > 2 || digits.find_first_not_of("0123456789") != std::string::npos)
      return false;
    const int precision = std::stoi(digits);
    if (precision > 12)
      return false;
    std::snprintf(text, sizeof(text), name.back() == 'f' ? "%.*f" : "%.*g", precision, values.Time);
  }
  else
    return false;
  out += text;
  return true;
}

/// The label, or "" with `error` set.
std::string Render(const std::string& format, const vtkISRTimeLabel::Values& values, std::string& error)
{
  std::string out;
  for (std::size_t i = 0; i < format.size(); ++i)
  {
    if (format[i] != '{')
    {
      out += format[i];
      continue;
    }
    const std::size_t close = format.find('}', i);
    const std::string name = close == std::string::npos ? "" : format.substr(i + 1, close - i - 1);
    if (close == std::string::npos || !Expand(name, values, out))
    {
      error = "--time-format: \"" + format + "\": " +
              (close == std::string::npos ? "a { is not closed" : "unknown placeholder {" + name + "}") +
              " (known: {time}, {time:.2f}, {time:.3g}, {unit}, {index}, {step}, {count})";
      return "";
    }
    i = close;
  }
  return out;
}
}

std::string vtkISRTimeLabel::Check(const std::string& format)
{
  std::string error;
  Render(format, Values(), error);
  return error;
}

std::string vtkISRTimeLabel::Format(const std::string& format, const Values& values)
{
  std::string error;
  return Render(format, values, error);
}
