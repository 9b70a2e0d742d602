#include "vtkISRElementMaterials.h"

#include "vtkActor.h"
#include "vtkCompositeDataDisplayAttributes.h"
#include "vtkCompositeDataSet.h"
#include "vtkCompositePolyDataMapper2.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkGeometryRepresentation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkPVLODActor.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkProperty.h"
#include "vtkView.h"

#include <vector>

namespace
{
bool ElementArray(vtkDataObject* block, const char* name, int components, double* values)
{
  vtkFieldData* fields = block ? block->GetFieldData() : nullptr;
  vtkDataArray* array = fields ? fields->GetArray(name) : nullptr;
  if (!array || array->GetNumberOfComponents() != components || array->GetNumberOfTuples() < 1)
    return false;
  array->GetTuple(0, values);
  return true;
}

/// The children of a composite data set (ParaView delivers multiblocks, or partitioned dataset
/// collections of partitioned datasets); none for a leaf.
std::vector<vtkDataObject*> Children(vtkDataObject* data)
{
  std::vector<vtkDataObject*> children;
  if (auto* blocks = vtkMultiBlockDataSet::SafeDownCast(data))
    for (unsigned int i = 0; i < blocks->GetNumberOfBlocks(); ++i)
      children.push_back(blocks->GetBlock(i));
  else if (auto* collection = vtkPartitionedDataSetCollection::SafeDownCast(data))
    for (unsigned int i = 0; i < collection->GetNumberOfPartitionedDataSets(); ++i)
      children.push_back(collection->GetPartitionedDataSet(i));
  else if (auto* partitioned = vtkPartitionedDataSet::SafeDownCast(data))
    for (unsigned int i = 0; i < partitioned->GetNumberOfPartitions(); ++i)
      children.push_back(partitioned->GetPartitionAsDataObject(i));
  return children;
}

/// The least shiny ISRElementSpecular (specular, power) of the leaves under `data`: VTK's
/// composite mapper has one specular for all blocks, and no element should look shinier than its
/// material (a stent's 0.9 on tissue would). False when no leaf has one.
bool Specular(vtkDataObject* data, double specular[2], bool found = false)
{
  if (vtkCompositeDataSet::SafeDownCast(data))
  {
    for (vtkDataObject* child : Children(data))
      found = Specular(child, specular, found) || found;
    return found;
  }
  double values[2];
  if (!ElementArray(data, "ISRElementSpecular", 2, values) || (found && values[0] >= specular[0]))
    return false;
  specular[0] = values[0];
  specular[1] = values[1];
  return true;
}
}

void vtkISRElementMaterials::Apply(vtkView* view)
{
  std::map<vtkCompositeDataDisplayAttributes*, Colors> set;
  std::set<const void*> present;
  for (int i = 0; i < view->GetNumberOfRepresentations(); ++i)
  {
    // Hidden representations too: their colours must stay known as defaults for when they show.
    auto* representation = vtkGeometryRepresentation::SafeDownCast(view->GetRepresentation(i));
    vtkPVLODActor* actor = representation ? representation->GetActor() : nullptr;
    if (!actor)
      continue;
    present.insert(representation);
    vtkMapper* mapper = actor->GetMapper();
    const bool scalarColoring = mapper && mapper->GetScalarVisibility();
    this->ApplyToMapper(mapper, scalarColoring, set);
    this->ApplyToMapper(actor->GetLODMapper(), scalarColoring, set);
    double specular[2];
    // Once per representation, and only over ParaView's default (0): a specular the user set,
    // before the first render or after, stays.
    if (mapper && !this->SpecularDone.count(representation) && representation->GetSpecular() == 0.0 &&
        Specular(mapper->GetInputDataObject(0, 0), specular))
    {
      // The representation's own value (it sets the property from it on every update), and the
      // property for this frame.
      representation->SetSpecular(specular[0]);
      representation->SetSpecularPower(specular[1]);
      actor->GetProperty()->SetSpecular(specular[0]);
      this->SpecularDone.insert(representation);
    }
  }
  // Representations and blocks that are gone are forgotten (a day of use adds no memory).
  this->Set.swap(set);
  for (auto it = this->SpecularDone.begin(); it != this->SpecularDone.end();)
    it = present.count(*it) ? std::next(it) : this->SpecularDone.erase(it);
}

void vtkISRElementMaterials::ApplyToMapper(
  vtkMapper* mapper, bool scalarColoring, std::map<vtkCompositeDataDisplayAttributes*, Colors>& set)
{
  auto* composite = vtkCompositePolyDataMapper2::SafeDownCast(mapper);
  vtkCompositeDataDisplayAttributes* attributes =
    composite ? composite->GetCompositeDataDisplayAttributes() : nullptr;
  if (!attributes)
    return;
  const auto before = this->Set.find(attributes);
  this->Visit(composite->GetInputDataObject(0, 0), attributes, false, scalarColoring,
    before != this->Set.end() ? before->second : Colors(), set[attributes]);
}

void vtkISRElementMaterials::Visit(vtkDataObject* block, vtkCompositeDataDisplayAttributes* attributes,
  bool chosenAbove, bool scalarColoring, const Colors& before, Colors& now)
{
  if (!block)
    return;
  const auto mine = before.find(block);
  double current[3];
  const bool coloured = attributes->HasBlockColor(block);
  if (coloured)
    attributes->GetBlockColor(block, current);
  // Ours only if it is still the colour set here; anything else is the user's choice.
  const bool isOurs =
    coloured && mine != before.end() && std::equal(current, current + 3, mine->second.begin());
  if (vtkCompositeDataSet::SafeDownCast(block))
  {
    for (vtkDataObject* child : Children(block))
      this->Visit(child, attributes, chosenAbove || (coloured && !isOurs), scalarColoring, before, now);
    return;
  }
  std::array<double, 3> color;
  if (!ElementArray(block, "ISRElementColor", 3, color.data()))
    return;
  if (scalarColoring || chosenAbove)
  {
    // Coloured by an array (block colours would hide it), or chosen by the user above.
    if (isOurs)
    {
      attributes->RemoveBlockColor(block);
      attributes->Modified(); // RemoveBlockColor does not say so, and the mapper must redraw
    }
    return;
  }
  if (isOurs)
    now[block] = mine->second;
  else if (!coloured)
  {
    attributes->SetBlockColor(block, color.data());
    now[block] = color;
  }
}
