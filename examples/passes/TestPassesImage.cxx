// A regression-image test written the VTK way, using the ISR passes: a torus over a plate, drawn
// with SSAO and the shadow cube, compared with a baseline by vtkRegressionTestImage.
//
//   TestPassesImage -V Baseline/TestPassesImage.png [-T TEMPDIR]
// Exit 0 when the picture matches (vtkTesting's metric, threshold 0.05). Without -V it only
// renders.
#include "vtkISRRenderSteps.h"
#include "vtkISRSSAOPass.h"
#include "vtkISRShadowCubePass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCubeSource.h"
#include "vtkNew.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

namespace
{
vtkActor* AddActor(vtkRenderer* renderer, vtkAlgorithm* source, double r, double g, double b)
{
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(source->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  renderer->AddActor(actor);
  return actor;
}
}

int main(int argc, char* argv[])
{
  vtkNew<vtkParametricTorus> torus;
  torus->SetRingRadius(1.0);
  torus->SetCrossSectionRadius(0.35);
  vtkNew<vtkParametricFunctionSource> ring;
  ring->SetParametricFunction(torus);
  ring->SetUResolution(96);
  ring->SetVResolution(48);
  vtkNew<vtkCubeSource> plate;
  plate->SetBounds(-1.8, 1.8, -1.8, 1.8, -0.55, -0.35);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  AddActor(renderer, ring, 0.85, 0.45, 0.45);
  AddActor(renderer, plate, 0.8, 0.8, 0.8);

  // Both passes are sized by the model's bounds: the same picture at any unit and place.
  const double bounds[6] = { -1.8, 1.8, -1.8, 1.8, -0.55, 0.35 };
  vtkNew<vtkISRSSAOPass> ssao;
  ssao->SetBounds(bounds);
  vtkNew<vtkISRShadowCubePass> shadows;
  shadows->SetBounds(bounds);
  renderer->SetPass(vtkISRRenderSteps::Make(shadows, ssao));

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(400, 300);
  window->AddRenderer(renderer);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(4, -6, 5);
  camera->SetFocalPoint(0, 0, -0.2);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();
  window->Render();

  // vtkTesting: PASSED (1), FAILED (0), NOT_RUN (no -V) or DO_INTERACTOR (-I).
  const int result = vtkRegressionTestImageThreshold(window, 0.05);
  return result == vtkTesting::FAILED ? 1 : 0;
}
