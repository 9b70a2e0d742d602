/**
 * @brief   A point's attribute over the time steps: at every step, the value on the surface
 *          nearest the point (vtkISRSurfaceProbe's rule), read straight from the BIN files
 *          through the cache.
 *
 * The rule, per step: the nearest point over the query's elements' full meshes (not proxies);
 * the value is the attribute of the element that point lies on, NaN when that element lacks it.
 * A step whose mesh cannot be read gives a row that is not Found and an error naming the file
 * (the other steps go on); a step where no element has a triangle is not Found without error;
 * an attribute file whose value count is not the mesh's vertex count is not read (an error naming
 * it; the value is NaN). Indices outside the scene throw std::invalid_argument.
 *
 * No polydata, no rendering: each step's files are pinned (vtkISRCache::Get), scanned once and
 * released, while the next steps are prefetched, so it runs on any thread (the cache is
 * thread-safe) and never waits for a frame. `cancelled`, when given, is asked before each step.
 */
#ifndef vtkISRPointHistory_h
#define vtkISRPointHistory_h

#include "vtkISRAnalysisModule.h"
#include "vtkISRSurfaceProbe.h"

#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

class vtkISRCache;
class vtkISRScene;

namespace vtkISRPointHistory
{
struct Query
{
  std::array<double, 3> Point{ {} };
  int Variant = 0;
  std::vector<int> Elements;  ///< scene indices; empty: every element
  int Attribute = -1;         ///< scene index; -1: positions only
  std::vector<int> TimeSteps; ///< scene indices; empty: every step, in order
  /// Prefetch the next steps while one is scanned. vtkISRCache::Prefetch replaces the cache's
  /// prefetch set, so only a cache of its own (isr probe, the bench) should; on a viewer's cache
  /// the steps are read one by one.
  bool PrefetchAhead = false;
};

struct Row
{
  int TimeStep = 0;
  bool Found = false;
  int Element = -1; ///< the element the nearest point lies on
  vtkISRSurfaceProbe::Sample Sample;
  double Value = 0.0; ///< NaN when not found or the element lacks the attribute
};

/// One row per step of the query, in its order.
VTKISRANALYSIS_EXPORT std::vector<Row> Compute(vtkISRCache& cache, const vtkISRScene& scene,
  const Query& query, std::vector<std::string>& errors, const std::function<bool()>& cancelled = {});

/// "FILE: N values for the mesh's M vertices: not read": an attribute file that does not fit
/// its mesh (the probes and quantities never index past its end).
VTKISRANALYSIS_EXPORT std::string CountProblem(const vtkISRScene& scene, int variant, int element, int step,
  int attribute, std::uint64_t values, std::uint64_t vertices);

/// The elements that have `attribute` (all elements for -1): what a probe of an attribute looks at
/// when no element is named, so the stent next to the wall does not hide the wall's value.
VTKISRANALYSIS_EXPORT std::vector<int> ElementsWith(const vtkISRScene& scene, int attribute);
}

#endif
