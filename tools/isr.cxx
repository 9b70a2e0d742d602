// The `isr` command line tool: demo scenes, conversion, inspection, verification, benchmarks.
#include "isrCommands.h"

#include "vtkISRErrorCollector.h"

#include <csignal>
#include <cstring>
#include <exception>
#include <iostream>

namespace
{
const char* Usage = R"(usage: isr COMMAND [ARGS]

commands:
  demo OUTDIR [--timesteps N] [--size small|medium|large] [--seed S] [--no-proxies] [--force]
      write a synthetic stented coronary artery scene (OUTDIR/scene.isr)
  convert INPUT... -o OUTDIR [--element NAME] [--variant NAME] [--unit NAME=UNIT] ...
      convert .vtp .vtu .vts .vtr .vtk .stl .ply .obj meshes and .pvd series into an ISR
      scene (isr convert --help lists every option)
  info FILE
      print a BIN header or a scene summary as JSON
  verify SCENE
      check every file of a scene; exit 1 with a list of problems
  bench SUITE [--json] [--size small|medium|large]
      run a benchmark suite (isr bench --help lists the suites)
  colormaps [--load FILE.json]... [--export-paraview PRESETS.json]
      list colormaps and scales; export them as ParaView colour presets
  probe SCENE --point X,Y,Z [--element E] [--attribute A]
      the attribute on the surface nearest a point at every time step, as CSV
  stats SCENE [--csv] [--attribute A] [--axis X,Y,Z]
      lumen volume, narrowest section, stenosis, neointima volume, attribute statistics per step
  compare A B --element E [--attribute A] [--variant V] [--variant-b V]
      what changed from run A to run B at each time (B's surface's distance, or B - A), as CSV

Run 'isr COMMAND --help' for the options of one command.
)";
}

int main(int argc, char** argv)
{
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))
  {
    std::cout << Usage;
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  // A file size limit (ulimit -f) makes a write fail with EFBIG, reported with the file's name
  // like a full disk, instead of killing the process with SIGXFSZ halfway through a scene.
  std::signal(SIGXFSZ, SIG_IGN);
  // VTK's errors reach the user inside the messages that name the file, one line each, not as
  // VTK's multi-line dumps.
  vtkISRErrorCollector::RouteOutputWindow();
  try
  {
    if (command == "demo")
      return isrDemo(argc - 2, argv + 2);
    if (command == "convert")
      return isrConvert(argc - 2, argv + 2);
    if (command == "info")
      return isrInfo(argc - 2, argv + 2);
    if (command == "verify")
      return isrVerify(argc - 2, argv + 2);
    if (command == "bench")
      return isrBench(argc - 2, argv + 2);
    if (command == "colormaps")
      return isrColormaps(argc - 2, argv + 2);
    if (command == "probe")
      return isrProbe(argc - 2, argv + 2);
    if (command == "stats")
      return isrStats(argc - 2, argv + 2);
    if (command == "compare")
      return isrCompare(argc - 2, argv + 2);
  }
  catch (const std::exception& e)
  {
    std::cerr << "isr " << command << ": " << e.what() << "\n";
    return 1;
  }
  std::cerr << "isr: unknown command '" << command << "'\n\n" << Usage;
  return 2;
}
