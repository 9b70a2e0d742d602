#include "vtkISRRenderSteps.h"

#include "vtkDualDepthPeelingPass.h"
#include "vtkImageProcessingPass.h"
#include "vtkLightsPass.h"
#include "vtkNew.h"
#include "vtkOpaquePass.h"
#include "vtkOverlayPass.h"
#include "vtkRenderPassCollection.h"
#include "vtkRenderStepsPass.h"
#include "vtkSequencePass.h"
#include "vtkTranslucentPass.h"
#include "vtkVolumetricPass.h"

vtkSmartPointer<vtkRenderStepsPass> vtkISRRenderSteps::Make(
  vtkImageProcessingPass* first, vtkImageProcessingPass* second, bool peelTranslucent)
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
  if (peelTranslucent)
  {
    vtkNew<vtkDualDepthPeelingPass> peeling;
    peeling->SetTranslucentPass(steps->GetTranslucentPass());
    steps->SetTranslucentPass(peeling);
  }
  return steps;
}

vtkSmartPointer<vtkRenderPass> vtkISRRenderSteps::MakeWithoutCamera(
  vtkImageProcessingPass* first, vtkImageProcessingPass* second)
{
  vtkSmartPointer<vtkRenderPass> opaque = vtkSmartPointer<vtkOpaquePass>::New();
  for (vtkImageProcessingPass* wrapper : { first, second })
  {
    if (wrapper)
    {
      wrapper->SetDelegatePass(opaque);
      opaque = wrapper;
    }
  }
  vtkNew<vtkRenderPassCollection> passes;
  passes->AddItem(vtkSmartPointer<vtkLightsPass>::New());
  passes->AddItem(opaque);
  passes->AddItem(vtkSmartPointer<vtkTranslucentPass>::New());
  passes->AddItem(vtkSmartPointer<vtkVolumetricPass>::New());
  passes->AddItem(vtkSmartPointer<vtkOverlayPass>::New());
  auto sequence = vtkSmartPointer<vtkSequencePass>::New();
  sequence->SetPasses(passes);
  return sequence;
}
