// vtkISRSceneView: the scene file read again, what is shown kept (Reload).
#include "vtkISRSceneView.h"

#include "vtkISRSceneViewInternals.h"

#include "vtkCamera.h"
#include "vtkNew.h"

#include <cmath>
#include <map>
#include <stdexcept>

namespace
{
/// What an element showed, kept by its name across a reload.
struct ElementState
{
  bool Visible, ColorMapped;
  double Opacity;
  unsigned int ClipMask;
};
}

int vtkISRSceneView::Reload(bool newestIfAtLast)
{
  Internals& in = *this->Internal;
  const vtkISRScene* scene = this->GetScene();
  if (!scene)
    throw std::runtime_error("Reload: no scene is open");
  const std::string path = in.FileName;
  const std::string variant = this->GetVariant();
  const auto& shownStep = scene->TimeSteps[in.TimeStep];
  const long long index = shownStep.Index;
  const double time = shownStep.Time;
  const bool atLast = in.TimeStep + 1 == static_cast<int>(scene->TimeSteps.size());
  const int steps = static_cast<int>(scene->TimeSteps.size());
  std::map<std::string, ElementState> elements;
  for (int e = 0; e < this->GetNumberOfElements(); ++e)
    elements[this->GetElementName(e)] = { in.Visible[e], in.ColorMapped[e], in.Opacity[e], in.ClipMask[e] };

  vtkNew<vtkCamera> camera; // Open fits the camera to the scene; a reload keeps the user's
  if (in.Renderer)
    camera->DeepCopy(in.Renderer->GetActiveCamera());

  this->Open(path); // throws naming the file; the scene shown until then stays

  if (in.Renderer)
  {
    in.Renderer->GetActiveCamera()->DeepCopy(camera);
    in.Renderer->ResetCameraClippingRange(in.ClippingBounds().data());
  }

  scene = this->GetScene();
  if (scene->FindVariant(variant) >= 0)
    this->SetVariant(variant);
  for (int e = 0; e < this->GetNumberOfElements(); ++e)
  {
    const auto kept = elements.find(this->GetElementName(e));
    if (kept == elements.end())
      continue; // a new element: shown as Open shows it
    this->SetElementVisible(e, kept->second.Visible);
    this->SetElementColorMapped(e, kept->second.ColorMapped);
    this->SetElementOpacity(e, kept->second.Opacity);
    this->SetElementClipMask(e, kept->second.ClipMask);
  }
  // The step shown before, by its index; else the one nearest its time.
  int step = 0;
  for (int s = 0; s < static_cast<int>(scene->TimeSteps.size()); ++s)
  {
    if (scene->TimeSteps[s].Index == index)
    {
      step = s;
      break;
    }
    if (std::abs(scene->TimeSteps[s].Time - time) < std::abs(scene->TimeSteps[step].Time - time))
      step = s;
  }
  if (newestIfAtLast && atLast)
    step = static_cast<int>(scene->TimeSteps.size()) - 1;
  this->SetTimeStep(step);
  this->Update();
  return static_cast<int>(scene->TimeSteps.size()) - steps;
}
