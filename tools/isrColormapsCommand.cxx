#include "isrCommandLine.h"
#include "isrCommands.h"

#include "vtkISRColorMaps.h"

#include <fstream>
#include <iostream>

int isrColormaps(int argc, char** argv)
{
  CLI::App app(
    "Lists the colormaps and scales (built-in, the user directory, --load files).", "isr colormaps");
  std::vector<std::string> files;
  std::string presets;
  app.add_option("--load", files, "a colormap file to load as well (repeatable)")
    ->allow_extra_args(false)
    ->take_all();
  app.add_option("--export-paraview", presets, "write them all as ParaView colour presets to this file");
  if (const int exit = isrParse(app, argc, argv); exit >= 0)
    return exit;
  vtkISRColorMaps::Registry registry;
  std::vector<std::string> errors;
  registry.LoadDirectory(vtkISRColorMaps::Registry::UserDirectory(), errors);
  for (const auto& file : files)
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
  if (!presets.empty())
  {
    const std::string& path = presets;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << registry.ToParaViewPresets().Dump();
    if (!out.flush())
      throw std::runtime_error(path + ": cannot write");
  }
  return 0;
}
