/**
 * @class   vtkISRScene
 * @brief   The scene model: variants, elements, time steps, attributes, file patterns, limits.
 *
 * A scene file (`.isr`, JSON, docs/scene-format.md) describes a time series of surface meshes in
 * several variants (full, clipped) and elements (stent, lumen, wall). Mesh files are found through
 * a pattern such as `{variant}/{element}/t{timestep:04}.bin`; per-vertex attributes follow the
 * naming convention of the original viewer, `mesh.bin` + `mesh.<attribute>.bin`.
 *
 * Cached limits (bounds, vertex and triangle counts per variant, element and time step) make
 * opening a scene cost only the parse of this file (Molenaar 2016, section 3.2: moving the
 * collection of limits to pre-processing fixed the start-up time). Without them the headers are
 * read instead (vtkISRSceneVerify::ReadLimits).
 *
 * Every path is resolved relative to the scene's folder and must stay inside it unless
 * AllowOutsidePaths is set: a scene from a colleague cannot make the viewer read /etc.
 */
#ifndef vtkISRScene_h
#define vtkISRScene_h

#include "vtkISRCoreModule.h"
#include "vtkISRJson.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

class VTKISRCORE_EXPORT vtkISRScene
{
public:
  static constexpr int FormatVersion = 1;

  struct Element
  {
    std::string Name;
    std::array<double, 3> Color{ { 0.8, 0.8, 0.8 } };
    double Specular = 0.3;
    double SpecularPower = 30.0;
    bool Visible = true; ///< shown when the scene opens (optional "visible" in the file)
  };

  struct TimeStep
  {
    std::int64_t Index = 0; ///< substituted for {timestep} in file patterns
    double Time = 0.0;      ///< physical time, strictly increasing
  };

  struct Attribute
  {
    std::string Name;
    std::string Unit;
    bool HasRange = false;
    std::array<double, 2> Range{ { 0.0, 0.0 } }; ///< over the whole series
    /// The smallest value above 0 over the series (where a log scale can start); 0: not known
    /// or none. Optional in the file ("smallest_positive").
    double SmallestPositive = 0.0;
    std::vector<std::string> Elements; ///< empty: every element has it
  };

  struct Limits
  {
    std::array<double, 6> Bounds{ {} };
    std::uint64_t Vertices = 0;
    std::uint64_t Triangles = 0;
  };

  struct LoadOptions
  {
    bool AllowOutsidePaths = false;
  };

  std::string Name;
  std::string LengthUnit;
  std::string TimeUnit;
  std::vector<std::string> Variants;
  std::vector<Element> Elements;
  std::vector<TimeStep> TimeSteps;
  std::vector<Attribute> Attributes;
  std::string MeshPattern;
  std::string ProxyPattern; ///< empty: the scene has no proxies
  /// The vessel's axis direction (optional "axis" in the file; ISR3D's runs are along x): what
  /// the quantities along the vessel are measured on. All zero: not given (then found from the
  /// lumen, see vtkISRVesselQuantities).
  std::array<double, 3> Axis{ { 0.0, 0.0, 0.0 } };
  bool HasAxis() const { return this->Axis[0] != 0.0 || this->Axis[1] != 0.0 || this->Axis[2] != 0.0; }

  /// Folder that relative paths are resolved against (the scene file's folder).
  std::string Directory;
  bool AllowOutsidePaths = false;

  /// Loads and validates a scene file. Throws std::runtime_error "PATH: problem".
  static vtkISRScene Load(const std::string& path, const LoadOptions& options);
  static vtkISRScene Load(const std::string& path);
  /// Validates a parsed document; `source` names it in errors.
  static vtkISRScene FromJson(const vtkISRJson& document, const std::string& directory,
    const std::string& source, const LoadOptions& options);

  vtkISRJson ToJson() const;
  /// Writes the scene file atomically (temporary file, then rename).
  void Save(const std::string& path) const;

  /// Checks names, patterns, times and limits; throws with a message naming the field.
  void Validate() const;

  int FindVariant(const std::string& name) const;
  /// The time steps' times, in order.
  std::vector<double> GetTimes() const;
  int FindElement(const std::string& name) const;
  int FindAttribute(const std::string& name) const;
  bool ElementHasAttribute(int element, int attribute) const;

  std::string MeshPath(int variant, int element, int timestep) const;
  std::string ProxyPath(int variant, int element, int timestep) const;
  bool HasProxies() const { return !this->ProxyPattern.empty(); }
  /// `mesh.bin` -> `mesh.<attribute>.bin` (the original viewer's convention).
  static std::string AttributePath(const std::string& meshPath, const std::string& attribute);

  bool HasCachedLimits() const { return !this->CachedLimits.empty(); }
  const Limits& GetLimits(int variant, int element, int timestep) const;
  void SetLimits(int variant, int element, int timestep, const Limits& limits);
  /// Allocates (zeroed) limits for every variant, element and time step.
  void ResetLimits();
  void ClearLimits() { this->CachedLimits.clear(); }
  /// Union of the cached bounds over all time steps of a variant (-1: all variants).
  std::array<double, 6> GetSeriesBounds(int variant = -1) const;

  /// Substitutes a pattern. Exposed for tests and `isr convert`.
  std::string ExpandPattern(const std::string& pattern, int variant, int element, int timestep) const;

private:
  std::string Resolve(const std::string& relative) const;
  std::size_t LimitsIndex(int variant, int element, int timestep) const;

  std::vector<Limits> CachedLimits;
};

#endif
