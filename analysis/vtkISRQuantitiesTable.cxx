#include "vtkISRQuantitiesTable.h"

#include "vtkISRCsv.h"
#include "vtkISRScene.h"

#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkTable.h"

#include <limits>
#include <ostream>
#include <stdexcept>

namespace vtkISRQuantitiesTable
{
const std::vector<Quantity>& Quantities()
{
  using Step = vtkISRVesselQuantities::Step;
  static const std::vector<Quantity> quantities = {
    { "lumen_volume", "lumen volume", 3, &Step::LumenVolume },
    { "minimum_area", "minimum lumen area", 2, &Step::MinimumArea },
    { "minimum_area_position", "minimum area position", 1, &Step::MinimumAreaPosition },
    { "reference_area", "reference area", 2, &Step::ReferenceArea },
    { "area_stenosis_percent", "area stenosis (%)", 0, &Step::AreaStenosisPercent },
    { "neointima_volume", "neointima volume", 3, &Step::NeointimaVolume },
  };
  return quantities;
}

std::vector<StatisticsColumn> SceneColumns(const vtkISRScene& scene, const std::vector<int>& attributes)
{
  std::vector<StatisticsColumn> columns;
  for (int e = 0; e < static_cast<int>(scene.Elements.size()); ++e)
    for (const int a : attributes)
      if (scene.ElementHasAttribute(e, a))
        columns.push_back({ e, a, scene.Elements[e].Name + "." + scene.Attributes[a].Name });
  return columns;
}

namespace
{
vtkDoubleArray* AddColumn(vtkTable* table, const std::string& name, vtkIdType rows)
{
  vtkNew<vtkDoubleArray> column;
  column->SetName(name.c_str());
  column->SetNumberOfValues(rows);
  column->Fill(std::numeric_limits<double>::quiet_NaN());
  table->AddColumn(column);
  return column;
}

const vtkISRVesselQuantities::AttributeStatistics* Find(
  const vtkISRVesselQuantities::Step& step, const StatisticsColumn& column)
{
  for (const auto& statistics : step.Attributes)
    if (statistics.Element == column.Element && statistics.Attribute == column.Attribute)
      return &statistics;
  return nullptr;
}
}

vtkSmartPointer<vtkTable> Make(const std::vector<vtkISRVesselQuantities::Step>& steps,
  const std::vector<double>& indices, const std::vector<double>& times,
  const std::vector<StatisticsColumn>& columns)
{
  if (indices.size() != steps.size() || times.size() != steps.size())
    throw std::invalid_argument("vtkISRQuantitiesTable::Make: one index and one time a step");
  auto table = vtkSmartPointer<vtkTable>::New();
  const auto rows = static_cast<vtkIdType>(steps.size());
  vtkDoubleArray* index = AddColumn(table, "index", rows);
  vtkDoubleArray* time = AddColumn(table, "time", rows);
  for (vtkIdType r = 0; r < rows; ++r)
    index->SetValue(r, indices[r]), time->SetValue(r, times[r]);
  for (const Quantity& quantity : Quantities())
  {
    vtkDoubleArray* values = AddColumn(table, quantity.Column, rows);
    for (vtkIdType r = 0; r < rows; ++r)
      values->SetValue(r, steps[r].*quantity.Value);
  }
  using Statistics = vtkISRVesselQuantities::AttributeStatistics;
  const std::pair<const char*, double Statistics::*> statistics[] = { { "mean", &Statistics::Mean },
    { "p05", &Statistics::P05 }, { "p50", &Statistics::P50 }, { "p95", &Statistics::P95 } };
  for (const StatisticsColumn& column : columns)
    for (const auto& [suffix, member] : statistics)
    {
      vtkDoubleArray* values = AddColumn(table, column.Name + "." + suffix, rows);
      for (vtkIdType r = 0; r < rows; ++r)
        if (const Statistics* found = Find(steps[r], column))
          values->SetValue(r, found->*member);
    }
  return table;
}

vtkSmartPointer<vtkTable> Make(
  const vtkISRScene& scene, const vtkISRVesselQuantities::Result& result, const std::vector<int>& attributes)
{
  std::vector<double> indices, times;
  for (const auto& step : result.Steps)
  {
    indices.push_back(static_cast<double>(scene.TimeSteps[step.TimeStep].Index));
    times.push_back(scene.TimeSteps[step.TimeStep].Time);
  }
  return Make(result.Steps, indices, times, SceneColumns(scene, attributes));
}

void WriteCsv(std::ostream& out, vtkTable* table)
{
  const vtkIdType columns = table->GetNumberOfColumns();
  for (vtkIdType c = 0; c < columns; ++c)
    out << (c ? "," : "") << vtkISRCsv::Text(table->GetColumnName(c));
  out << "\n";
  for (vtkIdType r = 0; r < table->GetNumberOfRows(); ++r)
  {
    for (vtkIdType c = 0; c < columns; ++c)
      out << (c ? "," : "") << vtkISRCsv::Cell(table->GetValue(r, c).ToDouble());
    out << "\n";
  }
}
}
