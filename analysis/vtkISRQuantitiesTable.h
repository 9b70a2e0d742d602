/**
 * @brief   The vessel's quantities over time as one table, a row a time step: what `isr stats
 *          --csv` writes, isr-viewer plots and the ParaView filter "ISR Quantities Over Time"
 *          outputs, so their columns are the same.
 *
 * Columns, every one a vtkDoubleArray, in order: `index` and `time`; the quantities (Quantities(),
 * vtkISRVesselQuantities' rules); then for each statistics column, `ELEMENT.ATTRIBUTE.mean`,
 * `.p05`, `.p50` and `.p95`. NaN where a step has no value (not measured).
 */
#ifndef vtkISRQuantitiesTable_h
#define vtkISRQuantitiesTable_h

#include "vtkISRAnalysisModule.h"
#include "vtkISRVesselQuantities.h"

#include "vtkSmartPointer.h"

#include <iosfwd>
#include <string>
#include <vector>

class vtkISRScene;
class vtkTable;

namespace vtkISRQuantitiesTable
{
/// One of vtkISRVesselQuantities::Step's quantities: its column, a label for a plot's axis, and
/// its dimension as a power of length (3: a volume; 0: a percentage).
struct Quantity
{
  const char* Column;
  const char* Label;
  int LengthPower;
  double vtkISRVesselQuantities::Step::*Value;
};
VTKISRANALYSIS_EXPORT const std::vector<Quantity>& Quantities();

/// An element's attribute whose statistics get columns: indices as in the steps'
/// AttributeStatistics, `Name` as in the table (ELEMENT.ATTRIBUTE).
struct StatisticsColumn
{
  int Element = -1;
  int Attribute = -1;
  std::string Name;
};

/// The elements and `attributes` of a scene that have them, in the scene's element order.
VTKISRANALYSIS_EXPORT std::vector<StatisticsColumn> SceneColumns(
  const vtkISRScene& scene, const std::vector<int>& attributes);

/// The table of `steps`, with one index and one time a step.
VTKISRANALYSIS_EXPORT vtkSmartPointer<vtkTable> Make(const std::vector<vtkISRVesselQuantities::Step>& steps,
  const std::vector<double>& indices, const std::vector<double>& times,
  const std::vector<StatisticsColumn>& columns);

/// The table of a scene's result: the scene's step indices and times, SceneColumns.
VTKISRANALYSIS_EXPORT vtkSmartPointer<vtkTable> Make(
  const vtkISRScene& scene, const vtkISRVesselQuantities::Result& result, const std::vector<int>& attributes);

/// A header of the column names, then a line a row (vtkISRCsv's cells).
VTKISRANALYSIS_EXPORT void WriteCsv(std::ostream& out, vtkTable* table);
}

#endif
