// `isr convert`: meshes VTK can read and .pvd series -> BIN files + a scene with cached limits.
#include "isrCommandLine.h"
#include "isrCommands.h"
#include "isrConvertCommon.h"
#include "isrConvertOutput.h"
#include "isrISR3D.h"
#include "isrMeshImport.h"
#include "isrProgress.h"
#include "isrSceneArguments.h"

#include "vtkISRBinWriter.h"
#include "vtkISRScene.h"
#include "vtkISRSceneVerify.h"
#include "vtkISRStagingFolder.h"

#include "vtkPolyData.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

namespace fs = std::filesystem;

using isrConvertOutput::NoticeBoard;
using isrConvertOutput::RangeMap;
using isrConvertOutput::WriteImported;

using namespace isrConvertCommon;

namespace
{

std::string Lower(std::string s)
{
  std::transform(
    s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

std::vector<ElementSource> CollectSources(
  const std::vector<std::string>& inputs, const std::vector<std::string>& names)
{
  std::vector<ElementSource> sources;
  for (std::size_t i = 0; i < inputs.size(); ++i)
  {
    const std::string& input = inputs[i];
    const std::string stem = isrMeshImport::SanitizeName(fs::path(input).stem().string());
    if (Lower(fs::path(input).extension().string()) != ".pvd")
    {
      sources.push_back({ stem, { 0.0 }, { input } });
      continue;
    }
    std::map<int, ElementSource> parts;
    for (const auto& entry : isrMeshImport::ReadCollection(input))
    {
      ElementSource& part = parts[entry.Part];
      part.Times.push_back(entry.Time);
      part.Files.push_back(entry.File);
    }
    for (auto& [part, source] : parts)
    {
      source.Name = parts.size() == 1 ? stem : stem + "_" + std::to_string(part);
      // ParaView sorts a collection by time: do the same, and refuse duplicates.
      std::vector<std::size_t> order(source.Times.size());
      for (std::size_t k = 0; k < order.size(); ++k)
        order[k] = k;
      std::stable_sort(order.begin(), order.end(),
        [&](std::size_t a, std::size_t b) { return source.Times[a] < source.Times[b]; });
      ElementSource sorted{ source.Name, {}, {} };
      for (const std::size_t k : order)
      {
        if (!sorted.Times.empty() && sorted.Times.back() == source.Times[k])
          throw std::runtime_error(input + ": two data sets of part " + std::to_string(part) + " at time " +
                                   std::to_string(source.Times[k]));
        sorted.Times.push_back(source.Times[k]);
        sorted.Files.push_back(source.Files[k]);
      }
      sources.push_back(sorted);
    }
  }
  if (!names.empty())
  {
    if (names.size() != sources.size())
      throw std::runtime_error("--element: " + std::to_string(names.size()) + " names for " +
                               std::to_string(sources.size()) + " elements in the inputs");
    for (std::size_t i = 0; i < names.size(); ++i)
      sources[i].Name = names[i];
  }
  return sources;
}

std::vector<double> CommonTimes(const std::vector<ElementSource>& sources)
{
  std::vector<double> times{ 0.0 };
  for (const auto& source : sources)
  {
    if (source.Times.size() <= 1)
      continue;
    if (times.size() > 1 && times != source.Times)
      throw std::runtime_error("element \"" + source.Name + "\" has other time steps than the other series");
    times = source.Times;
  }
  return times;
}

/// A static input is shared by every time step: link its files instead of writing copies.
void LinkOrCopy(const std::string& from, const std::string& to)
{
  std::error_code error;
  fs::remove(to, error);
  fs::create_hard_link(from, to, error);
  if (error)
    fs::copy_file(from, to, fs::copy_options::overwrite_existing);
}

/// Merges the conversion into an existing scene of the output folder (another variant).
vtkISRScene MergeInto(const std::string& scenePath, const vtkISRScene& fresh, bool checkAttributes)
{
  vtkISRScene existing = vtkISRScene::Load(scenePath);
  if (existing.Elements.size() != fresh.Elements.size())
    throw std::runtime_error(scenePath + ": has " + std::to_string(existing.Elements.size()) +
                             " elements, this conversion gives " + std::to_string(fresh.Elements.size()) +
                             ": every variant needs the same elements (convert into another folder)");
  for (const auto& element : fresh.Elements)
    if (existing.FindElement(element.Name) < 0)
      throw std::runtime_error(
        scenePath + ": has no element \"" + element.Name + "\" (every variant needs the same elements)");
  if (existing.TimeSteps.size() != fresh.TimeSteps.size())
    throw std::runtime_error(scenePath + ": has " + std::to_string(existing.TimeSteps.size()) +
                             " time steps, this conversion gives " + std::to_string(fresh.TimeSteps.size()));
  for (std::size_t t = 0; t < fresh.TimeSteps.size(); ++t)
    if (existing.TimeSteps[t].Time != fresh.TimeSteps[t].Time ||
        existing.TimeSteps[t].Index != fresh.TimeSteps[t].Index)
      throw std::runtime_error(scenePath + ": time step " + std::to_string(t) + " has another time or index");
  if (existing.MeshPattern != fresh.MeshPattern || existing.ProxyPattern != fresh.ProxyPattern)
    throw std::runtime_error(
      scenePath + ": uses other file patterns (or proxies differ) than isr convert writes");
  if (existing.FindVariant(fresh.Variants[0]) < 0)
    existing.Variants.push_back(fresh.Variants[0]);
  // Units are the scene's: a variant may name them first, never change them.
  auto mergeUnit = [&](std::string& old, const std::string& given, const std::string& what)
  {
    if (!given.empty() && !old.empty() && given != old)
      throw std::runtime_error(scenePath + ": " + what + " is \"" + old +
                               "\" there, this conversion says \"" + given +
                               "\": every variant needs the same units");
    if (!given.empty())
      old = given;
  };
  mergeUnit(existing.LengthUnit, fresh.LengthUnit, "the length unit");
  mergeUnit(existing.TimeUnit, fresh.TimeUnit, "the time unit");
  auto sameDirection = [](const std::array<double, 3>& a, const std::array<double, 3>& b)
  {
    // Directions, not vectors: (2, 0, 0) is (1, 0, 0).
    const double dot = a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    const double na = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
    const double nb = std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2]);
    return dot > (1.0 - 1e-12) * na * nb;
  };
  if (fresh.HasAxis() && existing.HasAxis() && !sameDirection(fresh.Axis, existing.Axis))
    throw std::runtime_error(scenePath + ": has another axis than this conversion's --axis");
  if (fresh.HasAxis())
    existing.Axis = fresh.Axis;
  if (!checkAttributes)
    return existing;
  // Attributes belong to elements in every variant: the new variant must carry the same ones.
  auto carriers = [](const vtkISRScene& scene, int a)
  {
    std::vector<std::string> names;
    for (int e = 0; e < static_cast<int>(scene.Elements.size()); ++e)
      if (scene.ElementHasAttribute(e, a))
        names.push_back(scene.Elements[e].Name);
    std::sort(names.begin(), names.end());
    return names;
  };
  if (existing.Attributes.size() != fresh.Attributes.size())
    throw std::runtime_error(scenePath + ": has " + std::to_string(existing.Attributes.size()) +
                             " attributes, this conversion gives " + std::to_string(fresh.Attributes.size()) +
                             ": every variant needs the same attributes");
  for (int f = 0; f < static_cast<int>(fresh.Attributes.size()); ++f)
  {
    const auto& attribute = fresh.Attributes[f];
    const int a = existing.FindAttribute(attribute.Name);
    if (a < 0 || carriers(existing, a) != carriers(fresh, f))
      throw std::runtime_error(
        scenePath + ": attribute \"" + attribute.Name +
        "\" is missing or on other elements there: every variant needs the same attributes");
    auto& old = existing.Attributes[a];
    mergeUnit(old.Unit, attribute.Unit, "the unit of \"" + attribute.Name + "\"");
    if (attribute.SmallestPositive > 0)
      old.SmallestPositive = old.SmallestPositive > 0
                               ? std::min(old.SmallestPositive, attribute.SmallestPositive)
                               : attribute.SmallestPositive;
    if (old.HasRange)
      old.Range = { { std::min(old.Range[0], attribute.Range[0]),
        std::max(old.Range[1], attribute.Range[1]) } };
  }
  return existing;
}

/// -1 to go on, else the exit code (isrParse).
int ParseArguments(int argc, char** argv, ConvertArguments& a)
{
  CLI::App app(
    "Converts meshes VTK can read into an ISR scene: .vtp .vtu .vts .vtr .vti .vtk .stl .ply "
    ".obj (surfaces, the outer surface of a volume mesh, flat images; not 3D images) and "
    ".pvd time series. Each input (each part of a .pvd) becomes one element; a single-file "
    "input is the same at every time step. Converting into a folder that has a scene.isr "
    "adds (or replaces) the variant. An ISR3D run (its output folder, its <base>_<iteration>.vtp "
    "files, or its stage4.<base>_<iteration>.dat checkpoints) becomes a scene of its own: outputs are time "
    "steps at iteration * smc.dt hours (the "
    "run's .ymmsl, or --dt), agent types are elements holding the tissue surface of their agents, "
    "in the variants full and clipped; converting the run again into its folder adds only the outputs "
    "it lacks, made as the first were (isr3d-run.json records how).",
    "isr convert");
  app.add_option("INPUT", a.Inputs, "the meshes and series")->required();
  app.add_option("-o,--output", a.Output, "the scene's folder")->required();
  app.add_option("--element", a.Elements, "element names, one per input (NAME[,NAME...], repeatable)")
    ->allow_extra_args(false) // one value per occurrence: what follows is an input
    ->take_all();
  app.add_option("--variant", a.Variant, "the variant written")->capture_default_str();
  app.add_option("--name", a.Name, "the scene's name (default: the folder's name)");
  app.add_option("--unit", a.Units, "an attribute's unit, NAME=UNIT, e.g. wss=Pa (repeatable)")
    ->allow_extra_args(false)
    ->take_all();
  app.add_option("--length-unit", a.LengthUnit, "the unit of the coordinates, e.g. mm");
  app.add_option("--time-unit", a.TimeUnit, "the unit of the times, e.g. days");
  app.add_option("--axis", a.Axis,
    "the vessel's axis direction X,Y,Z, for isr stats (default: the lumen's principal axis)");
  app.add_option("--time", a.Time, "the time of each step, T0,T1,... (instead of the inputs' own)");
  app.add_option("--dt", a.Dt, "step k at time k * D (instead of the inputs' own)");
  app
    .add_option("--agent-scale", a.Agents.RadiusScale,
      "ISR3D runs: each agent's radius is scaled by F in the tissue surface, so that neighbouring cells "
      "merge")
    ->check(CLI::Range(0.5, 4.0))
    ->capture_default_str();
  app
    .add_option("--agent-spacing", a.Agents.SpacingOfRadius,
      "ISR3D runs: the surface grid's spacing as a fraction of the agents' median radius")
    ->check(CLI::Range(0.1, 4.0))
    ->capture_default_str();
  app.add_flag("--no-lumen", a.NoLumen,
    "ISR3D runs: no lumen element (the free lumen's boundary; about half again the conversion's time)");
  app.add_option("--cell-data", a.CellData, "cell arrays averaged onto the points, or left out")
    ->check(CLI::IsMember({ "points", "skip" }))
    ->capture_default_str();
  app.add_option("--nan", a.Nan, "replace NaN and infinite values by this (default: refuse them)");
  app
    .add_option(
      "--proxy-fraction", a.ProxyFraction, "proxies keep about this share of the triangles; 0: none")
    ->check(CLI::Range(0.0, 1.0))
    ->capture_default_str();
  app.add_option("--threads", a.Threads, "files converted at once")
    ->check(CLI::Range(1, 64))
    ->capture_default_str();
  const int exit = isrParse(app, argc, argv);
  for (const CLI::Option* option : app.get_options())
    if (option->count() > 0 && !option->get_lnames().empty())
      a.Given.insert("--" + option->get_lnames().front());
  return exit;
}

/// One input file of an element converted: its mesh, attributes and proxy, and for a static
/// input (one file for the whole series) links for every other time step.
struct ConvertJob
{
  int Element, TimeStep;
};

void RunConvertJob(const ConvertJob& job, const vtkISRScene& scene, const ElementSource& source,
  std::size_t timeSteps, const isrMeshImport::ImportOptions& importOptions, double proxyFraction,
  RangeMap& ranges, NoticeBoard& notices)
{
  const std::string& input = source.Files[job.TimeStep];
  isrMeshImport::Notices notes;
  vtkSmartPointer<vtkPolyData> surface = isrMeshImport::ReadSurface(input, importOptions, &notes);
  const isrMeshImport::ImportedMesh mesh = isrMeshImport::ToBuffers(surface, input, importOptions, &notes);
  notices.Add(source.Name, notes);
  const std::string meshPath = scene.MeshPath(0, job.Element, job.TimeStep);
  WriteImported(mesh, meshPath);
  for (const auto& attribute : mesh.Attributes)
    ranges.Add(source.Name, attribute);
  if (scene.HasProxies())
    WriteImported(
      isrMeshImport::MakeProxy(mesh, proxyFraction), scene.ProxyPath(0, job.Element, job.TimeStep));
  if (source.Files.size() != 1)
    return;
  for (int t = 1; t < static_cast<int>(timeSteps); ++t)
    for (const bool proxy : { false, true })
    {
      if (proxy && !scene.HasProxies())
        continue;
      const std::string from = proxy ? scene.ProxyPath(0, job.Element, 0) : meshPath;
      const std::string to = proxy ? scene.ProxyPath(0, job.Element, t) : scene.MeshPath(0, job.Element, t);
      LinkOrCopy(from, to);
      for (const auto& attribute : mesh.Attributes)
        LinkOrCopy(
          vtkISRScene::AttributePath(from, attribute.Name), vtkISRScene::AttributePath(to, attribute.Name));
    }
}

}

