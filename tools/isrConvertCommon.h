/**
 * @brief   What the two routes of `isr convert` share: the command line's arguments, the scene
 *          model before files are written, parallel jobs, attributes and units.
 *
 * Meshes and series (tools/isrConvert.cxx) and ISR3D runs (tools/isrConvertRun.cxx) both write
 * their files through a vtkISRStagingFolder and the scene file last.
 */
#ifndef isrConvertCommon_h
#define isrConvertCommon_h

#include "isrConvertOutput.h"
#include "isrISR3D.h"
#include "isrMeshImport.h"

#include "vtkISRScene.h"

#include <array>
#include <cstddef>
#include <functional>
#include <set>
#include <string>
#include <vector>

namespace isrConvertCommon
{
/// One element's input: a file per time step (a single file for static inputs).
struct ElementSource
{
  std::string Name;
  std::vector<double> Times;
  std::vector<std::string> Files;
};

/// What the command line asks for.
struct ConvertArguments
{
  std::vector<std::string> Inputs;
  std::string Output;
  std::vector<std::string> Elements; ///< comma-separated lists, as given
  std::string Variant = "default";
  std::string Name; ///< empty: the output folder's name
  double ProxyFraction = 0.1;
  int Threads = 2;
  std::string CellData = "points";
  std::string Nan, Time, Dt; ///< empty: not given (checked when used, with the option's name)
  std::vector<std::string> Units;
  std::string TimeUnit, LengthUnit;
  std::string Axis;                ///< --axis X,Y,Z: the vessel's axis direction (empty: not given)
  isrISR3D::SurfaceOptions Agents; ///< ISR3D runs: how agents become tissue surfaces
  bool NoLumen = false;            ///< ISR3D runs: no lumen element
  std::set<std::string> Given;     ///< the options given, by long name ("--dt")
};

/// `text` as a finite number; throws naming `--option`.
double ParseNumber(const std::string& text, const char* option);

/// --axis X,Y,Z as a direction (all zero when not given); throws naming the option.
std::array<double, 3> AxisFromArguments(const ConvertArguments& args);

/// Times from --time T0,T1,... or --dt D (step k at k*D), replacing the inputs' own times.
std::vector<double> TimesFromArguments(const ConvertArguments& args, std::vector<double> times);

/// --unit NAME=UNIT (repeatable). NAME is an attribute, or a vector whose components and
/// magnitude became attributes (Velocity gives Velocity_0, ..., Velocity_magnitude).
void ApplyUnits(vtkISRScene& scene, const std::vector<std::string>& units);

isrMeshImport::ImportOptions ImportOptionsFromArguments(const ConvertArguments& args);

/// Runs `count` jobs on `threads` threads with a progress line ("k/n NOUN"); returns the first
/// error a job threw ("" when none did). A failed job does not stop the others.
std::string RunJobs(
  std::size_t count, int threads, const std::string& noun, const std::function<void(std::size_t)>& job);

/// The new scene's model before any file is written: one variant, the elements, the times, the
/// file patterns (attributes come from the converted files).
vtkISRScene MakeScene(
  const ConvertArguments& args, const std::vector<ElementSource>& sources, const std::vector<double>& times);

/// The scene's attributes from the converted files' ranges, each listing its elements in the
/// scene's order (none: every element). An element carries an attribute only if every one of
/// its time steps has it: a step without it is an error naming its input.
void AddAttributes(
  vtkISRScene& scene, isrConvertOutput::RangeMap& ranges, const std::vector<ElementSource>& sources);

/// An ISR3D run into a scene of its own, or, into a folder where it was converted before, only
/// the outputs that are not there yet. Returns the exit code.
int ConvertRun(const ConvertArguments& args, const isrISR3D::Run& run);
}

#endif
