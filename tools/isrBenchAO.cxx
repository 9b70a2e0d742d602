// `isr bench ao`: how closely each ambient-occlusion pass follows ray-traced ambient occlusion
// (isrAOGroundTruth) on the frames it draws: the clipped demo vessel, a crease with a closed
// form and a stented tube, at radii of 1, 3 and 6 % of the diagonal, 640x360, kernel 32, blur on.
#include "isrAOCases.h"
#include "isrAOGroundTruth.h"
#include "isrBench.h"

#include "vtkISRDemoScene.h"
#include "vtkISRRenderSteps.h"
#include "vtkISRSSAOPass.h"

#include "vtkCamera.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkRenderStepsPass.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <stdexcept>

namespace
{
constexpr int Width = 640, Height = 360, KernelSize = 32, Rays = 256;
constexpr double RadiusFractions[] = { 0.01, 0.03, 0.06 };

/// A pass as the suite switches it on, for a world radius.
struct Pass
{
  std::string Name;
  std::function<void(vtkRenderer*, double)> Use;
};

std::vector<Pass> Passes(vtkISRSSAOPass* isr)
{
  auto ours = [isr](int mode, double resolution, int blur = vtkISROptionSchema::ssao_blur::Default)
  {
    return [isr, mode, resolution, blur](vtkRenderer* renderer, double radius)
    {
      renderer->SetUseSSAO(false);
      isr->SetBlurRadius(blur);
      isr->SetMode(mode);
      isr->SetResolutionScale(resolution);
      isr->SetKernelSize(KernelSize);
      isr->SetRadius(radius);
      renderer->SetPass(vtkISRRenderSteps::Make(isr));
    };
  };
  auto vtk = [isr](vtkRenderer* renderer, double radius)
  {
    renderer->SetPass(nullptr);
    renderer->SetUseSSAO(true);
    renderer->SetSSAOKernelSize(KernelSize);
    renderer->SetSSAORadius(radius);
    renderer->SetSSAOBias(isr->GetBias() * radius); // the same fraction of the radius as ours
    renderer->SetSSAOBlur(true);
  };
  // The first is the default (the schema's resolution and blur), whose headlines carry no suffix.
  namespace schema = vtkISROptionSchema;
  return { { "horizon",
             ours(vtkISRSSAOPass::Horizon, schema::ssao_resolution::Default, schema::ssao_blur::Default) },
    { "horizon_half", ours(vtkISRSSAOPass::Horizon, 0.5, 1) },
    { "horizon_full", ours(vtkISRSSAOPass::Horizon, 1.0, 1) },
    { "horizon_full_blur0", ours(vtkISRSSAOPass::Horizon, 1.0, 0) },
    { "thesis", ours(vtkISRSSAOPass::Thesis, 0.5) }, { "thesis_full", ours(vtkISRSSAOPass::Thesis, 1.0) },
    { "vtk", vtk } };
}

void Plain(vtkRenderer* renderer)
{
  renderer->SetPass(nullptr);
  renderer->SetUseSSAO(false);
}

double MedianFrameMs(vtkRenderWindow* window, int frames)
{
  std::vector<double> times;
  for (int i = 0; i < frames + 2; ++i)
  {
    const auto start = std::chrono::steady_clock::now();
    window->Render();
    window->WaitForCompletion();
    if (i >= 2)
      times.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  return isrMedian(times);
}

/// Grey image of values in [0, 1] (NaN: mid-blue), or of differences (red: the pass darker than
/// the truth, blue: lighter, white: equal; full colour at 0.5).
void WriteImage(const std::string& path, const std::vector<float>& values, bool difference)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(Width, Height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* rgb = static_cast<unsigned char*>(image->GetScalarPointer());
  for (std::size_t i = 0; i < values.size(); ++i)
  {
    unsigned char* p = rgb + 3 * i;
    const float v = values[i];
    if (std::isnan(v))
    {
      p[0] = 60, p[1] = 70, p[2] = 110;
      continue;
    }
    if (!difference)
    {
      p[0] = p[1] = p[2] = static_cast<unsigned char>(255.0 * std::clamp(v, 0.0f, 1.0f));
      continue;
    }
    const double t = std::clamp(std::abs(v) * 2.0, 0.0, 1.0);
    const auto fade = static_cast<unsigned char>(255.0 * (1.0 - t));
    p[0] = v < 0 ? 255 : fade;
    p[1] = fade;
    p[2] = v < 0 ? fade : 255;
  }
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(path.c_str());
  writer->SetInputData(image);
  writer->Write();
}

struct Measured
{
  isrAOAgreement Agreement;
  double FrameMs = 0;
};

/// One case: every pass at every radius against the truth of the same frame.
std::map<std::string, std::vector<Measured>> MeasureCase(
  const isrAOCase& shape, const isrBenchContext& context, int frames, const std::string& suite)
{
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(Width, Height);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1, 1, 1);
  window->AddRenderer(renderer);
  shape.Show(renderer);
  const isrAOGroundTruth truth(shape.Surfaces());
  vtkNew<vtkISRSSAOPass> isr;
  const std::vector<Pass> passes = Passes(isr);
  std::map<std::string, std::vector<Measured>> results;
  for (double fraction : RadiusFractions)
  {
    const double radius = fraction * shape.Diagonal();
    const std::string tag = shape.Name + "_r" + std::to_string(static_cast<int>(std::lround(fraction * 100)));
    Plain(renderer);
    const double plainMs = MedianFrameMs(window, frames);
    const std::vector<unsigned char> plain = isrBenchPixels(window);
    const std::vector<float> ao = truth.Frame(renderer, radius, Rays);
    context.Report(suite, tag + "_frame_ms_plain", plainMs, "ms");
    if (!context.ImageDirectory.empty())
      WriteImage(context.ImageDirectory + "/ao_" + tag + "_truth.png", ao, false);
    for (const Pass& pass : passes)
    {
      pass.Use(renderer, radius);
      Measured m;
      m.FrameMs = MedianFrameMs(window, frames);
      const std::vector<unsigned char> drawn = isrBenchPixels(window);
      m.Agreement = isrCompareWithTruth(ao, plain, drawn);
      results[pass.Name].push_back(m);
      const std::string name = tag + "_" + pass.Name;
      context.Report(suite, name + "_pearson", m.Agreement.Pearson, "");
      context.Report(suite, name + "_strength_a", m.Agreement.StrengthA, "");
      context.Report(suite, name + "_residual_ao", m.Agreement.ResidualAO, "AO");
      context.Report(suite, name + "_halo", m.Agreement.Halo, "");
      context.Report(suite, name + "_frame_ms", m.FrameMs, "ms");
      if (!context.ImageDirectory.empty())
      {
        std::vector<float> darkening = isrDarkening(ao, plain, drawn), difference(ao.size());
        for (std::size_t i = 0; i < ao.size(); ++i)
          difference[i] = darkening[i] - ao[i];
        WriteImage(context.ImageDirectory + "/ao_" + name + ".png", darkening, false);
        WriteImage(context.ImageDirectory + "/ao_" + name + "_difference.png", difference, true);
      }
    }
  }
  return results;
}

/// The ground truth against the crease's closed form, along the floor at right angles to the wall.
double CreaseTruthError(double radius)
{
  const isrAOCase crease = isrAOCrease();
  const isrAOGroundTruth truth({ crease.Meshes[0], crease.Meshes[1] });
  double worst = 0;
  for (int i = 0; i <= 40; ++i)
  {
    const double distance = 1.2 * radius * (i + 0.5) / 41.0;
    const double traced = truth.Visibility({ distance, 0, 0 }, { 0, 0, 1 }, radius, 4 * Rays, i + 1);
    worst = std::max(worst, std::abs(traced - isrCreaseVisibility(distance, radius)));
  }
  return worst;
}
}

