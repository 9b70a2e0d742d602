#include "vtkISRViewOptions.h"

#include "vtkISRScene.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace
{
using Options = vtkISRViewOptions;

bool ToDouble(const std::string& text, double& value)
{
  if (text.empty())
    return false;
  char* end = nullptr;
  errno = 0;
  value = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(value);
}

bool ToInt(const std::string& text, int& value)
{
  if (text.empty())
    return false;
  char* end = nullptr;
  errno = 0;
  const long parsed = std::strtol(text.c_str(), &end, 10);
  if (errno != 0 || end != text.c_str() + text.size() || parsed < -1000000000 || parsed > 1000000000)
    return false;
  value = static_cast<int>(parsed);
  return true;
}

bool ToBool(const std::string& text, bool& value)
{
  if (text == "1" || text == "true" || text == "on" || text == "yes")
    value = true;
  else if (text == "0" || text == "false" || text == "off" || text == "no")
    value = false;
  else
    return false;
  return true;
}

/// "a,b,c" into exactly `count` finite numbers.
bool ToDoubles(const std::string& text, std::size_t count, double* values)
{
  std::vector<std::string> parts;
  std::string part;
  std::istringstream stream(text);
  while (std::getline(stream, part, ','))
    parts.push_back(part);
  if (parts.size() != count || (!text.empty() && text.back() == ','))
    return false;
  for (std::size_t i = 0; i < count; ++i)
    if (!ToDouble(parts[i], values[i]))
      return false;
  return true;
}

std::string Number(double value)
{
  std::ostringstream text;
  text.precision(17);
  text << value;
  return text.str();
}

std::string Bad(const std::string& name, const std::string& value, const std::string& expected)
{
  return "--" + name + ": \"" + value + "\" is not " + expected;
}

Options::Option Text(const char* name, const char* value, const char* help, std::string Options::*member)
{
  return { name, value, help, false,
    [member](Options& o, const std::string& v) -> std::string
    {
      o.*member = v;
      return "";
    },
    [member](const Options& o) { return o.*member; } };
}

Options::Option Integer(
  const char* name, const char* help, bool setting, int Options::*member, int low, int high)
{
  return { name, "N", help, setting,
    [=](Options& o, const std::string& v) -> std::string
    {
      int parsed = 0;
      if (!ToInt(v, parsed) || parsed < low || parsed > high)
        return Bad(name, v, "an integer in [" + std::to_string(low) + ", " + std::to_string(high) + "]");
      o.*member = parsed;
      return "";
    },
    [member](const Options& o) { return std::to_string(o.*member); } };
}

Options::Option Real(const char* name, const char* value, const char* help, bool setting,
  double Options::*member, double low, double high)
{
  return { name, value, help, setting,
    [=](Options& o, const std::string& v) -> std::string
    {
      double parsed = 0;
      if (!ToDouble(v, parsed) || parsed < low || parsed > high)
        return Bad(name, v, "a number in [" + Number(low) + ", " + Number(high) + "]");
      o.*member = parsed;
      return "";
    },
    [member](const Options& o) { return Number(o.*member); } };
}

Options::Option Flag(const char* name, const char* help, bool setting, bool Options::*member)
{
  return { name, "", help, setting,
    [=](Options& o, const std::string& v) -> std::string
    {
      bool parsed = true;
      if (!v.empty() && !ToBool(v, parsed))
        return Bad(name, v, "true or false");
      o.*member = parsed;
      return "";
    },
    [member](const Options& o) { return std::string(o.*member ? "true" : "false"); } };
}

std::vector<Options::Option> MakeTable()
{
  std::vector<Options::Option> table;
  table.push_back({ "timestep", "INDEX",
    "the time step to show, by the scene's own index (as in its file names)", false,
    [](Options& o, const std::string& v) -> std::string
    {
      int parsed = 0;
      if (!ToInt(v, parsed) || parsed < 0)
        return Bad("timestep", v, "a time step index (a non-negative integer; --step K counts positions)");
      o.HasTimeStepIndex = true;
      o.TimeStepIndex = parsed;
      return "";
    },
    [](const Options& o) { return o.HasTimeStepIndex ? std::to_string(o.TimeStepIndex) : std::string(); } });
  table.push_back(
    { "step", "K", "the time step at position K (0: the first; negative from the end, -1: the last)", false,
      [](Options& o, const std::string& v) -> std::string
      {
        int parsed = 0;
        if (!ToInt(v, parsed))
          return Bad("step", v, "an integer");
        o.HasStep = true;
        o.Step = parsed;
        return "";
      },
      [](const Options& o) { return o.HasStep ? std::to_string(o.Step) : std::string(); } });
  table.push_back(Text("variant", "NAME", "variant to show (default: the scene's first)", &Options::Variant));
  table.push_back(Text("attribute", "NAME", "attribute to colour by", &Options::Attribute));
  table.push_back(Text("colormap", "NAME", "colormap (isr colormaps lists them)", &Options::ColorMap));
  table.push_back(
    { "colormap-file", "FILE.json", "more colormaps and scales (docs/colormaps.md; repeatable)", false,
      [](Options& o, const std::string& v) -> std::string
      {
        if (v.empty())
          return "--colormap-file needs a file name";
        o.ColorMapFiles.push_back(v);
        return "";
      },
      [](const Options& o)
      {
        std::string text;
        for (const auto& file : o.ColorMapFiles)
          text += (text.empty() ? "" : ",") + file;
        return text;
      } });
  table.push_back(Text("scale", "NAME", "colour scale: linear, log, sqrt, symlog, power", &Options::Scale));
  table.push_back({ "range-mode", "MODE", "colour range: series, current or manual", false,
    [](Options& o, const std::string& v) -> std::string
    {
      if (v != "series" && v != "current" && v != "manual")
        return Bad("range-mode", v, "series, current or manual");
      o.RangeMode = v;
      return "";
    },
    [](const Options& o) { return o.RangeMode; } });
  table.push_back({ "range", "LO,HI", "manual colour range (sets --range-mode manual)", false,
    [](Options& o, const std::string& v) -> std::string
    {
      double values[2];
      if (!ToDoubles(v, 2, values) || !(values[0] < values[1]))
        return Bad("range", v, "two numbers LO,HI with LO < HI");
      o.Range = { { values[0], values[1] } };
      o.HasRange = true;
      o.RangeMode = "manual";
      return "";
    },
    [](const Options& o) { return Number(o.Range[0]) + "," + Number(o.Range[1]); } });
  table.push_back({ "cutoff", "LO,HI", "show only values in [LO, HI] of the attribute", false,
    [](Options& o, const std::string& v) -> std::string
    {
      double values[2];
      if (!ToDoubles(v, 2, values) || !(values[0] <= values[1]))
        return Bad("cutoff", v, "two numbers LO,HI with LO <= HI");
      o.Cutoff = { { values[0], values[1] } };
      o.HasCutoff = true;
      return "";
    },
    [](const Options& o) { return Number(o.Cutoff[0]) + "," + Number(o.Cutoff[1]); } });
  table.push_back({ "opacity", "ELEMENT=F",
    "an element's opacity in [0, 1], e.g. wall=0.3 (repeatable; order-independent transparency)", false,
    [](Options& o, const std::string& v) -> std::string
    {
      const std::size_t equals = v.rfind('=');
      double opacity = 0;
      if (equals == std::string::npos || equals == 0 || !ToDouble(v.substr(equals + 1), opacity) ||
          !(opacity >= 0 && opacity <= 1))
        return Bad("opacity", v, "ELEMENT=F with F in [0, 1]");
      o.Opacities.emplace_back(v.substr(0, equals), opacity);
      return "";
    },
    [](const Options& o)
    {
      std::string text;
      for (const auto& [element, opacity] : o.Opacities)
        text += (text.empty() ? "" : ",") + element + "=" + Number(opacity);
      return text;
    } });
  table.push_back(Flag("ssao", "screen-space ambient occlusion", true, &Options::SSAO));
  table.push_back(Flag("shadow-cube", "the shadow projection cube", true, &Options::ShadowCube));
  table.push_back(
    Flag("shadow-element-colors", "shadows in each element's colour", true, &Options::ShadowElementColors));
  table.push_back({ "camera", "AZ,EL,ZOOM", "camera from the default view: degrees, degrees, factor", false,
    [](Options& o, const std::string& v) -> std::string
    {
      double values[3];
      if (!ToDoubles(v, 3, values) || !(values[2] > 0))
        return Bad("camera", v, "AZIMUTH,ELEVATION,ZOOM with ZOOM > 0");
      o.Camera = { { values[0], values[1], values[2] } };
      o.HasCamera = true;
      return "";
    },
    [](const Options& o)
    { return Number(o.Camera[0]) + "," + Number(o.Camera[1]) + "," + Number(o.Camera[2]); } });
  table.push_back({ "size", "WxH", "image or window size in pixels", false,
    [](Options& o, const std::string& v) -> std::string
    {
      const auto x = v.find('x');
      int w = 0, h = 0;
      if (x == std::string::npos || !ToInt(v.substr(0, x), w) || !ToInt(v.substr(x + 1), h) || w < 16 ||
          h < 16 || w > 8192 || h > 8192)
        return Bad("size", v, "WIDTHxHEIGHT with each in [16, 8192]");
      o.Size = { { w, h } };
      return "";
    },
    [](const Options& o) { return std::to_string(o.Size[0]) + "x" + std::to_string(o.Size[1]); } });
  table.push_back(
    Text("screenshot", "OUT.png", "render one frame offscreen into OUT.png and exit", &Options::Screenshot));
  table.push_back(Real("cache-budget", "MB", "memory for cached time steps (0: a quarter of the memory)",
    true, &Options::CacheBudgetMB, 0.0, 1e7));
  table.push_back(
    Integer("prefetch-window", "time steps read ahead while playing", true, &Options::PrefetchWindow, 0, 64));
  table.push_back(Integer("io-threads", "threads reading time steps", true, &Options::IOThreads, 1, 16));
  table.push_back(Flag("gpu-pool", "keep neighbouring time steps on the GPU, uploads spread over frames",
    true, &Options::GPUPool));
  table.push_back(Real("upload-budget", "MB", "the most the GPU pool uploads in one frame", true,
    &Options::UploadBudgetMB, 1.0, 4096.0));
  table.push_back(
    Integer("shadow-resolution", "shadow map side in texels", true, &Options::ShadowResolution, 64, 4096));
  table.push_back(Flag("cutoff-layers",
    "move cutoffs at the cost of a full-screen pass (layers captured once; not with SSAO or shadows)", true,
    &Options::CutoffLayers));
  table.push_back(Real("ssao-radius", "R", "SSAO radius in scene units (0: 5% of the scene)", true,
    &Options::SSAORadius, 0.0, 1e9));
  table.push_back(
    Integer("ssao-kernel-size", "SSAO samples per pixel", true, &Options::SSAOKernelSize, 8, 128));
  table.push_back(Real("ssao-intensity", "F", "SSAO strength", true, &Options::SSAOIntensity, 0.0, 4.0));
  table.push_back(
    Integer("ssao-blur", "SSAO blur radius in pixels (0: off)", true, &Options::SSAOBlur, 0, 4));
  table.push_back(Flag("frame-times", "show the frame-time overlay", true, &Options::FrameTimes));
  table.push_back(Flag("help", "print this help and exit", false, &Options::Help));
  return table;
}
}

