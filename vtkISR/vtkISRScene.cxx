#include "vtkISRScene.h"

#include "vtkISRReplaceFile.h"
#include "vtkISRSceneFields.h"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

using namespace vtkISRSceneFields;

vtkISRScene vtkISRScene::Load(const std::string& path)
{
  return Load(path, LoadOptions());
}

vtkISRScene vtkISRScene::Load(const std::string& path, const LoadOptions& options)
{
  // A folder stands for the scene file in it (what `isr convert -o FOLDER` writes).
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored))
  {
    const std::string inside = (std::filesystem::path(path) / "scene.isr").string();
    if (!std::filesystem::is_regular_file(inside, ignored))
      Fail(path + ": is a folder with no scene file (scene.isr) in it");
    return Load(inside, options);
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream)
  {
    Fail(path + ": cannot open: " + std::strerror(errno));
  }
  stream.seekg(0, std::ios::end);
  const std::streamoff size = stream.tellg();
  const vtkISRJson::ParseLimits limits;
  if (size < 0 || static_cast<std::uint64_t>(size) > limits.MaxBytes)
  {
    Fail(path + ": scene file is larger than " + std::to_string(limits.MaxBytes) + " bytes");
  }
  stream.seekg(0);
  std::string text(static_cast<std::size_t>(size), '\0');
  stream.read(text.data(), size);
  if (!stream)
  {
    Fail(path + ": read failed");
  }
  vtkISRJson document;
  std::string error;
  if (!vtkISRJson::Parse(text, document, error, limits))
  {
    Fail(path + ": invalid JSON: " + error);
  }
  return FromJson(document, ParentDirectory(path), path, options);
}

