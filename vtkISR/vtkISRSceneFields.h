/**
 * @brief   The checked readers of a scene file's fields (vtkISRScene's parser): each throws
 *          std::runtime_error "CONTEXT: problem" naming the field, so every message of a bad
 *          scene file says where in the file the problem is. Internal to ISR::Core.
 */
#ifndef vtkISRSceneFields_h
#define vtkISRSceneFields_h

#include "vtkISRJson.h"

#include <array>
#include <cstdint>
#include <string>

namespace vtkISRSceneFields
{
[[noreturn]] void Fail(const std::string& what);

const vtkISRJson& Require(const vtkISRJson& object, const char* key, const std::string& context);
std::string GetString(const vtkISRJson& value, const std::string& context);
double GetNumber(const vtkISRJson& value, const std::string& context);
/// A number in the stream's default form (6 significant digits), for messages.
std::string FormatNumber(double number);
std::uint64_t GetCount(const vtkISRJson& value, const std::string& context);
const vtkISRJson& GetArray(const vtkISRJson& value, const std::string& context);
/// "" when the key is absent.
std::string OptionalString(const vtkISRJson& object, const char* key, const std::string& context);
/// 1 to 63 bytes, not . or .., no path separators, braces or control characters.
void CheckName(const std::string& name, const std::string& context);
/// Lexically normalises a relative path; returns false if it is absolute or climbs above its root.
bool StaysInside(const std::string& path);
void CheckPattern(const std::string& pattern, const std::string& context, bool allowOutside);
/// Three components in [0, 1].
std::array<double, 3> GetColor(const vtkISRJson& value, const std::string& context);
/// Three finite components, not all zero (a direction).
std::array<double, 3> GetDirection(const vtkISRJson& value, const std::string& context);
std::string ParentDirectory(const std::string& path);
}

#endif
