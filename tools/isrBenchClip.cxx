// `isr bench clip`: a clip plane dragged across the demo in isr-viewer's view (vtkISRSceneView,
// 1280x720, the GPU pool on, every element shown): a frame per plane position against a frame
// with nothing changed, and against VTK's vtkClipPolyData run for the same cut and drawn. The caps'
// share is the difference to the same drag without caps.
#include "isrBench.h"

#include "vtkISRClipPlane.h"
#include "vtkISRResidencyPool.h"
#include "vtkISRSceneReader.h"
#include "vtkISRSceneView.h"

#include "vtkActor.h"
#include "vtkBoundingBox.h"
#include "vtkCamera.h"
#include "vtkClipPolyData.h"
#include "vtkMapper.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPlane.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkWindowToImageFilter.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace
{
constexpr int Positions = 20;

struct Drag
{
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkISRSceneView> View;
  std::array<double, 3> Centre{}, Normal{};
  double HalfDepth = 1.0; ///< half the model's extent along the normal

  explicit Drag(const std::string& path)
  {
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0); // as isr-viewer's window
    this->Window->SetSize(1280, 720);
    this->Renderer->SetBackground(1, 1, 1);
    this->Window->AddRenderer(this->Renderer);
    this->View->SetRenderer(this->Renderer);
    this->View->SetGPUPool(true);
    this->View->Open(path);
    this->View->SetTimeStep(-1);
    this->View->ResetCamera();
    for (int i = 0; i < 400 && (!this->View->IsShownInFull() || this->View->GetResidencyPool()->WantsFrame());
         ++i)
      this->Frame();
    double bounds[6];
    this->View->GetReader()->GetSeriesBounds(bounds);
    vtkBoundingBox box(bounds);
    box.GetCenter(this->Centre.data());
    // As View > Clip Planes adds a plane: facing away from the camera.
    this->Renderer->GetActiveCamera()->GetDirectionOfProjection(this->Normal.data());
    this->HalfDepth = 0.0;
    for (int c = 0; c < 3; ++c)
      this->HalfDepth += 0.5 * std::abs(this->Normal[c]) * (bounds[2 * c + 1] - bounds[2 * c]);
  }

  double Frame()
  {
    const auto start = std::chrono::steady_clock::now();
    this->View->Update();
    this->Window->Render();
    this->Window->WaitForCompletion();
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  }

  /// Position i of the drag: across the model's bounds along the normal, from 90 % of the way to
  /// the near side to 90 % of the way to the far side.
  vtkISRClipPlane At(int i) const
  {
    vtkISRClipPlane plane;
    const double offset = this->HalfDepth * 0.9 * (-1.0 + 2.0 * i / (Positions - 1));
    for (int c = 0; c < 3; ++c)
      plane.Origin[c] = this->Centre[c] + offset * this->Normal[c];
    plane.Normal = this->Normal;
    return plane;
  }

  std::vector<double> DragFrames(bool caps)
  {
    this->View->SetClipCaps(caps);
    std::vector<double> times;
    this->View->SetClipPlanes({ this->At(0) });
    this->Frame(); // the shader with clipping (and caps) compiles once
    for (int i = 0; i < Positions; ++i)
    {
      this->View->SetClipPlanes({ this->At(i) });
      times.push_back(this->Frame());
    }
    return times;
  }

  /// VTK's way: vtkClipPolyData on every element's mesh for each position, the cut drawn by
  /// plain mappers (an upload each time), in the same window and camera.
  std::vector<double> FilterFrames()
  {
    std::vector<vtkSmartPointer<vtkPolyData>> meshes; // held: hiding the elements releases them
    std::vector<std::array<double, 3>> colors;
    for (int e = 0; e < this->View->GetNumberOfElements(); ++e)
    {
      vtkActor* actor = this->View->GetElementActor(e);
      meshes.push_back(vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput()));
      std::array<double, 3> color;
      actor->GetProperty()->GetColor(color.data());
      colors.push_back(color);
    }
    this->View->SetClipPlanes({});
    this->View->SetGPUPool(false);
    for (int e = 0; e < this->View->GetNumberOfElements(); ++e)
      this->View->SetElementVisible(e, false);
    this->View->Update();
    std::vector<vtkSmartPointer<vtkClipPolyData>> clips;
    std::vector<vtkSmartPointer<vtkActor>> actors;
    vtkNew<vtkPlane> plane;
    for (std::size_t e = 0; e < meshes.size(); ++e)
    {
      auto clip = vtkSmartPointer<vtkClipPolyData>::New();
      clip->SetInputData(meshes[e]);
      clip->SetClipFunction(plane);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(clip->GetOutputPort());
      mapper->ScalarVisibilityOff();
      auto actor = vtkSmartPointer<vtkActor>::New();
      actor->SetMapper(mapper);
      actor->GetProperty()->SetColor(colors[e].data());
      this->Renderer->AddActor(actor);
      clips.push_back(clip);
      actors.push_back(actor);
    }
    std::vector<double> times;
    for (int i = 0; i < Positions; ++i)
    {
      const auto cut = this->At(i);
      plane->SetOrigin(cut.Origin.data());
      plane->SetNormal(cut.Normal.data());
      times.push_back(this->Frame()); // the filters run in the render's pipeline update
    }
    for (auto& actor : actors)
      this->Renderer->RemoveActor(actor);
    return times;
  }

  void Save(const std::string& file)
  {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(this->Window);
    vtkNew<vtkPNGWriter> png;
    png->SetInputConnection(grab->GetOutputPort());
    png->SetFileName(file.c_str());
    png->Write();
  }
};

