/**
 * @file    vtkISRSceneRequests.h
 * @brief   The cache requests for a scene's files: which key and which path an element's mesh,
 *          proxy and attribute files have at a time step.
 *
 * The scene reader (current step and prefetch) and the GPU residency pool (steps it uploads and
 * proxies) ask the same cache for the same files; one definition keeps their keys equal, so one
 * finds what the other loaded.
 */
#ifndef vtkISRSceneRequests_h
#define vtkISRSceneRequests_h

#include "vtkISRCache.h"
#include "vtkISRCoreModule.h"

#include <vector>

class vtkISRScene;

namespace vtkISRSceneRequests
{
/// The mesh (attribute < 0) or an attribute file of an element at a step, full or proxy.
VTKISRCORE_EXPORT vtkISRCache::Request Make(
  const vtkISRScene& scene, int variant, int element, int step, bool proxy, int attribute = -1);

/// The element's mesh, then each of `attributes` the element has.
VTKISRCORE_EXPORT std::vector<vtkISRCache::Request> ForElement(const vtkISRScene& scene, int variant,
  int element, int step, bool proxy, const std::vector<int>& attributes);
}

#endif