namespace
{
/// The "elements" array: names, or objects with a name and a material.
std::vector<vtkISRScene::Element> ReadElements(const vtkISRJson& document, const std::string& ctx)
{
  std::vector<vtkISRScene::Element> result;
  const vtkISRJson& elements = GetArray(Require(document, "elements", ctx), ctx + ": elements");
  for (std::size_t i = 0; i < elements.Size(); ++i)
  {
    const std::string ectx = ctx + ": elements[" + std::to_string(i) + "]";
    const vtkISRJson& e = elements[i];
    vtkISRScene::Element element;
    if (e.IsString())
    {
      element.Name = e.AsString();
    }
    else if (e.IsObject())
    {
      element.Name = GetString(Require(e, "name", ectx), ectx + ".name");
      if (const vtkISRJson* color = e.Find("color"))
        element.Color = GetColor(*color, ectx + ".color");
      if (const vtkISRJson* specular = e.Find("specular"))
        element.Specular = GetNumber(*specular, ectx + ".specular");
      if (const vtkISRJson* power = e.Find("specular_power"))
        element.SpecularPower = GetNumber(*power, ectx + ".specular_power");
      if (const vtkISRJson* visible = e.Find("visible"))
        element.Visible =
          visible->IsBool() ? visible->AsBool() : (Fail(ectx + ".visible: expected true or false"), true);
    }
    else
    {
      Fail(ectx + ": expected an object or a name");
    }
    result.push_back(element);
  }
  return result;
}

/// The "timesteps" array: times, or objects {index, time}.
std::vector<vtkISRScene::TimeStep> ReadTimeSteps(const vtkISRJson& document, const std::string& ctx)
{
  std::vector<vtkISRScene::TimeStep> result;
  const vtkISRJson& steps = GetArray(Require(document, "timesteps", ctx), ctx + ": timesteps");
  for (std::size_t i = 0; i < steps.Size(); ++i)
  {
    const std::string tctx = ctx + ": timesteps[" + std::to_string(i) + "]";
    const vtkISRJson& t = steps[i];
    vtkISRScene::TimeStep step;
    if (t.IsNumber())
    {
      step.Index = static_cast<std::int64_t>(i);
      step.Time = t.AsNumber();
    }
    else if (t.IsObject())
    {
      step.Index = static_cast<std::int64_t>(GetCount(Require(t, "index", tctx), tctx + ".index"));
      step.Time = GetNumber(Require(t, "time", tctx), tctx + ".time");
    }
    else
    {
      Fail(tctx + ": expected an object {index, time} or a time value");
    }
    result.push_back(step);
  }
  return result;
}

/// The optional "attributes" array.
std::vector<vtkISRScene::Attribute> ReadAttributes(const vtkISRJson& document, const std::string& ctx)
{
  std::vector<vtkISRScene::Attribute> result;
  if (const vtkISRJson* attributes = document.Find("attributes"))
  {
    GetArray(*attributes, ctx + ": attributes");
    for (std::size_t i = 0; i < attributes->Size(); ++i)
    {
      const std::string actx = ctx + ": attributes[" + std::to_string(i) + "]";
      const vtkISRJson& a = (*attributes)[i];
      vtkISRScene::Attribute attribute;
      if (!a.IsObject())
        Fail(actx + ": expected an object");
      attribute.Name = GetString(Require(a, "name", actx), actx + ".name");
      attribute.Unit = OptionalString(a, "unit", actx);
      if (const vtkISRJson* range = a.Find("range"))
      {
        GetArray(*range, actx + ".range");
        if (range->Size() != 2)
          Fail(actx + ".range: expected [min, max]");
        attribute.Range = { GetNumber((*range)[0], actx + ".range"),
          GetNumber((*range)[1], actx + ".range") };
        attribute.HasRange = true;
      }
      if (const vtkISRJson* positive = a.Find("smallest_positive"))
        attribute.SmallestPositive = GetNumber(*positive, actx + ".smallest_positive");
      if (const vtkISRJson* on = a.Find("elements"))
      {
        GetArray(*on, actx + ".elements");
        for (std::size_t k = 0; k < on->Size(); ++k)
          attribute.Elements.push_back(GetString((*on)[k], actx + ".elements"));
      }
      result.push_back(attribute);
    }
  }
  return result;
}

/// The optional "limits" object: per variant, element and time step (the names are valid).
void ReadLimits(const vtkISRJson& document, const std::string& ctx, vtkISRScene& scene)
{
  if (const vtkISRJson* limits = document.Find("limits"))
  {
    const std::string lctx = ctx + ": limits";
    if (!limits->IsObject())
      Fail(lctx + ": expected an object");
    scene.ResetLimits();
    for (int v = 0; v < static_cast<int>(scene.Variants.size()); ++v)
    {
      const std::string vctx = lctx + "." + scene.Variants[v];
      const vtkISRJson& perElement = Require(*limits, scene.Variants[v].c_str(), lctx);
      for (int e = 0; e < static_cast<int>(scene.Elements.size()); ++e)
      {
        const std::string ectx = vctx + "." + scene.Elements[e].Name;
        const vtkISRJson& list = GetArray(Require(perElement, scene.Elements[e].Name.c_str(), vctx), ectx);
        if (list.Size() != scene.TimeSteps.size())
        {
          Fail(ectx + ": " + std::to_string(list.Size()) + " entries for " +
               std::to_string(scene.TimeSteps.size()) + " time steps");
        }
        for (int t = 0; t < static_cast<int>(list.Size()); ++t)
        {
          const std::string tctx = ectx + "[" + std::to_string(t) + "]";
          const vtkISRJson& entry = list[t];
          vtkISRScene::Limits l;
          const vtkISRJson& bounds = GetArray(Require(entry, "bounds", tctx), tctx + ".bounds");
          if (bounds.Size() != 6)
            Fail(tctx + ".bounds: expected six numbers");
          for (std::size_t k = 0; k < 6; ++k)
            l.Bounds[k] = GetNumber(bounds[k], tctx + ".bounds");
          l.Vertices = GetCount(Require(entry, "vertices", tctx), tctx + ".vertices");
          l.Triangles = GetCount(Require(entry, "triangles", tctx), tctx + ".triangles");
          if (l.Bounds[0] > l.Bounds[1] || l.Bounds[2] > l.Bounds[3] || l.Bounds[4] > l.Bounds[5])
            Fail(tctx + ".bounds: minimum greater than maximum");
          scene.SetLimits(v, e, t, l);
        }
      }
    }
  }
}

}

