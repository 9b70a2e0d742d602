// The option schema (vtkISR/isrOptions.json) against every copy of its facts: the options
// table and its defaults, the passes' and the reader's clamps and defaults, and the ParaView
// properties that mirror options.
#include "vtkISROptionSchema.h"
#include "vtkISRSSAOPass.h"
#include "vtkISRSceneReader.h"
#include "vtkISRShadowCubePass.h"
#include "vtkISRViewOptions.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkXMLDataElement.h"
#include "vtkXMLDataParser.h"

#include <gtest/gtest.h>

#include <charconv>
#include <functional>
#include <string>

using vtkISROptionSchema::Type;

namespace
{
std::string Number(double value)
{
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}

/// The element named `name` (its `name` attribute) anywhere under `element`.
vtkXMLDataElement* FindNamed(vtkXMLDataElement* element, const std::string& name)
{
  if (element->GetAttribute("name") && name == element->GetAttribute("name") &&
      std::string(element->GetName()).find("Property") != std::string::npos)
    return element;
  for (int i = 0; i < element->GetNumberOfNestedElements(); ++i)
    if (vtkXMLDataElement* found = FindNamed(element->GetNestedElement(i), name))
      return found;
  return nullptr;
}

/// Checks a pass's or the reader's numeric property: its default, and that setting beyond each
/// end of the schema's range clamps to it.
template<typename Get, typename Set>
void ExpectClampedLikeTheSchema(const char* option, Get get, Set set)
{
  const vtkISRViewOptions::Option* entry = vtkISRViewOptions::Find(option);
  ASSERT_NE(entry, nullptr) << option;
  const vtkISROptionSchema::Option& schema = *entry->Schema;
  EXPECT_EQ(static_cast<double>(get()), schema.Default) << option << ": default";
  const double below = schema.Kind == Type::Int ? schema.Minimum - 1 : schema.Minimum - 0.5;
  const double above = schema.Kind == Type::Int ? schema.Maximum + 1 : schema.Maximum * 2 + 1;
  set(below);
  EXPECT_EQ(static_cast<double>(get()), schema.Minimum) << option << ": minimum";
  set(above);
  EXPECT_EQ(static_cast<double>(get()), schema.Maximum) << option << ": maximum";
}
}

TEST(OptionSchema, EveryOptionIsInTheTableInSchemaOrderWithItsDefault)
{
  const auto& table = vtkISRViewOptions::Table();
  ASSERT_EQ(static_cast<int>(table.size()), vtkISROptionSchema::Count);
  const vtkISRViewOptions fresh;
  for (int i = 0; i < vtkISROptionSchema::Count; ++i)
  {
    const auto& schema = vtkISROptionSchema::Options[i];
    EXPECT_EQ(table[i].Name, schema.Name);
    EXPECT_EQ(table[i].Schema, &schema);
    EXPECT_FALSE(std::string(schema.Help).empty()) << schema.Name;
    // Every option but a flag takes a value, shown in the help as its syntax.
    EXPECT_EQ(std::string(schema.Value).empty(), schema.Kind == Type::Bool) << schema.Name;
    const std::string text = table[i].Format(fresh);
    switch (schema.Kind)
    {
      case Type::Bool:
        EXPECT_EQ(text, schema.Default != 0 ? "true" : "false") << schema.Name;
        break;
      case Type::Int:
      case Type::Double:
        EXPECT_EQ(text, Number(schema.Default)) << schema.Name;
        EXPECT_LE(schema.Minimum, schema.Default) << schema.Name;
        EXPECT_LE(schema.Default, schema.Maximum) << schema.Name;
        break;
      case Type::String:
      case Type::Enum:
        EXPECT_EQ(text, schema.DefaultText) << schema.Name;
        break;
      case Type::Custom:
        EXPECT_FALSE(std::string(schema.Value).empty())
          << schema.Name << ": a custom option shows its syntax";
        break;
    }
  }
}

TEST(OptionSchema, TypedOptionsTakeTheirRangeAndChoicesFromTheSchema)
{
  for (const auto& schema : vtkISROptionSchema::Options)
  {
    vtkISRViewOptions options;
    if (schema.Kind == Type::Int || schema.Kind == Type::Double)
    {
      EXPECT_EQ(options.Set(schema.Name, Number(schema.Maximum)), "") << schema.Name;
      EXPECT_EQ(options.Set(schema.Name, Number(schema.Minimum)), "") << schema.Name;
      const double step = schema.Kind == Type::Int ? 1 : (schema.Maximum - schema.Minimum) * 0.01;
      const std::string error = options.Set(schema.Name, Number(schema.Maximum + step));
      EXPECT_NE(error.find(std::string("--") + schema.Name), std::string::npos) << error;
      EXPECT_NE(error.find(Number(schema.Maximum)), std::string::npos) << "the range is not in: " << error;
    }
    if (schema.Kind == Type::Enum)
    {
      EXPECT_EQ(options.Set(schema.Name, "none-of-them"),
        std::string("--") + schema.Name + ": \"none-of-them\" is not one of " + schema.Choices);
    }
  }
}

