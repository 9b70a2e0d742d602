/**
 * @brief   ISR3D runs for `isr convert`: recognising a run, its time step, and the tissue
 *          surfaces of its agents.
 *
 * ISR3D (github ISR3D/ISR3D, the multiscale in-stent restenosis model) writes one ASCII VTK XML
 * PolyData file per output iteration, `<outputDir>/<baseName>_<iteration, 6 digits>.vtp`: the
 * agents' centres as points (no cells), point arrays `radius`, `typeId` and the run's
 * `run_vtp_scalars` and `run_vtp_vectors`. Iteration k is at k * `smc.dt` hours (the run's
 * `.ymmsl`). Lengths are millimetres.
 *
 * A run is recognised by its file names alone: one folder given, or files given, whose `.vtp`
 * files are all `<base>_<6 digits>.vtp` of one base. What a file holds is checked when it is
 * read, and a file that is not what ISR3D writes is an error naming it and what is missing.
 * A run's checkpoints, `stage<N>.<base>_<6 digits>.dat` (AgentContainer::writeFile: a line an
 * agent, its type, position, pos0, radius and the fields of its type), are read the same way
 * where a folder has no `.vtp` outputs (or when given as the files); every field is an
 * attribute of the types that have it.
 *
 * Tissue surfaces: the agents of one type are spheres; their union, each radius scaled by
 * `RadiusScale` (so that neighbouring cells merge into tissue), is the zero level of a distance
 * field on a regular grid, contoured with vtkFlyingEdges3D. Every default is relative to the
 * data: the grid spacing is a fraction of the median radius, grown (with a notice) when the grid
 * would exceed `MaxVoxels`. Each surface vertex takes the values of the nearest agent. A scalar
 * that is NaN at every agent of a type (ISR3D's value for a quantity the type does not have) is
 * not that element's attribute.
 */
#ifndef isrISR3D_h
#define isrISR3D_h

#include "isrMeshImport.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace isrISR3D
{
struct Run
{
  std::string Folder;   ///< where the files are
  std::string BaseName; ///< the run's base name (`<base>_<iteration>.vtp`)
  std::vector<std::int64_t> Iterations;
  std::vector<std::string> Files; ///< one per iteration, in increasing order
  bool Checkpoints = false;       ///< the files are checkpoints (.dat), not outputs (.vtp)
  /// Checkpoints (.dat) of the run beside its .vtp outputs in the folder given: not converted.
  std::size_t CheckpointsBeside = 0;
};

/// The run among `inputs` (one folder, or files of one run), or nothing when they are not an
/// ISR3D run. Throws, naming the folder, when a folder holds files of several runs.
std::optional<Run> Recognise(const std::vector<std::string>& inputs);

/// The run's time step in hours: `smc.dt` of the `.ymmsl` files beside the files (or in the
/// folder above); 0 when there is none. Throws naming the files when two disagree.
/// `source` gets the file it came from.
double ReadTimeStep(const Run& run, std::string* source = nullptr);

/// An agent type of ISR3D (lib/util/agentTypeId.h) as a scene element.
struct AgentType
{
  int Id;
  std::string Element;
  std::array<double, 3> Color;
  double Specular;
};
/// The type of `id`; unknown ids get an element "type_<id>".
AgentType TypeOf(int id);

struct SurfaceOptions
{
  double RadiusScale = 1.5;          ///< sphere radius factor: neighbouring cells merge
  double SpacingOfRadius = 0.5;      ///< grid spacing as a fraction of the median radius
  std::uint64_t MaxVoxels = 1 << 25; ///< per type; a larger grid is coarsened, with a notice
  /// The clipped variant keeps y >= CutY, the cut face closed flat: the same plane at every
  /// step (CutOf the first output), so that time steps compare.
  double CutY = 0.0;
  bool Lumen = true; ///< the lumen element too (about half again the time of the tissues)
  isrMeshImport::ImportOptions Import;
};

/// The variants a run becomes: the whole vessel, and the half on the +y side of a plane through
/// the vessel's centre (what the default camera, looking along +y, sees into).
const std::vector<std::string>& Variants();

/// The clipped variant's plane for a run: y at the centre of the agents of `firstOutput`.
double CutOf(const std::string& firstOutput);

/// Smooth muscle cells inside the internal elastic lamina are the neointima, the others the
/// media: split by the IEL's local radius around the local centre of slabs along x (ISR3D's
/// vessel axis). Without IEL agents every SMC is media.
constexpr int NeointimaType = 104; ///< an element of its own, not an ISR3D type id
/// The free lumen (LumenSurface) is an element too: the fluid's boundary, where ISR3D's wall
/// shear stress (wssMax) lives.
constexpr int LumenType = 105;

/// One variant's surfaces at one output, keyed by element name.
using Surfaces = std::map<std::string, isrMeshImport::ImportedMesh>;

/// Reads one output file of a run and returns, per variant (Variants() order), the tissue
/// surface of each agent type present, with the agents' scalars as attributes (`typeId` left
/// out), and the lumen: the boundary of the free space (outside every agent's scaled sphere)
/// that holds the vessel's axis, closed flat at the first and last agents along x, its values
/// those of the nearest endothelial agent (of any agent without endothelium). Throws naming the
/// file when it cannot be read or lacks what ISR3D writes.
std::vector<Surfaces> TissueSurfaces(
  const std::string& path, const SurfaceOptions& options = {}, isrMeshImport::Notices* notices = nullptr);
}

#endif
