// libFuzzer target: ISR3D's .dat checkpoints (isrISR3D::ReadCheckpoint), then what it accepted
// checked against the rules its header states.
#include "isrFuzzUtilities.h"

#include "isrISR3DCheckpoint.h"

#include "vtkDataArray.h"
#include "vtkPointData.h"

#include <cstdlib>
#include <stdexcept>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const isrMemoryFile file(data, size);
  vtkSmartPointer<vtkPolyData> agents;
  try
  {
    agents = isrISR3D::ReadCheckpoint(file.Path());
  }
  catch (const std::runtime_error&)
  {
    return 0;
  }
  vtkPointData* arrays = agents->GetPointData();
  vtkDataArray* type = arrays->GetArray("typeId");
  if (agents->GetNumberOfPoints() == 0 || !type || !arrays->GetArray("radius") || !arrays->GetArray("pos0"))
    std::abort();
  for (vtkIdType i = 0; i < agents->GetNumberOfPoints(); ++i)
  {
    const double id = type->GetComponent(i, 0);
    if (!(id >= 4 && id <= 9))
      std::abort();
  }
  return 0;
}
