#include "vtkSMISRSceneReaderProxy.h"

#include "vtkObjectFactory.h"
#include "vtkSMSettings.h"
#include "vtkSMStringVectorProperty.h"
#include "vtk_nlohmannjson.h"
#include VTK_NLOHMANN_JSON(json.hpp)

#include <algorithm>
#include <vector>

vtkStandardNewMacro(vtkSMISRSceneReaderProxy);

namespace
{
// Below the site's (1.0) and the user's settings: a title the user set wins.
constexpr double TitlePriority = 0.5;
}

std::string vtkSMISRSceneReaderProxy::TitleSettings(const std::vector<std::string>& units)
{
  nlohmann::json tables = nlohmann::json::object();
  for (std::size_t i = 0; i + 1 < units.size(); i += 2)
    if (!units[i].empty() && !units[i + 1].empty())
      tables[units[i]]["Title"] = units[i] + " (" + units[i + 1] + ")";
  if (tables.empty())
    return "";
  return nlohmann::json{ { "array_lookup_tables", tables } }.dump();
}

void vtkSMISRSceneReaderProxy::UpdatePipelineInformation()
{
  this->Superclass::UpdatePipelineInformation();
  auto* property = vtkSMStringVectorProperty::SafeDownCast(this->GetProperty("AttributeUnits"));
  if (!property)
    return;
  std::vector<std::string> units;
  for (unsigned int i = 0; i < property->GetNumberOfElements(); ++i)
    units.emplace_back(property->GetElement(i) ? property->GetElement(i) : "");
  const std::string settings = TitleSettings(units);
  // The newest scene's titles a little above the earlier ones (of two scenes with different
  // units for one name, the last opened titles the bars), all below the site's and the user's
  // settings; nothing new when the same scene is opened again.
  static std::string last;
  static int added = 0;
  if (settings.empty() || settings == last)
    return;
  last = settings;
  vtkSMSettings::GetInstance()->AddCollectionFromString(
    settings, std::min(TitlePriority + 1e-6 * ++added, 0.99));
}

void vtkSMISRSceneReaderProxy::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
