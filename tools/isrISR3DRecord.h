/**
 * @brief   How an ISR3D run was converted, kept beside its scene so that converting the run
 *          again adds its new outputs exactly as the first ones were made.
 *
 * `isr convert` writes `isr3d-run.json` into the scene's folder with the scene file. Converting
 * into a folder that has one adds the outputs of the same run (its base name) that the scene
 * lacks, with the recorded time step, cut plane and surface options: the result equals
 * converting every output at once. An option given again must have its recorded value: another
 * value would make steps that do not compare, so it is refused, naming the option.
 */
#ifndef isrISR3DRecord_h
#define isrISR3DRecord_h

#include <string>

namespace isrISR3D
{
struct ConversionRecord
{
  static constexpr const char* FileName = "isr3d-run.json";
  static constexpr int FormatVersion = 1;

  std::string BaseName;
  bool Checkpoints = false;     ///< converted from the run's checkpoints (.dat), not its outputs
  double TimeStepHours = 0.0;   ///< hours per iteration; 0: the times were given (--time)
  double CutY = 0.0;            ///< the clipped variant's plane
  double RadiusScale = 0.0;     ///< --agent-scale
  double SpacingOfRadius = 0.0; ///< --agent-spacing
  double ProxyFraction = 0.0;   ///< --proxy-fraction
  std::string CellData;         ///< --cell-data
  bool Lumen = true;            ///< not --no-lumen
  std::string Nan;              ///< --nan as given; empty: not given

  /// Writes the record (replacing a file there); throws naming the file.
  void Save(const std::string& path) const;
  /// Reads a record; throws "PATH: problem" for a missing, malformed or newer file.
  static ConversionRecord Load(const std::string& path);
};
}

#endif