const std::vector<vtkISRViewOptions::Option>& vtkISRViewOptions::Table()
{
  static const std::vector<Option> table = MakeTable();
  return table;
}

const vtkISRViewOptions::Option* vtkISRViewOptions::Find(const std::string& name)
{
  for (const auto& option : Table())
    if (option.Name == name)
      return &option;
  return nullptr;
}

std::string vtkISRViewOptions::Parse(int argc, const char* const* argv)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument.rfind("--", 0) != 0)
    {
      if (!this->Scene.empty())
        return "unexpected argument \"" + argument + "\" (a scene was already given: \"" + this->Scene +
               "\")";
      this->Scene = argument;
      continue;
    }
    std::string name = argument.substr(2), value;
    bool hasValue = false;
    if (const auto equals = name.find('='); equals != std::string::npos)
    {
      value = name.substr(equals + 1);
      name = name.substr(0, equals);
      hasValue = true;
    }
    const Option* option = Find(name);
    if (!option)
      return "unknown option \"--" + name + "\" (see --help)";
    if (!option->Value.empty() && !hasValue)
    {
      if (i + 1 >= argc)
        return "--" + name + " needs a value " + option->Value;
      value = argv[++i];
    }
    if (const std::string error = option->Parse(*this, value); !error.empty())
      return error;
  }
  if (this->HasTimeStepIndex && this->HasStep)
    return "--timestep INDEX and --step K both choose the time step: give one";
  return "";
}

