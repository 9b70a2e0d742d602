/**
 * @brief   Quantities of a stented vessel per time step, from its surfaces: lumen volume, the
 *          narrowest cross-section and where it is, percent area stenosis, neointima volume, and
 *          each attribute's area-weighted mean and percentiles per element.
 *
 * The rules (lengths and areas in the scene's length unit):
 * - Elements by name: `lumen` (required), `stent` and `neointima` (optional).
 * - Axis: the query's, else the scene's (`axis` in the scene file), else the lumen's principal
 *   axis at the first step computed, kept for every step so positions compare over time.
 * - Sections: vtkISRVesselSections::Cut of the lumen, `Sections` slabs over its extent.
 * - Lumen volume: vtkMassProperties when the lumen is closed (a cast), else the sections' sum of
 *   area x slab length (an open tube between its ends). NaN when neither applies (the lumen of a
 *   clipped variant, open and cut open).
 * - The stented segment is the stent's extent along the axis (no stent: the whole lumen). The
 *   minimum area is the smallest section area in it; the reference area is the mean of the
 *   sections' areas on each side outside it (proximal and distal means averaged; one side alone
 *   when the other has none; NaN without a stent); percent area stenosis is
 *   100 x (1 - minimum / reference).
 * - Neointima volume: 0 for an empty `neointima` element (none yet), a closed one's
 *   vtkMassProperties volume; else (no such element, or an open one), within the
 *   stented segment, per slab the area inside the stent's mid-surface (a circle halfway between
 *   the slab's innermost and outermost stent points, measured across the axis from the section's
 *   centre: a strut's centreline, whatever its mesh's vertex spacing) less the lumen's, at least
 *   0, times the slab length (NaN when no closed section lies in the stented segment). NaN
 *   without a stent or neointima.
 * - Attribute statistics: per element and attribute the element has, vertex values weighted by
 *   a third of the area of their triangles, so the numbers do not depend on how finely a region
 *   is meshed: the mean and the 5th, 50th and 95th percentiles (the smallest value whose
 *   cumulative weight reaches the fraction).
 * A file that cannot be read leaves that step's quantities that need it NaN, with an error
 * naming the file: no lumen, every quantity; an unreadable stent, those of the stented segment
 * and the neointima found from it; an unreadable neointima, its volume. A step whose lumen has
 * fewer than two points is all NaN (and the axis, when found from the lumen, is found at the next
 * step that has one). An attribute file whose value count is not its mesh's is left out.
 */
#ifndef vtkISRVesselQuantities_h
#define vtkISRVesselQuantities_h

#include "vtkISRAnalysisModule.h"
#include "vtkISRVesselSections.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

class vtkISRCache;
class vtkISRScene;
class vtkPolyData;

namespace vtkISRVesselQuantities
{
struct Query
{
  int Variant = 0;
  int Sections = 200;
  std::array<double, 3> Axis{ {} }; ///< all zero: the scene's, else the lumen's principal axis
  std::vector<int> Attributes;      ///< scene indices; empty: every attribute
  std::vector<int> TimeSteps;       ///< scene indices; empty: every step
};

struct AttributeStatistics
{
  int Element = -1;
  int Attribute = -1;
  double Mean = 0.0, P05 = 0.0, P50 = 0.0, P95 = 0.0;
};

struct Step
{
  int TimeStep = 0;
  double LumenVolume = 0.0;
  double MinimumArea = 0.0;
  double MinimumAreaPosition = 0.0; ///< along the unit axis
  double ReferenceArea = 0.0;
  double AreaStenosisPercent = 0.0;
  double NeointimaVolume = 0.0;
  std::vector<AttributeStatistics> Attributes;
  vtkISRVesselSections::Sections Sections;
};

struct Result
{
  std::array<double, 3> Axis{ {} }; ///< unit
  std::string AxisSource;           ///< "query", "scene" or "lumen principal axis"
  std::vector<Step> Steps;
};

/// Throws std::runtime_error when the scene has no `lumen` element or the query is invalid.
/// `progress` gets the fraction done before each step; when `cancelled` says so (asked before
/// each step) the steps measured so far are returned.
VTKISRANALYSIS_EXPORT Result Compute(vtkISRCache& cache, const vtkISRScene& scene, const Query& query,
  std::vector<std::string>& errors, const std::function<void(double)>& progress = {},
  const std::function<bool()>& cancelled = {});

/// The axis by the rule above: `given` unless zero (throws when it is not a direction), else
/// `scene` unless zero or not finite, else the lumen's principal axis; `source` ("query", "scene"
/// or "lumen principal axis") is set once one applied.
VTKISRANALYSIS_EXPORT std::array<double, 3> ChooseAxis(const std::array<double, 3>& given,
  const std::array<double, 3>& scene, vtkPolyData* lumen, std::string& source);

/// The area-weighted statistics of one per-vertex attribute on a triangle surface (rule above).
VTKISRANALYSIS_EXPORT AttributeStatistics Statistics(vtkPolyData* surface, const float* values);

/// One step's surfaces.
struct Surfaces
{
  vtkPolyData* Lumen = nullptr;
  vtkPolyData* Stent = nullptr;     ///< null: the scene has none (or it could not be read)
  vtkPolyData* Neointima = nullptr; ///< null: the scene has none (or it could not be read)
  bool StentUnreadable = false;     ///< the scene has a stent whose file could not be read
  bool NeointimaUnreadable = false; ///< the same for the neointima
};

/// A step whose every quantity is NaN (not measured: no lumen).
VTKISRANALYSIS_EXPORT Step Unmeasured(int timeStep);

/// The quantities of one step from its surfaces (rules above).
VTKISRANALYSIS_EXPORT Step Measure(const Surfaces& surfaces, const std::array<double, 3>& axis, int sections);
}

#endif
