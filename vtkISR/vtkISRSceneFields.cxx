#include "vtkISRSceneFields.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace vtkISRSceneFields
{
void Fail(const std::string& what)
{
  throw std::runtime_error(what);
}

const vtkISRJson& Require(const vtkISRJson& object, const char* key, const std::string& context)
{
  const vtkISRJson* value = object.Find(key);
  if (!value)
  {
    Fail(context + ": missing \"" + key + "\"");
  }
  return *value;
}

std::string GetString(const vtkISRJson& value, const std::string& context)
{
  if (!value.IsString())
  {
    Fail(context + ": expected a string");
  }
  return value.AsString();
}

double GetNumber(const vtkISRJson& value, const std::string& context)
{
  if (!value.IsNumber())
  {
    Fail(context + ": expected a number");
  }
  return value.AsNumber();
}

std::string FormatNumber(double number)
{
  std::ostringstream text;
  text << number;
  return text.str();
}

std::uint64_t GetCount(const vtkISRJson& value, const std::string& context)
{
  const double number = GetNumber(value, context);
  // 2^53: the largest integer a JSON number (a double) holds exactly.
  if (number < 0 || std::floor(number) != number)
  {
    Fail(context + ": expected a non-negative integer");
  }
  if (number > 9007199254740992.0)
  {
    Fail(context + ": " + FormatNumber(number) +
         " is above the largest index or count, 9007199254740992 (2^53)");
  }
  return static_cast<std::uint64_t>(number);
}

const vtkISRJson& GetArray(const vtkISRJson& value, const std::string& context)
{
  if (!value.IsArray())
  {
    Fail(context + ": expected an array");
  }
  return value;
}

std::string OptionalString(const vtkISRJson& object, const char* key, const std::string& context)
{
  const vtkISRJson* value = object.Find(key);
  return value ? GetString(*value, context + "." + key) : std::string();
}

void CheckName(const std::string& name, const std::string& context)
{
  if (name.empty() || name == "." || name == ".." || name.size() > 63)
  {
    Fail(context + ": \"" + name + "\" is not a valid name (1 to 63 bytes, not . or ..)");
  }
  for (const char c : name)
  {
    if (c == '/' || c == '\\' || c == '{' || c == '}' || static_cast<unsigned char>(c) < 0x20)
    {
      Fail(context + ": \"" + name + "\" contains a character not allowed in names");
    }
  }
}

bool StaysInside(const std::string& path)
{
  if (path.empty() || path[0] == '/')
  {
    return false;
  }
  int depth = 0;
  std::size_t start = 0;
  while (start <= path.size())
  {
    const std::size_t end = std::min(path.find('/', start), path.size());
    const std::string part = path.substr(start, end - start);
    if (part == "..")
    {
      if (--depth < 0)
      {
        return false;
      }
    }
    else if (!part.empty() && part != ".")
    {
      ++depth;
    }
    start = end + 1;
  }
  return depth > 0;
}

void CheckPattern(const std::string& pattern, const std::string& context, bool allowOutside)
{
  if (pattern.empty())
  {
    Fail(context + ": empty file pattern");
  }
  // Validate the placeholder syntax by expanding with neutral names.
  std::string expanded;
  for (std::size_t i = 0; i < pattern.size(); ++i)
  {
    if (pattern[i] == '}')
    {
      Fail(context + ": unmatched '}' in \"" + pattern + "\"");
    }
    if (pattern[i] != '{')
    {
      expanded += pattern[i];
      continue;
    }
    const std::size_t close = pattern.find('}', i);
    if (close == std::string::npos)
    {
      Fail(context + ": unmatched '{' in \"" + pattern + "\"");
    }
    const std::string token = pattern.substr(i + 1, close - i - 1);
    const bool known =
      token == "variant" || token == "element" || token == "timestep" ||
      (token.rfind("timestep:0", 0) == 0 && token.size() == 11 && token[10] >= '1' && token[10] <= '9');
    if (!known)
    {
      Fail(context + ": unknown placeholder {" + token + "} in \"" + pattern +
           "\" (use {variant}, {element}, {timestep} or {timestep:0N})");
    }
    expanded += "x";
    i = close;
  }
  if (!allowOutside && !StaysInside(expanded))
  {
    Fail(context + ": \"" + pattern + "\" leaves the scene's folder (set AllowOutsidePaths to allow it)");
  }
}

std::array<double, 3> GetColor(const vtkISRJson& value, const std::string& context)
{
  GetArray(value, context);
  if (value.Size() != 3)
  {
    Fail(context + ": expected three components");
  }
  std::array<double, 3> color{};
  for (std::size_t i = 0; i < 3; ++i)
  {
    color[i] = GetNumber(value[i], context);
    if (!(color[i] >= 0.0 && color[i] <= 1.0))
    {
      Fail(context + ": components must lie in [0, 1]");
    }
  }
  return color;
}

std::string ParentDirectory(const std::string& path)
{
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos)
  {
    return ".";
  }
  return slash == 0 ? "/" : path.substr(0, slash);
}
std::array<double, 3> GetDirection(const vtkISRJson& value, const std::string& context)
{
  GetArray(value, context);
  if (value.Size() != 3)
    Fail(context + ": expected three components");
  std::array<double, 3> direction{};
  for (std::size_t i = 0; i < 3; ++i)
  {
    direction[i] = GetNumber(value[i], context);
    if (!std::isfinite(direction[i]))
      Fail(context + ": components must be finite");
  }
  if (direction[0] == 0.0 && direction[1] == 0.0 && direction[2] == 0.0)
    Fail(context + ": a direction cannot be zero");
  return direction;
}
}
