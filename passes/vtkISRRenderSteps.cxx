#include "vtkISRRenderSteps.h"

#include "vtkImageProcessingPass.h"
#include "vtkRenderStepsPass.h"

vtkSmartPointer<vtkRenderStepsPass> vtkISRRenderSteps::Make(
  vtkImageProcessingPass* first, vtkImageProcessingPass* second)
{
  auto steps = vtkSmartPointer<vtkRenderStepsPass>::New();
  vtkSmartPointer<vtkRenderPass> opaque = steps->GetOpaquePass();
  for (vtkImageProcessingPass* wrapper : { first, second })
  {
    if (wrapper)
    {
      wrapper->SetDelegatePass(opaque);
      opaque = wrapper;
    }
  }
  steps->SetOpaquePass(opaque);
  return steps;
}