vtkISRScene vtkISRScene::FromJson(const vtkISRJson& document, const std::string& directory,
  const std::string& source, const LoadOptions& options)
{
  const std::string& ctx = source;
  if (!document.IsObject())
  {
    Fail(ctx + ": the document must be a JSON object");
  }
  vtkISRScene scene;
  scene.Directory = directory;
  scene.AllowOutsidePaths = options.AllowOutsidePaths;

  const std::string format = GetString(Require(document, "format", ctx), ctx + ": format");
  if (format != "isr-scene")
  {
    Fail(ctx + ": format: \"" + format + "\" is not \"isr-scene\"");
  }
  const double version = GetNumber(Require(document, "version", ctx), ctx + ": version");
  if (version != FormatVersion)
  {
    Fail(ctx + ": version: " + std::to_string(version) + " is not supported (this build reads 1)");
  }
  scene.Name = OptionalString(document, "name", ctx);
  scene.LengthUnit = OptionalString(document, "length_unit", ctx);
  scene.TimeUnit = OptionalString(document, "time_unit", ctx);
  if (const vtkISRJson* axis = document.Find("axis"))
    scene.Axis = GetDirection(*axis, ctx + ": axis");

  const vtkISRJson& variants = GetArray(Require(document, "variants", ctx), ctx + ": variants");
  for (std::size_t i = 0; i < variants.Size(); ++i)
  {
    scene.Variants.push_back(GetString(variants[i], ctx + ": variants[" + std::to_string(i) + "]"));
  }

  scene.Elements = ReadElements(document, ctx);
  scene.TimeSteps = ReadTimeSteps(document, ctx);
  scene.Attributes = ReadAttributes(document, ctx);

  const vtkISRJson& files = Require(document, "files", ctx);
  if (!files.IsObject())
    Fail(ctx + ": files: expected an object");
  scene.MeshPattern = GetString(Require(files, "mesh", ctx + ": files"), ctx + ": files.mesh");
  scene.ProxyPattern = OptionalString(files, "proxy", ctx + ": files");

  // Names and patterns must be valid before limits are indexed by them.
  try
  {
    scene.Validate();
  }
  catch (const std::exception& e)
  {
    Fail(ctx + ": " + e.what());
  }

  ReadLimits(document, ctx, scene);
  return scene;
}

void vtkISRScene::Validate() const
{
  if (this->Variants.empty())
    Fail("variants: at least one is required");
  for (double c : this->Axis)
    if (!std::isfinite(c))
      Fail("axis: components must be finite");
  if (this->Elements.empty())
    Fail("elements: at least one is required");
  if (this->TimeSteps.empty())
    Fail("timesteps: at least one is required");
  for (std::size_t i = 0; i < this->Variants.size(); ++i)
  {
    CheckName(this->Variants[i], "variants[" + std::to_string(i) + "]");
    if (this->FindVariant(this->Variants[i]) != static_cast<int>(i))
      Fail("variants: \"" + this->Variants[i] + "\" appears twice");
  }
  for (std::size_t i = 0; i < this->Elements.size(); ++i)
  {
    const Element& e = this->Elements[i];
    CheckName(e.Name, "elements[" + std::to_string(i) + "].name");
    if (this->FindElement(e.Name) != static_cast<int>(i))
      Fail("elements: \"" + e.Name + "\" appears twice");
    if (!std::isfinite(e.Specular) || e.Specular < 0 || e.Specular > 1)
      Fail("elements[" + std::to_string(i) + "].specular: must lie in [0, 1]");
    if (!std::isfinite(e.SpecularPower) || e.SpecularPower < 0 || e.SpecularPower > 1000)
      Fail("elements[" + std::to_string(i) + "].specular_power: must lie in [0, 1000]");
  }
  std::unordered_set<std::int64_t> indices;
  for (std::size_t i = 0; i < this->TimeSteps.size(); ++i)
  {
    const TimeStep& t = this->TimeSteps[i];
    if (!std::isfinite(t.Time))
      Fail("timesteps[" + std::to_string(i) + "].time: not finite");
    if (i > 0 && !(t.Time > this->TimeSteps[i - 1].Time))
      Fail("timesteps[" + std::to_string(i) + "].time: times must increase strictly");
    if (t.Index < 0)
      Fail("timesteps[" + std::to_string(i) + "].index: negative");
    if (!indices.insert(t.Index).second)
      Fail("timesteps[" + std::to_string(i) + "].index: " + std::to_string(t.Index) + " appears twice");
  }
  for (std::size_t i = 0; i < this->Attributes.size(); ++i)
  {
    const Attribute& a = this->Attributes[i];
    const std::string actx = "attributes[" + std::to_string(i) + "]";
    CheckName(a.Name, actx + ".name");
    // `mesh.<attribute>.bin`: a dot would make the name ambiguous, "proxy" would collide with
    // the proxy mesh of the tools' patterns.
    if (a.Name.find('.') != std::string::npos || a.Name == "proxy")
      Fail(actx + ".name: \"" + a.Name + "\" cannot be an attribute name (no '.', not \"proxy\")");
    if (this->FindAttribute(a.Name) != static_cast<int>(i))
      Fail("attributes: \"" + a.Name + "\" appears twice");
    if (a.HasRange && (!std::isfinite(a.Range[0]) || !std::isfinite(a.Range[1]) || a.Range[0] > a.Range[1]))
      Fail(actx + ".range: must be finite with min <= max");
    if (!(a.SmallestPositive >= 0) || !std::isfinite(a.SmallestPositive) ||
        (a.HasRange && a.SmallestPositive > 0 &&
          (a.SmallestPositive < a.Range[0] || a.SmallestPositive > a.Range[1])))
      Fail(actx + ".smallest_positive: must be above 0 and within the range");
    for (const std::string& element : a.Elements)
    {
      if (this->FindElement(element) < 0)
        Fail(actx + ".elements: \"" + element + "\" is not an element of the scene");
    }
  }
  CheckPattern(this->MeshPattern, "files.mesh", this->AllowOutsidePaths);
  if (!this->ProxyPattern.empty())
  {
    CheckPattern(this->ProxyPattern, "files.proxy", this->AllowOutsidePaths);
    if (this->ProxyPattern == this->MeshPattern)
      Fail("files.proxy: must differ from files.mesh");
  }
}

