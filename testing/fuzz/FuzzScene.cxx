// libFuzzer target: the JSON parser and the scene model's validation, and path expansion of
// every accepted scene. Nothing may crash, hang or escape the scene's folder.
#include "vtkISRJson.h"
#include "vtkISRScene.h"

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  vtkISRJson document;
  std::string error;
  if (!vtkISRJson::Parse(text, document, error))
    return 0;
  (void)document.Dump(); // the writer must handle whatever the parser accepts
  try
  {
    const vtkISRScene scene =
      vtkISRScene::FromJson(document, "/scene", "fuzz.isr", vtkISRScene::LoadOptions());
    const int variants = static_cast<int>(scene.Variants.size());
    const int elements = static_cast<int>(scene.Elements.size());
    const int steps = static_cast<int>(std::min<std::size_t>(scene.TimeSteps.size(), 16));
    for (int v = 0; v < variants; ++v)
      for (int e = 0; e < elements; ++e)
        for (int t = 0; t < steps; ++t)
        {
          const std::string path = scene.MeshPath(v, e, t);
          if (path.compare(0, 7, "/scene/") != 0 || path.find("/../") != std::string::npos)
            std::abort(); // a path that leaves the folder got through
          if (scene.HasCachedLimits())
            (void)scene.GetLimits(v, e, t);
        }
    (void)scene.ToJson().Dump();
  }
  catch (const std::runtime_error&)
  {
  }
  return 0;
}
