#include "isrHeadless.h"

#include "vtkISRDemoScene.h"
#include "vtkISRSceneView.h"
#include "vtkISRScreenshot.h"
#include "vtkISRViewOptions.h"

#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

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
    if (const std::string error = vtkISRScreenshot::CheckName(options.Screenshot); !error.empty())
      throw std::runtime_error("--screenshot: " + error);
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
    // One frame: nothing to prefetch or spread, so no GPU pool (vtkISRSceneView default).
    view->SetReaderSettings(options.CacheBudgetMB, 0, options.IOThreads);
    for (const auto& warning : view->GetColorMapWarnings())
      std::cerr << "isr-viewer: warning: " << warning << "\n";
    for (const auto& file : options.ColorMapFiles)
      view->LoadColorMapFile(file);
    view->Open(options.Scene.empty() ? DemoScene() : options.Scene);
    view->Apply(options);
    // Reader errors come from the update; Write renders the one frame.
    view->Update();
    if (!view->GetErrors().empty())
    {
      std::string text;
      for (const auto& error : view->GetErrors())
        text += (text.empty() ? "" : "\n") + error;
      throw std::runtime_error(text);
    }
    if (!view->GetColorRangeNote().empty())
      std::cerr << "isr-viewer: notice: " << view->GetColorRangeNote() << "\n";
    if (!vtkISRScreenshot::Write(window, options.Screenshot))
      throw std::runtime_error(options.Screenshot + ": cannot write the image");
    return 0;
  }
  catch (const std::exception& error)
  {
    std::cerr << "isr-viewer: " << error.what() << "\n";
    return 1;
  }
}
