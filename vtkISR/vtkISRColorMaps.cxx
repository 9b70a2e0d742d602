#include "vtkISRColorMaps.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vtkISRColorMaps
{
namespace
{
ColorMap Make(const std::string& name, std::vector<ControlPoint> points, bool diverging = false)
{
  return ColorMap{ name, std::move(points), diverging };
}

ControlPoint Byte(double position, int r, int g, int b)
{
  return { position, { { r / 255.0, g / 255.0, b / 255.0 } } };
}

std::vector<ColorMap> BuiltInMaps()
{
  std::vector<ColorMap> maps;
  // The original viewer's rainbow: blue, cyan, green, yellow, red.
  maps.push_back(
    Make("rainbow", { { 0.0, { { 0, 0, 1 } } }, { 0.25, { { 0, 1, 1 } } }, { 0.5, { { 0, 1, 0 } } },
                      { 0.75, { { 1, 1, 0 } } }, { 1.0, { { 1, 0, 0 } } } }));
  // Exactly the thesis's listing 5.2: piecewise linear through (59,76,192), (220,221,221), (180,4,38).
  maps.push_back(
    Make("cool-to-warm", { Byte(0.0, 59, 76, 192), Byte(0.5, 220, 221, 221), Byte(1.0, 180, 4, 38) }, true));
  // matplotlib's viridis and inferno at every 32nd entry of their 256-entry tables (and a few
  // more where they bend): within 1/255 of the originals between the points' neighbours.
  maps.push_back(Make("viridis",
    { { 0.0, { { 0.267004, 0.004874, 0.329415 } } }, { 0.125, { { 0.282327, 0.140926, 0.457517 } } },
      { 0.25, { { 0.253935, 0.265254, 0.529983 } } }, { 0.375, { { 0.206756, 0.371758, 0.553117 } } },
      { 0.5, { { 0.163625, 0.471133, 0.558148 } } }, { 0.625, { { 0.127568, 0.566949, 0.550556 } } },
      { 0.75, { { 0.134692, 0.658636, 0.517649 } } }, { 0.8125, { { 0.266941, 0.748751, 0.440573 } } },
      { 0.875, { { 0.477504, 0.821444, 0.318195 } } }, { 0.9375, { { 0.741388, 0.873449, 0.149561 } } },
      { 1.0, { { 0.993248, 0.906157, 0.143936 } } } }));
  maps.push_back(Make("inferno",
    { { 0.0, { { 0.001462, 0.000466, 0.013866 } } }, { 0.125, { { 0.087411, 0.044556, 0.224813 } } },
      { 0.25, { { 0.258234, 0.038571, 0.406485 } } }, { 0.375, { { 0.416331, 0.090203, 0.432943 } } },
      { 0.5, { { 0.578304, 0.148039, 0.404411 } } }, { 0.625, { { 0.735683, 0.215906, 0.330245 } } },
      { 0.75, { { 0.865006, 0.316822, 0.226055 } } }, { 0.875, { { 0.954506, 0.468744, 0.099874 } } },
      { 1.0, { { 0.988362, 0.998364, 0.644924 } } } }));
  maps.push_back(Make("grayscale", { { 0.0, { { 0, 0, 0 } } }, { 1.0, { { 1, 1, 1 } } } }));
  // ColorBrewer's 5-class PRGn: a diverging map for signed attributes, light in the middle.
  maps.push_back(Make("purple-green",
    { Byte(0.0, 64, 0, 75), Byte(0.25, 153, 112, 171), Byte(0.5, 247, 247, 247), Byte(0.75, 90, 174, 97),
      Byte(1.0, 0, 68, 27) },
    true));
  return maps;
}

std::vector<Scale> BuiltInScales()
{
  return { { "linear", ScaleType::Linear, 1.0 }, { "log", ScaleType::Log, 1.0 },
    { "sqrt", ScaleType::Sqrt, 1.0 }, { "symlog", ScaleType::SymLog, 0.01 } };
}

double SignedSqrt(double x)
{
  return x < 0 ? -std::sqrt(-x) : std::sqrt(x);
}

double SymLog(double x, double threshold)
{
  return (x < 0 ? -1.0 : 1.0) * std::log10(1.0 + std::abs(x) / threshold);
}

void CheckName(const std::string& name, const std::string& context)
{
  if (name.empty() || name.size() > 63)
    throw std::runtime_error(context + ": name must have 1 to 63 bytes");
  for (const char c : name)
    if (static_cast<unsigned char>(c) < 0x20)
      throw std::runtime_error(context + ": name contains a control character");
}

double Number(const vtkISRJson& value, const std::string& context)
{
  if (!value.IsNumber())
    throw std::runtime_error(context + ": expected a number");
  return value.AsNumber();
}

ColorMap ParseColorMap(const vtkISRJson& object, const std::string& context)
{
  if (!object.IsObject())
    throw std::runtime_error(context + ": expected an object");
  const vtkISRJson* name = object.Find("name");
  if (!name || !name->IsString())
    throw std::runtime_error(context + ": missing \"name\"");
  ColorMap map;
  map.Name = name->AsString();
  CheckName(map.Name, context);
  if (const vtkISRJson* diverging = object.Find("diverging"))
    map.Diverging = diverging->IsBool() && diverging->AsBool();
  const vtkISRJson* points = object.Find("points");
  if (!points || !points->IsArray() || points->Size() < 2 || points->Size() > 1024)
    throw std::runtime_error(
      context + " \"" + map.Name + "\": \"points\" must list 2 to 1024 [position, r, g, b]");
  for (std::size_t i = 0; i < points->Size(); ++i)
  {
    const std::string pctx = context + " \"" + map.Name + "\": points[" + std::to_string(i) + "]";
    const vtkISRJson& p = (*points)[i];
    if (!p.IsArray() || p.Size() != 4)
      throw std::runtime_error(pctx + ": expected [position, r, g, b]");
    ControlPoint point{ Number(p[0], pctx),
      { { Number(p[1], pctx), Number(p[2], pctx), Number(p[3], pctx) } } };
    for (const double c : point.Color)
      if (!(c >= 0.0 && c <= 1.0))
        throw std::runtime_error(pctx + ": colour components must lie in [0, 1]");
    if (!(point.Position >= 0.0 && point.Position <= 1.0))
      throw std::runtime_error(pctx + ": position must lie in [0, 1]");
    if (!map.Points.empty() && !(point.Position > map.Points.back().Position))
      throw std::runtime_error(pctx + ": positions must increase");
    map.Points.push_back(point);
  }
  if (map.Points.front().Position != 0.0 || map.Points.back().Position != 1.0)
    throw std::runtime_error(
      context + " \"" + map.Name + "\": the first point must be at 0 and the last at 1");
  return map;
}

Scale ParseScale(const vtkISRJson& object, const std::string& context)
{
  if (!object.IsObject())
    throw std::runtime_error(context + ": expected an object");
  const vtkISRJson* name = object.Find("name");
  const vtkISRJson* type = object.Find("type");
  if (!name || !name->IsString() || !type || !type->IsString())
    throw std::runtime_error(context + ": needs \"name\" and \"type\"");
  Scale scale;
  scale.Name = name->AsString();
  CheckName(scale.Name, context);
  const std::string& t = type->AsString();
  const std::string sctx = context + " \"" + scale.Name + "\"";
  if (t == "linear")
    scale.Type = ScaleType::Linear;
  else if (t == "log")
    scale.Type = ScaleType::Log;
  else if (t == "sqrt")
    scale.Type = ScaleType::Sqrt;
  else if (t == "symlog")
  {
    scale.Type = ScaleType::SymLog;
    const vtkISRJson* threshold = object.Find("threshold");
    scale.Parameter = threshold ? Number(*threshold, sctx + ".threshold") : 0.01;
    if (!(scale.Parameter > 0.0 && scale.Parameter <= 1.0))
      throw std::runtime_error(sctx + ": threshold must lie in (0, 1]");
  }
  else if (t == "power")
  {
    scale.Type = ScaleType::Power;
    const vtkISRJson* exponent = object.Find("exponent");
    if (!exponent)
      throw std::runtime_error(sctx + ": a power scale needs \"exponent\"");
    scale.Parameter = Number(*exponent, sctx + ".exponent");
    if (!(scale.Parameter > 0.0 && scale.Parameter <= 100.0))
      throw std::runtime_error(sctx + ": exponent must lie in (0, 100]");
  }
  else
    throw std::runtime_error(sctx + ": unknown type \"" + t + "\" (linear, log, sqrt, symlog, power)");
  return scale;
}

std::string Float(double value)
{
  std::ostringstream out;
  out.precision(9);
  out << std::showpoint << value;
  return out.str();
}
}

std::array<double, 3> Evaluate(const ColorMap& map, double position)
{
  if (map.Points.empty())
    return { { 0, 0, 0 } };
  const double x = std::isfinite(position) ? std::clamp(position, 0.0, 1.0) : 0.0;
  std::size_t i = 1;
  while (i + 1 < map.Points.size() && map.Points[i].Position < x)
    ++i;
  const ControlPoint& a = map.Points[i - 1];
  const ControlPoint& b = map.Points[std::min(i, map.Points.size() - 1)];
  const double span = b.Position - a.Position;
  const double t = span > 0 ? std::clamp((x - a.Position) / span, 0.0, 1.0) : 0.0;
  return { { a.Color[0] + t * (b.Color[0] - a.Color[0]), a.Color[1] + t * (b.Color[1] - a.Color[1]),
    a.Color[2] + t * (b.Color[2] - a.Color[2]) } };
}

double LogFloor(double low, double high)
{
  const double floor = high * 1e-6;
  return low > floor ? low : floor;
}

double ToPosition(const Scale& scale, double value, double low, double high)
{
  if (!std::isfinite(value) || !(high > low))
    return 0.0;
  double p = 0.0;
  switch (scale.Type)
  {
    case ScaleType::Linear:
      p = (value - low) / (high - low);
      break;
    case ScaleType::Log:
    {
      if (!(high > 0))
        return 0.0;
      const double lo = LogFloor(low, high);
      p = (std::log10(std::max(value, lo)) - std::log10(lo)) / (std::log10(high) - std::log10(lo));
      break;
    }
    case ScaleType::Sqrt:
      p = (SignedSqrt(value) - SignedSqrt(low)) / (SignedSqrt(high) - SignedSqrt(low));
      break;
    case ScaleType::SymLog:
    {
      const double threshold = scale.Parameter * std::max(std::abs(low), std::abs(high));
      p = (SymLog(value, threshold) - SymLog(low, threshold)) /
          (SymLog(high, threshold) - SymLog(low, threshold));
      break;
    }
    case ScaleType::Power:
      p = std::pow(std::clamp((value - low) / (high - low), 0.0, 1.0), scale.Parameter);
      break;
  }
  return std::clamp(p, 0.0, 1.0);
}

std::string GLSLPosition(const Scale& scale)
{
  // The same formulas as ToPosition, in float.
  std::string body;
  switch (scale.Type)
  {
    case ScaleType::Linear:
      body = "  return clamp((value - low) / (high - low), 0.0, 1.0);\n";
      break;
    case ScaleType::Log:
      body = "  if (!(high > 0.0)) return 0.0;\n"
             "  float lo = low > high * 1e-6 ? low : high * 1e-6;\n"
             "  return clamp((log2(max(value, lo)) - log2(lo)) / (log2(high) - log2(lo)), 0.0, 1.0);\n";
      break;
    case ScaleType::Sqrt:
      body = "  float v = sign(value) * sqrt(abs(value)), a = sign(low) * sqrt(abs(low)), b = sign(high) * "
             "sqrt(abs(high));\n"
             "  return clamp((v - a) / (b - a), 0.0, 1.0);\n";
      break;
    case ScaleType::SymLog:
      body =
        "  float t = " + Float(scale.Parameter) +
        " * max(abs(low), abs(high));\n"
        "  float v = sign(value) * log2(1.0 + abs(value) / t), a = sign(low) * log2(1.0 + abs(low) / t),\n"
        "    b = sign(high) * log2(1.0 + abs(high) / t);\n"
        "  return clamp((v - a) / (b - a), 0.0, 1.0);\n";
      break;
    case ScaleType::Power:
      body = "  return pow(clamp((value - low) / (high - low), 0.0, 1.0), " + Float(scale.Parameter) + ");\n";
      break;
  }
  return "float isrScalePosition(float value, float low, float high)\n{\n  if (!(high > low)) return 0.0;\n" +
         body + "}\n";
}

std::vector<double> Ticks(const Scale& scale, double low, double high, int count)
{
  std::vector<double> ticks;
  if (!std::isfinite(low) || !std::isfinite(high) || low > high)
    return ticks;
  if (low == high)
    return { low };
  if (scale.Type == ScaleType::Log && high > 0)
  {
    // Decades; over less than two of them, 1, 2 and 5 times each decade.
    const double lo = LogFloor(low, high);
    for (const std::vector<double>& multiples : { std::vector<double>{ 1 }, std::vector<double>{ 1, 2, 5 } })
    {
      for (double decade = std::pow(10.0, std::floor(std::log10(lo) + 1e-9)); decade <= high * (1 + 1e-9);
           decade *= 10)
        for (const double m : multiples)
          if (m * decade >= lo * (1 - 1e-9) && m * decade <= high * (1 + 1e-9))
            ticks.push_back(m * decade);
      if (ticks.size() >= 3)
      {
        if (ticks.front() > 2.0 * lo)
          ticks.insert(ticks.begin(), lo);
        return ticks;
      }
      ticks.clear();
    }
  }
  const double rough = (high - low) / std::max(1, count - 1);
  const double power = std::pow(10.0, std::floor(std::log10(rough)));
  // The largest round step not above the rough one: at least `count` - 1 intervals fit.
  double step = power;
  for (const double multiple : { 2.0, 5.0 })
    if (multiple * power <= rough * (1 + 1e-9))
      step = multiple * power;
  const double first = std::ceil(low / step - 1e-9), last = std::floor(high / step + 1e-9);
  for (double k = first; k <= last; ++k)
    ticks.push_back(k == 0 ? 0.0 : k * step);
  return ticks;
}

std::string TickFormat(const std::vector<double>& ticks)
{
  double largest = 0, gap = 0;
  for (std::size_t i = 0; i < ticks.size(); ++i)
  {
    largest = std::max(largest, std::abs(ticks[i]));
    if (i > 0)
    {
      const double d = std::abs(ticks[i] - ticks[i - 1]);
      gap = gap > 0 ? std::min(gap, d) : d;
    }
  }
  if (!(largest > 0))
    return "%g";
  // Significant digits: those of the largest tick down to the decade of the smallest gap (or of
  // the smallest non-zero tick, for decades), at least the integer digits.
  double finest = gap > 0 ? gap : largest;
  for (const double t : ticks)
    if (t != 0)
      finest = std::min(finest, std::abs(t));
  // (a decade's exponent, tolerant of steps like 0.01 that are a hair below it in binary)
  auto exponent = [](double x) { return static_cast<int>(std::floor(std::log10(x) + 1e-6)); };
  const int digits = exponent(largest) - exponent(finest) + 1;
  const int integerDigits = largest >= 1 ? exponent(largest) + 1 : 1;
  return "%." + std::to_string(std::clamp(std::max(digits, integerDigits), 1, 7)) + "g";
}

Registry::Registry()
  : Maps(BuiltInMaps())
  , Scales(BuiltInScales())
{
}

const ColorMap* Registry::FindColorMap(const std::string& name) const
{
  for (const auto& map : this->Maps)
    if (map.Name == name)
      return &map;
  return nullptr;
}

const Scale* Registry::FindScale(const std::string& name) const
{
  for (const auto& scale : this->Scales)
    if (scale.Name == name)
      return &scale;
  return nullptr;
}

void Registry::LoadFile(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw std::runtime_error(path + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  vtkISRJson document;
  std::string error;
  vtkISRJson::ParseLimits limits;
  limits.MaxBytes = 16u << 20;
  if (!vtkISRJson::Parse(text.str(), document, error, limits))
    throw std::runtime_error(path + ": invalid JSON: " + error);
  if (!document.IsObject())
    throw std::runtime_error(path + ": expected an object with \"colormaps\" and/or \"scales\"");
  std::vector<ColorMap> maps;
  std::vector<Scale> scales;
  if (const vtkISRJson* list = document.Find("colormaps"))
  {
    if (!list->IsArray())
      throw std::runtime_error(path + ": \"colormaps\" must be an array");
    for (std::size_t i = 0; i < list->Size(); ++i)
      maps.push_back(ParseColorMap((*list)[i], path + ": colormaps[" + std::to_string(i) + "]"));
  }
  if (const vtkISRJson* list = document.Find("scales"))
  {
    if (!list->IsArray())
      throw std::runtime_error(path + ": \"scales\" must be an array");
    for (std::size_t i = 0; i < list->Size(); ++i)
      scales.push_back(ParseScale((*list)[i], path + ": scales[" + std::to_string(i) + "]"));
  }
  for (std::size_t i = 0; i < maps.size(); ++i)
  {
    bool taken = this->FindColorMap(maps[i].Name) != nullptr;
    for (std::size_t k = 0; k < i; ++k)
      taken = taken || maps[k].Name == maps[i].Name;
    if (taken)
      throw std::runtime_error(path + ": colormap \"" + maps[i].Name + "\" is already defined");
  }
  for (std::size_t i = 0; i < scales.size(); ++i)
  {
    bool taken = this->FindScale(scales[i].Name) != nullptr;
    for (std::size_t k = 0; k < i; ++k)
      taken = taken || scales[k].Name == scales[i].Name;
    if (taken)
      throw std::runtime_error(path + ": scale \"" + scales[i].Name + "\" is already defined");
  }
  this->Maps.insert(this->Maps.end(), maps.begin(), maps.end());
  this->Scales.insert(this->Scales.end(), scales.begin(), scales.end());
}

void Registry::LoadDirectory(const std::string& directory, std::vector<std::string>& errors)
{
  std::error_code code;
  if (!std::filesystem::is_directory(directory, code))
    return;
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::directory_iterator(directory, code))
    if (entry.path().extension() == ".json")
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end()); // a stable order for names defined twice
  for (const auto& file : files)
  {
    try
    {
      this->LoadFile(file);
    }
    catch (const std::exception& e)
    {
      errors.push_back(e.what());
    }
  }
}