namespace
{
template<typename Values>
vtkISRJson NumberArray(const Values& values)
{
  vtkISRJson array = vtkISRJson::MakeArray();
  for (const double value : values)
    array.Append(value);
  return array;
}

vtkISRJson TextArray(const std::vector<std::string>& texts)
{
  vtkISRJson array = vtkISRJson::MakeArray();
  for (const auto& text : texts)
    array.Append(text);
  return array;
}

vtkISRJson ElementsJson(const std::vector<vtkISRScene::Element>& elements)
{
  vtkISRJson list = vtkISRJson::MakeArray();
  for (const auto& e : elements)
  {
    vtkISRJson element = vtkISRJson::MakeObject();
    element.Set("name", e.Name);
    element.Set("color", NumberArray(e.Color));
    element.Set("specular", e.Specular);
    element.Set("specular_power", e.SpecularPower);
    if (!e.Visible)
      element.Set("visible", false); // absent: shown, as in files written before it existed
    list.Append(element);
  }
  return list;
}

vtkISRJson TimeStepsJson(const std::vector<vtkISRScene::TimeStep>& steps)
{
  vtkISRJson list = vtkISRJson::MakeArray();
  for (const auto& t : steps)
  {
    vtkISRJson step = vtkISRJson::MakeObject();
    step.Set("index", static_cast<long long>(t.Index));
    step.Set("time", t.Time);
    list.Append(step);
  }
  return list;
}

vtkISRJson AttributesJson(const std::vector<vtkISRScene::Attribute>& attributes)
{
  vtkISRJson list = vtkISRJson::MakeArray();
  for (const auto& a : attributes)
  {
    vtkISRJson attribute = vtkISRJson::MakeObject();
    attribute.Set("name", a.Name);
    if (!a.Unit.empty())
      attribute.Set("unit", a.Unit);
    if (a.HasRange)
      attribute.Set("range", NumberArray(a.Range));
    if (a.SmallestPositive > 0)
      attribute.Set("smallest_positive", a.SmallestPositive);
    if (!a.Elements.empty())
      attribute.Set("elements", TextArray(a.Elements));
    list.Append(attribute);
  }
  return list;
}

/// The cached limits: variant, then element, then a list over the steps.
vtkISRJson LimitsJson(const vtkISRScene& scene)
{
  vtkISRJson limits = vtkISRJson::MakeObject();
  for (int v = 0; v < static_cast<int>(scene.Variants.size()); ++v)
  {
    vtkISRJson perElement = vtkISRJson::MakeObject();
    for (int e = 0; e < static_cast<int>(scene.Elements.size()); ++e)
    {
      vtkISRJson list = vtkISRJson::MakeArray();
      for (int t = 0; t < static_cast<int>(scene.TimeSteps.size()); ++t)
      {
        const vtkISRScene::Limits& l = scene.GetLimits(v, e, t);
        vtkISRJson entry = vtkISRJson::MakeObject();
        entry.Set("bounds", NumberArray(l.Bounds));
        entry.Set("vertices", static_cast<unsigned long long>(l.Vertices));
        entry.Set("triangles", static_cast<unsigned long long>(l.Triangles));
        list.Append(entry);
      }
      perElement.Set(scene.Elements[e].Name, list);
    }
    limits.Set(scene.Variants[v], perElement);
  }
  return limits;
}
}

