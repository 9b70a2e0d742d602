#include "isrHeadless.h"

#include "vtkISRAnimationExport.h"
#include "vtkISRDemoScene.h"
#include "vtkISRFrameOutput.h"
#include "vtkISRScene.h"
#include "vtkISRSceneView.h"
#include "vtkISRScreenshot.h"
#include "vtkISRViewOptions.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <unistd.h>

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

namespace
{
/// What the options ask to write: "" when nothing or exactly one of the three outputs.
std::string CheckOneOutput(const vtkISRViewOptions& options)
{
  const int outputs = !options.Screenshot.empty() + !options.Movie.empty() + !options.Frames.empty();
  return outputs > 1 ? "give one of --screenshot, --movie and --frames" : "";
}

}

vtkISRFrameOutput::Settings isrHeadless::OutputSettings(const vtkISRViewOptions& options)
{
  vtkISRFrameOutput::Settings settings;
  settings.Type = options.Movie.empty() ? vtkISRFrameOutput::Kind::Series : vtkISRFrameOutput::Kind::Movie;
  settings.Path = options.Movie.empty() ? options.Frames : options.Movie;
  settings.FramesPerSecond = options.FramesPerSecond;
  settings.Width = options.Size[0];
  settings.Height = options.Size[1];
  settings.Transparent = options.Transparent;
  return settings;
}

namespace
{

/// Every name and value checked before the scene is read or anything rendered.
void CheckOutput(const vtkISRViewOptions& options)
{
  if (const std::string error = CheckOneOutput(options); !error.empty())
    throw std::runtime_error(error);
  if (!options.Screenshot.empty())
  {
    const std::filesystem::path output(options.Screenshot);
    if (const std::string error = vtkISRScreenshot::CheckName(options.Screenshot); !error.empty())
      throw std::runtime_error("--screenshot: " + error);
    if (options.Transparent &&
        vtkISRScreenshot::FormatOf(options.Screenshot) != vtkISRScreenshot::Format::PNG)
      throw std::runtime_error(
        "--screenshot: " + options.Screenshot + ": JPEG has no transparency (--transparent needs .png)");
    if (output.has_parent_path() && !std::filesystem::is_directory(output.parent_path()))
      throw std::runtime_error(
        "--screenshot: the folder \"" + output.parent_path().string() + "\" does not exist");
    return;
  }
  if (const std::string error = vtkISRFrameOutput::Check(isrHeadless::OutputSettings(options));
      !error.empty())
    throw std::runtime_error((options.Movie.empty() ? "--frames: " : "--movie: ") + error);
}

void Export(vtkISRSceneView* view, vtkRenderWindow* window, const vtkISRViewOptions& options)
{
  std::vector<long long> indices;
  for (const auto& step : view->GetScene()->TimeSteps)
    indices.push_back(step.Index);
  const auto frames = vtkISRAnimationPlan::Frames(indices, options.TimeSteps, options.Orbit);
  auto output = vtkISRFrameOutput::Open(isrHeadless::OutputSettings(options));
  const std::string name = options.Movie.empty() ? options.Frames : options.Movie;
  isrHeadless::ProgressLine progress(name);
  vtkISRAnimationExport::Timing timing;
  const std::string error = vtkISRAnimationExport::Run(
    view, window, frames, *output, options.Transparent,
    [&](int done, int total) { return progress(done, total); }, &timing);
  if (!error.empty())
    throw std::runtime_error(error);
  output->Commit();
  std::cerr << "isr-viewer: " << name << ": " << timing.Summary() << "\n";
}
}

isrHeadless::ProgressLine::ProgressLine(const std::string& output)
  : Output(output)
  , Terminal(::isatty(2) != 0)
{
}

bool isrHeadless::ProgressLine::operator()(int done, int total)
{
  const double elapsed = std::chrono::duration<double>(Clock::now() - this->Start).count();
  const double left = elapsed / done * (total - done);
  const int tenth = done * 10 / total;
  if (!this->Terminal && tenth == this->LastTenth && done != total)
    return true;
  this->LastTenth = tenth;
  char line[160];
  std::snprintf(
    line, sizeof(line), "isr-viewer: %s: frame %d/%d, %.0f s left", this->Output.c_str(), done, total, left);
  std::cerr << (this->Terminal ? "\r" : "") << line << (this->Terminal && done != total ? "" : "\n")
            << std::flush;
  return true;
}

isrHeadless::OffscreenView::OffscreenView(
  const vtkISRViewOptions& options, const std::string& scene, const std::array<int, 2>& size, bool animation)
{
  this->Window->SetOffScreenRendering(1);
  this->Window->SetMultiSamples(0);
  this->Window->SetAlphaBitPlanes(options.Transparent ? 1 : 0);
  this->Window->SetSize(size[0], size[1]);
  this->Renderer->SetBackground(1.0, 1.0, 1.0);
  this->Renderer->SetBackgroundAlpha(options.Transparent ? 0.0 : 1.0);
  this->Window->AddRenderer(this->Renderer);
  this->View->SetRenderer(this->Renderer);
  this->View->SetReaderSettings(
    options.CacheBudgetMB, animation ? options.PrefetchWindow : 0, options.IOThreads);
  this->View->SetGPUPool(animation && options.GPUPool);
  for (const auto& warning : this->View->GetColorMapWarnings())
    std::cerr << "isr-viewer: warning: " << warning << "\n";
  for (const auto& file : options.ColorMapFiles)
    this->View->LoadColorMapFile(file);
  this->View->Open(scene);
  this->View->Apply(options);
}

void isrHeadless::OffscreenView::Update()
{
  this->View->Update();
  if (this->View->GetErrors().empty())
    return;
  std::string text;
  for (const auto& error : this->View->GetErrors())
    text += (text.empty() ? "" : "\n") + error;
  throw std::runtime_error(text);
}

int isrHeadless::Run(const vtkISRViewOptions& options)
{
  try
  {
    CheckOutput(options);
    const bool animation = options.Screenshot.empty();
    if (!options.Compare.empty())
      return animation ? CompareAnimation(options) : CompareScreenshot(options);
    OffscreenView offscreen(
      options, options.Scene.empty() ? DemoScene() : options.Scene, options.Size, animation);
    // Reader errors come from the update; Write renders the one frame.
    offscreen.Update();
    if (!offscreen.View->GetColorRangeNote().empty())
      std::cerr << "isr-viewer: notice: " << offscreen.View->GetColorRangeNote() << "\n";
    if (animation)
      Export(offscreen.View, offscreen.Window, options);
    else
    {
      offscreen.Window->Render();
      if (!vtkISRScreenshot::WriteImage(
            vtkISRScreenshot::Capture(offscreen.Window, options.Transparent), options.Screenshot))
        throw std::runtime_error(options.Screenshot + ": cannot write the image");
    }
    return 0;
  }
  catch (const std::exception& error)
  {
    std::cerr << "isr-viewer: " << error.what() << "\n";
    return 1;
  }
}
