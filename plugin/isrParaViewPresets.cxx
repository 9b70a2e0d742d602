// Called when the plugin loads (paraview_add_plugin INITIALIZERS): the ISR colormaps become
// ParaView colour presets named "ISR <name>", the same control points as vtkISRColorMaps, so a
// ParaView picture and an isr-viewer picture use the same colours.
#include "isrParaViewPresets.h"

#include "vtkISRColorMaps.h"

#include "vtkSMTransferFunctionPresets.h"

void isr_paraview_register_presets()
{
  vtkSMTransferFunctionPresets* presets = vtkSMTransferFunctionPresets::GetInstance();
  if (!presets)
    return;
  const vtkISRColorMaps::Registry registry;
  const vtkISRJson all = registry.ToParaViewPresets();
  for (std::size_t i = 0; i < all.Size(); ++i)
  {
    const vtkISRJson& preset = all[i];
    const vtkISRJson* nameValue = preset.Find("Name");
    if (!nameValue || !nameValue->IsString())
      continue;
    const std::string name = nameValue->AsString();
    // Presets persist in the user's settings: add each once.
    if (presets->HasPreset(name.c_str()))
      continue;
    presets->AddPreset(name.c_str(), preset.DumpCompact());
  }
}
