/**
 * @class   vtkISRRenderSteps
 * @brief   Builds VTK's render steps with ISR passes in the opaque slot.
 *
 * vtkRenderStepsPass is a camera pass over a sequence of lights, opaque, translucent, volumetric
 * and overlay passes. The ISR passes that post-process opaque geometry (SSAO) belong in the opaque
 * slot: translucent geometry drawn after them is then not occluded (as in Molenaar 2016) and
 * still depth-tests against the depth they write.
 */
#ifndef vtkISRRenderSteps_h
#define vtkISRRenderSteps_h

#include "vtkISRPassesModule.h"

#include "vtkSmartPointer.h"

class vtkImageProcessingPass;
class vtkRenderPass;
class vtkRenderStepsPass;

namespace vtkISRRenderSteps
{
/**
 * VTK's vtkRenderStepsPass with its opaque step wrapped: `first` wraps VTK's opaque pass and
 * `second` wraps `first`. Null entries are skipped; none gives VTK's default steps.
 * `peelTranslucent`: the translucent step is VTK's dual depth peeling around its translucent
 * pass (order-independent transparency), else the translucent pass alone (in prop order).
 */
VTKISRPASSES_EXPORT vtkSmartPointer<vtkRenderStepsPass> Make(vtkImageProcessingPass* first = nullptr,
  vtkImageProcessingPass* second = nullptr, bool peelTranslucent = false);

/**
 * The same steps without the camera pass (lights, wrapped opaque, translucent, volumetric,
 * overlay): for renderers that set up the camera and clear themselves, such as ParaView's
 * synchronized renderers, whose render-pass slot runs inside their own camera pass (and, in
 * parallel, inside IceT's draw callback, where a second clear would be wrong).
 */
VTKISRPASSES_EXPORT vtkSmartPointer<vtkRenderPass> MakeWithoutCamera(
  vtkImageProcessingPass* first = nullptr, vtkImageProcessingPass* second = nullptr);
}

#endif