int vtkISRViewOptions::ResolveTimeStep(const vtkISRScene& scene) const
{
  const int count = static_cast<int>(scene.TimeSteps.size());
  if (this->HasStep)
  {
    if (this->Step < -count || this->Step >= count)
      throw std::runtime_error("--step " + std::to_string(this->Step) + ": the scene has " +
                               std::to_string(count) + " time steps (0 to " + std::to_string(count - 1) +
                               ", or -" + std::to_string(count) + " to -1 from the end)");
    return this->Step < 0 ? count + this->Step : this->Step;
  }
  if (!this->HasTimeStepIndex)
    return 0;
  for (int t = 0; t < count; ++t)
    if (scene.TimeSteps[t].Index == this->TimeStepIndex)
      return t;
  std::string indices = std::to_string(scene.TimeSteps.front().Index);
  if (count > 1)
    indices += (count > 2 ? ", " + std::to_string(scene.TimeSteps[1].Index) : std::string()) +
               (count > 3 ? ", ..., " : ", ") + std::to_string(scene.TimeSteps.back().Index);
  throw std::runtime_error("--timestep " + std::to_string(this->TimeStepIndex) +
                           ": the scene has no time step of that index (its indices: " + indices +
                           "; --step K chooses by position)");
}

std::string vtkISRViewOptions::Set(const std::string& name, const std::string& value)
{
  const Option* option = Find(name);
  if (!option)
    return "unknown option \"" + name + "\"";
  return option->Parse(*this, value);
}

std::string vtkISRViewOptions::Get(const std::string& name) const
{
  const Option* option = Find(name);
  return option ? option->Format(*this) : std::string();
}

std::string vtkISRViewOptions::Usage(const std::string& program)
{
  std::ostringstream text;
  text << "usage: " << program << " [SCENE.isr] [options]\n"
       << "Opens an ISR scene (default: the built-in demo scene).\n\noptions:\n";
  for (const auto& option : Table())
  {
    std::string left = "  --" + option.Name + (option.Value.empty() ? "" : " " + option.Value);
    if (left.size() < 28)
      left.resize(28, ' ');
    else
      left += "  ";
    text << left << option.Help << (option.Setting ? " [setting]" : "") << "\n";
  }
  return text.str();
}
