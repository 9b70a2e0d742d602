#include "isrBench.h"

#include "vtkISRDemoScene.h"
#include "vtkISRScene.h"

#include "isrArguments.h"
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
  const isrArguments args(argc, argv, { "size", "repeats", "workdir", "images", "changes", "view", "pool" },
    { "json", "keep", "help" });
  static const std::map<std::string, int (*)(const isrBenchContext&)> suites = { { "read", &isrBenchRead },
    { "cache", &isrBenchCache }, { "ssao", &isrBenchSSAO }, { "shadowcube", &isrBenchShadowCube },
    { "cutoff", &isrBenchCutoff }, { "soak", &isrBenchSoak }, { "paraview", &isrBenchParaView },
    { "scrub", &isrBenchScrub }, { "convert", &isrBenchConvert } };
  if (args.Flag("help") || args.Positional.size() != 1 || !suites.count(args.Positional[0]))
  {
    std::cerr << "usage: isr bench SUITE [--json] [--size small|medium|large] [--repeats N] [--workdir DIR] "
                 "[--keep] [--changes N] [--view app|axis] [--pool on|off]\n"
                 "suites:";
    for (const auto& suite : suites)
      std::cerr << " " << suite.first;
    std::cerr << "\n";
    return args.Flag("help") ? 0 : 2;
  }
  isrBenchContext context;
  context.Json = args.Flag("json");
  context.Size = args.Get("size");
  context.ImageDirectory = args.Get("images"); // empty: each suite's own default
  context.View = args.Has("view") ? args.Get("view") : "app";
  const std::string pool = args.Has("pool") ? args.Get("pool") : "on";
  if (pool != "on" && pool != "off")
    throw std::runtime_error("--pool: \"" + pool + "\" is not on or off");
  context.Pool = pool == "on";
  if (context.View != "app" && context.View != "axis")
    throw std::runtime_error("--view: \"" + context.View + "\" is not app or axis");
  context.Repeats = static_cast<int>(args.GetInteger("repeats", 5, 1, 1000));
  context.Changes = static_cast<int>(args.GetInteger("changes", 0, 1, 10000000));
  namespace fs = std::filesystem;
  const bool ownDirectory = !args.Has("workdir");
  if (ownDirectory)
  {
    std::string pattern = (fs::temp_directory_path() / "isr-bench-XXXXXX").string();
    if (!::mkdtemp(pattern.data()))
      throw std::runtime_error("cannot create a scratch directory in " + fs::temp_directory_path().string());
    context.WorkDirectory = pattern;
  }
  else
  {
    context.WorkDirectory = args.Get("workdir");
    fs::create_directories(context.WorkDirectory);
  }
  int result = 1;
  try
  {
    result = suites.at(args.Positional[0])(context);
  }
  catch (...)
  {
    if (ownDirectory && !args.Flag("keep"))
      fs::remove_all(context.WorkDirectory);
    throw;
  }
  if (ownDirectory && !args.Flag("keep"))
    fs::remove_all(context.WorkDirectory);
  return result;
}
