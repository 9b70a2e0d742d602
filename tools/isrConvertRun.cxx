// `isr convert` of an ISR3D run: its outputs become time steps, its agent types elements holding
// tissue surfaces (isrISR3D); converting the run again into its folder adds only the new outputs.
#include "isrConvertCommon.h"
#include "isrConvertOutput.h"
#include "isrISR3D.h"
#include "isrISR3DRecord.h"

#include "vtkISRBinFile.h"
#include "vtkISRJson.h"
#include "vtkISRScene.h"
#include "vtkISRSceneVerify.h"
#include "vtkISRStagingFolder.h"

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <mutex>
#include <set>

namespace fs = std::filesystem;

using isrConvertCommon::ConvertArguments;
using isrConvertOutput::NoticeBoard;
using isrConvertOutput::RangeMap;
using isrConvertOutput::WriteImported;

namespace
{
/// A number as the record writes it (the shortest text that reads back the same).
std::string FormatNumber(double value)
{
  return vtkISRJson(value).DumpCompact();
}

/// Times of an ISR3D run: iteration k at k * dt hours (dt from --dt or the run's .ymmsl), or
/// --time as given (`dt` is then 0).
std::vector<double> RunTimes(const ConvertArguments& args, const isrISR3D::Run& run, double& dt)
{
  dt = 0.0;
  if (!args.Time.empty())
    return isrConvertCommon::TimesFromArguments(args, std::vector<double>(run.Iterations.size(), 0.0));
  std::string source = "--dt";
  dt = args.Dt.empty() ? isrISR3D::ReadTimeStep(run, &source) : isrConvertCommon::ParseNumber(args.Dt, "dt");
  if (!(dt > 0))
    throw std::runtime_error(run.Folder + ": no .ymmsl with smc.dt beside the run's files or above them: "
                                          "give --dt HOURS (the run's smc.dt)");
  std::cerr << "isr convert: ISR3D run \"" << run.BaseName << "\": " << run.Files.size()
            << (run.Checkpoints ? " checkpoints" : " outputs") << ", iterations " << run.Iterations.front()
            << " to " << run.Iterations.back() << ", smc.dt = " << dt << " h (" << source << ")\n";
  if (run.CheckpointsBeside > 0)
    std::cerr << "isr convert: the run's " << run.CheckpointsBeside
              << " checkpoints (.dat) beside its outputs are left: give them as the files to convert them\n";
  std::vector<double> times;
  for (const std::int64_t iteration : run.Iterations)
    times.push_back(static_cast<double>(iteration) * dt);
  return times;
}

/// The path of an element's mesh (or proxy) in variant v at step t, by the scene's patterns.
std::string ElementPath(const vtkISRScene& scene, const std::string& element, int v, int t, bool proxy)
{
  vtkISRScene one = scene;
  one.Elements = { { element, { { 0.8, 0.8, 0.8 } }, 0.3, 30.0 } };
  return proxy ? one.ProxyPath(v, 0, t) : one.MeshPath(v, 0, t);
}

/// Per variant and step, the elements that have a surface there.
using Presence = std::vector<std::vector<std::set<std::string>>>;

/// Writes one output's surfaces (and proxies) for every variant and notes what is present.
void WriteRunOutput(const vtkISRScene& scene, const std::vector<isrISR3D::Surfaces>& surfaces, int t,
  double proxyFraction, RangeMap& ranges, Presence& present, std::mutex& mutex)
{
  for (int v = 0; v < static_cast<int>(surfaces.size()); ++v)
    for (const auto& [element, mesh] : surfaces[v])
    {
      const std::string path = ElementPath(scene, element, v, t, false);
      fs::create_directories(fs::path(path).parent_path());
      WriteImported(mesh, path);
      if (scene.HasProxies())
        WriteImported(isrMeshImport::MakeProxy(mesh, proxyFraction), ElementPath(scene, element, v, t, true));
      for (const auto& attribute : mesh.Attributes)
        ranges.Add(element, attribute);
      std::lock_guard<std::mutex> lock(mutex);
      present[v][t].insert(element);
    }
}

/// The agent types a run can have, in ISR3D's type order (the neointima after the media): the
/// order of the scene's elements.
const std::vector<isrISR3D::AgentType>& RunTypes()
{
  static const std::vector<isrISR3D::AgentType> types = []
  {
    std::vector<int> ids{ 1, 2, 3, 4, isrISR3D::NeointimaType };
    for (int id = 5; id < 64; ++id)
      ids.push_back(id);
    ids.push_back(isrISR3D::LumenType);
    std::vector<isrISR3D::AgentType> ordered;
    for (const int id : ids)
      ordered.push_back(isrISR3D::TypeOf(id));
    return ordered;
  }();
  return types;
}

/// Where `element` comes in the scene's elements (after every type for an unknown name).
std::size_t ElementRank(const std::string& element)
{
  const auto& types = RunTypes();
  return static_cast<std::size_t>(
    std::find_if(types.begin(), types.end(), [&](const auto& type) { return type.Element == element; }) -
    types.begin());
}

/// An empty mesh (and proxy) of `element` at step t of variant v, with empty `attributes` files.
void WriteEmptyMesh(const vtkISRScene& scene, const std::string& element,
  const std::vector<std::string>& attributes, int v, int t)
{
  isrMeshImport::ImportedMesh empty;
  for (const auto& name : attributes)
    empty.Attributes.push_back({ name, {} });
  for (const bool proxy : { false, true })
    if (!proxy || scene.HasProxies())
    {
      const std::string path = ElementPath(scene, element, v, t, proxy);
      fs::create_directories(fs::path(path).parent_path());
      WriteImported(empty, path);
    }
}

/// The run's elements in ISR3D's type order, and empty meshes (with empty attribute files)
/// wherever a type is absent.
void AddRunElements(vtkISRScene& scene, const Presence& present, RangeMap& ranges, const isrISR3D::Run& run)
{
  for (const isrISR3D::AgentType& type : RunTypes())
  {
    if (std::none_of(present[0].begin(), present[0].end(),
          [&type](const std::set<std::string>& step) { return step.count(type.Element) > 0; }))
      continue;
    // The lumen is a closed cast of the fluid: shown, it would hide the vessel's inside.
    scene.Elements.push_back(
      { type.Element, type.Color, type.Specular, 30.0, type.Id != isrISR3D::LumenType });
    std::vector<std::string> attributes;
    for (const auto& [name, elements] : ranges.Elements)
      if (std::find(elements.begin(), elements.end(), type.Element) != elements.end())
        attributes.push_back(name);
    for (int v = 0; v < static_cast<int>(present.size()); ++v)
      for (int t = 0; t < static_cast<int>(present[v].size()); ++t)
        if (!present[v][t].count(type.Element))
          WriteEmptyMesh(scene, type.Element, attributes, v, t);
  }
  if (scene.Elements.empty())
    throw std::runtime_error(run.Folder + ": no agent type of run \"" + run.BaseName + "\" has a surface");
}

/// The clipped variant's plane, from the first output that can be read (the others say why).
double RunCut(const isrISR3D::Run& run)
{
  for (const auto& file : run.Files)
  {
    try
    {
      return isrISR3D::CutOf(file);
    }
    catch (const std::exception&)
    {
    }
  }
  return 0.0;
}

/// Drops the outputs that could not be read from the scene's steps and the bookkeeping; their
/// files (iterations as indices) were never written, and the others keep their paths.
void LeaveOut(
  const std::vector<bool>& failed, vtkISRScene& scene, Presence& present, std::vector<std::string>& files)
{
  for (std::size_t t = failed.size(); t-- > 0;)
    if (failed[t])
    {
      scene.TimeSteps.erase(scene.TimeSteps.begin() + static_cast<std::ptrdiff_t>(t));
      files.erase(files.begin() + static_cast<std::ptrdiff_t>(t));
      for (auto& steps : present)
        steps.erase(steps.begin() + static_cast<std::ptrdiff_t>(t));
    }
}

/// Converts the outputs `files` (one per step of `scene`) into the staging folder that is the
/// scene's directory, with the surfaces' attribute ranges in `ranges` and the elements each
/// step has in `present`. An output that cannot be read is left out of the scene's steps, named
/// with its iteration on stderr; returns how many were. Throws when none could be read, or
/// when writing failed (a full disk).
std::size_t ConvertOutputs(vtkISRScene& scene, std::vector<std::string>& files, const ConvertArguments& args,
  const isrISR3D::SurfaceOptions& options, const vtkISRStagingFolder& staging, RangeMap& ranges,
  Presence& present)
{
  const std::size_t count = files.size();
  NoticeBoard notices;
  present.assign(scene.Variants.size(), std::vector<std::set<std::string>>(count));
  std::vector<bool> failed(count, false);
  std::vector<std::string> problems; // outputs left out
  std::mutex mutex;                  // `problems`, `failed` and `present`
  // An input that cannot be read is left out; an error writing (the disk) stops the conversion.
  const std::string fatal = isrConvertCommon::RunJobs(count, args.Threads, "outputs",
    [&](std::size_t t)
    {
      std::vector<isrISR3D::Surfaces> surfaces;
      try
      {
        isrMeshImport::Notices notes;
        surfaces = isrISR3D::TissueSurfaces(files[t], options, &notes);
        for (const auto& [element, mesh] : surfaces[0])
          notices.Add(element, notes);
      }
      catch (const std::exception& e)
      {
        std::lock_guard<std::mutex> lock(mutex);
        failed[t] = true;
        problems.push_back(
          std::string(e.what()) + " (iteration " + std::to_string(scene.TimeSteps[t].Index) + ")");
        return;
      }
      WriteRunOutput(scene, surfaces, static_cast<int>(t), args.ProxyFraction, ranges, present, mutex);
    });
  if (!fatal.empty())
    throw std::runtime_error(staging.Translate(fatal));
  if (problems.size() == count)
    throw std::runtime_error(problems.front());
  std::sort(problems.begin(), problems.end());
  for (const auto& problem : problems)
    std::cerr << "isr convert: error: " << problem << ": left out\n";
  notices.Print(std::cerr);
  LeaveOut(failed, scene, present, files);
  return problems.size();
}

/// The run's elements and attributes after its outputs are converted (files per element for
/// the messages of AddAttributes).
void AddElementsAndAttributes(vtkISRScene& scene, const Presence& present, RangeMap& ranges,
  const isrISR3D::Run& run, const std::vector<std::string>& files)
{
  AddRunElements(scene, present, ranges, run);
  scene.Validate();
  std::vector<isrConvertCommon::ElementSource> sources;
  for (const auto& element : scene.Elements)
    sources.push_back({ element.Name, {}, files });
  isrConvertCommon::AddAttributes(scene, ranges, sources);
}

/// The outputs of `run` (one per step of `scene`) written into the staging folder, with the
/// scene's elements and attributes; returns how many outputs were left out.
std::size_t StageOutputs(vtkISRScene& scene, const isrISR3D::Run& run, const ConvertArguments& args,
  const isrISR3D::SurfaceOptions& options, const vtkISRStagingFolder& staging)
{
  scene.Directory = staging.GetPath();
  RangeMap ranges;
  Presence present;
  std::vector<std::string> files = run.Files;
  const std::size_t leftOut = ConvertOutputs(scene, files, args, options, staging, ranges, present);
  AddElementsAndAttributes(scene, present, ranges, run, files);
  return leftOut;
}

/// A run into a new scene: each output file becomes a time step (its iteration the step's
/// index), each agent type an element holding the tissue surface of its agents, the agents'
/// scalars its attributes; with the record of how, for adding outputs later. An output that
/// cannot be read is left out, naming the file and its iteration, and the others convert (exit
/// status 1). A type absent at a step has an empty mesh.
int ConvertNewRun(const ConvertArguments& args, const isrISR3D::Run& run, const std::string& scenePath)
{
  isrISR3D::SurfaceOptions options = args.Agents;
  options.Import = isrConvertCommon::ImportOptionsFromArguments(args);
  options.CutY = RunCut(run);
  options.Lumen = !args.NoLumen;
  double dt = 0;
  const std::vector<double> times = RunTimes(args, run, dt);
  ConvertArguments named = args;
  named.LengthUnit = args.LengthUnit.empty() ? "mm" : args.LengthUnit;
  named.TimeUnit = args.TimeUnit.empty() ? "h" : args.TimeUnit;
  vtkISRScene scene = isrConvertCommon::MakeScene(named, {}, times);
  if (!scene.HasAxis())
    scene.Axis = { { 1.0, 0.0, 0.0 } }; // ISR3D's vessel runs along x
  scene.Variants = isrISR3D::Variants();
  for (std::size_t t = 0; t < times.size(); ++t)
    scene.TimeSteps[t].Index = run.Iterations[t];
  vtkISRStagingFolder staging(args.Output);
  const std::size_t leftOut = StageOutputs(scene, run, args, options, staging);
  isrConvertCommon::ApplyUnits(scene, args.Units);
  vtkISRSceneVerify::ReadLimits(scene, args.Threads);
  isrISR3D::ConversionRecord record;
  record.BaseName = run.BaseName;
  record.Checkpoints = run.Checkpoints;
  record.TimeStepHours = dt;
  record.CutY = options.CutY;
  record.RadiusScale = options.RadiusScale;
  record.SpacingOfRadius = options.SpacingOfRadius;
  record.ProxyFraction = args.ProxyFraction;
  record.CellData = args.CellData;
  record.Nan = args.Nan;
  record.Lumen = !args.NoLumen;
  record.Save((fs::path(staging.GetPath()) / isrISR3D::ConversionRecord::FileName).string());
  scene.Save((fs::path(staging.GetPath()) / "scene.isr").string());
  staging.Commit("scene.isr");
  std::cout << scenePath << "\n";
  return leftOut == 0 ? 0 : 1;
}

/// The arguments outputs are added with: the record's. An option given again must repeat its
/// recorded value, or the new steps would not compare with the old ones.
ConvertArguments KeptArguments(
  ConvertArguments args, const isrISR3D::ConversionRecord& record, const std::string& recordPath)
{
  const auto given = [&args](const char* option) { return args.Given.count(option) > 0; };
  const auto refuse = [&recordPath](const std::string& option, const std::string& recorded)
  {
    throw std::runtime_error(recordPath + ": the run was converted with " + option + " " + recorded +
                             ", and outputs added to it are made the same way (to change it, convert "
                             "the run into a new folder)");
  };
  if (given("--time"))
    throw std::runtime_error(
      "option --time: cannot add outputs to a converted run (a step is at its iteration x dt)");
  if (!(record.TimeStepHours > 0))
    throw std::runtime_error(recordPath + ": the run's times were given with --time: convert the run "
                                          "into a new folder to add outputs");
  if (given("--dt") && isrConvertCommon::ParseNumber(args.Dt, "dt") != record.TimeStepHours)
    refuse("--dt", FormatNumber(record.TimeStepHours));
  if (given("--agent-scale") && args.Agents.RadiusScale != record.RadiusScale)
    refuse("--agent-scale", FormatNumber(record.RadiusScale));
  if (given("--agent-spacing") && args.Agents.SpacingOfRadius != record.SpacingOfRadius)
    refuse("--agent-spacing", FormatNumber(record.SpacingOfRadius));
  if (given("--proxy-fraction") && args.ProxyFraction != record.ProxyFraction)
    refuse("--proxy-fraction", FormatNumber(record.ProxyFraction));
  if (given("--cell-data") && args.CellData != record.CellData)
    refuse("--cell-data", record.CellData);
  if (given("--nan") && (record.Nan.empty() || isrConvertCommon::ParseNumber(args.Nan, "nan") !=
                                                 isrConvertCommon::ParseNumber(record.Nan, "nan")))
  {
    if (record.Nan.empty())
      throw std::runtime_error(recordPath + ": the run was converted without --nan, and outputs added to "
                                            "it are made the same way (to change it, convert the run "
                                            "into a new folder)");
    refuse("--nan", record.Nan);
  }
  if (given("--no-lumen") && record.Lumen)
    throw std::runtime_error(recordPath +
                             ": the run was converted with its lumen, and outputs added to it are "
                             "made the same way (to change it, convert the run into a new folder)");
  args.Dt = FormatNumber(record.TimeStepHours);
  args.Agents.RadiusScale = record.RadiusScale;
  args.Agents.SpacingOfRadius = record.SpacingOfRadius;
  args.ProxyFraction = record.ProxyFraction;
  args.CellData = record.CellData;
  args.Nan = record.Nan;
  return args;
}

/// The outputs of `run` whose iterations `scene` does not have yet.
isrISR3D::Run NewOutputs(const isrISR3D::Run& run, const vtkISRScene& scene)
{
  std::set<std::int64_t> converted;
  for (const auto& step : scene.TimeSteps)
    converted.insert(step.Index);
  isrISR3D::Run added{ run.Folder, run.BaseName, {}, {} };
  for (std::size_t k = 0; k < run.Iterations.size(); ++k)
    if (!converted.count(run.Iterations[k]))
    {
      added.Iterations.push_back(run.Iterations[k]);
      added.Files.push_back(run.Files[k]);
    }
  return added;
}

/// The names of the elements of `scene` that carry attribute `a`.
std::set<std::string> Carriers(const vtkISRScene& scene, int a)
{
  std::set<std::string> names;
  for (int e = 0; e < static_cast<int>(scene.Elements.size()); ++e)
    if (scene.ElementHasAttribute(e, a))
      names.insert(scene.Elements[e].Name);
  return names;
}

/// The attributes of the old steps and the added ones: ranges joined, carriers the union, in
/// name order (as a conversion of every output lists them). An element of both must carry the
/// same attributes in both: a run's scalars are the same at every output.
std::vector<vtkISRScene::Attribute> JoinAttributes(
  const vtkISRScene& old, const vtkISRScene& added, const vtkISRScene& merged, const std::string& folder)
{
  std::set<std::string> names;
  for (const vtkISRScene* scene : { &old, &added })
    for (const auto& attribute : scene->Attributes)
      names.insert(attribute.Name);
  std::vector<vtkISRScene::Attribute> joined;
  for (const std::string& name : names)
  {
    const int a = old.FindAttribute(name), b = added.FindAttribute(name);
    vtkISRScene::Attribute attribute = a >= 0 ? old.Attributes[a] : added.Attributes[b];
    std::set<std::string> carriers = a >= 0 ? Carriers(old, a) : std::set<std::string>{};
    const std::set<std::string> addedCarriers = b >= 0 ? Carriers(added, b) : std::set<std::string>{};
    for (const auto& element : added.Elements)
      if (old.FindElement(element.Name) >= 0 &&
          carriers.count(element.Name) != addedCarriers.count(element.Name))
        throw std::runtime_error(
          folder + ": element \"" + element.Name + "\" has attribute \"" + name + "\" " +
          (carriers.count(element.Name) ? "in the converted outputs but not in the new ones"
                                        : "in the new outputs but not in the converted ones") +
          ": convert the run into a new folder");
    if (a >= 0 && b >= 0)
    {
      const auto& more = added.Attributes[b];
      attribute.Range = { { std::min(attribute.Range[0], more.Range[0]),
        std::max(attribute.Range[1], more.Range[1]) } };
      attribute.HasRange = attribute.HasRange || more.HasRange;
      if (more.SmallestPositive > 0)
        attribute.SmallestPositive = attribute.SmallestPositive > 0
                                       ? std::min(attribute.SmallestPositive, more.SmallestPositive)
                                       : more.SmallestPositive;
    }
    carriers.insert(addedCarriers.begin(), addedCarriers.end());
    attribute.Elements.clear();
    for (const auto& element : merged.Elements)
      if (carriers.count(element.Name))
        attribute.Elements.push_back(element.Name);
    if (attribute.Elements.size() == merged.Elements.size())
      attribute.Elements.clear();
    joined.push_back(attribute);
  }
  return joined;
}

/// The scene of the old steps (files in the destination) and the added ones (files staged):
/// elements of both in type order, steps in iteration order, attributes joined. Where an
/// element of one is absent from the other's steps, empty meshes are staged; limits come from
/// the old scene's cache and the staged files' headers.
vtkISRScene MergeSteps(
  const vtkISRScene& old, const vtkISRScene& added, const std::string& stagingPath, const std::string& folder)
{
  vtkISRScene merged = old;
  for (const auto& element : added.Elements)
    if (old.FindElement(element.Name) < 0)
      merged.Elements.push_back(element);
  std::stable_sort(merged.Elements.begin(), merged.Elements.end(),
    [](const auto& a, const auto& b) { return ElementRank(a.Name) < ElementRank(b.Name); });
  merged.TimeSteps.insert(merged.TimeSteps.end(), added.TimeSteps.begin(), added.TimeSteps.end());
  std::sort(merged.TimeSteps.begin(), merged.TimeSteps.end(),
    [](const auto& a, const auto& b) { return a.Index < b.Index; });
  std::map<std::int64_t, int> oldStep; // iteration -> the old scene's step
  for (int t = 0; t < static_cast<int>(old.TimeSteps.size()); ++t)
    oldStep[old.TimeSteps[t].Index] = t;
  merged.Attributes = JoinAttributes(old, added, merged, folder);

  vtkISRScene staged = merged;
  staged.Directory = stagingPath;
  for (int e = 0; e < static_cast<int>(merged.Elements.size()); ++e)
  {
    const std::string& name = merged.Elements[e].Name;
    const bool inOld = old.FindElement(name) >= 0, inAdded = added.FindElement(name) >= 0;
    const vtkISRScene& from = inOld ? old : added; // both: the same attributes (JoinAttributes)
    std::vector<std::string> attributes;
    for (int a = 0; a < static_cast<int>(from.Attributes.size()); ++a)
      if (from.ElementHasAttribute(from.FindElement(name), a))
        attributes.push_back(from.Attributes[a].Name);
    for (int t = 0; t < static_cast<int>(merged.TimeSteps.size()); ++t)
    {
      const bool stepIsOld = oldStep.count(merged.TimeSteps[t].Index) > 0;
      if (stepIsOld ? inOld : inAdded)
        continue; // the element has a mesh there
      for (int v = 0; v < static_cast<int>(merged.Variants.size()); ++v)
        WriteEmptyMesh(staged, name, attributes, v, t);
    }
  }
  merged.ResetLimits();
  for (int v = 0; v < static_cast<int>(merged.Variants.size()); ++v)
    for (int e = 0; e < static_cast<int>(merged.Elements.size()); ++e)
      for (int t = 0; t < static_cast<int>(merged.TimeSteps.size()); ++t)
      {
        const int oe = old.FindElement(merged.Elements[e].Name);
        const auto ot = oldStep.find(merged.TimeSteps[t].Index);
        if (oe >= 0 && ot != oldStep.end() && old.HasCachedLimits())
        {
          merged.SetLimits(v, e, t, old.GetLimits(v, oe, ot->second));
          continue;
        }
        const std::string path =
          oe >= 0 && ot != oldStep.end() ? old.MeshPath(v, oe, ot->second) : staged.MeshPath(v, e, t);
        const vtkISRBinFormat::Header header = vtkISRBinFile::ReadHeader(path);
        vtkISRScene::Limits limits;
        std::copy(header.Bounds, header.Bounds + 6, limits.Bounds.begin());
        limits.Vertices = header.VertexCount;
        limits.Triangles = header.TriangleCount;
        merged.SetLimits(v, e, t, limits);
      }
  return merged;
}

/// Adds the outputs of a run that its scene (converted before, with its record) lacks, made as
/// the first ones were; nothing is written when there are none. Outputs that failed before are
/// tried again. The old steps' files are left as they are: a viewer showing them is undisturbed
/// until the new scene file replaces the old one, last.
int AddNewOutputs(const ConvertArguments& given, const isrISR3D::Run& run, const std::string& scenePath)
{
  const std::string recordPath = (fs::path(given.Output) / isrISR3D::ConversionRecord::FileName).string();
  if (!fs::exists(recordPath))
    throw std::runtime_error(scenePath + ": not a converted ISR3D run (no " +
                             isrISR3D::ConversionRecord::FileName +
                             " beside it): convert the run into a folder of its own");
  const isrISR3D::ConversionRecord record = isrISR3D::ConversionRecord::Load(recordPath);
  if (record.BaseName != run.BaseName)
    throw std::runtime_error(scenePath + ": holds ISR3D run \"" + record.BaseName + "\", not \"" +
                             run.BaseName + "\": convert this run into a folder of its own");
  if (record.Checkpoints != run.Checkpoints)
    throw std::runtime_error(
      scenePath + ": was converted from the run's " +
      (record.Checkpoints ? "checkpoints (.dat)" : "outputs (.vtp)") + ", these are its " +
      (run.Checkpoints ? "checkpoints" : "outputs") +
      ": give the same kind of file (the folder's .dat files, or a folder of their own)");
  const ConvertArguments args = KeptArguments(given, record, recordPath);
  const vtkISRScene old = vtkISRScene::Load(scenePath);
  if (old.Variants != isrISR3D::Variants())
    throw std::runtime_error(scenePath + ": its variants are not those of a converted ISR3D run");
  const isrISR3D::Run added = NewOutputs(run, old);
  if (added.Files.empty())
  {
    std::cerr << "isr convert: ISR3D run \"" << run.BaseName << "\": no new outputs (" << old.TimeSteps.size()
              << " converted, iterations " << old.TimeSteps.front().Index << " to "
              << old.TimeSteps.back().Index << ")\n";
    std::cout << scenePath << "\n";
    return 0;
  }
  std::cerr << "isr convert: ISR3D run \"" << run.BaseName << "\": " << added.Files.size()
            << " new outputs, iterations " << added.Iterations.front() << " to " << added.Iterations.back()
            << ", beside " << old.TimeSteps.size()
            << " converted; smc.dt = " << FormatNumber(record.TimeStepHours) << " h (" << recordPath << ")\n";
  isrISR3D::SurfaceOptions options = args.Agents;
  options.Import = isrConvertCommon::ImportOptionsFromArguments(args);
  options.CutY = record.CutY;
  options.Lumen = record.Lumen;
  std::vector<double> times;
  for (const std::int64_t iteration : added.Iterations)
    times.push_back(static_cast<double>(iteration) * record.TimeStepHours);
  vtkISRScene scene = isrConvertCommon::MakeScene(args, {}, times);
  scene.Variants = old.Variants;
  scene.MeshPattern = old.MeshPattern;
  scene.ProxyPattern = old.ProxyPattern;
  for (std::size_t t = 0; t < times.size(); ++t)
    scene.TimeSteps[t].Index = added.Iterations[t];
  vtkISRStagingFolder staging(args.Output);
  const std::size_t leftOut = StageOutputs(scene, added, args, options, staging);
  vtkISRScene merged = MergeSteps(old, scene, staging.GetPath(), run.Folder);
  if (given.Given.count("--name"))
    merged.Name = given.Name;
  isrConvertCommon::ApplyUnits(merged, args.Units);
  merged.Validate();
  merged.Save((fs::path(staging.GetPath()) / "scene.isr").string());
  staging.Commit("scene.isr");
  std::cout << scenePath << "\n";
  return leftOut == 0 ? 0 : 1;
}
}

int isrConvertCommon::ConvertRun(const ConvertArguments& args, const isrISR3D::Run& run)
{
  const std::string scenePath = (fs::path(args.Output) / "scene.isr").string();
  return fs::exists(scenePath) ? AddNewOutputs(args, run, scenePath) : ConvertNewRun(args, run, scenePath);
}
