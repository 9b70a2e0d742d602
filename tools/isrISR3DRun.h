/**
 * @brief   A synthetic ISR3D run (`isr demo --isr3d`): what ISR3D's writer writes, for tests and
 *          for trying `isr convert` without a cluster.
 *
 * A stented vessel along x, in millimetres, of agents of ISR3D's radius (0.015): endothelium,
 * internal elastic lamina, media of smooth muscle cells, external elastic lamina, stent struts
 * as rings pressed into the wall, and a neointima of smooth muscle cells that grows inward
 * around the struts from one output to the next (the endothelium on top of it). Files as ISR3D
 * writes them (vtkWriter.hh): `<folder>/<base>_<iteration, 6 digits>.vtp`, ASCII, the centres
 * as `position` (Float64), no cells, `radius`, the scalars typeId, state, age, wssMax and
 * neoDist (NaN where the agent's type does not have the quantity, as ISR3D writes), the vector
 * pos0; and `input_stage4.ymmsl` with smc.dt and smc.run_vtk_iter.
 */
#ifndef isrISR3DRun_h
#define isrISR3DRun_h

#include <cstdint>
#include <string>

namespace isrISR3D
{
struct SyntheticRun
{
  std::string BaseName = "vessel";
  int Outputs = 4;
  int IterationsPerOutput = 240; ///< smc.run_vtk_iter
  double TimeStepHours = 1.0;    ///< smc.dt
  double Scale = 1.0;            ///< vessel radius and length factor (agents keep their size)
  std::uint64_t Seed = 1;
  /// Also the checkpoints ISR3D writes every run_dat_iter iterations, `stage4.<base>_<iteration>.dat`
  /// (and their neighbour lists, `stage4.<base>_nb_<iteration>.dat`), of the same agents.
  bool Checkpoints = false;
};

/// Writes the run into `folder` (created); returns the number of agents of the last output.
std::uint64_t WriteSyntheticRun(const std::string& folder, const SyntheticRun& run);
}

#endif
