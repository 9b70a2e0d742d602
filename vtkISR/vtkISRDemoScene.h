/**
 * @class   vtkISRDemoScene
 * @brief   Generates a synthetic, physically plausible stented coronary artery scene.
 *
 * The vessel runs along z (millimetres). Elements:
 *  - `stent`: diamond cells formed by two families of helical struts crossing each other, closed
 *    by a hoop at each end, swept as thin tubes on the initial lumen surface (half embedded);
 *  - `lumen`: the blood-facing surface, radius R0 - h(theta, z, t), where the neointima thickness h
 *    grows over time (saturating), most strongly next to the struts and at the stent edges, until
 *    it covers the struts;
 *  - `wall`: the outer vessel wall (with mild positive remodelling), closed at the vessel ends and,
 *    in the `clipped` variant, along the cut, so the tissue between lumen and wall is a solid.
 * Variants: `full` and `clipped` (the half y >= 0, the cut faces closed).
 * Attributes on the lumen: `wss`, wall shear stress of Poiseuille flow with the local radius,
 * tau = 4 mu Q / (pi r^3) in Pa, lowered in the recirculation next to uncovered struts; and
 * `thickness`, h in mm. Every mesh has a low-polygon proxy generated from the same functions.
 *
 * Deterministic for a given seed (its own SplitMix64, no std distributions). Time steps are
 * generated in parallel threads; the scene file carries cached limits and attribute ranges.
 */
#ifndef vtkISRDemoScene_h
#define vtkISRDemoScene_h

#include "vtkISRCoreModule.h"

#include <cstdint>
#include <functional>
#include <string>

namespace vtkISRDemoScene
{
enum class Size
{
  Small,  ///< < 50 k vertices per time step: tests
  Medium, ///< ~ 150 k vertices per time step
  Large   ///< ~ 1.5 M vertices per time step, like the thesis's data
};

struct Options
{
  int TimeSteps = 20;
  Size MeshSize = Size::Small;
  std::uint64_t Seed = 1;
  int Threads = 0; ///< 0: one per core
  bool Proxies = true;
  /// Called with the fraction done (0..1) from the calling thread.
  std::function<void(double)> Progress;
};

VTKISRCORE_EXPORT bool ParseSize(const std::string& text, Size& size);
VTKISRCORE_EXPORT const char* SizeName(Size size);

/// Writes the scene into `directory` (created if missing); returns the scene file's path.
/// Throws std::runtime_error on IO errors.
VTKISRCORE_EXPORT std::string Generate(const std::string& directory, const Options& options);

/// Scene file name inside the directory.
VTKISRCORE_EXPORT const char* SceneFileName();
}

#endif
