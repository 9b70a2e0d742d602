/**
 * @class   vtkISRViewOptions
 * @brief   The viewer's options, declared once: command line, persisted settings and UI share them.
 *
 * As in F3D, every option is defined once, in the option schema (vtkISR/isrOptions.json, compiled
 * into vtkISROptionSchema.h): name, type, default, range, unit, help, scope and whether it
 * persists as a setting. This table binds each to a member (typed options: parsing and range
 * checks from the schema) or to a parser of its own (values with a syntax, such as LO,HI), so
 * `isr-viewer --help`, the headless command line, the QSettings keys and the settings dialog
 * cannot drift apart: the settings key of an option is its command-line name. Numbers are read
 * and written in the C locale whatever the process's locale. Parsing never throws past Parse():
 * a bad value becomes an error message naming the option.
 */
#ifndef vtkISRViewOptions_h
#define vtkISRViewOptions_h

#include "vtkISRAnimationPlan.h"
#include "vtkISRClipPlane.h"
#include "vtkISROptionSchema.h"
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
  std::string ColorMap = vtkISROptionSchema::colormap::Default;
  std::string Scale = vtkISROptionSchema::scale::Default;
  std::vector<std::string> ColorMapFiles;                          ///< --colormap-file, repeatable
  std::string RangeMode = vtkISROptionSchema::range_mode::Default; ///< series, current or manual
  bool HasRange = false;                                           ///< --range LO,HI (implies manual)
  std::array<double, 2> Range{ { 0.0, 1.0 } };
  bool HasCutoff = false;
  std::array<double, 2> Cutoff{ { 0.0, 0.0 } };
  /// --opacity ELEMENT=F, repeatable: (element name, opacity in [0, 1]); checked against the
  /// scene when applied.
  std::vector<std::pair<std::string, double>> Opacities;
  std::vector<vtkISRClipPlane> ClipPlanes; ///< --clip, repeatable (checked when parsed)
  std::vector<std::string> Unclipped;      ///< --unclipped ELEMENT, repeatable
  bool Caps = vtkISROptionSchema::caps::Default;
  bool SSAO = vtkISROptionSchema::ssao::Default;
  bool ShadowCube = vtkISROptionSchema::shadow_cube::Default;
  bool ShadowElementColors = vtkISROptionSchema::shadow_element_colors::Default;
  bool HasCamera = false;
  std::array<double, 3> Camera{ { 0.0, 0.0, 1.0 } }; ///< azimuth, elevation (degrees), zoom
  std::array<int, 2> Size{ { 1280, 720 } };
  std::string
    Screenshot; ///< non-empty: render one frame offscreen into this PNG or JPEG (by its extension) and exit
  std::string Compare; ///< non-empty: run B shown beside the scene (--compare)
  std::string Movie;   ///< non-empty: export the time steps into this movie and exit
  std::string Frames;  ///< non-empty: export the time steps into this image series pattern and exit
  vtkISRAnimationPlan::Range TimeSteps; ///< --timesteps (default: every step)
  int FramesPerSecond = vtkISROptionSchema::fps::Default;
  double Orbit = vtkISROptionSchema::orbit::Default;
  bool Transparent = vtkISROptionSchema::transparent::Default;
  bool Follow = vtkISROptionSchema::follow::Default;        ///< reload when the scene file changes
  std::string Legend = vtkISROptionSchema::legend::Default; ///< right, left, bottom, top or off
  std::string Title;
  bool TimeLabel = vtkISROptionSchema::time_label::Default;
  std::string TimeFormat = vtkISROptionSchema::time_format::Default;
  bool Help = false;

  // Settings (persisted by the app); what each means is in the schema's help.
  double CacheBudgetMB = vtkISROptionSchema::cache_budget::Default;
  int PrefetchWindow = vtkISROptionSchema::prefetch_window::Default;
  int IOThreads = vtkISROptionSchema::io_threads::Default;
  bool GPUPool = vtkISROptionSchema::gpu_pool::Default;
  double UploadBudgetMB = vtkISROptionSchema::upload_budget::Default;
  int ShadowResolution = vtkISROptionSchema::shadow_resolution::Default;
  double ShadowStrength = vtkISROptionSchema::shadow_strength::Default;
  double ShadowPadding = vtkISROptionSchema::shadow_padding::Default;
  double SSAORadius = vtkISROptionSchema::ssao_radius::Default;
  double SSAORelativeRadius = vtkISROptionSchema::ssao_relative_radius::Default;
  int SSAOKernelSize = vtkISROptionSchema::ssao_kernel_size::Default;
  double SSAOIntensity = vtkISROptionSchema::ssao_intensity::Default;
  std::string SSAOMode = vtkISROptionSchema::ssao_mode::Default; ///< horizon or thesis
  int SSAOBlur = vtkISROptionSchema::ssao_blur::Default;
  double SSAOResolution = vtkISROptionSchema::ssao_resolution::Default;
  bool CutoffLayers = vtkISROptionSchema::cutoff_layers::Default;
  bool FrameTimes = vtkISROptionSchema::frame_times::Default; ///< never in saved images

  struct Option
  {
    std::string Name;  ///< command-line name without "--", and the settings key
    std::string Value; ///< value syntax for the help ("" for a flag)
    std::string Help;
    bool Setting;                                                             ///< persisted by the app
    std::function<std::string(vtkISRViewOptions&, const std::string&)> Parse; ///< "" or an error
    std::function<std::string(const vtkISRViewOptions&)> Format;
    const vtkISROptionSchema::Option* Schema; ///< type, default, range and unit
  };
  /// The table of every option.
  static const std::vector<Option>& Table();
  static const Option* Find(const std::string& name);

  /// Parses argv[1..] (split by CLI11, applied by the table); returns "" or an error message
  /// naming the offending argument. A non-repeatable option given twice is an error.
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
