#include "vtkISRJson.h"

#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <unordered_set>

namespace
{
const vtkISRJson NullValue;

/// Builds a vtkISRJson from nlohmann json's SAX events (VTK::nlohmannjson: its lexer checks the
/// grammar, escapes, surrogates and UTF-8), adding the limits and rules of this format: nesting
/// depth, finite numbers, no duplicate keys, no U+0000 in strings. Errors found here name the
/// path of the value ("attributes[2].name"); grammar errors the line and column.
class Builder : public nlohmann::json_sax<nlohmann::json>
{
public:
  explicit Builder(const vtkISRJson::ParseLimits& limits)
    : Limits(limits)
  {
  }

  bool null() override { return this->Add(vtkISRJson()); }
  bool boolean(bool value) override { return this->Add(vtkISRJson(value)); }
  bool number_integer(number_integer_t value) override
  {
    return this->Add(vtkISRJson(static_cast<double>(value)));
  }
  bool number_unsigned(number_unsigned_t value) override
  {
    return this->Add(vtkISRJson(static_cast<double>(value)));
  }
  bool number_float(number_float_t value, const string_t& text) override
  {
    if (!std::isfinite(value))
      return this->Fail("number " + text + " is out of range");
    return this->Add(vtkISRJson(value));
  }
  bool string(string_t& value) override
  {
    if (value.find('\0') != std::string::npos)
      return this->Fail("a string contains U+0000");
    return this->Add(vtkISRJson(std::move(value)));
  }
  bool binary(binary_t&) override { return this->Fail("binary values are not JSON"); }
  bool start_object(std::size_t) override { return this->Open(vtkISRJson::MakeObject()); }
  bool key(string_t& value) override
  {
    Level& level = this->Stack.back();
    if (!level.Keys.insert(value).second)
      return this->Fail("duplicate key \"" + value + "\"");
    level.Key = std::move(value);
    return true;
  }
  bool end_object() override { return this->Close(); }
  bool start_array(std::size_t) override { return this->Open(vtkISRJson::MakeArray()); }
  bool end_array() override { return this->Close(); }
  bool parse_error(std::size_t byte, const std::string&, const nlohmann::detail::exception& e) override
  {
    this->ErrorByte = byte;
    // nlohmann's text: "[json.exception.parse_error.101] parse error at line 1, column 2: syntax
    // error while parsing value - invalid literal; last read: 'x'": keep what went wrong.
    std::string what = e.what();
    if (const auto bracket = what.find("] ");
        what.rfind("[json.exception", 0) == 0 && bracket != std::string::npos)
      what = what.substr(bracket + 2);
    if (const auto at = what.find("syntax error while parsing "); at != std::string::npos)
    {
      what = what.substr(at + std::strlen("syntax error while parsing "));
      if (const auto dash = what.find(" - "); dash != std::string::npos)
        what = what.substr(dash + 3); // "value - invalid literal": the part after the dash
    }
    if (what.rfind("number overflow", 0) == 0)
      what = "number out of range (" + what + ")";
    if (what.find("UTF-8") != std::string::npos)
      what = "invalid UTF-8 in a string (" + what + ")";
    this->Error = what;
    return false;
  }

  vtkISRJson Result;
  std::string Error;         ///< empty: none
  std::size_t ErrorByte = 0; ///< 1-based byte of a grammar error; 0: an error of this format
  std::string ErrorPath;     ///< where a format error is

private:
  struct Level
  {
    vtkISRJson Value;
    std::string Key;
    std::unordered_set<std::string> Keys;
  };

  bool Open(vtkISRJson value)
  {
    if (this->Stack.size() >= this->Limits.MaxDepth)
      return this->Fail("nesting deeper than " + std::to_string(this->Limits.MaxDepth) + " levels");
    this->Stack.push_back({ std::move(value), {}, {} });
    return true;
  }

  bool Close()
  {
    vtkISRJson value = std::move(this->Stack.back().Value);
    this->Stack.pop_back();
    return this->Add(std::move(value));
  }

