#include "isrCommandLine.h"
#include "isrCommands.h"

#include "vtkISRScene.h"
#include "vtkISRSceneVerify.h"

#include <iostream>

int isrVerify(int argc, char** argv)
{
  CLI::App app("Checks every file of a scene; exits 1 with the list of problems.", "isr verify");
  std::string path;
  int threads = 2;
  vtkISRScene::LoadOptions options;
  app.add_option("SCENE", path, "the scene file (.isr)")->required();
  app.add_option("--threads", threads, "files checked at once")
    ->check(CLI::Range(1, 64))
    ->capture_default_str();
  app.add_flag(
    "--allow-outside-paths", options.AllowOutsidePaths, "accept file patterns that leave the scene's folder");
  if (const int exit = isrParse(app, argc, argv); exit >= 0)
    return exit;
  const vtkISRScene scene = vtkISRScene::Load(path, options);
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
