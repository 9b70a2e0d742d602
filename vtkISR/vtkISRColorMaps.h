/**
 * @class   vtkISRColorMaps
 * @brief   Colormaps and colour scales: built-in, loaded from JSON, exported as ParaView presets.
 *
 * As in the original viewer (Molenaar 2016, section 5.1), an attribute value is first mapped to a
 * position in [0, 1] by a scale, then to a colour by a colormap; both are extensible without
 * recompiling. Here both are data, not code: a colormap is a list of control points interpolated
 * linearly in RGB, a scale is a type with parameters. The same definitions drive the CPU
 * reference (Evaluate, ToPosition) and the GLSL the colour-mapping shader is built from
 * (GLSLPosition), so the two cannot drift apart. Formats: docs/colormaps.md.
 *
 * Scales: linear; log (base 10; values <= 0 and a range reaching <= 0 are clamped to the
 * positive floor max(range max * 1e-6, smallest positive bound), so zeros map to the bottom of
 * the scale instead of producing NaN); sqrt (signed: -sqrt(-x) below 0); symlog (linear within
 * +-threshold, logarithmic outside, for signed attributes); power (x^exponent on the normalised
 * value).
 */
#ifndef vtkISRColorMaps_h
#define vtkISRColorMaps_h

#include "vtkISRCoreModule.h"
#include "vtkISRJson.h"

#include <array>
#include <string>
#include <vector>

namespace vtkISRColorMaps
{
struct ControlPoint
{
  double Position; ///< 0..1
  std::array<double, 3> Color;
};

struct ColorMap
{
  std::string Name;
  std::vector<ControlPoint> Points; ///< sorted by position, first at 0, last at 1
  bool Diverging = false;           ///< meant for signed data (centre at 0.5)
};

enum class ScaleType
{
  Linear,
  Log,
  Sqrt,
  SymLog,
  Power
};

struct Scale
{
  std::string Name;
  ScaleType Type = ScaleType::Linear;
  double Parameter = 1.0; ///< symlog: linear threshold (fraction of the range); power: exponent
};

/// Colour at a position in [0, 1] (clamped), components 0..1.
VTKISRCORE_EXPORT std::array<double, 3> Evaluate(const ColorMap& map, double position);

/// Where a log scale over [low, high] starts: low, or high * 1e-6 when low is below that.
VTKISRCORE_EXPORT double LogFloor(double low, double high);

/// Position in [0, 1] (clamped) of `value` within [low, high] under `scale`.
VTKISRCORE_EXPORT double ToPosition(const Scale& scale, double value, double low, double high);

/// GLSL: `float isrScalePosition(float value, float low, float high)` for `scale`.
VTKISRCORE_EXPORT std::string GLSLPosition(const Scale& scale);

/// Tick values for a scale bar, each a round number within [low, high]: for log, the decades, or
/// over less than two decades 1, 2 and 5 times each (and `low` itself when it lies well below
/// the first tick, so the bar shows where it starts); else
/// multiples of the largest step of 1, 2 or 5 times a power of ten that gives at least `count`
/// - 1 intervals (zero is exactly zero). A range of one value (low == high) has that value as its only tick.
VTKISRCORE_EXPORT std::vector<double> Ticks(const Scale& scale, double low, double high, int count = 5);

/// A printf format that prints every one of `ticks` with the digits that tell them apart and no
/// more (0.2 not 0.200000, 5000 not 5e+03).
VTKISRCORE_EXPORT std::string TickFormat(const std::vector<double>& ticks);

/// The registry: built-ins first, then user definitions (which may not replace a built-in).
class VTKISRCORE_EXPORT Registry
{
public:
  Registry(); ///< with the built-ins

  const std::vector<ColorMap>& GetColorMaps() const { return this->Maps; }
  const std::vector<Scale>& GetScales() const { return this->Scales; }
  const ColorMap* FindColorMap(const std::string& name) const;
  const Scale* FindScale(const std::string& name) const;

  /// Loads a JSON file with "colormaps" and/or "scales" (docs/colormaps.md). Throws
  /// std::runtime_error naming the file and the problem; on error nothing is added.
  void LoadFile(const std::string& path);
  /// Loads every *.json in `directory` (missing directory: nothing). Errors are collected in
  /// `errors` (one per bad file); the good files are still loaded.
  void LoadDirectory(const std::string& directory, std::vector<std::string>& errors);
  /// $XDG_CONFIG_HOME/isr-viewer/colormaps (or ~/.config/isr-viewer/colormaps).
  static std::string UserDirectory();

  /// ParaView's colour preset format: a JSON array of {"Name", "ColorSpace", "RGBPoints"}.
  vtkISRJson ToParaViewPresets() const;

private:
  std::vector<ColorMap> Maps;
  std::vector<Scale> Scales;
};

/// 256 RGB8 texels of a colormap, what the shader's 1-D texture holds.
VTKISRCORE_EXPORT std::vector<unsigned char> Texels(const ColorMap& map, int count = 256);
}

#endif