int isrBenchAO(const isrBenchContext& context)
{
  const std::string suite = "ao";
  vtkISRDemoScene::Options options;
  options.TimeSteps = 1;
  options.Proxies = false;
  options.MeshSize = vtkISRDemoScene::Size::Medium;
  if (!context.Size.empty() && !vtkISRDemoScene::ParseSize(context.Size, options.MeshSize))
    throw std::runtime_error("--size: \"" + context.Size + "\" is not small, medium or large");
  isrAOCase vessel;
  vessel.Name = "vessel";
  for (const isrBenchSurface& surface :
    isrBenchClippedVessel(vtkISRDemoScene::Generate(context.WorkDirectory + "/demo", options)))
  {
    vessel.Meshes.push_back(surface.Mesh);
    vessel.Colors.push_back(surface.Color);
  }
  vtkNew<vtkCamera> view;
  isrBenchClippedVesselView(view);
  view->GetPosition(vessel.Position.data());
  view->GetFocalPoint(vessel.FocalPoint.data());
  view->GetViewUp(vessel.ViewUp.data());
  vessel.ViewAngle = view->GetViewAngle();

  for (double fraction : RadiusFractions)
    context.Report(suite,
      "truth_crease_max_error_r" + std::to_string(static_cast<int>(std::lround(fraction * 100))),
      CreaseTruthError(fraction * std::sqrt(12.0)), "AO");
  const int frames = std::max(3, context.Repeats);
  std::map<std::string, std::vector<Measured>> all;
  for (const isrAOCase& shape : { vessel, isrAOCrease(), isrAOStentedTube() })
    for (auto& [pass, measured] : MeasureCase(shape, context, frames, suite))
      all[pass].insert(all[pass].end(), measured.begin(), measured.end());
  // Headlines: the worst case of each figure; the default mode's without a suffix.
  vtkNew<vtkISRSSAOPass> defaults;
  const std::string defaultMode = vtkISRSSAOPass::ModeName(defaults->GetMode());
  for (const auto& [pass, measured] : all)
  {
    double pearson = 1, strength = std::numeric_limits<double>::max(), halo = 0, residual = 0;
    for (const Measured& m : measured)
    {
      pearson = std::min(pearson, m.Agreement.Pearson);
      strength = std::min(strength, m.Agreement.StrengthA);
      halo = std::max(halo, m.Agreement.Halo);
      residual = std::max(residual, m.Agreement.ResidualAO);
    }
    const std::string suffix = pass == defaultMode ? "" : "_" + pass;
    context.Report(suite, "pearson_min" + suffix, pearson, "");
    context.Report(suite, "strength_a_min" + suffix, strength, "");
    context.Report(suite, "halo_max" + suffix, halo, "");
    context.Report(suite, "residual_ao_max" + suffix, residual, "AO");
  }
  return 0;
}
