#include "vtkISRJson.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <unordered_set>

namespace
{
const vtkISRJson NullValue;

class Parser
{
public:
  Parser(const std::string& text, const vtkISRJson::ParseLimits& limits)
    : Text(text)
    , Limits(limits)
  {
  }

  vtkISRJson ParseDocument()
  {
    if (this->Text.size() > this->Limits.MaxBytes)
    {
      this->Fail("document is larger than " + std::to_string(this->Limits.MaxBytes) + " bytes");
    }
    this->SkipSpace();
    vtkISRJson value = this->ParseValue(0);
    this->SkipSpace();
    if (this->Pos != this->Text.size())
    {
      this->Fail("unexpected text after the end of the document");
    }
    return value;
  }

  [[noreturn]] void Fail(const std::string& what) const
  {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < this->Pos && i < this->Text.size(); ++i)
    {
      if (this->Text[i] == '\n')
      {
        ++line;
        column = 1;
      }
      else
      {
        ++column;
      }
    }
    throw std::runtime_error(
      "line " + std::to_string(line) + ", column " + std::to_string(column) + ": " + what);
  }

private:
  void SkipSpace()
  {
    while (this->Pos < this->Text.size())
    {
      const char c = this->Text[this->Pos];
      if (c != ' ' && c != '\t' && c != '\n' && c != '\r')
      {
        break;
      }
      ++this->Pos;
    }
  }

  char Peek() const { return this->Pos < this->Text.size() ? this->Text[this->Pos] : '\0'; }

  void Expect(char c)
  {
    if (this->Peek() != c)
    {
      this->Fail(std::string("expected '") + c + "'");
    }
    ++this->Pos;
  }

  void ExpectWord(const char* word)
  {
    const std::size_t start = this->Pos;
    for (const char* p = word; *p; ++p)
    {
      if (this->Peek() != *p)
      {
        this->Pos = start; // report where the bad literal begins
        this->Fail(std::string("invalid literal, expected '") + word + "'");
      }
      ++this->Pos;
    }
  }

  vtkISRJson ParseValue(std::size_t depth)
  {
    if (depth >= this->Limits.MaxDepth)
    {
      this->Fail("nesting deeper than " + std::to_string(this->Limits.MaxDepth) + " levels");
    }
    switch (this->Peek())
    {
      case '{':
        return this->ParseObject(depth);
      case '[':
        return this->ParseArray(depth);
      case '"':
        return vtkISRJson(this->ParseString());
      case 't':
        this->ExpectWord("true");
        return vtkISRJson(true);
      case 'f':
        this->ExpectWord("false");
        return vtkISRJson(false);
      case 'n':
        this->ExpectWord("null");
        return vtkISRJson();
      case '\0':
        this->Fail("unexpected end of document");
      default:
        return this->ParseNumber();
    }
  }

  vtkISRJson ParseObject(std::size_t depth)
  {
    vtkISRJson object = vtkISRJson::MakeObject();
    this->Expect('{');
    this->SkipSpace();
    if (this->Peek() == '}')
    {
      ++this->Pos;
      return object;
    }
    // A set keeps duplicate detection linear for objects with many keys.
    std::unordered_set<std::string> seen;
    for (;;)
    {
      this->SkipSpace();
      if (this->Peek() != '"')
      {
        this->Fail("expected a string as object key");
      }
      std::string key = this->ParseString();
      if (!seen.insert(key).second)
      {
        this->Fail("duplicate key \"" + key + "\"");
      }
      this->SkipSpace();
      this->Expect(':');
      this->SkipSpace();
      object.AppendMember(std::move(key), this->ParseValue(depth + 1));
      this->SkipSpace();
      if (this->Peek() == ',')
      {
        ++this->Pos;
        continue;
      }
      this->Expect('}');
      return object;
    }
  }

  vtkISRJson ParseArray(std::size_t depth)
  {
    vtkISRJson array = vtkISRJson::MakeArray();
    this->Expect('[');
    this->SkipSpace();
    if (this->Peek() == ']')
    {
      ++this->Pos;
      return array;
    }
    for (;;)
    {
      this->SkipSpace();
      array.Append(this->ParseValue(depth + 1));
      this->SkipSpace();
      if (this->Peek() == ',')
      {
        ++this->Pos;
        continue;
      }
      this->Expect(']');
      return array;
    }
  }

  unsigned ParseHex4()
  {
    unsigned value = 0;
    for (int i = 0; i < 4; ++i)
    {
      const char c = this->Peek();
      unsigned digit;
      if (c >= '0' && c <= '9')
        digit = c - '0';
      else if (c >= 'a' && c <= 'f')
        digit = c - 'a' + 10;
      else if (c >= 'A' && c <= 'F')
        digit = c - 'A' + 10;
      else
        this->Fail("invalid \\u escape");
      value = value * 16 + digit;
      ++this->Pos;
    }
    return value;
  }

