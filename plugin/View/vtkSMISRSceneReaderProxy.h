/**
 * @class   vtkSMISRSceneReaderProxy
 * @brief   The ISR scene reader's server-manager proxy: the scene's units reach the scalar bar.
 *
 * ParaView titles a new scalar bar from the setting array_lookup_tables.NAME.Title, else with
 * the array's name; nothing in ParaView 5.11 reads a unit from the data. Each time the reader's
 * information is updated (a scene opened) this proxy adds a settings collection, at a priority
 * below the user's and the site's settings, titling each attribute with a unit "NAME (UNIT)"
 * (from the information property AttributeUnits). Client side: it works in the GUI, pvpython
 * and client-server sessions alike. The titles go by array name, so another data set with an
 * array of the same name in the session gets the same title; of two scenes with different units
 * for one name, the last opened wins.
 */
#ifndef vtkSMISRSceneReaderProxy_h
#define vtkSMISRSceneReaderProxy_h

#include "vtkISRParaViewViewModule.h"
#include "vtkSMSourceProxy.h"

#include <string>
#include <vector>

class VTKISRPARAVIEWVIEW_EXPORT vtkSMISRSceneReaderProxy : public vtkSMSourceProxy
{
public:
  static vtkSMISRSceneReaderProxy* New();
  vtkTypeMacro(vtkSMISRSceneReaderProxy, vtkSMSourceProxy);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  void UpdatePipelineInformation() override;

  /// The settings (JSON) for the titles of `units` (name, unit, name, unit, ...), "" for none.
  static std::string TitleSettings(const std::vector<std::string>& units);

protected:
  vtkSMISRSceneReaderProxy() = default;
  ~vtkSMISRSceneReaderProxy() override = default;

private:
  vtkSMISRSceneReaderProxy(const vtkSMISRSceneReaderProxy&) = delete;
  void operator=(const vtkSMISRSceneReaderProxy&) = delete;
};

#endif
