#include "vtkISRQuantitiesOverTime.h"

#include "vtkISRQuantitiesTable.h"
#include "vtkISRVesselQuantities.h"
#include "vtkISRVesselSections.h"

#include "vtkAppendPolyData.h"
#include "vtkCellArray.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkFloatArray.h"
#include "vtkGeometryFilter.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkObjectFactory.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkStringArray.h"
#include "vtkTable.h"
#include "vtkTriangleFilter.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(vtkISRQuantitiesOverTime);

namespace
{
struct ElementSurface
{
  std::string Name;
  vtkSmartPointer<vtkPolyData> Surface; ///< never null; no points: the element is empty here
};

bool AllTriangles(vtkPolyData* surface)
{
  if (surface->GetNumberOfStrips() > 0)
    return false;
  vtkCellArray* polys = surface->GetPolys();
  return polys->IsHomogeneous() == 3 || polys->GetNumberOfCells() == 0;
}

/// One block's leaves as one triangle surface (rule in the header).
vtkSmartPointer<vtkPolyData> BlockSurface(vtkDataObject* block)
{
  std::vector<vtkDataSet*> leaves;
  if (auto* composite = vtkCompositeDataSet::SafeDownCast(block))
    leaves = vtkCompositeDataSet::GetDataSets<vtkDataSet>(composite);
  else if (auto* dataSet = vtkDataSet::SafeDownCast(block))
    leaves.push_back(dataSet);
  vtkNew<vtkAppendPolyData> append;
  vtkSmartPointer<vtkPolyData> only;
  for (vtkDataSet* leaf : leaves)
  {
    vtkSmartPointer<vtkPolyData> surface = vtkPolyData::SafeDownCast(leaf);
    if (!surface)
    {
      vtkNew<vtkGeometryFilter> outer;
      outer->SetInputData(leaf);
      outer->Update();
      surface = outer->GetOutput();
    }
    if (surface->GetNumberOfPoints() == 0)
      continue;
    only = surface;
    append->AddInputData(surface);
  }
  if (append->GetNumberOfInputConnections(0) > 1)
  {
    append->Update();
    only = append->GetOutput();
  }
  if (!only)
    return vtkSmartPointer<vtkPolyData>::New();
  if (AllTriangles(only))
    return only;
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputData(only);
  triangles->PassVertsOff();
  triangles->PassLinesOff();
  triangles->Update();
  return triangles->GetOutput();
}

std::string BlockName(vtkInformation* metaData, unsigned int index)
{
  if (metaData && metaData->Has(vtkCompositeDataSet::NAME()))
    return metaData->Get(vtkCompositeDataSet::NAME());
  return "block " + std::to_string(index);
}

/// The input's elements: its top-level blocks by name, or a lone data set as `soleName`.
std::vector<ElementSurface> ElementSurfaces(vtkDataObject* input, const std::string& soleName)
{
  std::vector<ElementSurface> elements;
  if (auto* blocks = vtkMultiBlockDataSet::SafeDownCast(input))
  {
    for (unsigned int i = 0; i < blocks->GetNumberOfBlocks(); ++i)
      elements.push_back({ BlockName(blocks->HasMetaData(i) ? blocks->GetMetaData(i) : nullptr, i),
        BlockSurface(blocks->GetBlock(i)) });
  }
  else if (auto* collection = vtkPartitionedDataSetCollection::SafeDownCast(input))
  {
    for (unsigned int i = 0; i < collection->GetNumberOfPartitionedDataSets(); ++i)
      elements.push_back({ BlockName(collection->HasMetaData(i) ? collection->GetMetaData(i) : nullptr, i),
        BlockSurface(collection->GetPartitionedDataSet(i)) });
  }
  else if (vtkDataSet::SafeDownCast(input))
    elements.push_back({ soleName, BlockSurface(input) });
  return elements;
}

const ElementSurface* FindElement(const std::vector<ElementSurface>& elements, const char* name)
{
  for (const auto& element : elements)
    if (name && element.Name == name)
      return &element;
  return nullptr;
}

/// The values of a one-component array as floats (in place when they are).
const float* FloatValues(vtkDataArray* array, std::vector<float>& copy)
{
  if (auto* floats = vtkFloatArray::SafeDownCast(array))
    return floats->GetPointer(0);
  copy.resize(static_cast<std::size_t>(array->GetNumberOfTuples()));
  for (vtkIdType i = 0; i < array->GetNumberOfTuples(); ++i)
    copy[i] = static_cast<float>(array->GetComponent(i, 0));
  return copy.data();
}

/// The input's `ISRAxis` (the scene's, from the reader); zero without one.
std::array<double, 3> SceneAxis(vtkDataObject* input)
{
  vtkDataArray* axis = input ? input->GetFieldData()->GetArray("ISRAxis") : nullptr;
  if (!axis || axis->GetNumberOfComponents() != 3 || axis->GetNumberOfTuples() != 1)
    return { {} };
  return { { axis->GetComponent(0, 0), axis->GetComponent(0, 1), axis->GetComponent(0, 2) } };
}

std::size_t IndexOf(std::vector<std::string>& names, const std::string& name)
{
  const auto found = std::find(names.begin(), names.end(), name);
  if (found != names.end())
    return static_cast<std::size_t>(found - names.begin());
  names.push_back(name);
  return names.size() - 1;
}
}

