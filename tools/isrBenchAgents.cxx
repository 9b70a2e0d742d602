// `isr bench agents` (and the end of `isr bench isr3d`): a frame of an ISR3D output's agents as
// spheres, drawn four ways in one window at 1280x720 from the same camera: vtkISRAgentMapper's
// ray-cast impostors, vtkGlyph3DMapper with VTK's default sphere (8 x 8),
// vtkPointGaussianMapper in its fastest opaque configuration (a shaded disc per agent, a triangle
// just around it; its depth is the disc's, not the sphere's) and VTK's own impostors
// (vtkOpenGLSphereMapper). Each agent has its own radius and the colour of its type. The fraction
// of the window each covers is reported beside its frame time: the four must draw the same
// pixels for the times to compare.
#include "isrBench.h"
#include "isrISR3DRun.h"

#include "vtkISRAgentMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkFloatArray.h"
#include "vtkGlyph3DMapper.h"
#include "vtkNew.h"
#include "vtkOpenGLSphereMapper.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPointGaussianMapper.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkWindowToImageFilter.h"
#include "vtkXMLPolyDataReader.h"

#include <chrono>
#include <stdexcept>

namespace
{
enum class AgentDrawing
{
  Impostors,
  Glyphs,
  PointGaussian,
  VtkSpheres
};

vtkSmartPointer<vtkMapper> MapperFor(AgentDrawing drawing)
{
  if (drawing == AgentDrawing::Impostors)
    return vtkSmartPointer<vtkISRAgentMapper>::New();
  if (drawing == AgentDrawing::VtkSpheres)
  {
    auto spheres = vtkSmartPointer<vtkOpenGLSphereMapper>::New();
    spheres->SetScaleArray("radius"); // read as floats
    return spheres;
  }
  if (drawing == AgentDrawing::Glyphs)
  {
    auto glyphs = vtkSmartPointer<vtkGlyph3DMapper>::New();
    vtkNew<vtkSphereSource> sphere;
    sphere->SetRadius(1.0);
    glyphs->SetSourceConnection(sphere->GetOutputPort());
    glyphs->SetScaleArray("radius");
    glyphs->SetScaleModeToScaleByMagnitude();
    return glyphs;
  }
  auto splats = vtkSmartPointer<vtkPointGaussianMapper>::New();
  splats->SetScaleArray("radius");
  splats->SetEmissive(0);
  splats->SetTriangleScale(1.0f);
  splats->SetSplatShaderCode("//VTK::Color::Impl\n"
                             "  float isrDisc = dot(offsetVCVSOutput.xy, offsetVCVSOutput.xy);\n"
                             "  if (isrDisc > 1.0) { discard; }\n"
                             "  diffuseColor *= sqrt(1.0 - isrDisc);\n");
  return splats;
}

double FrameMs(vtkRenderWindow* window)
{
  const auto start = std::chrono::steady_clock::now();
  window->Render();
  window->WaitForCompletion();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

double CoveredFraction(vtkRenderWindow* window)
{
  const std::vector<unsigned char> pixels = isrBenchPixels(window);
  std::size_t covered = 0;
  for (std::size_t i = 0; i + 2 < pixels.size(); i += 3)
    covered += (pixels[i] | pixels[i + 1] | pixels[i + 2]) != 0;
  return static_cast<double>(covered) / static_cast<double>(pixels.size() / 3);
}

vtkSmartPointer<vtkPolyData> ReadAgents(const std::string& file)
{
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(file.c_str());
  reader->Update();
  auto agents = vtkSmartPointer<vtkPolyData>::New();
  agents->ShallowCopy(reader->GetOutput());
  vtkDataArray* radii = agents->GetPointData()->GetArray("radius");
  if (!radii || !agents->GetPointData()->GetArray("typeId"))
    throw std::runtime_error(file + ": not an ISR3D output (no radius or typeId)");
  // The glyph and Gaussian mappers read the radii as they are; ISR3D writes them as doubles.
  vtkNew<vtkFloatArray> radii32;
  radii32->DeepCopy(radii);
  radii32->SetName("radius");
  agents->GetPointData()->AddArray(radii32);
  agents->GetPointData()->SetActiveScalars("typeId");
  // VTK's sphere mapper draws nothing for points without cells (the others ignore the cells).
  vtkNew<vtkCellArray> vertices;
  for (vtkIdType agent = 0; agent < agents->GetNumberOfPoints(); ++agent)
    vertices->InsertNextCell(1, &agent);
  agents->SetVerts(vertices);
  return agents;
}
}

void isrBenchAgentFrames(const isrBenchContext& context, const std::string& suite, const std::string& file)
{
  vtkSmartPointer<vtkPolyData> agents = ReadAgents(file);
  context.Report(suite, "agents_drawn", static_cast<double>(agents->GetNumberOfPoints()), "agents");
  struct Drawing
  {
    AgentDrawing Kind;
    const char* Name;
    double Ms = 0, Covered = 0;
  };
  Drawing drawings[] = { { AgentDrawing::Impostors, "agents" }, { AgentDrawing::Glyphs, "glyphs" },
    { AgentDrawing::PointGaussian, "point_gaussian" }, { AgentDrawing::VtkSpheres, "vtk_spheres" } };
  vtkNew<vtkRenderWindow> window;
  window->SetSize(1280, 720);
  window->SetMultiSamples(0);
  vtkNew<vtkRenderer> renderer;
  window->AddRenderer(renderer);
  vtkNew<vtkActor> actor;
  renderer->AddActor(actor);
  // One camera for the three, around the spheres' bounds.
  vtkNew<vtkCamera> view;
  {
    vtkNew<vtkISRAgentMapper> bounding;
    bounding->SetInputData(agents);
    renderer->ResetCamera(bounding->GetBounds());
    view->DeepCopy(renderer->GetActiveCamera());
    view->Elevation(20);
    view->Zoom(1.4);
  }
  for (Drawing& drawing : drawings)
  {
    vtkSmartPointer<vtkMapper> mapper = MapperFor(drawing.Kind);
    mapper->SetInputDataObject(0, agents);
    mapper->SetScalarRange(4, 9); // ISR3D's 3D agent types, SMC to ECM
    actor->SetMapper(mapper);
    renderer->GetActiveCamera()->DeepCopy(view);
    renderer->ResetCameraClippingRange();
    window->Render(); // upload
    // The camera turns a little each frame: nothing of a frame is reused.
    const int frames = std::max(3, context.Repeats);
    std::vector<double> times;
    for (int frame = 0; frame < frames; ++frame)
    {
      renderer->GetActiveCamera()->Azimuth(frame % 2 ? 1.0 : -1.0);
      times.push_back(FrameMs(window));
    }
    drawing.Ms = isrMedian(times);
    drawing.Covered = CoveredFraction(window);
    if (!context.ImageDirectory.empty())
    {
      vtkNew<vtkWindowToImageFilter> grab;
      grab->SetInput(window);
      vtkNew<vtkPNGWriter> writer;
      writer->SetInputConnection(grab->GetOutputPort());
      writer->SetFileName((context.ImageDirectory + "/agents_" + drawing.Name + ".png").c_str());
      writer->Write();
    }
    actor->SetMapper(nullptr);
    mapper->ReleaseGraphicsResources(window);
    context.Report(suite, std::string("frame_ms_") + drawing.Name, drawing.Ms, "ms");
    context.Report(suite, std::string("covered_") + drawing.Name, drawing.Covered, "fraction");
  }
  context.Report(suite, "speedup_vs_glyphs", drawings[1].Ms / drawings[0].Ms, "ratio");
  context.Report(suite, "ratio_to_point_gaussian", drawings[0].Ms / drawings[2].Ms, "ratio");
}

int isrBenchAgents(const isrBenchContext& context)
{
  isrISR3D::SyntheticRun synthetic;
  synthetic.Outputs = 2; // the second has a neointima, as isr3d's
  synthetic.Scale = context.Size == "small" ? 1.0 : context.Size == "large" ? 8.0 : 4.0;
  const std::string run = context.WorkDirectory + "/isr3d-run";
  isrISR3D::WriteSyntheticRun(run, synthetic);
  isrBenchAgentFrames(context, "agents", run + "/vessel_000240.vtp");
  return 0;
}
