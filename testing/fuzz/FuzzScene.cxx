// libFuzzer target: the JSON parser and the scene model's validation, and path expansion of
// every accepted scene. Nothing may crash, hang or escape the scene's folder.
#include "vtkISRJson.h"
#include "vtkISRScene.h"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace
{
/// True if the absolute path, normalised lexically, still lies below /scene/. Scenes may use ".."
/// inside their own folder ("a/b/../c"), so the check must resolve it rather than reject it.
/// Written apart from the model's own check on purpose: an oracle that called it could not
/// catch a bug in it.
bool InsideSceneFolder(const std::string& path)
{
  const std::string root = "/scene/";
  if (path.compare(0, root.size(), root) != 0)
    return false;
  int depth = 0;
  std::size_t start = root.size();
  while (start <= path.size())
  {
    const std::size_t end = std::min(path.find('/', start), path.size());
    const std::string part = path.substr(start, end - start);
    if (part == ".." && --depth < 0)
      return false;
    if (part != ".." && !part.empty() && part != ".")
      ++depth;
    start = end + 1;
  }
  return depth > 0;
}
}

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
          if (!InsideSceneFolder(path))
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
