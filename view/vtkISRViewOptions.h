/**
 * @class   vtkISRViewOptions
 * @brief   The viewer's options, declared once: command line, persisted settings and UI share them.
 *
 * As in F3D, each option is one entry of a table (name, value syntax, help, whether it persists as
 * a setting) with its parser and formatter, so `isr-viewer --help`, the headless command line and
 * the QSettings keys cannot drift apart: the settings key of an option is its command-line name.
 * Parsing never throws past Parse(): a bad value becomes an error message naming the option.
 */
#ifndef vtkISRViewOptions_h
#define vtkISRViewOptions_h

#include "vtkISRViewModule.h"

#include <array>
#include <functional>
#include <string>
#include <vector>

class vtkISRScene;

struct VTKISRVIEW_EXPORT vtkISRViewOptions
{
  // What is shown (command line only).
  std::string Scene; ///< positional; empty: the built-in demo scene
  /// --timestep INDEX: the scene's own time step index (as in its file names).
  bool HasTimeStepIndex = false;
  long long TimeStepIndex = 0;
  /// --step K: the time step at position K (0: the first; negative counts from the end, -1: last).
  bool HasStep = false;
  int Step = 0;
  std::string Variant;   ///< empty: the scene's first
  std::string Attribute; ///< empty: no colour mapping
  std::string ColorMap = "cool-to-warm";
  std::string Scale = "linear";
  std::vector<std::string> ColorMapFiles; ///< --colormap-file, repeatable
  std::string RangeMode = "series";       ///< series, current or manual
  bool HasRange = false;                  ///< --range LO,HI (implies manual)
  std::array<double, 2> Range{ { 0.0, 1.0 } };
  bool HasCutoff = false;
  std::array<double, 2> Cutoff{ { 0.0, 0.0 } };
  /// --opacity ELEMENT=F, repeatable: (element name, opacity in [0, 1]); checked against the
  /// scene when applied.
  std::vector<std::pair<std::string, double>> Opacities;
  bool SSAO = false;
  bool ShadowCube = false;
  bool ShadowElementColors = false; ///< each element's shadow in its own colour
  bool HasCamera = false;
  std::array<double, 3> Camera{ { 0.0, 0.0, 1.0 } }; ///< azimuth, elevation (degrees), zoom
  std::array<int, 2> Size{ { 1280, 720 } };
  std::string Screenshot; ///< non-empty: render one frame offscreen into this PNG and exit
  bool Help = false;

  // Settings (persisted by the app).
  double CacheBudgetMB = 0.0; ///< 0: a quarter of the memory
  int PrefetchWindow = 2;
  int IOThreads = 2;
  bool GPUPool = true;          ///< vtkISRResidencyPool: neighbouring steps resident, spread uploads
  double UploadBudgetMB = 64.0; ///< the most the pool uploads in one frame (its budget adapts below)
  int ShadowResolution = 1024;
  double SSAORadius = 0.0; ///< world units; 0: relative to the scene
  int SSAOKernelSize = 32;
  double SSAOIntensity = 2.0;
  int SSAOBlur = 2;
  bool CutoffLayers = true; ///< cutoff changes composited from depth-peeled layers
  bool FrameTimes = false;  ///< the frame-time overlay (never in saved images)

  struct Option
  {
    std::string Name;  ///< command-line name without "--", and the settings key
    std::string Value; ///< value syntax for the help ("" for a flag)
    std::string Help;
    bool Setting;                                                             ///< persisted by the app
    std::function<std::string(vtkISRViewOptions&, const std::string&)> Parse; ///< "" or an error
    std::function<std::string(const vtkISRViewOptions&)> Format;
  };
  /// The table of every option.
  static const std::vector<Option>& Table();
  static const Option* Find(const std::string& name);

  /// Parses argv[1..]; returns "" or an error message naming the offending argument.
  std::string Parse(int argc, const char* const* argv);
  /// Sets one option from text (the settings path); "" or an error.
  std::string Set(const std::string& name, const std::string& value);
  std::string Get(const std::string& name) const;
  /// The position of the time step --timestep or --step chooses in `scene` (0 when neither);
  /// throws std::runtime_error with the valid indices or range when there is no such step.
  int ResolveTimeStep(const vtkISRScene& scene) const;
  /// The usage text generated from the table.
  static std::string Usage(const std::string& program);
};

#endif
