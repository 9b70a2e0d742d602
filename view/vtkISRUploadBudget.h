/**
 * @class   vtkISRUploadBudget
 * @brief   How many bytes the residency pool may upload in the next frame, from what the last
 *          frames cost.
 *
 * Two limits, both measured as the pool runs (no timing constants baked in for one machine):
 * - Keep up: a step's pieces should be resident before the player reaches it, so a step is
 *   spread over 60 % of the frames that pass between two step changes (counted while playing;
 *   10 before the first change).
 * - Stay smooth: uploads may add at most `fraction` of an ordinary frame. The cost of a byte is
 *   what frames with uploads took beyond the median of frames without (the build in the pool
 *   plus what the renderer then spends: llvmpipe allocates and copies buffers, the parked first
 *   draw builds shaders and runs the vertex stage), smoothed over frames.
 * The smooth limit wins: when the player outruns it, the pool shows proxies, as the original
 * viewer did (Molenaar 2016, section 3.4), instead of stuttering.
 *
 * Deterministic for given inputs: the pool feeds it frame times; tests feed it numbers.
 */
#ifndef vtkISRUploadBudget_h
#define vtkISRUploadBudget_h

#include "vtkISRViewModule.h"

#include <cstdint>
#include <vector>

class VTKISRVIEW_EXPORT vtkISRUploadBudget
{
public:
  /// A frame is over: the pool's own work, the renderer's time after it, and the bytes uploaded.
  void AddFrame(double workMs, double renderMs, std::uint64_t bytes);
  /// The shown step changed (after `AddFrame` of the frames in between).
  void StepChanged();

  /// The budget for the next frame: within [minimum, cap]; `stepBytes` is what one step uploads.
  std::uint64_t Budget(
    std::uint64_t stepBytes, std::uint64_t minimum, std::uint64_t cap, double fraction) const;

  double GetFramesPerStep() const { return this->FramesPerStep; }
  /// Median milliseconds of recent frames without uploads (0 before there is one).
  double GetOrdinaryFrameMs() const;
  /// Milliseconds a frame costs per uploaded MiB (0 before it was measured).
  double GetMsPerMiB() const { return this->MsPerByte * (1 << 20); }
  void Clear() { *this = vtkISRUploadBudget(); }

private:
  std::vector<double> Ordinary; ///< ring of the last frames without uploads
  std::size_t Next = 0;
  double MsPerByte = 0.0;
  double FramesPerStep = 10.0;
  int FramesSinceChange = 0;
  bool Changed = false; ///< a step change was seen (FramesPerStep is measured)
};

#endif
