// The JSON parser: valid documents, hostile ones, and exact number round trips.
#include "vtkISRJson.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <string>

namespace
{
std::string ParseError(const std::string& text)
{
  vtkISRJson value;
  std::string error;
  if (vtkISRJson::Parse(text, value, error))
    return std::string();
  return error;
}
}

TEST(Json, ParsesNestedDocuments)
{
  vtkISRJson value;
  std::string error;
  ASSERT_TRUE(vtkISRJson::Parse(
    R"( {"a": [1, 2.5, -3e2, true, false, null], "b": {"c": "d\n\u00e9\ud83d\ude00"}} )", value, error))
    << error;
  ASSERT_TRUE(value.IsObject());
  const vtkISRJson* a = value.Find("a");
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->Size(), 6u);
  EXPECT_EQ((*a)[1].AsNumber(), 2.5);
  EXPECT_EQ((*a)[2].AsNumber(), -300.0);
  EXPECT_TRUE((*a)[3].AsBool());
  EXPECT_TRUE((*a)[5].IsNull());
  EXPECT_EQ(value.Find("b")->Find("c")->AsString(), "d\n\xC3\xA9\xF0\x9F\x98\x80");
  EXPECT_EQ(value.Find("missing"), nullptr);
  EXPECT_TRUE((*a)[99].IsNull());
}

TEST(Json, RejectsMalformedDocumentsWithAPosition)
{
  EXPECT_NE(ParseError("{\"a\": 1,}").find("line 1"), std::string::npos);
  // Where parsing stopped: the line break that ended the bad literal.
  EXPECT_EQ(ParseError("{\n  \"a\": tru\n}").rfind("line 2, column 11: invalid literal", 0), 0u)
    << ParseError("{\n  \"a\": tru\n}");
  EXPECT_FALSE(ParseError("[1, 2").empty());
  EXPECT_FALSE(ParseError("\"unterminated").empty());
  EXPECT_FALSE(ParseError("\"tab\there\"").empty());
  EXPECT_FALSE(ParseError("\"\\x\"").empty());
  EXPECT_FALSE(ParseError("\"\\ud800\"").empty());
  EXPECT_FALSE(ParseError("\"\\u0000\"").empty());
  EXPECT_FALSE(ParseError("01").empty());
  EXPECT_FALSE(ParseError("1.").empty());
  EXPECT_FALSE(ParseError("+1").empty());
  EXPECT_FALSE(ParseError("NaN").empty());
  EXPECT_FALSE(ParseError("Infinity").empty());
  EXPECT_FALSE(ParseError("{} {}").empty());
  EXPECT_FALSE(ParseError("").empty());
  EXPECT_EQ(ParseError("{\"a\": 1, \"a\": 2}"), "in the document: duplicate key \"a\"");
  // Errors of the format's own rules name the value's path.
  EXPECT_EQ(ParseError("{\"list\": [1, {\"b\": \"\\u0000\"}]}"), "at list[1].b: a string contains U+0000");
  EXPECT_EQ(ParseError("[[1], {\"x\": 1, \"x\": 2}]"), "at [1]: duplicate key \"x\"");
}

TEST(Json, AcceptsUtf8AndRejectsMalformedSequences)
{
  vtkISRJson value;
  std::string error;
  const std::string text = "\"\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80 \xF4\x8F\xBF\xBF\"";
  ASSERT_TRUE(vtkISRJson::Parse(text, value, error)) << error;
  EXPECT_EQ(value.AsString(), text.substr(1, text.size() - 2));
  for (const char* bad : { "\"\x80\"", "\"\xC0\xAF\"", "\"\xC3\"", "\"\xE2\x82\"", "\"\xED\xA0\x80\"",
         "\"\xF4\x90\x80\x80\"", "\"\xF5\x80\x80\x80\"", "\"\xE0\x80\xAF\"", "\"\xFF\"" })
  {
    EXPECT_NE(ParseError(bad).find("invalid UTF-8"), std::string::npos) << ParseError(bad);
  }
}

TEST(Json, RejectsHostileDocuments)
{
  // Deep nesting stops at the limit instead of exhausting the stack.
  EXPECT_NE(ParseError(std::string(100000, '[')).find("nesting deeper"), std::string::npos);
  EXPECT_NE(ParseError("1e400").find("out of range"), std::string::npos);
  EXPECT_NE(ParseError("-1e400").find("out of range"), std::string::npos);
  vtkISRJson::ParseLimits small;
  small.MaxBytes = 10;
  vtkISRJson value;
  std::string error;
  EXPECT_FALSE(vtkISRJson::Parse("[1,2,3,4,5,6,7]", value, error, small));
  EXPECT_NE(error.find("larger than"), std::string::npos);
}

TEST(Json, ManyKeysParseInLinearTime)
{
  std::string text = "{";
  for (int i = 0; i < 200000; ++i)
    text += (i ? ",\"k" : "\"k") + std::to_string(i) + "\":" + std::to_string(i);
  text += "}";
  vtkISRJson value;
  std::string error;
  ASSERT_TRUE(vtkISRJson::Parse(text, value, error)) << error;
  EXPECT_EQ(value.Size(), 200000u);
}

TEST(Json, NumbersRoundTripExactly)
{
  vtkISRJson array = vtkISRJson::MakeArray();
  const double values[] = { 0.1, 1.0 / 3.0, 1e-300, DBL_MAX, -DBL_MIN, 123456789012345.0, 0.0 };
  for (double v : values)
    array.Append(v);
  array.Append("quote \" backslash \\ newline \n control \x01");
  for (const std::string& text : { array.Dump(), array.DumpCompact() })
  {
    vtkISRJson back;
    std::string error;
    ASSERT_TRUE(vtkISRJson::Parse(text, back, error)) << error;
    for (std::size_t i = 0; i < sizeof(values) / sizeof(values[0]); ++i)
      EXPECT_EQ(back[i].AsNumber(), values[i]);
    EXPECT_EQ(back[7].AsString(), array[7].AsString());
  }
  EXPECT_EQ(array.DumpCompact().find('\n'), std::string::npos);
}