  bool Add(vtkISRJson value)
  {
    if (this->Stack.empty())
      this->Result = std::move(value);
    else if (this->Stack.back().Value.IsArray())
      this->Stack.back().Value.Append(std::move(value));
    else
      this->Stack.back().Value.AppendMember(std::move(this->Stack.back().Key), std::move(value));
    return true;
  }

  bool Fail(const std::string& what)
  {
    std::string path;
    for (const Level& level : this->Stack)
    {
      if (level.Value.IsArray())
        path += "[" + std::to_string(level.Value.Size()) + "]";
      else if (!level.Key.empty()) // the member being read (none between members)
        path += (path.empty() ? "" : ".") + level.Key;
    }
    this->ErrorPath = path;
    this->Error = what;
    return false;
  }

  const vtkISRJson::ParseLimits& Limits;
  std::vector<Level> Stack;
};

/// "line L, column C" of a 1-based byte position.
std::string Position(const std::string& text, std::size_t byte)
{
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i)
  {
    if (text[i] == '\n')
    {
      ++line;
      column = 1;
    }
    else
      ++column;
  }
  return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

void AppendEscaped(std::string& out, const std::string& s)
{
  out += '"';
  for (const char c : s)
  {
    switch (c)
    {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20)
        {
          static const char* hex = "0123456789abcdef";
          out += "\\u00";
          out += hex[(c >> 4) & 0xF];
          out += hex[c & 0xF];
        }
        else
        {
          out += c;
        }
    }
  }
  out += '"';
}

void AppendNumber(std::string& out, double value)
{
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out.append(buffer, result.ptr);
}

bool IsScalarArray(const vtkISRJson& value)
{
  for (const auto& element : value.Elements())
  {
    if (element.IsArray() || element.IsObject())
    {
      return false;
    }
  }
  return true;
}
}

vtkISRJson::vtkISRJson(bool value)
  : Kind(Type::Bool)
  , BoolValue(value)
{
}

vtkISRJson::vtkISRJson(double value)
  : Kind(Type::Number)
  , NumberValue(value)
{
}

vtkISRJson::vtkISRJson(int value)
  : vtkISRJson(static_cast<double>(value))
{
}

vtkISRJson::vtkISRJson(long long value)
  : vtkISRJson(static_cast<double>(value))
{
}

vtkISRJson::vtkISRJson(unsigned long long value)
  : vtkISRJson(static_cast<double>(value))
{
}

vtkISRJson::vtkISRJson(const char* value)
  : vtkISRJson(std::string(value))
{
}

vtkISRJson::vtkISRJson(std::string value)
  : Kind(Type::String)
  , StringValue(std::move(value))
{
}

vtkISRJson vtkISRJson::MakeArray()
{
  vtkISRJson value;
  value.Kind = Type::Array;
  return value;
}

vtkISRJson vtkISRJson::MakeObject()
{
  vtkISRJson value;
  value.Kind = Type::Object;
  return value;
}

std::size_t vtkISRJson::Size() const
{
  if (this->Kind == Type::Array)
    return this->ArrayValue.size();
  if (this->Kind == Type::Object)
    return this->ObjectValue.size();
  return 0;
}

const vtkISRJson& vtkISRJson::operator[](std::size_t index) const
{
  if (this->Kind != Type::Array || index >= this->ArrayValue.size())
  {
    return NullValue;
  }
  return this->ArrayValue[index];
}

void vtkISRJson::Append(vtkISRJson value)
{
  if (this->Kind != Type::Array)
  {
    *this = MakeArray();
  }
  this->ArrayValue.push_back(std::move(value));
}

const vtkISRJson* vtkISRJson::Find(const std::string& key) const
{
  if (this->Kind != Type::Object)
  {
    return nullptr;
  }
  for (const auto& member : this->ObjectValue)
  {
    if (member.first == key)
    {
      return &member.second;
    }
  }
  return nullptr;
}

