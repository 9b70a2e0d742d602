/**
 * @class   vtkISRSceneVerify
 * @brief   Checks every file of a scene: headers, checksums, index ranges, limits, attributes.
 *
 * What `isr verify` runs, and what a user runs after copying a scene from a cluster. Unlike a
 * reader, which validates only what it must to stay memory-safe, this reads every byte: payload
 * checksums, finite coordinates, cached limits against the headers, attribute files against
 * their meshes and the scene's series ranges, proxies likewise. Files are checked in parallel.
 * Also provides ReadLimits(), the header-only scan that replaces missing cached limits.
 */
#ifndef vtkISRSceneVerify_h
#define vtkISRSceneVerify_h

#include "vtkISRCoreModule.h"
#include "vtkISRScene.h"

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace vtkISRSceneVerify
{
struct Report
{
  std::vector<std::string> Problems;
  std::uint64_t FilesChecked = 0;
  std::uint64_t BytesChecked = 0;
};

VTKISRCORE_EXPORT Report Verify(const vtkISRScene& scene, int threads = 2);

/**
 * Reads the limits of every mesh from its header only (256 bytes each), in parallel, and stores
 * them in the scene. Throws std::runtime_error naming the first file that cannot be read.
 */
VTKISRCORE_EXPORT void ReadLimits(vtkISRScene& scene, int threads = 2);
/// As above, but collects one message per unreadable file in `errors` (their limits stay zero)
/// instead of throwing: a scene with a few broken files still opens.
VTKISRCORE_EXPORT void ReadLimits(vtkISRScene& scene, int threads, std::vector<std::string>& errors);

/// Runs `task(i)` for i in [0, count) on `threads` threads (work stealing by an atomic counter).
VTKISRCORE_EXPORT void ParallelFor(
  std::size_t count, int threads, const std::function<void(std::size_t)>& task);
}

#endif