vtkISRJson vtkISRScene::ToJson() const
{
  vtkISRJson document = vtkISRJson::MakeObject();
  document.Set("format", "isr-scene");
  document.Set("version", FormatVersion);
  document.Set("name", this->Name);
  if (!this->LengthUnit.empty())
    document.Set("length_unit", this->LengthUnit);
  if (!this->TimeUnit.empty())
    document.Set("time_unit", this->TimeUnit);
  if (this->HasAxis())
    document.Set("axis", NumberArray(this->Axis));
  document.Set("variants", TextArray(this->Variants));
  document.Set("elements", ElementsJson(this->Elements));
  document.Set("timesteps", TimeStepsJson(this->TimeSteps));
  document.Set("attributes", AttributesJson(this->Attributes));
  vtkISRJson files = vtkISRJson::MakeObject();
  files.Set("mesh", this->MeshPattern);
  if (!this->ProxyPattern.empty())
    files.Set("proxy", this->ProxyPattern);
  document.Set("files", files);
  if (this->HasCachedLimits())
    document.Set("limits", LimitsJson(*this));
  return document;
}

void vtkISRScene::Save(const std::string& path) const
{
  this->Validate();
  const std::string text = this->ToJson().Dump();
  // Readers see the old or the new scene, never a part of one; a failed write leaves the old one.
  vtkISRReplaceFile::Write(
    path, [&text](std::FILE* file) { return std::fwrite(text.data(), 1, text.size(), file) == text.size(); });
}

std::vector<double> vtkISRScene::GetTimes() const
{
  std::vector<double> times;
  for (const auto& step : this->TimeSteps)
    times.push_back(step.Time);
  return times;
}

int vtkISRScene::FindVariant(const std::string& name) const
{
  for (std::size_t i = 0; i < this->Variants.size(); ++i)
    if (this->Variants[i] == name)
      return static_cast<int>(i);
  return -1;
}

int vtkISRScene::FindElement(const std::string& name) const
{
  for (std::size_t i = 0; i < this->Elements.size(); ++i)
    if (this->Elements[i].Name == name)
      return static_cast<int>(i);
  return -1;
}

int vtkISRScene::FindAttribute(const std::string& name) const
{
  for (std::size_t i = 0; i < this->Attributes.size(); ++i)
    if (this->Attributes[i].Name == name)
      return static_cast<int>(i);
  return -1;
}

bool vtkISRScene::ElementHasAttribute(int element, int attribute) const
{
  const Attribute& a = this->Attributes.at(attribute);
  if (a.Elements.empty())
    return true;
  for (const auto& name : a.Elements)
    if (name == this->Elements.at(element).Name)
      return true;
  return false;
}