void Measure(const isrBenchContext& context, const std::string& size, const std::string& suffix)
{
  isrBenchContext sized = context;
  sized.Size = size;
  sized.WorkDirectory = context.WorkDirectory + "/" + size; // a demo scene of each size
  std::filesystem::create_directories(sized.WorkDirectory);
  Drag drag(isrBenchDemo(sized, 2, size.c_str(), true));
  std::vector<double> still;
  for (int i = 0; i < Positions; ++i)
    still.push_back(drag.Frame());
  const double staticMs = isrMedian(still);
  const double capsMs = isrMedian(drag.DragFrames(true));
  if (!context.ImageDirectory.empty())
  {
    drag.View->SetClipPlanes({ drag.At(Positions / 2) });
    drag.Frame();
    drag.Save(context.ImageDirectory + "/clip" + suffix + ".png");
  }
  const double bareMs = isrMedian(drag.DragFrames(false));
  const double filterMs = isrMedian(drag.FilterFrames());
  const std::string suite = "clip";
  context.Report(suite, "frame_ms_static" + suffix, staticMs, "ms");
  context.Report(suite, "clip_ms" + suffix, capsMs, "ms");
  context.Report(suite, "clip_ms_without_caps" + suffix, bareMs, "ms");
  context.Report(suite, "clip_filter_ms" + suffix, filterMs, "ms");
  context.Report(suite, "clip_over_static_frame" + suffix, capsMs / staticMs, "x");
  context.Report(suite, "speedup_vs_clip_filter" + suffix, filterMs / capsMs, "x");
  context.Report(suite, "cap_share" + suffix, std::max(0.0, capsMs - bareMs) / capsMs, "");
  // However fast the clipping, a clipped frame costs at least a frame: the most the speedup can
  // be where the render itself takes that long.
  context.Report(suite, "speedup_bound_by_render" + suffix, filterMs / staticMs, "x");
}
}

int isrBenchClip(const isrBenchContext& context)
{
  // The headline figures are the medium demo's; the large one's carry "_large".
  if (context.Size.empty() || context.Size == "medium")
    Measure(context, "medium", "");
  if (context.Size.empty() || context.Size == "large")
    Measure(context, "large", "_large");
  if (context.Size == "small")
    Measure(context, "small", "_small");
  return 0;
}
