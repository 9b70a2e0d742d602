// `isr bench probe`: a pinned point's history through the cache (vtkISRPointHistory), cold (a new
// cache: every file read) and warm (the series resident, as in isr-viewer after playing it),
// against ParaView's Plot Selection Over Time (tools/paraview/isr_bench_probe.py).
#include "isrBench.h"

#include "vtkISRBinFile.h"
#include "vtkISRCache.h"
#include "vtkISRDemoScene.h"
#include "vtkISRPointHistory.h"
#include "vtkISRScene.h"

#include "vtkTimerLog.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace
{
struct Series
{
  std::string Scene;
  std::uint32_t Vertex = 0; ///< the lumen's vertex nearest the middle of its first step
  std::array<double, 3> Point{ {} };
  double ColdMs = 0.0, WarmMs = 0.0;
  double FirstValue = 0.0;
  std::size_t Steps = 0;
};

std::string MakeSeries(const std::string& directory, vtkISRDemoScene::Size size, int steps)
{
  vtkISRDemoScene::Options options;
  options.TimeSteps = steps;
  options.MeshSize = size;
  options.Proxies = false;
  return vtkISRDemoScene::Generate(directory, options);
}

/// The lumen's vertex nearest the middle of its first step's bounds, on its top side (y max).
void ChoosePoint(const vtkISRScene& scene, Series& series)
{
  const auto mesh = vtkISRBinFile::Open(scene.MeshPath(0, scene.FindElement("lumen"), 0));
  const double* b = mesh->GetHeader().Bounds;
  const double centre[3] = { 0.5 * (b[0] + b[1]), b[3], 0.5 * (b[4] + b[5]) };
  double best = std::numeric_limits<double>::infinity();
  for (std::uint64_t v = 0; v < mesh->GetVertexCount(); ++v)
  {
    const float* p = mesh->GetPositions() + 3 * v;
    const double d2 =
      std::pow(p[0] - centre[0], 2) + std::pow(p[1] - centre[1], 2) + std::pow(p[2] - centre[2], 2);
    if (d2 < best)
    {
      best = d2;
      series.Vertex = static_cast<std::uint32_t>(v);
      series.Point = { { p[0], p[1], p[2] } };
    }
  }
}

double Median(std::vector<double> values)
{
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

void Measure(Series& series, int repeats)
{
  const vtkISRScene scene = vtkISRScene::Load(series.Scene);
  ChoosePoint(scene, series);
  vtkISRPointHistory::Query query;
  query.Point = series.Point;
  query.Elements = { scene.FindElement("lumen") };
  query.Attribute = scene.FindAttribute("wss");
  query.PrefetchAhead = true; // a cache of its own, as isr probe
  std::vector<double> cold, warm;
  for (int r = 0; r < repeats; ++r)
  {
    vtkISRCache cache; // a quarter of the memory: the series stays resident for the warm run
    std::vector<std::string> errors;
    double start = vtkTimerLog::GetUniversalTime();
    const auto rows = vtkISRPointHistory::Compute(cache, scene, query, errors);
    cold.push_back(1000.0 * (vtkTimerLog::GetUniversalTime() - start));
    start = vtkTimerLog::GetUniversalTime();
    vtkISRPointHistory::Compute(cache, scene, query, errors);
    warm.push_back(1000.0 * (vtkTimerLog::GetUniversalTime() - start));
    if (!errors.empty())
      throw std::runtime_error(errors.front());
    series.Steps = rows.size();
    series.FirstValue = rows.front().Value;
  }
  series.ColdMs = Median(cold);
  series.WarmMs = Median(warm);
}

std::string Number(double value)
{
  char text[32];
  std::snprintf(text, sizeof(text), "%.9g", value);
  return text;
}
}

int isrBenchProbe(const isrBenchContext& context)
{
  const vtkISRDemoScene::Size size = context.Size == "small"   ? vtkISRDemoScene::Size::Small
                                     : context.Size == "large" ? vtkISRDemoScene::Size::Large
                                                               : vtkISRDemoScene::Size::Medium;
  Series demo, long200;
  demo.Scene = MakeSeries(context.WorkDirectory + "/demo", size, 20);
  long200.Scene = MakeSeries(context.WorkDirectory + "/long", vtkISRDemoScene::Size::Small, 200);
  std::vector<std::string> arguments;
  for (Series* series : { &demo, &long200 })
  {
    Measure(*series, context.Repeats);
    for (const std::string& value : { series->Scene, std::to_string(series->Vertex), Number(series->Point[0]),
           Number(series->Point[1]), Number(series->Point[2]), Number(series->ColdMs), Number(series->WarmMs),
           Number(series->FirstValue), std::to_string(series->Steps) })
      arguments.push_back(value);
  }
  return isrRunParaViewBenchScript(context, "isr_bench_probe.py", arguments);
}
