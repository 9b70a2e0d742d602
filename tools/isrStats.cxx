// isr stats: the vessel's quantities per time step (vtkISRVesselQuantities), as CSV or a table.
#include "isrCommandLine.h"
#include "isrCommands.h"
#include "isrSceneArguments.h"

#include "vtkISRCache.h"
#include "vtkISRCsv.h"
#include "vtkISRQuantitiesTable.h"
#include "vtkISRScene.h"
#include "vtkISRVesselQuantities.h"

#include "vtkTable.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

namespace
{
struct StatsArguments
{
  std::string Scene;
  std::string Variant;
  std::vector<std::string> Attributes;
  std::string Axis;
  int Sections = vtkISRVesselQuantities::Query().Sections;
  bool Csv = false;
  std::string Profile;
};

void WriteTable(std::ostream& out, const vtkISRScene& scene, const vtkISRVesselQuantities::Result& result)
{
  const std::string length = scene.LengthUnit.empty() ? "" : " " + scene.LengthUnit;
  out << "axis " << vtkISRCsv::Cell(result.Axis[0]) << "," << vtkISRCsv::Cell(result.Axis[1]) << ","
      << vtkISRCsv::Cell(result.Axis[2]) << " (" << result.AxisSource << "); volumes in"
      << (length.empty() ? " length units" : length) << "^3, areas in"
      << (length.empty() ? " length units" : length) << "^2\n";
  char line[256];
  std::snprintf(line, sizeof(line), "%8s %12s %14s %12s %12s %12s %10s %14s\n", "index", "time", "lumen_vol",
    "min_area", "at", "ref_area", "stenosis%", "neointima_vol");
  out << line;
  for (const auto& step : result.Steps)
  {
    std::snprintf(line, sizeof(line), "%8lld %12.6g %14.6g %12.6g %12.6g %12.6g %10.3g %14.6g\n",
      static_cast<long long>(scene.TimeSteps[step.TimeStep].Index), scene.TimeSteps[step.TimeStep].Time,
      step.LumenVolume, step.MinimumArea, step.MinimumAreaPosition, step.ReferenceArea,
      step.AreaStenosisPercent, step.NeointimaVolume);
    out << line;
  }
}

void WriteProfile(
  const std::string& path, const vtkISRScene& scene, const vtkISRVesselQuantities::Result& result)
{
  std::ofstream out(path);
  if (!out)
    throw std::runtime_error(path + ": cannot be written");
  out << "index,time,position,area\n";
  for (const auto& step : result.Steps)
    for (const auto& section : step.Sections.List)
      out << scene.TimeSteps[step.TimeStep].Index << ","
          << vtkISRCsv::Cell(scene.TimeSteps[step.TimeStep].Time) << "," << vtkISRCsv::Cell(section.Position)
          << "," << vtkISRCsv::Cell(section.Area) << "\n";
  if (!out.flush())
    throw std::runtime_error(path + ": write failed");
}
}

int isrStats(int argc, char** argv)
{
  StatsArguments args;
  CLI::App app("The vessel's quantities at every time step: lumen volume, the narrowest cross-section and "
               "where it is along the axis, the reference area and percent area stenosis, the neointima "
               "volume, and each attribute's area-weighted mean and 5/50/95th percentiles per element "
               "(docs/quantities.md gives the rules)",
    "isr stats");
  app.add_option("SCENE", args.Scene, "the scene file or its folder")->required();
  app.add_option("--variant", args.Variant, "the variant (default: the scene's first)");
  app.add_option("--attribute", args.Attributes, "the attributes (NAME[,NAME...], repeatable; default: all)")
    ->take_all();
  app.add_option(
    "--axis", args.Axis, "the vessel's axis X,Y,Z (default: the scene's, else the lumen's principal axis)");
  app.add_option("--sections", args.Sections, "cross-sections along the lumen")
    ->check(CLI::Range(1, 100000))
    ->capture_default_str();
  app.add_flag(
    "--csv", args.Csv, "CSV on standard output, every quantity (default: a table of the vessel's)");
  app.add_option("--profile", args.Profile, "also write every section's position and area to this CSV file");
  if (const int code = isrParse(app, argc, argv); code >= 0)
    return code;

  const vtkISRScene scene = vtkISRScene::Load(args.Scene);
  vtkISRVesselQuantities::Query query;
  query.Sections = args.Sections;
  if (!args.Variant.empty())
    query.Variant = isrSceneArguments::Find(args.Scene, scene.Variants, args.Variant, "variant");
  if (!args.Axis.empty())
  {
    query.Axis = isrSceneArguments::ParseDirection(args.Axis, "--axis");
  }
  for (const auto& name : isrSplitLists(args.Attributes))
    query.Attributes.push_back(
      isrSceneArguments::Find(args.Scene, isrSceneArguments::AttributeNames(scene), name, "attribute"));
  std::vector<int> attributes = query.Attributes;
  if (attributes.empty())
    for (int a = 0; a < static_cast<int>(scene.Attributes.size()); ++a)
      attributes.push_back(a);

  vtkISRCache cache;
  std::vector<std::string> errors;
  vtkISRVesselQuantities::Result result;
  try
  {
    result = vtkISRVesselQuantities::Compute(cache, scene, query, errors);
  }
  catch (const std::exception& e)
  {
    throw std::runtime_error(args.Scene + ": " + e.what());
  }
  if (args.Csv)
    vtkISRQuantitiesTable::WriteCsv(std::cout, vtkISRQuantitiesTable::Make(scene, result, attributes));
  else
    WriteTable(std::cout, scene, result);
  if (!args.Profile.empty())
    WriteProfile(args.Profile, scene, result);
  for (const auto& error : errors)
    std::cerr << "isr stats: " << error << "\n";
  return errors.empty() ? 0 : 1;
}
