// Renders an ISR BIN mesh with the ISR render passes: ambient occlusion (vtkISRSSAOPass) and the
// shadow projection cube (vtkISRShadowCubePass), into a PNG. A program outside the ISR Viewer
// tree: it finds the library with find_package(ISRViewer) (see CMakeLists.txt beside it).
//
//   isrPassesExample MESH.bin OUT.png
#include "vtkISRBinReader.h"
#include "vtkISRRenderSteps.h"
#include "vtkISRSSAOPass.h"
#include "vtkISRShadowCubePass.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::cerr << "usage: " << argv[0] << " MESH.bin OUT.png\n";
    return 2;
  }
  vtkNew<vtkISRBinReader> reader;
  reader->SetFileName(argv[1]);
  reader->Update(); // a bad file is reported by the reader, naming it, and gives no points
  if (reader->GetOutput()->GetNumberOfPoints() == 0)
    return 1;

  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(reader->GetOutputPort());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.85, 0.45, 0.45);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(actor);
  renderer->SetBackground(1, 1, 1);
  // Both passes size themselves from the model's bounds, so any unit and place works.
  double bounds[6];
  reader->GetOutput()->GetBounds(bounds);
  vtkNew<vtkISRSSAOPass> ssao;
  ssao->SetBounds(bounds);
  vtkNew<vtkISRShadowCubePass> shadows;
  shadows->SetBounds(bounds);
  // VTK's render steps with the opaque step wrapped by the shadow cube (its walls are opaque
  // geometry) and that by the occlusion (which then darkens the walls' corners too).
  renderer->SetPass(vtkISRRenderSteps::Make(shadows, ssao));

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetSize(800, 600);
  window->AddRenderer(renderer);
  renderer->ResetCamera();
  renderer->GetActiveCamera()->Azimuth(30);
  renderer->GetActiveCamera()->Elevation(20);
  renderer->ResetCamera();
  window->Render();

  vtkNew<vtkWindowToImageFilter> capture;
  capture->SetInput(window);
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(argv[2]);
  writer->SetInputConnection(capture->GetOutputPort());
  writer->Write();
  return 0;
}
