#include "isrArguments.h"
#include "isrCommands.h"

#include "vtkISRColorMaps.h"

#include <fstream>
#include <iostream>

int isrColormaps(int argc, char** argv)
{
  const isrArguments args(argc, argv, { "export-paraview" }, { "help" }, { "load" });
  if (args.Flag("help") || !args.Positional.empty())
  {
    std::cerr << "usage: isr colormaps [--load FILE.json]... [--export-paraview PRESETS.json]\n"
                 "  lists the colormaps and scales (built-in, the user directory, --load files);\n"
                 "  --export-paraview writes them as ParaView colour presets\n";
    return args.Flag("help") ? 0 : 2;
  }
  vtkISRColorMaps::Registry registry;
  std::vector<std::string> errors;
  registry.LoadDirectory(vtkISRColorMaps::Registry::UserDirectory(), errors);
  for (const auto& file : args.GetAll("load"))
    registry.LoadFile(file); // a file named on the command line must load
  for (const auto& error : errors)
    std::cerr << "isr colormaps: skipped: " << error << "\n";
  std::cout << "colormaps:";
  for (const auto& map : registry.GetColorMaps())
    std::cout << " " << map.Name;
  std::cout << "\nscales:";
  for (const auto& scale : registry.GetScales())
    std::cout << " " << scale.Name;
  std::cout << "\n";
  if (args.Has("export-paraview"))
  {
    const std::string path = args.Get("export-paraview");
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << registry.ToParaViewPresets().Dump();
    if (!out.flush())
      throw std::runtime_error(path + ": cannot write");
  }
  return 0;
}
