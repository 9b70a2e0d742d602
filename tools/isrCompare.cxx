// isr compare: what changed between two runs (or two variants), a row a common time step
// (vtkISRStepPairing, vtkISRRunDifference).
#include "isrCommandLine.h"
#include "isrCommands.h"
#include "isrDifferenceScene.h"
#include "isrSceneArguments.h"

#include "vtkISRBinFile.h"
#include "vtkISRCache.h"
#include "vtkISRCsv.h"
#include "vtkISRElementFiles.h"
#include "vtkISRPointHistory.h"
#include "vtkISRRunDifference.h"
#include "vtkISRScene.h"
#include "vtkISRStepPairing.h"

#include <iostream>

namespace
{
struct CompareArguments
{
  std::string A, B;
  std::string Element;
  std::string Attribute;
  std::string VariantA, VariantB;
  std::string Scene; ///< --scene OUT: the difference scene's folder
};

struct Run
{
  std::string Path;
  vtkISRScene Scene;
  int Variant = 0;
  int Element = -1;
  int Attribute = -1;
};

Run OpenRun(const std::string& path, const std::string& variant, const CompareArguments& args)
{
  Run run;
  run.Path = path;
  run.Scene = vtkISRScene::Load(path);
  if (!variant.empty())
    run.Variant = isrSceneArguments::Find(path, run.Scene.Variants, variant, "variant");
  run.Element =
    isrSceneArguments::Find(path, isrSceneArguments::ElementNames(run.Scene), args.Element, "element");
  if (!args.Attribute.empty())
  {
    run.Attribute = isrSceneArguments::Find(
      path, isrSceneArguments::AttributeNames(run.Scene), args.Attribute, "attribute");
    if (!run.Scene.ElementHasAttribute(run.Element, run.Attribute))
      throw std::runtime_error(
        path + ": the element \"" + args.Element + "\" has no attribute \"" + args.Attribute + "\"");
  }
  return run;
}

vtkISRElementFiles PinStep(vtkISRCache& cache, const Run& run, int step, std::vector<std::string>& errors)
{
  vtkISRElementFiles::Selection selection;
  selection.Variant = run.Variant;
  selection.Element = run.Element;
  selection.TimeStep = step;
  if (run.Attribute >= 0)
    selection.Attributes = { run.Attribute };
  return vtkISRElementFiles::Pin(cache, run.Scene, selection, vtkISRElementFiles::Mode::Load, errors);
}

/// Whether the run's attribute file fits its mesh (else an error names it: no value is read past
/// its end).
bool AttributeFits(
  const Run& run, int step, const vtkISRElementFiles& files, std::vector<std::string>& errors)
{
  if (files.GetAttributeFiles().empty())
    return false;
  const auto values = files.GetAttributeFiles()[0]->GetVertexCount(),
             vertices = files.GetMesh()->GetVertexCount();
  if (values == vertices)
    return true;
  errors.push_back(vtkISRPointHistory::CountProblem(
    run.Scene, run.Variant, run.Element, step, run.Attribute, values, vertices));
  return false;
}

/// One common time's differences on A's surface, one a vertex of A; false (with an error) when
/// a file is missing or does not fit, or B's element has nothing there to compare with.
bool CompareStep(vtkISRCache& cache, const Run& a, const Run& b, const vtkISRStepPairing::StepPair& pair,
  std::vector<std::string>& errors, std::vector<float>& values, bool& sameMesh)
{
  const auto filesA = PinStep(cache, a, pair.StepA, errors);
  const auto filesB = PinStep(cache, b, pair.StepB, errors);
  const bool attribute = a.Attribute >= 0;
  if (!filesA || !filesB ||
      (attribute &&
        (!AttributeFits(a, pair.StepA, filesA, errors) || !AttributeFits(b, pair.StepB, filesB, errors))))
    return false;
  if (filesB.GetMesh()->GetTriangleCount() == 0 && filesA.GetMesh()->GetVertexCount() > 0)
  {
    errors.push_back(b.Scene.MeshPath(b.Variant, b.Element, pair.StepB) +
                     ": no triangles to compare with at t = " + vtkISRCsv::Cell(pair.Time));
    return false;
  }
  sameMesh = vtkISRRunDifference::SameTopology(*filesA.GetMesh(), *filesB.GetMesh());
  values = attribute
             ? vtkISRRunDifference::Attribute(*filesA.GetMesh(), filesA.GetAttributeFiles()[0]->GetValues(),
                 filesB.GetMesh(), filesB.GetAttributeFiles()[0]->GetValues())
             : vtkISRRunDifference::SignedDistance(*filesA.GetMesh(), filesB.GetMesh());
  return true;
}

std::string Index(const vtkISRScene& scene, int step)
{
  return step >= 0 ? vtkISRCsv::Cell(static_cast<double>(scene.TimeSteps[step].Index)) : "";
}
}

