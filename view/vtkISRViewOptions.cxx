#include "vtkISRViewOptions.h"

#include "vtkISRScene.h"
#include "vtkISRTimeLabel.h"

#include "vtk_cli11.h"

#include <charconv>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>
#include <variant>

namespace
{
using Options = vtkISRViewOptions;

// std::from_chars reads the C locale's numbers whatever the process's locale is (Qt sets the
// user's: a decimal comma would turn a persisted "2.5" into an error with strtod).
bool ToDouble(const std::string& text, double& value)
{
  const char* end = text.data() + text.size();
  const char* begin = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  const auto result = std::from_chars(begin, end, value);
  return !text.empty() && result.ec == std::errc() && result.ptr == end && std::isfinite(value);
}

bool ToInt(const std::string& text, int& value)
{
  const char* end = text.data() + text.size();
  const char* begin = text.data() + (!text.empty() && text[0] == '+' ? 1 : 0);
  long long parsed = 0;
  const auto result = std::from_chars(begin, end, parsed);
  if (text.empty() || result.ec != std::errc() || result.ptr != end || parsed < -1000000000 ||
      parsed > 1000000000)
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

/// The shortest text that reads back as `value` (C locale).
std::string Number(double value)
{
  char text[32];
  const auto result = std::to_chars(text, text + sizeof(text), value);
  return std::string(text, result.ptr);
}

std::string Bad(const std::string& name, const std::string& value, const std::string& expected)
{
  return "--" + name + ": \"" + value + "\" is not " + expected;
}

using Schema = vtkISROptionSchema::Option;
using Parser = std::function<std::string(Options&, const std::string&)>;
using Formatter = std::function<std::string(const Options&)>;
using Member = std::variant<bool Options::*, int Options::*, double Options::*, std::string Options::*>;

/// The members the typed options of the schema set (name -> member).
const std::map<std::string, Member>& Members()
{
  static const std::map<std::string, Member> members = { { "variant", &Options::Variant },
    { "attribute", &Options::Attribute }, { "colormap", &Options::ColorMap }, { "scale", &Options::Scale },
    { "range-mode", &Options::RangeMode }, { "screenshot", &Options::Screenshot },
    { "compare", &Options::Compare }, { "ssao", &Options::SSAO }, { "shadow-cube", &Options::ShadowCube },
    { "shadow-element-colors", &Options::ShadowElementColors }, { "cache-budget", &Options::CacheBudgetMB },
    { "prefetch-window", &Options::PrefetchWindow }, { "io-threads", &Options::IOThreads },
    { "gpu-pool", &Options::GPUPool }, { "upload-budget", &Options::UploadBudgetMB },
    { "shadow-resolution", &Options::ShadowResolution }, { "shadow-strength", &Options::ShadowStrength },
    { "shadow-padding", &Options::ShadowPadding }, { "cutoff-layers", &Options::CutoffLayers },
    { "ssao-radius", &Options::SSAORadius }, { "ssao-relative-radius", &Options::SSAORelativeRadius },
    { "ssao-kernel-size", &Options::SSAOKernelSize }, { "ssao-intensity", &Options::SSAOIntensity },
    { "ssao-mode", &Options::SSAOMode }, { "ssao-resolution", &Options::SSAOResolution },
    { "ssao-blur", &Options::SSAOBlur }, { "frame-times", &Options::FrameTimes },
    { "movie", &Options::Movie }, { "frames", &Options::Frames }, { "fps", &Options::FramesPerSecond },
    { "orbit", &Options::Orbit }, { "transparent", &Options::Transparent }, { "title", &Options::Title },
    { "legend", &Options::Legend }, { "time-label", &Options::TimeLabel },
    { "time-format", &Options::TimeFormat }, { "caps", &Options::Caps }, { "follow", &Options::Follow },
    { "help", &Options::Help } };
  return members;
}

std::string Range(const Schema& schema)
{
  return "[" + Number(schema.Minimum) + ", " + Number(schema.Maximum) + "]";
}

/// Parser and formatter of a typed option, its range and choices from the schema.
std::pair<Parser, Formatter> Typed(const Schema& schema, const Member& member)
{
  const std::string name = schema.Name;
  if (auto* flag = std::get_if<bool Options::*>(&member))
    return { [=, m = *flag](Options& o, const std::string& v) -> std::string
      {
        bool parsed = true;
        if (!v.empty() && !ToBool(v, parsed))
          return Bad(name, v, "true or false");
        o.*m = parsed;
        return "";
      },
      [m = *flag](const Options& o) { return std::string(o.*m ? "true" : "false"); } };
  if (auto* integer = std::get_if<int Options::*>(&member))
    return { [=, m = *integer](Options& o, const std::string& v) -> std::string
      {
        int parsed = 0;
        if (!ToInt(v, parsed) || parsed < schema.Minimum || parsed > schema.Maximum)
          return Bad(name, v, "an integer in " + Range(schema));
        o.*m = parsed;
        return "";
      },
      [m = *integer](const Options& o) { return std::to_string(o.*m); } };
  if (auto* real = std::get_if<double Options::*>(&member))
    return { [=, m = *real](Options& o, const std::string& v) -> std::string
      {
        double parsed = 0;
        if (!ToDouble(v, parsed) || parsed < schema.Minimum || parsed > schema.Maximum)
          return Bad(name, v, "a number in " + Range(schema));
        o.*m = parsed;
        return "";
      },
      [m = *real](const Options& o) { return Number(o.*m); } };
  const auto m = std::get<std::string Options::*>(member);
  const std::string choices = schema.Choices;
  return { [=](Options& o, const std::string& v) -> std::string
    {
      if (!choices.empty() && ("," + choices + ",").find("," + v + ",") == std::string::npos)
        return Bad(name, v, "one of " + choices);
      o.*m = v;
      return "";
    },
    [m](const Options& o) { return o.*m; } };
}

using CustomParsers = std::map<std::string, std::pair<Parser, Formatter>>;

/// --timestep and --step: which time step, by index or position.
void AddTimeStepOptions(CustomParsers& custom)
{
  custom["timestep"] = { [](Options& o, const std::string& v) -> std::string
    {
      int parsed = 0;
      if (!ToInt(v, parsed) || parsed < 0)
        return Bad("timestep", v, "a time step index (a non-negative integer; --step K counts positions)");
      o.HasTimeStepIndex = true;
      o.TimeStepIndex = parsed;
      return "";
    },
    [](const Options& o) { return o.HasTimeStepIndex ? std::to_string(o.TimeStepIndex) : std::string(); } };
  custom["step"] = { [](Options& o, const std::string& v) -> std::string
    {
      int parsed = 0;
      if (!ToInt(v, parsed))
        return Bad("step", v, "an integer");
      o.HasStep = true;
      o.Step = parsed;
      return "";
    },
    [](const Options& o) { return o.HasStep ? std::to_string(o.Step) : std::string(); } };
}

/// Colour mapping and elements: colormap files, the manual range, the cutoff, opacities.
void AddColourOptions(CustomParsers& custom)
{
  custom["colormap-file"] = { [](Options& o, const std::string& v) -> std::string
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
    } };
  custom["range"] = { [](Options& o, const std::string& v) -> std::string
    {
      double values[2];
      if (!ToDoubles(v, 2, values) || !(values[0] < values[1]))
        return Bad("range", v, "two numbers LO,HI with LO < HI");
      o.Range = { { values[0], values[1] } };
      o.HasRange = true;
      o.RangeMode = "manual";
      return "";
    },
    [](const Options& o) { return Number(o.Range[0]) + "," + Number(o.Range[1]); } };
  custom["cutoff"] = { [](Options& o, const std::string& v) -> std::string
    {
      double values[2];
      if (!ToDoubles(v, 2, values) || !(values[0] <= values[1]))
        return Bad("cutoff", v, "two numbers LO,HI with LO <= HI");
      o.Cutoff = { { values[0], values[1] } };
      o.HasCutoff = true;
      return "";
    },
    [](const Options& o) { return Number(o.Cutoff[0]) + "," + Number(o.Cutoff[1]); } };
  custom["opacity"] = { [](Options& o, const std::string& v) -> std::string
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
    } };
}

