#include "isrArguments.h"
#include "isrCommands.h"
#include "isrProgress.h"

#include "vtkISRDemoScene.h"

#include <chrono>
#include <iostream>

int isrDemo(int argc, char** argv)
{
  const isrArguments args(argc, argv, { "timesteps", "size", "seed", "threads" }, { "no-proxies", "help" });
  if (args.Flag("help") || args.Positional.size() != 1)
  {
    std::cerr << "usage: isr demo OUTDIR [--timesteps N] [--size small|medium|large] [--seed S] "
                 "[--threads T] [--no-proxies]\n";
    return args.Flag("help") ? 0 : 2;
  }
  vtkISRDemoScene::Options options;
  options.TimeSteps = static_cast<int>(args.GetInteger("timesteps", 20, 1, 100000));
  options.Seed = static_cast<std::uint64_t>(args.GetInteger("seed", 1, 0, (1LL << 62)));
  options.Threads = static_cast<int>(args.GetInteger("threads", 0, 0, 256));
  options.Proxies = !args.Flag("no-proxies");
  const std::string size = args.Get("size", "small");
  if (!vtkISRDemoScene::ParseSize(size, options.MeshSize))
  {
    std::cerr << "isr demo: --size: \"" << size << "\" is not small, medium or large\n";
    return 2;
  }
  isrProgress progress("isr demo");
  options.Progress = [&](double f) { progress(f); };
  const auto start = std::chrono::steady_clock::now();
  const std::string scene = vtkISRDemoScene::Generate(args.Positional[0], options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << scene << "\n";
  std::cerr << "isr demo: " << options.TimeSteps << " time steps (" << size << ") in " << seconds << " s\n";
  return 0;
}