void vtkISRJson::Set(const std::string& key, vtkISRJson value)
{
  if (this->Kind != Type::Object)
  {
    *this = MakeObject();
  }
  for (auto& member : this->ObjectValue)
  {
    if (member.first == key)
    {
      member.second = std::move(value);
      return;
    }
  }
  this->ObjectValue.emplace_back(key, std::move(value));
}

bool vtkISRJson::Parse(const std::string& text, vtkISRJson& out, std::string& error)
{
  return Parse(text, out, error, ParseLimits());
}

bool vtkISRJson::Parse(
  const std::string& text, vtkISRJson& out, std::string& error, const ParseLimits& limits)
{
  if (text.size() > limits.MaxBytes)
  {
    error = "line 1, column 1: document is larger than " + std::to_string(limits.MaxBytes) + " bytes";
    return false;
  }
  Builder builder(limits);
  if (nlohmann::json::sax_parse(text, &builder, nlohmann::json::input_format_t::json, /*strict=*/true))
  {
    out = std::move(builder.Result);
    return true;
  }
  if (builder.ErrorByte > 0)
    error = Position(text, builder.ErrorByte) + ": " + builder.Error;
  else
    error = (builder.ErrorPath.empty() ? std::string("in the document") : "at " + builder.ErrorPath) + ": " +
            builder.Error;
  return false;
}

std::string vtkISRJson::Dump() const
{
  std::string out;
  this->DumpTo(out, 0);
  out += '\n';
  return out;
}

std::string vtkISRJson::DumpCompact() const
{
  std::string out;
  this->DumpTo(out, -1);
  return out;
}

// indent < 0 writes the compact form.
void vtkISRJson::DumpTo(std::string& out, int indent) const
{
  const bool compact = indent < 0;
  const std::string pad(compact ? 0 : static_cast<std::size_t>(indent + 2), ' ');
  const int inner = compact ? -1 : indent + 2;
  const char* separator = compact ? "," : ",\n";
  const char* open = compact ? "" : "\n";
  const std::string closePad(compact ? 0 : static_cast<std::size_t>(indent), ' ');
  switch (this->Kind)
  {
    case Type::Null:
      out += "null";
      break;
    case Type::Bool:
      out += this->BoolValue ? "true" : "false";
      break;
    case Type::Number:
      AppendNumber(out, this->NumberValue);
      break;
    case Type::String:
      AppendEscaped(out, this->StringValue);
      break;
    case Type::Array:
      if (this->ArrayValue.empty())
      {
        out += "[]";
      }
      else if (compact || IsScalarArray(*this))
      {
        out += '[';
        for (std::size_t i = 0; i < this->ArrayValue.size(); ++i)
        {
          if (i)
            out += compact ? "," : ", ";
          this->ArrayValue[i].DumpTo(out, inner);
        }
        out += ']';
      }
      else
      {
        out += "[\n";
        for (std::size_t i = 0; i < this->ArrayValue.size(); ++i)
        {
          out += pad;
          this->ArrayValue[i].DumpTo(out, inner);
          out += i + 1 < this->ArrayValue.size() ? ",\n" : "\n";
        }
        out += closePad;
        out += ']';
      }
      break;
    case Type::Object:
      if (this->ObjectValue.empty())
      {
        out += "{}";
        break;
      }
      out += '{';
      out += open;
      for (std::size_t i = 0; i < this->ObjectValue.size(); ++i)
      {
        out += pad;
        AppendEscaped(out, this->ObjectValue[i].first);
        out += compact ? ":" : ": ";
        this->ObjectValue[i].second.DumpTo(out, inner);
        out += i + 1 < this->ObjectValue.size() ? separator : open;
      }
      out += closePad;
      out += '}';
      break;
  }
}

void vtkISRJson::AppendMember(std::string key, vtkISRJson value)
{
  if (this->Kind != Type::Object)
  {
    *this = MakeObject();
  }
  this->ObjectValue.emplace_back(std::move(key), std::move(value));
}
