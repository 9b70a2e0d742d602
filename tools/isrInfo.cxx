#include "isrCommandLine.h"
#include "isrCommands.h"

#include "vtkISRBinFile.h"
#include "vtkISRJson.h"
#include "vtkISRScene.h"

#include <cstdio>
#include <cstring>
#include <iostream>
#include <memory>

namespace
{
vtkISRJson Numbers(const double* values, int count)
{
  vtkISRJson array = vtkISRJson::MakeArray();
  for (int i = 0; i < count; ++i)
    array.Append(values[i]);
  return array;
}

vtkISRJson DescribeBin(const std::string& path)
{
  // Open as a reader would (indices included), so that info never describes a file the
  // readers reject.
  const std::shared_ptr<vtkISRBinFile> file = vtkISRBinFile::Open(path);
  const vtkISRBinFormat::Header& h = file->GetHeader();
  vtkISRJson info = vtkISRJson::MakeObject();
  info.Set("file", path);
  info.Set("format", "isr-bin");
  info.Set("version", static_cast<int>(h.Version));
  info.Set("kind", vtkISRBinFormat::KindName(h.Kind));
  info.Set("vertices", static_cast<unsigned long long>(h.VertexCount));
  if (h.Kind == vtkISRBinFormat::KindMesh)
  {
    info.Set("triangles", static_cast<unsigned long long>(h.TriangleCount));
    info.Set("bounds", Numbers(h.Bounds, 6));
  }
  else if (h.Kind == vtkISRBinFormat::KindAgents)
  {
    info.Set("agents", static_cast<unsigned long long>(h.VertexCount));
    info.Set("bounds", Numbers(h.Bounds, 6));
    info.Set("radius_range", Numbers(h.ValueRange, 2));
  }
  else
  {
    info.Set("attribute", vtkISRBinFormat::AttributeName(h));
    info.Set("range", Numbers(h.ValueRange, 2));
  }
  vtkISRJson arrays = vtkISRJson::MakeObject();
  for (std::uint32_t slot = 0; slot < vtkISRBinFormat::SlotCount; ++slot)
  {
    if (h.Arrays[slot].Size == 0)
      continue;
    vtkISRJson ref = vtkISRJson::MakeObject();
    ref.Set("offset", static_cast<unsigned long long>(h.Arrays[slot].Offset));
    ref.Set("bytes", static_cast<unsigned long long>(h.Arrays[slot].Size));
    arrays.Set(vtkISRBinFormat::SlotName(slot), ref);
  }
  info.Set("arrays", arrays);
  info.Set("payload_checksum", (h.Flags & vtkISRBinFormat::FlagPayloadChecksum) != 0);
  return info;
}

vtkISRJson DescribeScene(const std::string& path)
{
  const vtkISRScene scene = vtkISRScene::Load(path);
  vtkISRJson info = vtkISRJson::MakeObject();
  info.Set("file", path);
  info.Set("format", "isr-scene");
  info.Set("version", vtkISRScene::FormatVersion);
  info.Set("name", scene.Name);
  if (!scene.LengthUnit.empty())
    info.Set("length_unit", scene.LengthUnit);
  vtkISRJson variants = vtkISRJson::MakeArray();
  for (const auto& v : scene.Variants)
    variants.Append(v);
  info.Set("variants", variants);
  vtkISRJson elements = vtkISRJson::MakeArray();
  for (const auto& e : scene.Elements)
    elements.Append(e.Name);
  info.Set("elements", elements);
  vtkISRJson steps = vtkISRJson::MakeObject();
  steps.Set("count", static_cast<unsigned long long>(scene.TimeSteps.size()));
  const double range[2] = { scene.TimeSteps.front().Time, scene.TimeSteps.back().Time };
  steps.Set("time_range", Numbers(range, 2));
  if (!scene.TimeUnit.empty())
    steps.Set("time_unit", scene.TimeUnit);
  info.Set("timesteps", steps);
  vtkISRJson attributes = vtkISRJson::MakeArray();
  for (const auto& a : scene.Attributes)
  {
    vtkISRJson attribute = vtkISRJson::MakeObject();
    attribute.Set("name", a.Name);
    attribute.Set("unit", a.Unit);
    if (a.HasRange)
      attribute.Set("range", Numbers(a.Range.data(), 2));
    attributes.Append(attribute);
  }
  info.Set("attributes", attributes);
  info.Set("proxies", scene.HasProxies());
  info.Set("cached_limits", scene.HasCachedLimits());
  if (scene.HasCachedLimits())
  {
    const auto bounds = scene.GetSeriesBounds();
    info.Set("series_bounds", Numbers(bounds.data(), 6));
    vtkISRJson sizes = vtkISRJson::MakeObject();
    for (int v = 0; v < static_cast<int>(scene.Variants.size()); ++v)
    {
      unsigned long long vertices = 0, triangles = 0;
      for (int e = 0; e < static_cast<int>(scene.Elements.size()); ++e)
      {
        const auto& l = scene.GetLimits(v, e, static_cast<int>(scene.TimeSteps.size()) - 1);
        vertices += l.Vertices;
        triangles += l.Triangles;
      }
      vtkISRJson size = vtkISRJson::MakeObject();
      size.Set("vertices", vertices);
      size.Set("triangles", triangles);
      sizes.Set(scene.Variants[v], size);
    }
    info.Set("last_timestep_size", sizes);
  }
  return info;
}

bool HasBinMagic(const std::string& path)
{
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (!file)
    return false;
  char magic[sizeof(vtkISRBinFormat::Magic)] = {};
  const bool ok = std::fread(magic, 1, sizeof(magic), file) == sizeof(magic) &&
                  std::memcmp(magic, vtkISRBinFormat::Magic, sizeof(magic)) == 0;
  std::fclose(file);
  return ok;
}
}

int isrInfo(int argc, char** argv)
{
  CLI::App app("Prints a BIN file's header or a scene's summary as JSON.", "isr info");
  std::string path;
  app.add_option("FILE", path, "a .bin file or a .isr scene")->required();
  if (const int exit = isrParse(app, argc, argv); exit >= 0)
    return exit;
  const bool isBin = HasBinMagic(path) || (path.size() > 4 && path.compare(path.size() - 4, 4, ".bin") == 0);
  std::cout << (isBin ? DescribeBin(path) : DescribeScene(path)).Dump();
  return 0;
}