int isrCompare(int argc, char** argv)
{
  CompareArguments args;
  CLI::App app("What changed between run A and run B, at every time of either, as CSV: on A's surface of "
               "the element, the signed distance of B's surface (positive along A's normals) or, with "
               "--attribute, B's value minus A's (the same mesh: per vertex; else at B's surface nearest "
               "each vertex of A); each run shows its step nearest the time",
    "isr compare");
  app.add_option("A", args.A, "run A: a scene file or its folder")->required();
  app.add_option("B", args.B, "run B (the same scene for two of its variants)")->required();
  app.add_option("--element", args.Element, "the element compared")->required();
  app.add_option("--attribute", args.Attribute, "compare this attribute (default: the geometry)");
  app.add_option("--variant", args.VariantA, "A's variant (default: its first)");
  app.add_option("--variant-b", args.VariantB, "B's variant (default: --variant, else its first)");
  app.add_option("--scene", args.Scene,
    "also write a scene of A at the common times with the difference as an attribute of the element "
    "(distance_from_b, or ATTRIBUTE_difference; its range symmetric about 0) into this new folder");
  if (const int code = isrParse(app, argc, argv); code >= 0)
    return code;

  const Run a = OpenRun(args.A, args.VariantA, args);
  const Run b = OpenRun(args.B, args.VariantB.empty() ? args.VariantA : args.VariantB, args);
  const auto pairs = vtkISRStepPairing::Align(a.Scene.GetTimes(), b.Scene.GetTimes());
  isrDifferenceScene scene(a.Scene, a.Variant, a.Element, a.Attribute);
  if (!args.Scene.empty())
    scene.Begin(args.Scene, pairs);
  vtkISRCache cache;
  std::vector<std::string> errors;
  std::cout
    << "time,index_a,index_b,at_time_a,at_time_b,same_mesh,vertices,mean,minimum,maximum,mean_magnitude\n";
  for (std::size_t k = 0; k < pairs.size(); ++k)
  {
    const auto& pair = pairs[k];
    std::vector<float> values;
    bool sameMesh = false;
    const std::size_t problems = errors.size();
    const bool compared =
      pair.StepA >= 0 && pair.StepB >= 0 && CompareStep(cache, a, b, pair, errors, values, sameMesh);
    if (!compared && errors.size() == problems)
      errors.push_back("t = " + vtkISRCsv::Cell(pair.Time) + ": nothing to compare there");
    const auto summary = vtkISRRunDifference::Summarize(values);
    std::cout << vtkISRCsv::Cell(pair.Time) << "," << Index(a.Scene, pair.StepA) << ","
              << Index(b.Scene, pair.StepB) << "," << pair.AtTimeA << "," << pair.AtTimeB << ","
              << (compared ? (sameMesh ? "1" : "0") : "") << "," << summary.Count << ","
              << vtkISRCsv::Cell(summary.Mean) << "," << vtkISRCsv::Cell(summary.Minimum) << ","
              << vtkISRCsv::Cell(summary.Maximum) << "," << vtkISRCsv::Cell(summary.MeanMagnitude) << "\n";
    if (!args.Scene.empty() && compared)
      scene.AddStep(static_cast<int>(k), pair.StepA, values);
  }
  if (!args.Scene.empty() && errors.empty())
    scene.Commit();
  else if (!args.Scene.empty())
    errors.push_back(args.Scene + ": not written (a step could not be compared)");
  for (const auto& error : errors)
    std::cerr << "isr compare: " << error << "\n";
  return errors.empty() ? 0 : 1;
}