struct vtkISRQuantitiesOverTime::Internals
{
  std::vector<double> TimeSteps; ///< the input's; empty: one row of the data as it is
  std::size_t Current = 0;       ///< the step the next execution measures
  std::vector<vtkISRVesselQuantities::Step> Steps;
  std::vector<double> Indices, Times;
  std::vector<std::string> ElementNames, AttributeNames; ///< what the steps' statistics index
  std::vector<std::pair<int, int>> Columns;              ///< (element, attribute) seen, in order
  std::array<double, 3> Axis{ {} };
  std::string AxisSource; ///< empty: not chosen yet
  bool ReportedMissingLumen = false;

  /// Everything measured so far forgotten; the input's time steps kept.
  void Restart()
  {
    Internals fresh;
    fresh.TimeSteps = std::move(this->TimeSteps);
    *this = std::move(fresh);
  }

  void MeasureAttributes(const std::vector<ElementSurface>& elements, vtkISRVesselQuantities::Step& step)
  {
    for (const auto& element : elements)
    {
      vtkPointData* points = element.Surface->GetPointData();
      const int e = static_cast<int>(IndexOf(this->ElementNames, element.Name));
      for (int a = 0; a < points->GetNumberOfArrays(); ++a)
      {
        vtkDataArray* array = points->GetArray(a);
        if (!array || !array->GetName() || array == points->GetNormals() ||
            array->GetNumberOfComponents() != 1)
          continue;
        std::vector<float> copy;
        auto statistics = vtkISRVesselQuantities::Statistics(element.Surface, FloatValues(array, copy));
        statistics.Element = e;
        statistics.Attribute = static_cast<int>(IndexOf(this->AttributeNames, array->GetName()));
        const std::pair<int, int> column(statistics.Element, statistics.Attribute);
        if (std::find(this->Columns.begin(), this->Columns.end(), column) == this->Columns.end())
          this->Columns.push_back(column);
        step.Attributes.push_back(statistics);
      }
    }
  }

  vtkSmartPointer<vtkTable> Table()
  {
    std::vector<std::pair<int, int>> ordered = this->Columns;
    std::stable_sort(ordered.begin(), ordered.end(),
      [](const std::pair<int, int>& a, const std::pair<int, int>& b) { return a.first < b.first; });
    std::vector<vtkISRQuantitiesTable::StatisticsColumn> columns;
    for (const auto& [e, a] : ordered)
      columns.push_back({ e, a, this->ElementNames[e] + "." + this->AttributeNames[a] });
    auto table = vtkISRQuantitiesTable::Make(this->Steps, this->Indices, this->Times, columns);
    vtkNew<vtkDoubleArray> axis;
    axis->SetName("Axis");
    axis->SetNumberOfComponents(3);
    axis->InsertNextTuple(this->Axis.data());
    table->GetFieldData()->AddArray(axis);
    vtkNew<vtkStringArray> source;
    source->SetName("AxisSource");
    source->InsertNextValue(this->AxisSource);
    table->GetFieldData()->AddArray(source);
    return table;
  }
};

vtkISRQuantitiesOverTime::vtkISRQuantitiesOverTime()
  : Sections(vtkISRVesselQuantities::Query().Sections)
  , Internal(new Internals)
{
  this->SetLumenElement("lumen");
  this->SetStentElement("stent");
  this->SetNeointimaElement("neointima");
}

vtkISRQuantitiesOverTime::~vtkISRQuantitiesOverTime()
{
  this->SetLumenElement(nullptr);
  this->SetStentElement(nullptr);
  this->SetNeointimaElement(nullptr);
}

int vtkISRQuantitiesOverTime::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkDataObject");
  return 1;
}

int vtkISRQuantitiesOverTime::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  auto& steps = this->Internal->TimeSteps;
  steps.clear();
  if (inInfo->Has(vtkStreamingDemandDrivenPipeline::TIME_STEPS()))
  {
    const double* times = inInfo->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
    steps.assign(times, times + inInfo->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()));
  }
  this->Internal->Current = 0;
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  outInfo->Remove(vtkStreamingDemandDrivenPipeline::TIME_RANGE());
  return 1;
}

int vtkISRQuantitiesOverTime::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  vtkInformation* inInfo = inputVector[0]->GetInformationObject(0);
  const Internals& in = *this->Internal;
  if (!in.TimeSteps.empty())
    inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), in.TimeSteps[in.Current]);
  // Whole surfaces (see the header), whichever piece is asked of the output.
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  inInfo->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_GHOST_LEVELS(), 0);
  return 1;
}