std::string vtkISRScene::ExpandPattern(
  const std::string& pattern, int variant, int element, int timestep) const
{
  std::string out;
  for (std::size_t i = 0; i < pattern.size(); ++i)
  {
    if (pattern[i] != '{')
    {
      out += pattern[i];
      continue;
    }
    const std::size_t close = pattern.find('}', i);
    const std::string token = pattern.substr(i + 1, close - i - 1);
    if (token == "variant")
      out += this->Variants.at(variant);
    else if (token == "element")
      out += this->Elements.at(element).Name;
    else
    {
      std::string number = std::to_string(this->TimeSteps.at(timestep).Index);
      if (token.size() == 11) // timestep:0N, checked by Validate
      {
        const std::size_t width = static_cast<std::size_t>(token[10] - '0');
        if (number.size() < width)
          number.insert(0, width - number.size(), '0');
      }
      out += number;
    }
    i = close;
  }
  return out;
}

std::string vtkISRScene::Resolve(const std::string& relative) const
{
  if (!relative.empty() && relative[0] == '/')
  {
    if (!this->AllowOutsidePaths)
      Fail(relative + ": absolute path outside the scene's folder");
    return relative;
  }
  if (!this->AllowOutsidePaths && !StaysInside(relative))
    Fail(relative + ": path leaves the scene's folder");
  return this->Directory + "/" + relative;
}

std::string vtkISRScene::MeshPath(int variant, int element, int timestep) const
{
  return this->Resolve(this->ExpandPattern(this->MeshPattern, variant, element, timestep));
}

std::string vtkISRScene::ProxyPath(int variant, int element, int timestep) const
{
  if (this->ProxyPattern.empty())
    return std::string();
  return this->Resolve(this->ExpandPattern(this->ProxyPattern, variant, element, timestep));
}

std::string vtkISRScene::AttributePath(const std::string& meshPath, const std::string& attribute)
{
  const std::string suffix = ".bin";
  if (meshPath.size() >= suffix.size() &&
      meshPath.compare(meshPath.size() - suffix.size(), suffix.size(), suffix) == 0)
  {
    return meshPath.substr(0, meshPath.size() - suffix.size()) + "." + attribute + suffix;
  }
  return meshPath + "." + attribute + suffix;
}

std::size_t vtkISRScene::LimitsIndex(int variant, int element, int timestep) const
{
  if (variant < 0 || element < 0 || timestep < 0 || variant >= static_cast<int>(this->Variants.size()) ||
      element >= static_cast<int>(this->Elements.size()) ||
      timestep >= static_cast<int>(this->TimeSteps.size()))
  {
    Fail("limits: index out of range");
  }
  return (static_cast<std::size_t>(variant) * this->Elements.size() + static_cast<std::size_t>(element)) *
           this->TimeSteps.size() +
         static_cast<std::size_t>(timestep);
}

const vtkISRScene::Limits& vtkISRScene::GetLimits(int variant, int element, int timestep) const
{
  if (this->CachedLimits.empty())
    Fail("limits: the scene has no cached limits");
  return this->CachedLimits[this->LimitsIndex(variant, element, timestep)];
}

void vtkISRScene::SetLimits(int variant, int element, int timestep, const Limits& limits)
{
  if (this->CachedLimits.empty())
    this->ResetLimits();
  this->CachedLimits[this->LimitsIndex(variant, element, timestep)] = limits;
}

void vtkISRScene::ResetLimits()
{
  this->CachedLimits.assign(this->Variants.size() * this->Elements.size() * this->TimeSteps.size(), Limits());
}

std::array<double, 6> vtkISRScene::GetSeriesBounds(int variant) const
{
  std::array<double, 6> bounds{ { std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity() } };
  bool any = false;
  for (int v = 0; v < static_cast<int>(this->Variants.size()); ++v)
  {
    if (variant >= 0 && v != variant)
      continue;
    for (int e = 0; e < static_cast<int>(this->Elements.size()); ++e)
    {
      for (int t = 0; t < static_cast<int>(this->TimeSteps.size()); ++t)
      {
        const Limits& l = this->GetLimits(v, e, t);
        if (l.Vertices == 0)
          continue;
        any = true;
        for (int k = 0; k < 3; ++k)
        {
          bounds[2 * k] = std::min(bounds[2 * k], l.Bounds[2 * k]);
          bounds[2 * k + 1] = std::max(bounds[2 * k + 1], l.Bounds[2 * k + 1]);
        }
      }
    }
  }
  if (!any)
    bounds = { { 0, 0, 0, 0, 0, 0 } };
  return bounds;
}
