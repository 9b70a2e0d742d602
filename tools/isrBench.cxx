#include "isrBench.h"

#include "vtkISRDemoScene.h"
#include "vtkISRScene.h"

#include "isrCommandLine.h"
#include "isrCommands.h"

#include "vtkISRJson.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <unistd.h>

void isrBenchContext::Report(
  const std::string& suite, const std::string& metric, double value, const std::string& unit) const
{
  if (this->Json)
  {
    vtkISRJson line = vtkISRJson::MakeObject();
    line.Set("suite", suite);
    line.Set("metric", metric);
    line.Set("value", value);
    line.Set("unit", unit);
    std::cout << line.DumpCompact() << std::endl;
  }
  else
  {
    std::cout << std::left << std::setw(12) << suite << std::setw(28) << metric << std::right << std::setw(14)
              << std::setprecision(4) << value << " " << unit << std::endl;
  }
}

double isrMedian(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

double isrMedianMs(int repeats, const std::function<void()>& run)
{
  run();
  std::vector<double> times;
  for (int i = 0; i < std::max(1, repeats); ++i)
  {
    const auto start = std::chrono::steady_clock::now();
    run();
    times.push_back(
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return isrMedian(times);
}

std::string isrBenchDemo(const isrBenchContext& context, int steps, const char* fallbackSize, bool proxies)
{
  vtkISRDemoScene::Options options;
  options.TimeSteps = steps;
  options.Proxies = proxies;
  const std::string size = context.Size.empty() ? fallbackSize : context.Size;
  if (!vtkISRDemoScene::ParseSize(size, options.MeshSize))
    throw std::runtime_error("--size: \"" + size + "\" is not small, medium or large");
  return vtkISRDemoScene::Generate(context.WorkDirectory + "/demo", options);
}

double isrBenchStepBytes(const vtkISRScene& scene, int variant, int step)
{
  double bytes = 0;
  for (int e = 0; e < static_cast<int>(scene.Elements.size()); ++e)
  {
    const auto& l = scene.GetLimits(variant, e, step);
    bytes += 256 + 12.0 * l.Triangles + 24.0 * l.Vertices;
    for (int a = 0; a < static_cast<int>(scene.Attributes.size()); ++a)
      if (scene.ElementHasAttribute(e, a))
        bytes += 256 + 4.0 * l.Vertices;
  }
  return bytes;
}

int isrBench(int argc, char** argv)
{
  static const std::map<std::string, int (*)(const isrBenchContext&)> suites = { { "read", &isrBenchRead },
    { "cache", &isrBenchCache }, { "ao", &isrBenchAO }, { "ssao", &isrBenchSSAO },
    { "shadowcube", &isrBenchShadowCube }, { "cutoff", &isrBenchCutoff }, { "soak", &isrBenchSoak },
    { "paraview", &isrBenchParaView }, { "export", &isrBenchExport }, { "probe", &isrBenchProbe },
    { "scrub", &isrBenchScrub }, { "convert", &isrBenchConvert }, { "isr3d", &isrBenchISR3D },
    { "agents", &isrBenchAgents }, { "clip", &isrBenchClip } };
  std::vector<std::string> names;
  for (const auto& suite : suites)
    names.push_back(suite.first);
  CLI::App app("Runs a benchmark suite: figures as a table, or JSON lines {suite, metric, value, unit} "
               "(docs/performance.md says what each suite measures).",
    "isr bench");
  isrBenchContext context;
  std::string suite, pool = "on", workdir;
  bool keep = false;
  app.add_option("SUITE", suite, "the suite")->required()->check(CLI::IsMember(names));
  app.add_flag("--json", context.Json, "JSON lines instead of a table");
  app.add_option("--size", context.Size, "the demo scene's size (default: the suite's)")
    ->check(CLI::IsMember({ "small", "medium", "large" }));
  app.add_option("--repeats", context.Repeats, "repetitions per figure (medians)")
    ->check(CLI::Range(1, 1000))
    ->capture_default_str();
  app.add_option("--changes", context.Changes, "soak: the number of random changes (default: the suite's)")
    ->check(CLI::Range(1, 10000000));
  app.add_option("--view", context.View, "cutoff: isr-viewer's first view or VTK's ResetCamera")
    ->check(CLI::IsMember({ "app", "axis" }))
    ->capture_default_str();
  app.add_option("--pool", pool, "soak: the GPU residency pool")
    ->check(CLI::IsMember({ "on", "off" }))
    ->capture_default_str();
  app.add_option("--images", context.ImageDirectory, "where suites that take screenshots write them");
  app.add_option(
    "--workdir", workdir, "scratch folder (default: a new one in the temporary folder, removed after)");
  app.add_flag("--keep", keep, "keep the scratch folder");
  if (const int exit = isrParse(app, argc, argv); exit >= 0)
    return exit;
  context.Pool = pool == "on";
  namespace fs = std::filesystem;
  const bool ownDirectory = workdir.empty();
  if (ownDirectory)
  {
    std::string pattern = (fs::temp_directory_path() / "isr-bench-XXXXXX").string();
    if (!::mkdtemp(pattern.data()))
      throw std::runtime_error("cannot create a scratch directory in " + fs::temp_directory_path().string());
    context.WorkDirectory = pattern;
  }
  else
  {
    context.WorkDirectory = workdir;
    fs::create_directories(context.WorkDirectory);
  }
  int result = 1;
  try
  {
    result = suites.at(suite)(context);
  }
  catch (...)
  {
    if (ownDirectory && !keep)
      fs::remove_all(context.WorkDirectory);
    throw;
  }
  if (ownDirectory && !keep)
    fs::remove_all(context.WorkDirectory);
  return result;
}