int vtkISRQuantitiesOverTime::RequestData(
  vtkInformation* request, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  if (in.Current == 0)
    in.Restart();
  vtkDataObject* input = vtkDataObject::GetData(inputVector[0], 0);
  this->MeasureStep(input);
  vtkTable* output = vtkTable::GetData(outputVector, 0);
  if (this->GetAbortExecute())
  {
    // A table of some steps would pass for the series': none, and the next update starts over.
    request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
    in.Current = 0;
    output->Initialize();
    vtkWarningMacro(
      "aborted after " << in.Steps.size() << " of " << in.TimeSteps.size() << " time steps: no table");
    return 1;
  }
  if (in.Current + 1 < in.TimeSteps.size())
  {
    ++in.Current;
    this->UpdateProgress(static_cast<double>(in.Current) / in.TimeSteps.size());
    request->Set(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING(), 1);
    return 1;
  }
  request->Remove(vtkStreamingDemandDrivenPipeline::CONTINUE_EXECUTING());
  in.Current = 0;
  output->ShallowCopy(in.Table());
  const int piece =
    outputVector->GetInformationObject(0)->Get(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER());
  if (piece > 0)
    output->SetNumberOfRows(0);
  return 1;
}

void vtkISRQuantitiesOverTime::MeasureStep(vtkDataObject* input)
{
  Internals& in = *this->Internal;
  const int position = static_cast<int>(in.Current);
  const std::vector<ElementSurface> elements =
    ElementSurfaces(input, this->LumenElement ? this->LumenElement : "");
  const ElementSurface* lumen = FindElement(elements, this->LumenElement);
  if (!lumen && !in.ReportedMissingLumen)
  {
    std::string names;
    for (const auto& element : elements)
      names += (names.empty() ? "" : ", ") + element.Name;
    vtkErrorMacro("no block named \""
                  << (this->LumenElement ? this->LumenElement : "")
                  << "\" in the input: the quantities are measured on the lumen (the input has: "
                  << (names.empty() ? "none" : names) << ")");
    in.ReportedMissingLumen = true;
  }
  // As vtkISRVesselQuantities::Compute: a step without a lumen of two points is all NaN.
  vtkISRVesselQuantities::Step step = vtkISRVesselQuantities::Unmeasured(position);
  try
  {
    if (lumen && lumen->Surface->GetNumberOfPoints() >= 2)
    {
      if (in.AxisSource.empty())
        in.Axis = vtkISRVesselQuantities::ChooseAxis({ { this->Axis[0], this->Axis[1], this->Axis[2] } },
          SceneAxis(input), lumen->Surface, in.AxisSource);
      vtkISRVesselQuantities::Surfaces surfaces;
      surfaces.Lumen = lumen->Surface;
      const ElementSurface* stent = FindElement(elements, this->StentElement);
      const ElementSurface* neointima = FindElement(elements, this->NeointimaElement);
      surfaces.Stent = stent ? stent->Surface.Get() : nullptr;
      surfaces.Neointima = neointima ? neointima->Surface.Get() : nullptr;
      step = vtkISRVesselQuantities::Measure(surfaces, in.Axis, this->Sections);
      step.TimeStep = position;
      in.MeasureAttributes(elements, step);
    }
  }
  catch (const std::exception& e)
  {
    // A lumen whose axis cannot be found (all its points on one spot), an Axis that is not a
    // direction: that step's row is NaN, the others are measured.
    vtkErrorMacro("time step " << position << ": " << e.what());
    step = vtkISRVesselQuantities::Unmeasured(position);
  }
  in.Steps.push_back(std::move(step));
  vtkDataArray* index = input ? input->GetFieldData()->GetArray("ISRTimeStepIndex") : nullptr;
  in.Indices.push_back(index && index->GetNumberOfTuples() > 0 ? index->GetComponent(0, 0) : position);
  const bool stamped = input && input->GetInformation()->Has(vtkDataObject::DATA_TIME_STEP());
  in.Times.push_back(!in.TimeSteps.empty() ? in.TimeSteps[in.Current]
                     : stamped             ? input->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP())
                                           : 0.0);
}

void vtkISRQuantitiesOverTime::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "LumenElement: " << (this->LumenElement ? this->LumenElement : "(none)") << "\n";
  os << indent << "StentElement: " << (this->StentElement ? this->StentElement : "(none)") << "\n";
  os << indent << "NeointimaElement: " << (this->NeointimaElement ? this->NeointimaElement : "(none)")
     << "\n";
  os << indent << "Axis: " << this->Axis[0] << ", " << this->Axis[1] << ", " << this->Axis[2] << "\n";
  os << indent << "Sections: " << this->Sections << "\n";
}
