/**
 * @brief   What the analysis panels computed for: the scene's folder, the cache (a reload makes a
 *          new one), the variant, the step count and what else a panel depends on; a panel whose
 *          key is unchanged has nothing to compute again.
 */
#ifndef isrAnalysisSource_h
#define isrAnalysisSource_h

#include "vtkISRScene.h"

#include <cstdio>
#include <string>

class vtkISRCache;

/// "" without a scene.
inline std::string isrAnalysisSourceKey(
  const vtkISRScene* scene, const vtkISRCache* cache, int variant, const std::string& more = std::string())
{
  if (!scene)
    return std::string();
  char identity[32];
  std::snprintf(identity, sizeof(identity), "%p", static_cast<const void*>(cache));
  return scene->Directory + "\n" + identity + "\n" + std::to_string(variant) + "\n" + more + "\n" +
         std::to_string(scene->TimeSteps.size());
}

#endif
