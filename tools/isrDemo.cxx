#include "isrCommandLine.h"
#include "isrCommands.h"
#include "isrISR3DRun.h"
#include "isrProgress.h"

#include "vtkISRDemoScene.h"
#include "vtkISRScene.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <set>

namespace fs = std::filesystem;

namespace
{
/// Every file a scene names (meshes, proxies, attributes) and the scene file itself.
std::set<fs::path> FilesOf(const vtkISRScene& scene, const fs::path& sceneFile)
{
  std::set<fs::path> files{ sceneFile.lexically_normal() };
  for (int v = 0; v < static_cast<int>(scene.Variants.size()); ++v)
    for (int e = 0; e < static_cast<int>(scene.Elements.size()); ++e)
      for (int t = 0; t < static_cast<int>(scene.TimeSteps.size()); ++t)
        for (const bool proxy : { false, true })
        {
          if (proxy && !scene.HasProxies())
            continue;
          const std::string mesh = proxy ? scene.ProxyPath(v, e, t) : scene.MeshPath(v, e, t);
          files.insert(fs::path(mesh).lexically_normal());
          for (int a = 0; a < static_cast<int>(scene.Attributes.size()); ++a)
            if (scene.ElementHasAttribute(e, a))
              files.insert(
                fs::path(vtkISRScene::AttributePath(mesh, scene.Attributes[a].Name)).lexically_normal());
        }
  return files;
}

/// Removes the files of the scene that was in the folder and the new one did not rewrite (a
/// longer series before, other sizes), and the folders that leaves empty; nothing else.
void RemoveStaleFiles(const std::set<fs::path>& before, const std::set<fs::path>& now, const fs::path& folder)
{
  std::set<fs::path> parents;
  for (const auto& file : before)
  {
    if (now.count(file))
      continue;
    std::error_code ignored;
    fs::remove(file, ignored);
    for (fs::path p = file.parent_path(); p != folder && p.has_relative_path(); p = p.parent_path())
      parents.insert(p);
  }
  for (auto it = parents.rbegin(); it != parents.rend(); ++it) // deepest first
  {
    std::error_code ignored;
    if (fs::is_directory(*it) && fs::is_empty(*it, ignored))
      fs::remove(*it, ignored);
  }
}
}

int isrDemo(int argc, char** argv)
{
  CLI::App app("Writes a synthetic stented coronary artery scene (OUTDIR/scene.isr). OUTDIR must be "
               "new or empty; --force replaces the scene in it, removing the files of the old scene "
               "that the new one does not have (other files stay).",
    "isr demo");
  std::string output, size = "small";
  vtkISRDemoScene::Options options;
  options.TimeSteps = 20;
  options.Threads = 0;
  long long seed = 1;
  bool noProxies = false, force = false;
  app.add_option("OUTDIR", output, "the folder to write")->required();
  app.add_option("--timesteps", options.TimeSteps, "time steps")
    ->check(CLI::Range(1, 100000))
    ->capture_default_str();
  app.add_option("--size", size, "mesh size")
    ->check(CLI::IsMember({ "small", "medium", "large" }))
    ->capture_default_str();
  app.add_option("--seed", seed, "the noise's seed (the same seed, the same scene)")
    ->check(CLI::Range(0LL, 1LL << 62))
    ->capture_default_str();
  app.add_option("--threads", options.Threads, "threads writing time steps (0: one per core)")
    ->check(CLI::Range(0, 256))
    ->capture_default_str();
  app.add_flag("--no-proxies", noProxies, "write no low-polygon proxies");
  app.add_flag("--force", force, "write into a folder that holds a scene or other files");
  bool isr3d = false;
  app.add_flag("--isr3d", isr3d,
    "write a synthetic ISR3D run instead (ISR3D's .vtp outputs and .ymmsl, for isr convert): "
    "--timesteps outputs, --size small, medium or large, --seed");
  bool checkpoints = false;
  app.add_flag("--checkpoints", checkpoints,
    "with --isr3d: also ISR3D's .dat checkpoints of the same agents (stage4.<base>_<iteration>.dat)");
  if (const int exit = isrParse(app, argc, argv); exit >= 0)
    return exit;
  options.Seed = static_cast<std::uint64_t>(seed);
  options.Proxies = !noProxies;
  vtkISRDemoScene::ParseSize(size, options.MeshSize);
  const fs::path folder = fs::path(output).lexically_normal();
  const fs::path sceneFile = folder / vtkISRDemoScene::SceneFileName();
  std::error_code error;
  if (fs::exists(folder) && !(fs::is_directory(folder) && fs::is_empty(folder, error)) && !force)
  {
    std::cerr << "isr demo: " << folder.string()
              << (fs::exists(sceneFile) ? " already holds a scene" : " is not an empty folder")
              << ": --force writes the demo there (replacing " << vtkISRDemoScene::SceneFileName()
              << " and the files it names), or choose a new folder\n";
    return 1;
  }
  if (isr3d)
  {
    isrISR3D::SyntheticRun run;
    run.Outputs = options.TimeSteps;
    run.Scale = size == "small" ? 1.0 : size == "medium" ? 2.0 : 4.0;
    run.Seed = options.Seed;
    run.Checkpoints = checkpoints;
    const std::uint64_t agents = isrISR3D::WriteSyntheticRun(folder.string(), run);
    std::cout << folder.string() << "\n";
    std::cerr << "isr demo: an ISR3D run of " << run.Outputs << " outputs, " << agents
              << " agents in the last\n";
    return 0;
  }
  std::set<fs::path> before;
  if (fs::is_regular_file(sceneFile))
  {
    try
    {
      before = FilesOf(vtkISRScene::Load(sceneFile.string()), sceneFile);
    }
    catch (const std::exception& e)
    {
      std::cerr << "isr demo: notice: the old scene cannot be read, its files stay: " << e.what() << "\n";
    }
  }
  isrProgress progress("isr demo");
  options.Progress = [&](double f) { progress(f); };
  const auto start = std::chrono::steady_clock::now();
  const std::string scene = vtkISRDemoScene::Generate(output, options);
  RemoveStaleFiles(before, FilesOf(vtkISRScene::Load(scene), sceneFile), folder);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << scene << "\n";
  std::cerr << "isr demo: " << options.TimeSteps << " time steps (" << size << ") in " << seconds << " s\n";
  return 0;
}
