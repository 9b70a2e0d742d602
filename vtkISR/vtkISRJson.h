/**
 * @class   vtkISRJson
 * @brief   Small, strict JSON value, parser and writer for scene and colormap files.
 *
 * A thin facade: parsing is nlohmann json's (bundled with VTK, fuzzed upstream), through its SAX
 * interface, so the scene code, the colormaps and the fuzz targets keep this small value type.
 * Scene files come from anywhere (colleagues, clusters), so the rules are those of hostile
 * input: the grammar strictly (no trailing text, no comments), valid UTF-8 and escapes (no lone
 * surrogates, no U+0000), finite numbers, no duplicate keys, bounded nesting depth and document
 * size. A grammar error carries the line and column where parsing stopped, any other the path of
 * the value ("at attributes[2]: duplicate key \"name\""). Object members keep their file order so
 * a rewritten scene file diffs cleanly.
 *
 * Numbers are printed with std::to_chars, the shortest text that reads back as the same double
 * (locale independent).
 */
#ifndef vtkISRJson_h
#define vtkISRJson_h

#include "vtkISRCoreModule.h"

#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

class VTKISRCORE_EXPORT vtkISRJson
{
public:
  enum class Type
  {
    Null,
    Bool,
    Number,
    String,
    Array,
    Object
  };

  vtkISRJson() = default;
  vtkISRJson(bool value);
  vtkISRJson(double value);
  vtkISRJson(int value);
  vtkISRJson(long long value);
  vtkISRJson(unsigned long long value);
  vtkISRJson(const char* value);
  vtkISRJson(std::string value);

  static vtkISRJson MakeArray();
  static vtkISRJson MakeObject();

  Type GetType() const { return this->Kind; }
  bool IsNull() const { return this->Kind == Type::Null; }
  bool IsBool() const { return this->Kind == Type::Bool; }
  bool IsNumber() const { return this->Kind == Type::Number; }
  bool IsString() const { return this->Kind == Type::String; }
  bool IsArray() const { return this->Kind == Type::Array; }
  bool IsObject() const { return this->Kind == Type::Object; }

  bool AsBool() const { return this->BoolValue; }
  double AsNumber() const { return this->NumberValue; }
  const std::string& AsString() const { return this->StringValue; }

  /// Array access; Size() is 0 for scalars.
  std::size_t Size() const;
  const vtkISRJson& operator[](std::size_t index) const;
  void Append(vtkISRJson value);

  /// Object access. Find() returns nullptr for a missing key or a non-object.
  const vtkISRJson* Find(const std::string& key) const;
  void Set(const std::string& key, vtkISRJson value);
  /// Adds a member without looking for an existing one (the parser has already checked).
  void AppendMember(std::string key, vtkISRJson value);
  const std::vector<std::pair<std::string, vtkISRJson>>& Members() const { return this->ObjectValue; }
  const std::vector<vtkISRJson>& Elements() const { return this->ArrayValue; }

  struct ParseLimits
  {
    std::size_t MaxDepth = 64;
    std::size_t MaxBytes = 256u << 20;
  };

  /// Parses a whole document. On failure returns false and sets error to "line L, column C: ...".
  static bool Parse(const std::string& text, vtkISRJson& out, std::string& error);
  static bool Parse(const std::string& text, vtkISRJson& out, std::string& error, const ParseLimits& limits);

  /// Serialises with two-space indentation; arrays of numbers stay on one line.
  std::string Dump() const;
  /// One line, no whitespace (JSON lines output).
  std::string DumpCompact() const;

private:
  void DumpTo(std::string& out, int indent) const;

  Type Kind = Type::Null;
  bool BoolValue = false;
  double NumberValue = 0.0;
  std::string StringValue;
  std::vector<vtkISRJson> ArrayValue;
  std::vector<std::pair<std::string, vtkISRJson>> ObjectValue;
};

#endif
