// isr probe: a point's attribute at every time step, as CSV (vtkISRPointHistory).
#include "isrCommandLine.h"
#include "isrCommands.h"
#include "isrSceneArguments.h"

#include "vtkISRCache.h"
#include "vtkISRCsv.h"
#include "vtkISRPointHistory.h"
#include "vtkISRScene.h"

#include <cmath>
#include <cstdio>
#include <iostream>

namespace
{
struct ProbeArguments
{
  std::string Scene;
  std::string Point;
  std::string Variant;
  std::vector<std::string> Elements;
  std::string Attribute;
};

vtkISRPointHistory::Query MakeQuery(const vtkISRScene& scene, const ProbeArguments& args)
{
  vtkISRPointHistory::Query query;
  query.PrefetchAhead = true; // its own cache
  query.Point = isrSceneArguments::ParseTriple(args.Point, "--point");
  if (!args.Variant.empty())
    query.Variant = isrSceneArguments::Find(args.Scene, scene.Variants, args.Variant, "variant");
  if (!args.Attribute.empty())
    query.Attribute = isrSceneArguments::Find(
      args.Scene, isrSceneArguments::AttributeNames(scene), args.Attribute, "attribute");
  for (const auto& name : isrSplitLists(args.Elements))
    query.Elements.push_back(
      isrSceneArguments::Find(args.Scene, isrSceneArguments::ElementNames(scene), name, "element"));
  if (query.Elements.empty())
    query.Elements = vtkISRPointHistory::ElementsWith(scene, query.Attribute);
  if (query.Elements.empty())
    throw std::runtime_error(args.Scene + ": no element has the attribute \"" + args.Attribute + "\"");
  return query;
}
}

int isrProbe(int argc, char** argv)
{
  ProbeArguments args;
  CLI::App app("The attribute on the surface nearest a point at every time step, as CSV: the time step's "
               "index and time, the element and the point of it nearest the given one, the distance and "
               "the attribute's value there (interpolated on the triangle, as drawn)",
    "isr probe");
  app.add_option("SCENE", args.Scene, "the scene file or its folder")->required();
  app.add_option("--point", args.Point, "the point X,Y,Z, in the scene's length unit")->required();
  app.add_option("--variant", args.Variant, "the variant (default: the scene's first)");
  app
    .add_option("--element", args.Elements,
      "the elements looked at (NAME[,NAME...], repeatable; default: "
      "those that have the attribute, or all)")
    ->take_all();
  app.add_option("--attribute", args.Attribute, "the attribute (default: none, positions only)");
  if (const int code = isrParse(app, argc, argv); code >= 0)
    return code;

  const vtkISRScene scene = vtkISRScene::Load(args.Scene);
  const vtkISRPointHistory::Query query = MakeQuery(scene, args);
  vtkISRCache cache;
  std::vector<std::string> errors;
  const auto rows = vtkISRPointHistory::Compute(cache, scene, query, errors);
  std::cout << "index,time,element,x,y,z,distance";
  if (query.Attribute >= 0)
    std::cout << "," << vtkISRCsv::Text(scene.Attributes[query.Attribute].Name);
  std::cout << "\n";
  for (const auto& row : rows)
  {
    const auto& step = scene.TimeSteps[row.TimeStep];
    std::cout << step.Index << "," << vtkISRCsv::Cell(step.Time) << ",";
    if (row.Found)
      std::cout << vtkISRCsv::Text(scene.Elements[row.Element].Name) << ","
                << vtkISRCsv::Cell(row.Sample.Position[0]) << "," << vtkISRCsv::Cell(row.Sample.Position[1])
                << "," << vtkISRCsv::Cell(row.Sample.Position[2]) << ","
                << vtkISRCsv::Cell(row.Sample.Distance);
    else
      std::cout << ",,,,";
    if (query.Attribute >= 0)
      std::cout << "," << vtkISRCsv::Cell(row.Value);
    std::cout << "\n";
  }
  for (const auto& error : errors)
    std::cerr << "isr probe: " << error << "\n";
  return errors.empty() ? 0 : 1;
}
