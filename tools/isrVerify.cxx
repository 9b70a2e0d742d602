#include "isrArguments.h"
#include "isrCommands.h"

#include "vtkISRScene.h"
#include "vtkISRSceneVerify.h"

#include <iostream>

int isrVerify(int argc, char** argv)
{
  const isrArguments args(argc, argv, { "threads" }, { "help", "allow-outside-paths" });
  if (args.Flag("help") || args.Positional.size() != 1)
  {
    std::cerr << "usage: isr verify SCENE [--threads N] [--allow-outside-paths]\n";
    return args.Flag("help") ? 0 : 2;
  }
  vtkISRScene::LoadOptions options;
  options.AllowOutsidePaths = args.Flag("allow-outside-paths");
  const vtkISRScene scene = vtkISRScene::Load(args.Positional[0], options);
  const int threads = static_cast<int>(args.GetInteger("threads", 2, 1, 64));
  const vtkISRSceneVerify::Report report = vtkISRSceneVerify::Verify(scene, threads);
  // Problems are errors (stderr); the summary is the command's result (stdout).
  for (const auto& problem : report.Problems)
    std::cerr << problem << "\n";
  std::cout << "isr verify: " << report.FilesChecked << " files, " << report.BytesChecked
            << " bytes checked, " << report.Problems.size() << " problem"
            << (report.Problems.size() == 1 ? "" : "s") << "\n";
  if (!scene.HasCachedLimits())
    std::cerr << "isr verify: note: the scene has no cached limits (opening it reads every header)\n";
  return report.Problems.empty() ? 0 : 1;
}
