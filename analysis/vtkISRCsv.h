/**
 * @brief   CSV cells as every `isr` command and the app write them: numbers that read back as
 *          the same float, NaN as an empty cell (not measured), text quoted only when it must be.
 */
#ifndef vtkISRCsv_h
#define vtkISRCsv_h

#include <cmath>
#include <cstdio>
#include <string>

namespace vtkISRCsv
{
/// A number: 9 significant digits (a float's value read back the same), an integer below 2^53
/// in full (a simulation's iteration number); "" for NaN.
inline std::string Cell(double value)
{
  if (std::isnan(value))
    return "";
  char text[32];
  if (value == std::floor(value) && std::fabs(value) < 9007199254740992.0)
    std::snprintf(text, sizeof(text), "%.0f", value);
  else
    std::snprintf(text, sizeof(text), "%.9g", value);
  return text;
}

/// A text: quoted (quotes doubled) when it holds a comma, a quote or a line break.
inline std::string Text(const std::string& text)
{
  if (text.find_first_of(",\"\r\n") == std::string::npos)
    return text;
  std::string quoted = "\"";
  for (const char c : text)
    quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}
}

#endif