namespace isrConvertCommon
{

double ParseNumber(const std::string& text, const char* option)
{
  std::istringstream in(text);
  in.imbue(std::locale::classic());
  double value = 0;
  if (!(in >> value) || !in.eof() || !std::isfinite(value))
    throw std::runtime_error(std::string("option --") + option + ": \"" + text + "\" is not a finite number");
  return value;
}

std::array<double, 3> AxisFromArguments(const ConvertArguments& args)
{
  if (args.Axis.empty())
    return { { 0.0, 0.0, 0.0 } };
  return isrSceneArguments::ParseDirection(args.Axis, "--axis");
}

/// Times from --time T0,T1,... or --dt D (step k at k*D), replacing the inputs' own times.
std::vector<double> TimesFromArguments(const ConvertArguments& args, std::vector<double> times)
{
  if (!args.Time.empty() && !args.Dt.empty())
    throw std::runtime_error("options --time and --dt: give one of them");
  if (!args.Time.empty())
  {
    const std::vector<std::string> items = isrSplitLists({ args.Time });
    std::vector<double> given;
    for (const auto& item : items)
      given.push_back(ParseNumber(item, "time"));
    if (given.size() != times.size())
      throw std::runtime_error("option --time: " + std::to_string(given.size()) + " times for " +
                               std::to_string(times.size()) + " time steps in the inputs");
    for (std::size_t k = 1; k < given.size(); ++k)
      if (!(given[k] > given[k - 1]))
        throw std::runtime_error(
          "option --time: times must increase (" + items[k] + " follows " + items[k - 1] + ")");
    return given;
  }
  if (!args.Dt.empty())
  {
    const double dt = ParseNumber(args.Dt, "dt");
    if (!(dt > 0))
      throw std::runtime_error("option --dt: must be positive");
    for (std::size_t k = 0; k < times.size(); ++k)
      times[k] = dt * static_cast<double>(k);
  }
  return times;
}

/// --unit NAME=UNIT (repeatable). NAME is an attribute, or a vector whose components and
/// magnitude became attributes (Velocity gives Velocity_0, ..., Velocity_magnitude).
void ApplyUnits(vtkISRScene& scene, const std::vector<std::string>& units)
{
  for (const auto& assignment : units)
  {
    const std::size_t equals = assignment.find('=');
    if (equals == std::string::npos || equals == 0)
      throw std::runtime_error("option --unit: \"" + assignment + "\" is not NAME=UNIT (e.g. wss=Pa)");
    const std::string name = assignment.substr(0, equals), unit = assignment.substr(equals + 1);
    bool found = false;
    for (auto& attribute : scene.Attributes)
    {
      const bool component = attribute.Name.size() > name.size() + 1 &&
                             attribute.Name.compare(0, name.size() + 1, name + "_") == 0 &&
                             scene.FindAttribute(name) < 0;
      if (attribute.Name == name || component)
      {
        attribute.Unit = unit;
        found = true;
      }
    }
    if (!found)
    {
      std::string known;
      for (const auto& attribute : scene.Attributes)
        known += (known.empty() ? "" : ", ") + attribute.Name;
      throw std::runtime_error("option --unit: no attribute \"" + name +
                               "\" (the attributes: " + (known.empty() ? "none" : known) + ")");
    }
  }
}

isrMeshImport::ImportOptions ImportOptionsFromArguments(const ConvertArguments& args)
{
  isrMeshImport::ImportOptions options;
  options.CellDataToPoints = args.CellData == "points";
  if (!args.Nan.empty())
  {
    const double value = ParseNumber(args.Nan, "nan");
    if (std::abs(value) > std::numeric_limits<float>::max())
      throw std::runtime_error("option --nan: " + args.Nan + " is beyond a float's range");
    options.ReplaceNonFinite = true;
    options.NonFiniteReplacement = static_cast<float>(value);
  }
  return options;
}

/// Runs `count` jobs on `threads` threads with a progress line ("k/n NOUN"); returns the first
/// error a job threw ("" when none did). A failed job does not stop the others.
std::string RunJobs(
  std::size_t count, int threads, const std::string& noun, const std::function<void(std::size_t)>& job)
{
  std::atomic<std::size_t> done{ 0 };
  std::mutex mutex; // the first error and the progress line
  std::string first;
  isrProgress progress("isr convert");
  vtkISRSceneVerify::ParallelFor(count, threads,
    [&](std::size_t j)
    {
      try
      {
        job(j);
      }
      catch (const std::exception& e)
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (first.empty())
          first = e.what();
      }
      const std::size_t finished = ++done;
      std::lock_guard<std::mutex> lock(mutex);
      progress(static_cast<double>(finished) / count,
        std::to_string(finished) + "/" + std::to_string(count) + " " + noun);
    });
  return first;
}

