// vtkISRSceneView: clip planes and caps (vtkISRCutoffMapper, vtkISRClipShader).
#include "vtkISRSceneView.h"

#include "vtkISRSceneViewInternals.h"

#include <stdexcept>

void vtkISRSceneView::SetClipPlanes(const std::vector<vtkISRClipPlane>& planes)
{
  const std::string problem = vtkISRClipPlane::CheckAll(planes);
  if (!problem.empty())
    throw std::runtime_error("--clip: " + problem);
  Internals& in = *this->Internal;
  if (planes == in.ClipPlanes)
    return;
  in.ClipPlanes = planes;
  in.ApplyClippingEverywhere();
  this->Modified();
}

const std::vector<vtkISRClipPlane>& vtkISRSceneView::GetClipPlanes() const
{
  return this->Internal->ClipPlanes;
}

void vtkISRSceneView::SetElementClipMask(int element, unsigned int mask)
{
  Internals& in = *this->Internal;
  if (element < 0 || element >= this->GetNumberOfElements() || in.ClipMask[element] == mask)
    return;
  in.ClipMask[element] = mask;
  in.ApplyClipping(element, in.Actors[element]);
  in.Pool->ForEachActor(element, [&](vtkActor* actor) { in.ApplyClipping(element, actor); });
  this->Modified();
}

unsigned int vtkISRSceneView::GetElementClipMask(int element) const
{
  const Internals& in = *this->Internal;
  return element >= 0 && element < this->GetNumberOfElements() ? in.ClipMask[element] : ~0u;
}

void vtkISRSceneView::SetClipCaps(bool on)
{
  Internals& in = *this->Internal;
  if (on == in.ClipCaps)
    return;
  in.ClipCaps = on;
  in.ApplyClippingEverywhere();
  this->Modified();
}

bool vtkISRSceneView::GetClipCaps() const
{
  return this->Internal->ClipCaps;
}