std::string Registry::UserDirectory()
{
  const char* config = std::getenv("XDG_CONFIG_HOME");
  const char* home = std::getenv("HOME");
  const std::string base = config && *config ? config : (home ? std::string(home) + "/.config" : ".");
  return base + "/isr-viewer/colormaps";
}

vtkISRJson Registry::ToParaViewPresets() const
{
  vtkISRJson presets = vtkISRJson::MakeArray();
  for (const auto& map : this->Maps)
  {
    vtkISRJson preset = vtkISRJson::MakeObject();
    preset.Set("Name", "ISR " + map.Name);
    // RGB: ParaView then interpolates exactly as Evaluate does.
    preset.Set("ColorSpace", "RGB");
    vtkISRJson points = vtkISRJson::MakeArray();
    for (const auto& p : map.Points)
    {
      points.Append(p.Position);
      for (const double c : p.Color)
        points.Append(c);
    }
    preset.Set("RGBPoints", points);
    vtkISRJson nan = vtkISRJson::MakeArray();
    for (const double c : { 1.0, 1.0, 0.0 })
      nan.Append(c);
    preset.Set("NanColor", nan);
    presets.Append(preset);
  }
  return presets;
}

std::vector<unsigned char> Texels(const ColorMap& map, int count)
{
  std::vector<unsigned char> texels;
  texels.reserve(3 * static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i)
  {
    // Texel i at position i / (count - 1): the shader samples at (p (count - 1) + 0.5) / count.
    const auto c = Evaluate(map, count > 1 ? static_cast<double>(i) / (count - 1) : 0.0);
    for (const double component : c)
      texels.push_back(static_cast<unsigned char>(std::lround(std::clamp(component, 0.0, 1.0) * 255.0)));
  }
  return texels;
}
}