/// The new scene's model before any file is written: one variant, the elements, the times, the
/// file patterns (attributes come from the converted files).
vtkISRScene MakeScene(
  const ConvertArguments& args, const std::vector<ElementSource>& sources, const std::vector<double>& times)
{
  vtkISRScene scene;
  const fs::path outputPath = fs::path(args.Output).lexically_normal();
  const std::string folderName =
    outputPath.has_filename() ? outputPath.filename().string() : outputPath.parent_path().filename().string();
  scene.Name = args.Name.empty() ? folderName : args.Name;
  scene.Variants = { args.Variant };
  scene.LengthUnit = args.LengthUnit;
  scene.TimeUnit = args.TimeUnit;
  scene.Axis = AxisFromArguments(args);
  for (const auto& source : sources)
    scene.Elements.push_back({ source.Name, { { 0.8, 0.8, 0.8 } }, 0.3, 30.0 });
  for (std::size_t t = 0; t < times.size(); ++t)
    scene.TimeSteps.push_back({ static_cast<std::int64_t>(t), times[t] });
  scene.MeshPattern = "{variant}/{element}/{element}_{timestep:04}.bin";
  if (args.ProxyFraction > 0.0)
    scene.ProxyPattern = "{variant}/{element}/{element}_{timestep:04}.proxy.bin";
  return scene;
}
/// The scene's attributes from the converted files' ranges. An element carries an attribute only
/// if every one of its time steps has it: a step without it is an error naming its input.
void AddAttributes(vtkISRScene& scene, RangeMap& ranges, const std::vector<ElementSource>& sources)
{
  for (const auto& [name, range] : ranges.Ranges)
  {
    vtkISRScene::Attribute attribute;
    attribute.Name = name;
    attribute.HasRange = true;
    attribute.Range = { { range.first, range.second } };
    const double positive = ranges.SmallestPositive[name];
    attribute.SmallestPositive = std::isfinite(positive) ? positive : 0.0;
    const std::vector<std::string>& carriers = ranges.Elements[name];
    for (const auto& element : scene.Elements) // the scene's order, not the jobs'
      if (std::find(carriers.begin(), carriers.end(), element.Name) != carriers.end())
        attribute.Elements.push_back(element.Name);
    if (attribute.Elements.size() == scene.Elements.size())
      attribute.Elements.clear();
    scene.Attributes.push_back(attribute);
  }
  const int steps = static_cast<int>(scene.TimeSteps.size());
  for (const auto& attribute : scene.Attributes)
    for (int e = 0; e < static_cast<int>(scene.Elements.size()); ++e)
      if (scene.ElementHasAttribute(e, scene.FindAttribute(attribute.Name)))
        for (int t = 0; t < steps; ++t)
          if (!fs::exists(vtkISRScene::AttributePath(scene.MeshPath(0, e, t), attribute.Name)))
            throw std::runtime_error(sources[e].Files[std::min<std::size_t>(t, sources[e].Files.size() - 1)] +
                                     ": has no point array \"" + attribute.Name +
                                     "\" that other time steps of element \"" + scene.Elements[e].Name +
                                     "\" have");
}
}

