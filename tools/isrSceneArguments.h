/**
 * @brief   Names given on an `isr` command line resolved in a scene, with errors that name the
 *          scene file and list what it has (isr probe, isr stats).
 */
#ifndef isrSceneArguments_h
#define isrSceneArguments_h

#include "vtkISRScene.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace isrSceneArguments
{
inline std::string List(const std::vector<std::string>& names)
{
  std::string text;
  for (const auto& name : names)
    text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none" : text;
}

/// The index of `name` in `names`, or throws "SCENE: no WHAT "NAME" (it has: ...)".
inline int Find(const std::string& scenePath, const std::vector<std::string>& names, const std::string& name,
  const char* what)
{
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name)
      return static_cast<int>(i);
  throw std::runtime_error(scenePath + ": no " + what + " \"" + name + "\" (it has: " + List(names) + ")");
}

inline std::vector<std::string> ElementNames(const vtkISRScene& scene)
{
  std::vector<std::string> names;
  for (const auto& element : scene.Elements)
    names.push_back(element.Name);
  return names;
}

inline std::vector<std::string> AttributeNames(const vtkISRScene& scene)
{
  std::vector<std::string> names;
  for (const auto& attribute : scene.Attributes)
    names.push_back(attribute.Name);
  return names;
}

/// "X,Y,Z" as three finite numbers; throws naming the option.
inline std::array<double, 3> ParseTriple(const std::string& text, const char* option)
{
  std::array<double, 3> value{ {} };
  std::size_t start = 0;
  for (int i = 0; i < 3; ++i)
  {
    const std::size_t comma = i < 2 ? text.find(',', start) : text.size();
    std::size_t used = 0;
    const std::string item = comma == std::string::npos ? std::string() : text.substr(start, comma - start);
    bool ok = !item.empty();
    try
    {
      value[i] = ok ? std::stod(item, &used) : 0.0;
    }
    catch (const std::exception&)
    {
      ok = false;
    }
    if (!ok || used != item.size() || !std::isfinite(value[i]) || (i == 2 && comma != text.size()))
      throw std::runtime_error(
        std::string("option ") + option + ": \"" + text + "\" is not three numbers X,Y,Z");
    start = comma + 1;
  }
  return value;
}

/// "X,Y,Z" as a direction: ParseTriple, not all zero (--axis of isr convert and isr stats).
inline std::array<double, 3> ParseDirection(const std::string& text, const char* option)
{
  const std::array<double, 3> direction = ParseTriple(text, option);
  if (direction[0] == 0.0 && direction[1] == 0.0 && direction[2] == 0.0)
    throw std::runtime_error(std::string("option ") + option + ": a direction cannot be zero");
  return direction;
}
}

#endif