/// Clip planes and the elements they leave whole.
void AddClipOptions(CustomParsers& custom)
{
  custom["clip"] = { [](Options& o, const std::string& v) -> std::string
    {
      vtkISRClipPlane plane;
      const std::string problem = vtkISRClipPlane::Parse(v, plane);
      if (!problem.empty())
        return "--clip \"" + v + "\": " + problem;
      if (o.ClipPlanes.size() >= static_cast<std::size_t>(vtkISRClipPlane::MaximumCount))
        return "--clip \"" + v + "\": at most " + std::to_string(vtkISRClipPlane::MaximumCount) +
               " clip planes";
      o.ClipPlanes.push_back(plane);
      return "";
    },
    [](const Options& o)
    {
      std::string text;
      for (const auto& plane : o.ClipPlanes)
        text += (text.empty() ? "" : ";") + plane.Format();
      return text;
    } };
  custom["unclipped"] = { [](Options& o, const std::string& v) -> std::string
    {
      if (v.empty())
        return "--unclipped needs an element name";
      o.Unclipped.push_back(v);
      return "";
    },
    [](const Options& o)
    {
      std::string text;
      for (const auto& element : o.Unclipped)
        text += (text.empty() ? "" : ",") + element;
      return text;
    } };
}

/// The picture: the camera and the size.
void AddFrameOptions(CustomParsers& custom)
{
  custom["camera"] = { [](Options& o, const std::string& v) -> std::string
    {
      double values[3];
      if (!ToDoubles(v, 3, values) || !(values[2] > 0))
        return Bad("camera", v, "AZIMUTH,ELEVATION,ZOOM with ZOOM > 0");
      o.Camera = { { values[0], values[1], values[2] } };
      o.HasCamera = true;
      return "";
    },
    [](const Options& o)
    { return Number(o.Camera[0]) + "," + Number(o.Camera[1]) + "," + Number(o.Camera[2]); } };
  custom["size"] = { [](Options& o, const std::string& v) -> std::string
    {
      const auto x = v.find('x');
      int w = 0, h = 0;
      if (x == std::string::npos || !ToInt(v.substr(0, x), w) || !ToInt(v.substr(x + 1), h) || w < 16 ||
          h < 16 || w > 8192 || h > 8192)
        return Bad("size", v, "WIDTHxHEIGHT with each in [16, 8192]");
      o.Size = { { w, h } };
      return "";
    },
    [](const Options& o) { return std::to_string(o.Size[0]) + "x" + std::to_string(o.Size[1]); } };
  custom["timesteps"] = { [](Options& o, const std::string& v)
    { return vtkISRAnimationPlan::ParseRange(v, o.TimeSteps); },
    [](const Options& o) { return vtkISRAnimationPlan::FormatRange(o.TimeSteps); } };
}

