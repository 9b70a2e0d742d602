#include "isrHeadless.h"

#include "vtkISRDemoScene.h"
#include "vtkISRSceneView.h"
#include "vtkISRViewOptions.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>

std::string isrHeadless::DemoScene()
{
  const char* cache = std::getenv("XDG_CACHE_HOME");
  const char* home = std::getenv("HOME");
  const std::filesystem::path base = cache && *cache ? cache : std::string(home ? home : "/tmp") + "/.cache";
  const std::filesystem::path directory = base / "isr-viewer" / "demo";
  const std::filesystem::path scene = directory / vtkISRDemoScene::SceneFileName();
  if (!std::filesystem::exists(scene))
  {
    std::cerr << "isr-viewer: generating the demo scene into " << directory.string() << "\n";
    vtkISRDemoScene::Options options;
    vtkISRDemoScene::Generate(directory.string(), options);
  }
  return scene.string();
}

int isrHeadless::Run(const vtkISRViewOptions& options)
{
  try
  {
    const std::filesystem::path output(options.Screenshot);
    if (output.has_parent_path() && !std::filesystem::is_directory(output.parent_path()))
      throw std::runtime_error(
        "--screenshot: the folder \"" + output.parent_path().string() + "\" does not exist");
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(options.Size[0], options.Size[1]);
    vtkNew<vtkRenderer> renderer;
    renderer->SetBackground(1.0, 1.0, 1.0);
    window->AddRenderer(renderer);
    vtkNew<vtkISRSceneView> view;
    view->SetRenderer(renderer);
    view->SetReaderSettings(options.CacheBudgetMB, 0, options.IOThreads);
    view->Open(options.Scene.empty() ? DemoScene() : options.Scene);
    view->Apply(options);
    view->Update();
    window->Render();
    if (!view->GetErrors().empty())
    {
      std::string text;
      for (const auto& error : view->GetErrors())
        text += (text.empty() ? "" : "\n") + error;
      throw std::runtime_error(text);
    }
    // The frame as rendered: a window-to-image filter would render again without the passes.
    const int* size = window->GetSize();
    vtkNew<vtkUnsignedCharArray> pixels;
    window->GetPixelData(0, 0, size[0] - 1, size[1] - 1, 0, pixels);
    vtkNew<vtkImageData> image;
    image->SetDimensions(size[0], size[1], 1);
    pixels->SetNumberOfComponents(3);
    image->GetPointData()->SetScalars(pixels);
    vtkNew<vtkPNGWriter> writer;
    writer->SetInputData(image);
    writer->SetFileName(options.Screenshot.c_str());
    writer->Write();
    if (writer->GetErrorCode() != 0 || !std::filesystem::exists(output))
      throw std::runtime_error(options.Screenshot + ": cannot write the PNG");
    return 0;
  }
  catch (const std::exception& error)
  {
    std::cerr << "isr-viewer: " << error.what() << "\n";
    return 1;
  }
}