int isrConvert(int argc, char** argv)
{
  ConvertArguments args;
  if (const int exit = ParseArguments(argc, argv, args); exit >= 0)
    return exit;
  if (const auto run = isrISR3D::Recognise(args.Inputs))
    return ConvertRun(args, *run);
  const std::string& output = args.Output;
  const int threads = args.Threads;
  const isrMeshImport::ImportOptions importOptions = ImportOptionsFromArguments(args);
  const std::vector<ElementSource> sources = CollectSources(args.Inputs, isrSplitLists(args.Elements));
  const std::vector<double> times = TimesFromArguments(args, CommonTimes(sources));
  vtkISRScene scene = MakeScene(args, sources, times);
  scene.Validate();

  const std::string scenePath = (fs::path(output) / "scene.isr").string();
  std::vector<std::string> otherVariants;
  if (fs::exists(scenePath))
  {
    // Refuse an incompatible merge before writing any file (attributes are checked after).
    vtkISRScene probe = scene;
    for (const auto& variant : MergeInto(scenePath, probe, /*checkAttributes=*/false).Variants)
      if (variant != scene.Variants[0])
        otherVariants.push_back(variant);
  }
  // Everything is written into a staging folder and moved into place at the end, the scene file
  // last: a conversion that fails (a bad input, a full disk) leaves the folder as it was, and a
  // viewer that has it open sees the old scene until the new one is complete.
  vtkISRStagingFolder staging(output);
  scene.Directory = staging.GetPath();
  for (const auto& variant : otherVariants)
    staging.LinkExisting(variant); // their limits are read with the new variant's
  for (const auto& element : scene.Elements)
    fs::create_directories(fs::path(staging.GetPath()) / scene.Variants[0] / element.Name);

  // One job per distinct input file; static inputs are written once and linked.
  std::vector<ConvertJob> jobs;
  for (int e = 0; e < static_cast<int>(sources.size()); ++e)
  {
    const int steps = sources[e].Files.size() == 1 ? 1 : static_cast<int>(times.size());
    for (int t = 0; t < steps; ++t)
      jobs.push_back({ e, t });
  }
  RangeMap ranges;
  NoticeBoard notices;
  const std::string firstError = RunJobs(jobs.size(), threads, "files",
    [&](std::size_t j)
    {
      RunConvertJob(jobs[j], scene, sources[jobs[j].Element], times.size(), importOptions, args.ProxyFraction,
        ranges, notices);
    });
  if (!firstError.empty())
    throw std::runtime_error(staging.Translate(firstError));
  notices.Print(std::cerr);
  AddAttributes(scene, ranges, sources);
  ApplyUnits(scene, args.Units);
  if (fs::exists(scenePath))
  {
    scene = MergeInto(scenePath, scene, /*checkAttributes=*/true);
    scene.Directory = staging.GetPath();
  }
  vtkISRSceneVerify::ReadLimits(scene, threads);
  scene.Save((fs::path(staging.GetPath()) / "scene.isr").string());
  staging.Commit("scene.isr");
  std::cout << scenePath << "\n";
  return 0;
}