/// The options whose values have a syntax of their own (name -> parser, formatter).
CustomParsers CustomOptions()
{
  CustomParsers custom;
  AddTimeStepOptions(custom);
  AddColourOptions(custom);
  AddClipOptions(custom);
  AddFrameOptions(custom);
  return custom;
}

/// The table from the schema: every option of vtkISROptionSchema bound to its member or to a
/// parser of its own; an option without either (or a binding without an option) is a defect
/// found by the first use (TestViewOptions).
std::vector<Options::Option> MakeTable()
{
  const CustomParsers custom = CustomOptions();
  std::vector<Options::Option> table;
  std::size_t bound = 0;
  for (const Schema& schema : vtkISROptionSchema::Options)
  {
    std::pair<Parser, Formatter> functions;
    if (schema.Kind == vtkISROptionSchema::Type::Custom)
    {
      const auto found = custom.find(schema.Name);
      if (found == custom.end())
        throw std::logic_error(std::string("option --") + schema.Name + " has no parser");
      functions = found->second;
    }
    else
    {
      const auto found = Members().find(schema.Name);
      if (found == Members().end())
        throw std::logic_error(std::string("option --") + schema.Name + " has no member");
      functions = Typed(schema, found->second);
    }
    if (std::string(schema.Name) == "time-format") // a template: its placeholders are checked
      functions.first = [parse = functions.first](Options& o, const std::string& v)
      {
        const std::string error = vtkISRTimeLabel::Check(v);
        return error.empty() ? parse(o, v) : error;
      };
    ++bound;
    table.push_back(
      { schema.Name, schema.Value, schema.Help, schema.Setting, functions.first, functions.second, &schema });
  }
  if (bound != custom.size() + Members().size())
    throw std::logic_error("vtkISRViewOptions: a member or parser has no option in the schema");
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

namespace
{
/// "--name needs a value SYNTAX" for a value option that ends the command line or is followed by
/// another option (CLI11 says only that an argument is missing).
std::string MissingValue(int argc, const char* const* argv)
{
  for (int i = 1; i < argc; ++i)
  {
    const std::string argument = argv[i];
    if (argument.rfind("--", 0) != 0 || argument.find('=') != std::string::npos)
      continue;
    const vtkISRViewOptions::Option* option = vtkISRViewOptions::Find(argument.substr(2));
    const bool valueFollows = i + 1 < argc && std::string(argv[i + 1]).rfind("--", 0) != 0;
    if (option && !option->Value.empty() && !valueFollows)
      return argument + " needs a value " + option->Value;
  }
  return "";
}

/// What CLI11 left over: an unknown option, or a second positional argument.
std::string Leftover(const std::vector<std::string>& remaining, const std::vector<std::string>& scenes)
{
  if (!remaining.empty() && remaining.front().rfind("-", 0) == 0)
    return "unknown option \"" + remaining.front().substr(0, remaining.front().find('=')) + "\" (see --help)";
  if (scenes.size() > 1)
    return "unexpected argument \"" + scenes[1] + "\" (a scene was already given: \"" + scenes[0] + "\")";
  if (!remaining.empty())
    return "unexpected argument \"" + remaining.front() + "\"";
  return "";
}
}

std::string vtkISRViewOptions::Parse(int argc, const char* const* argv)
{
  // CLI11 splits the command line (--name value, --name=value, flags with an optional =value,
  // repeats); every option only collects its texts, which the table's parsers then apply in the
  // table's order, so that each error names its option and the syntax it expects.
  CLI::App app("ISR Viewer", "isr-viewer");
  app.set_help_flag(); // --help is an option of the schema
  app.allow_extras();  // reported by Leftover() in our words
  std::vector<std::string> scenes;
  app.add_option("scene", scenes);
  const std::vector<Option>& table = Table();
  std::vector<std::vector<std::string>> texts(table.size());
  for (std::size_t i = 0; i < table.size(); ++i)
  {
    const std::string name = "--" + table[i].Name;
    CLI::Option* option =
      table[i].Value.empty() ? app.add_flag(name, texts[i]) : app.add_option(name, texts[i]);
    option->allow_extra_args(false); // one value per occurrence
  }
  if (const std::string missing = MissingValue(argc, argv); !missing.empty())
    return missing;
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::ParseError& error)
  {
    return error.what();
  }
  if (const std::string leftover = Leftover(app.remaining(), scenes); !leftover.empty())
    return leftover;
  if (!scenes.empty())
    this->Scene = scenes.front();
  for (std::size_t i = 0; i < table.size(); ++i)
  {
    if (texts[i].size() > 1 && !table[i].Schema->Repeatable)
      return "--" + table[i].Name + " is given more than once";
    for (const std::string& text : texts[i])
      if (const std::string error = table[i].Parse(*this, text); !error.empty())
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
