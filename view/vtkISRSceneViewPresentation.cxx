// vtkISRSceneView: a second view showing what another shows (CopyPresentation).
#include "vtkISRSceneView.h"

#include "vtkISRSSAOPass.h"
#include "vtkISRSceneViewInternals.h"
#include "vtkISRShadowCubePass.h"

#include "vtkCamera.h"
#include "vtkRenderer.h"

#include <stdexcept>

namespace
{
/// The settings a user chooses (not the bounds, which each view derives from its scene).
void CopyPassSettings(vtkISRSSAOPass* from, vtkISRSSAOPass* to)
{
  to->SetRadius(from->GetRadius());
  to->SetRelativeRadius(from->GetRelativeRadius());
  to->SetBias(from->GetBias());
  to->SetMode(from->GetMode());
  to->SetKernelSize(from->GetKernelSize());
  to->SetBlurRadius(from->GetBlurRadius());
  to->SetResolutionScale(from->GetResolutionScale());
  to->SetIntensity(from->GetIntensity());
  to->SetNormalsFromDepth(from->GetNormalsFromDepth());
}

void CopyPassSettings(vtkISRShadowCubePass* from, vtkISRShadowCubePass* to)
{
  to->SetPadding(from->GetPadding());
  to->SetDepthResolution(from->GetDepthResolution());
  to->SetShadowStrength(from->GetShadowStrength());
  to->SetShadowColor(from->GetShadowColor());
  to->SetWallColor(from->GetWallColor());
  to->SetElementColors(from->GetElementColors());
  to->SetOutline(from->GetOutline());
}
}

void vtkISRSceneView::CopyPresentation(const vtkISRSceneView* other)
{
  const Internals& from = *other->Internal;
  if (other->GetNumberOfElements() != this->GetNumberOfElements())
    throw std::runtime_error("CopyPresentation: the two views show scenes with different elements");
  this->SetVariant(other->GetVariant());
  for (int e = 0; e < this->GetNumberOfElements(); ++e)
  {
    this->SetElementVisible(e, other->GetElementVisible(e));
    this->SetElementColorMapped(e, other->GetElementColorMapped(e));
    this->SetElementOpacity(e, other->GetElementOpacity(e));
    this->SetElementClipMask(e, other->GetElementClipMask(e));
  }
  this->SetClipPlanes(other->GetClipPlanes());
  this->SetClipCaps(other->GetClipCaps());
  this->SetAttribute(from.Attribute);
  this->SetColorMap(from.ColorMap);
  this->SetScale(from.Scale);
  this->SetManualRange(from.ManualRange[0], from.ManualRange[1]);
  this->SetRangeMode(from.Mode);
  if (from.HasCutoff)
    this->SetCutoff(from.Cutoff[0], from.Cutoff[1]);
  else
    this->ClearCutoff();
  this->SetScalarBarVisible(from.ScalarBarWanted);
  this->SetTitle(other->GetTitle());
  this->SetLegendPlacement(other->GetLegendPlacement());
  this->SetTimeLabel(other->GetTimeLabel());
  this->SetTimeFormat(from.Annotations.GetTimeFormat());
  this->SetSSAO(other->GetSSAO());
  this->SetShadowCube(other->GetShadowCube());
  this->SetCutoffLayers(other->GetCutoffLayers());
  CopyPassSettings(other->GetSSAOPass(), this->GetSSAOPass());
  CopyPassSettings(other->GetShadowCubePass(), this->GetShadowCubePass());
  this->SetTimeStep(other->GetTimeStep());
  Internals& in = *this->Internal;
  if (in.Renderer && from.Renderer)
  {
    in.Renderer->GetActiveCamera()->DeepCopy(from.Renderer->GetActiveCamera());
    in.Renderer->SetBackground(from.Renderer->GetBackground());
    in.Renderer->ResetCameraClippingRange(in.ClippingBounds().data());
  }
}
