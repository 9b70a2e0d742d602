// libFuzzer target: the colormap and scale JSON loader, then evaluating whatever it accepted.
#include "isrFuzzUtilities.h"

#include "vtkISRColorMaps.h"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const isrMemoryFile file(data, size);
  vtkISRColorMaps::Registry registry;
  try
  {
    registry.LoadFile(file.Path());
  }
  catch (const std::runtime_error&)
  {
    return 0;
  }
  for (const auto& map : registry.GetColorMaps())
    for (const double p : { -1.0, 0.0, 0.3, 1.0, 2.0 })
      for (const double c : vtkISRColorMaps::Evaluate(map, p))
        if (!(c >= 0.0 && c <= 1.0))
          std::abort();
  for (const auto& scale : registry.GetScales())
    for (const double v : { -5.0, 0.0, 1e-9, 3.0, 1e30 })
    {
      const double p = vtkISRColorMaps::ToPosition(scale, v, -2.0, 7.0);
      if (!(p >= 0.0 && p <= 1.0))
        std::abort();
      (void)vtkISRColorMaps::GLSLPosition(scale);
    }
  (void)registry.ToParaViewPresets().Dump();
  return 0;
}