  static void AppendUtf8(std::string& out, std::uint32_t cp)
  {
    if (cp < 0x80)
    {
      out += static_cast<char>(cp);
    }
    else if (cp < 0x800)
    {
      out += static_cast<char>(0xC0 | (cp >> 6));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
    else if (cp < 0x10000)
    {
      out += static_cast<char>(0xE0 | (cp >> 12));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
    else
    {
      out += static_cast<char>(0xF0 | (cp >> 18));
      out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (cp & 0x3F));
    }
  }

  /// JSON text must be UTF-8 (RFC 8259): names become file paths, block names and labels, so
  /// a malformed sequence is rejected here rather than showing up as mojibake or a bad path.
  /// Expects Pos just after the lead byte; rejects overlong forms, surrogates and > U+10FFFF.
  void AppendUtf8Sequence(std::string& out)
  {
    const std::size_t start = this->Pos - 1;
    const auto lead = static_cast<unsigned char>(this->Text[start]);
    int continuation = 0;
    std::uint32_t cp = 0;
    if (lead >= 0xC2 && lead <= 0xDF)
    {
      continuation = 1;
      cp = lead & 0x1F;
    }
    else if (lead >= 0xE0 && lead <= 0xEF)
    {
      continuation = 2;
      cp = lead & 0x0F;
    }
    else if (lead >= 0xF0 && lead <= 0xF4)
    {
      continuation = 3;
      cp = lead & 0x07;
    }
    else
    {
      this->Pos = start;
      this->Fail("invalid UTF-8 in string");
    }
    for (int i = 0; i < continuation; ++i)
    {
      if (this->Pos >= this->Text.size() ||
          (static_cast<unsigned char>(this->Text[this->Pos]) & 0xC0) != 0x80)
      {
        this->Pos = start;
        this->Fail("invalid UTF-8 in string");
      }
      cp = (cp << 6) | (static_cast<unsigned char>(this->Text[this->Pos++]) & 0x3F);
    }
    const std::uint32_t smallest[] = { 0, 0x80, 0x800, 0x10000 };
    if (cp < smallest[continuation] || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF))
    {
      this->Pos = start;
      this->Fail("invalid UTF-8 in string");
    }
    out.append(this->Text, start, this->Pos - start);
  }

  std::string ParseString()
  {
    this->Expect('"');
    std::string out;
    for (;;)
    {
      if (this->Pos >= this->Text.size())
      {
        this->Fail("unterminated string");
      }
      const char c = this->Text[this->Pos++];
      if (c == '"')
      {
        return out;
      }
      if (static_cast<unsigned char>(c) < 0x20)
      {
        --this->Pos;
        this->Fail("control character in string");
      }
      if (static_cast<unsigned char>(c) >= 0x80)
      {
        this->AppendUtf8Sequence(out);
        continue;
      }
      if (c != '\\')
      {
        out += c;
        continue;
      }
      const char e = this->Peek();
      ++this->Pos;
      switch (e)
      {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u':
        {
          std::uint32_t cp = this->ParseHex4();
          if (cp >= 0xD800 && cp <= 0xDBFF)
          {
            if (this->Peek() != '\\')
              this->Fail("unpaired surrogate in \\u escape");
            ++this->Pos;
            if (this->Peek() != 'u')
              this->Fail("unpaired surrogate in \\u escape");
            ++this->Pos;
            const std::uint32_t low = this->ParseHex4();
            if (low < 0xDC00 || low > 0xDFFF)
              this->Fail("unpaired surrogate in \\u escape");
            cp = 0x10000 + ((cp - 0xD800) << 10) + (low - 0xDC00);
          }
          else if (cp >= 0xDC00 && cp <= 0xDFFF)
          {
            this->Fail("unpaired surrogate in \\u escape");
          }
          if (cp == 0)
          {
            this->Fail("NUL character in string");
          }
          AppendUtf8(out, cp);
          break;
        }
        default:
          --this->Pos;
          this->Fail("invalid escape in string");
      }
    }
  }

  vtkISRJson ParseNumber()
  {
    // Enforce JSON's grammar first: from_chars alone would accept "inf", "nan" and leading '+'.
    const std::size_t start = this->Pos;
    std::size_t p = this->Pos;
    auto digit = [&](std::size_t i)
    { return i < this->Text.size() && this->Text[i] >= '0' && this->Text[i] <= '9'; };
    if (p < this->Text.size() && this->Text[p] == '-')
      ++p;
    if (!digit(p))
      this->Fail("invalid value");
    if (this->Text[p] == '0')
      ++p;
    else
      while (digit(p))
        ++p;
    if (p < this->Text.size() && this->Text[p] == '.')
    {
      ++p;
      if (!digit(p))
      {
        this->Pos = p;
        this->Fail("invalid number: digits expected after '.'");
      }
      while (digit(p))
        ++p;
    }
    if (p < this->Text.size() && (this->Text[p] == 'e' || this->Text[p] == 'E'))
    {
      ++p;
      if (p < this->Text.size() && (this->Text[p] == '+' || this->Text[p] == '-'))
        ++p;
      if (!digit(p))
      {
        this->Pos = p;
        this->Fail("invalid number: digits expected in exponent");
      }
      while (digit(p))
        ++p;
    }
    double value = 0.0;
    const auto result = std::from_chars(this->Text.data() + start, this->Text.data() + p, value);
    if (result.ec == std::errc::result_out_of_range || !std::isfinite(value))
    {
      this->Fail("number out of range of a double");
    }
    if (result.ec != std::errc() || result.ptr != this->Text.data() + p)
    {
      this->Fail("invalid number");
    }
    this->Pos = p;
    return vtkISRJson(value);
  }

  const std::string& Text;
  const vtkISRJson::ParseLimits& Limits;
  std::size_t Pos = 0;
};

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
  try
  {
    Parser parser(text, limits);
    out = parser.ParseDocument();
    return true;
  }
  catch (const std::exception& e)
  {
    error = e.what();
    return false;
  }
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