TEST(OptionSchema, ThePassesAndTheReaderClampAndDefaultAsTheSchemaSays)
{
  vtkNew<vtkISRSSAOPass> ssao;
  ExpectClampedLikeTheSchema(
    "ssao-kernel-size", [&] { return ssao->GetKernelSize(); },
    [&](double v) { ssao->SetKernelSize(static_cast<int>(v)); });
  ExpectClampedLikeTheSchema(
    "ssao-intensity", [&] { return ssao->GetIntensity(); }, [&](double v) { ssao->SetIntensity(v); });
  ExpectClampedLikeTheSchema(
    "ssao-blur", [&] { return ssao->GetBlurRadius(); },
    [&](double v) { ssao->SetBlurRadius(static_cast<int>(v)); });
  ExpectClampedLikeTheSchema(
    "ssao-radius", [&] { return ssao->GetRadius(); }, [&](double v) { ssao->SetRadius(v); });
  ExpectClampedLikeTheSchema(
    "ssao-resolution", [&] { return ssao->GetResolutionScale(); },
    [&](double v) { ssao->SetResolutionScale(v); });
  ExpectClampedLikeTheSchema(
    "ssao-relative-radius", [&] { return ssao->GetRelativeRadius(); },
    [&](double v) { ssao->SetRelativeRadius(v); });
  vtkNew<vtkISRShadowCubePass> cube;
  ExpectClampedLikeTheSchema(
    "shadow-resolution", [&] { return cube->GetDepthResolution(); },
    [&](double v) { cube->SetDepthResolution(static_cast<int>(v)); });
  ExpectClampedLikeTheSchema(
    "shadow-strength", [&] { return cube->GetShadowStrength(); },
    [&](double v) { cube->SetShadowStrength(v); });
  ExpectClampedLikeTheSchema(
    "shadow-padding", [&] { return cube->GetPadding(); }, [&](double v) { cube->SetPadding(v); });
  vtkNew<vtkISRSceneReader> reader;
  ExpectClampedLikeTheSchema(
    "io-threads", [&] { return reader->GetIOThreads(); },
    [&](double v) { reader->SetIOThreads(static_cast<int>(v)); });
  ExpectClampedLikeTheSchema(
    "prefetch-window", [&] { return reader->GetPrefetchWindow(); },
    [&](double v) { reader->SetPrefetchWindow(static_cast<int>(v)); });
  ExpectClampedLikeTheSchema(
    "cache-budget", [&] { return reader->GetCacheBudgetMB(); },
    [&](double v) { reader->SetCacheBudgetMB(v); });
}

TEST(OptionSchema, TheParaViewPropertiesHaveTheSchemasDefaultsAndRanges)
{
  std::vector<vtkSmartPointer<vtkXMLDataParser>> parsers;
  for (const char* file :
    { "plugin/View/ISRView.xml", "plugin/View/ISRSurface.xml", "plugin/ISRReaders.xml" })
  {
    auto parser = vtkSmartPointer<vtkXMLDataParser>::New();
    parser->SetFileName((std::string(ISR_SOURCE_DIR) + "/" + file).c_str());
    ASSERT_TRUE(parser->Parse()) << file;
    parsers.push_back(parser);
  }
  int mirrored = 0;
  for (const auto& schema : vtkISROptionSchema::Options)
  {
    if (!*schema.ParaViewProperty)
      continue;
    ++mirrored;
    vtkXMLDataElement* property = nullptr;
    for (const auto& parser : parsers)
      property = property ? property : FindNamed(parser->GetRootElement(), schema.ParaViewProperty);
    ASSERT_NE(property, nullptr) << schema.ParaViewProperty << " (option --" << schema.Name << ")";
    double value = 0;
    ASSERT_TRUE(property->GetScalarAttribute("default_values", value)) << schema.ParaViewProperty;
    EXPECT_EQ(value, schema.ParaViewDefault) << schema.ParaViewProperty;
    if (schema.Kind == Type::Bool)
      continue;
    if (schema.Kind == Type::Enum)
    {
      // The entries are the choices, valued by their position (the pass's enum).
      vtkXMLDataElement* entries = property->FindNestedElementWithName("EnumerationDomain");
      ASSERT_NE(entries, nullptr) << schema.ParaViewProperty << " has no EnumerationDomain";
      std::string listed;
      for (int e = 0; e < entries->GetNumberOfNestedElements(); ++e)
      {
        vtkXMLDataElement* entry = entries->GetNestedElement(e);
        int position = -1;
        EXPECT_TRUE(entry->GetScalarAttribute("value", position));
        EXPECT_EQ(position, e) << schema.ParaViewProperty;
        listed += (e ? "," : "") + std::string(entry->GetAttribute("text"));
      }
      EXPECT_EQ(listed, schema.Choices) << schema.ParaViewProperty;
      continue;
    }
    vtkXMLDataElement* domain =
      property->FindNestedElementWithName(schema.Kind == Type::Int ? "IntRangeDomain" : "DoubleRangeDomain");
    ASSERT_NE(domain, nullptr) << schema.ParaViewProperty << " has no range";
    double low = 0, high = 0;
    EXPECT_TRUE(domain->GetScalarAttribute("min", low) && domain->GetScalarAttribute("max", high))
      << schema.ParaViewProperty << ": min and max";
    EXPECT_EQ(low, schema.Minimum) << schema.ParaViewProperty;
    EXPECT_EQ(high, schema.Maximum) << schema.ParaViewProperty;
  }
  EXPECT_GE(mirrored, 12);
}
