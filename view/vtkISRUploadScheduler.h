/**
 * @class   vtkISRUploadScheduler
 * @brief   The GPU residency pool's decisions, without OpenGL: which time steps to keep on the GPU,
 *          which pieces to upload in this frame, what to cancel and what to evict.
 *
 * The original viewer's frame-time spikes came from uploading a whole time step (up to 145 MB) in
 * the frame that shows it (Molenaar 2016, sections 3.3.4 and 3.4: "upload spreading"). Here a
 * step's meshes are split into pieces (chunks of triangles) whose buffers are each built in one
 * frame, and the steps around the current one are uploaded ahead of time, a few pieces per frame:
 *
 * - SetWanted() gives the steps to hold, most important first (the current step, then its
 *   neighbours in the playing direction). A wanted step becomes a candidate once its CPU data is
 *   in memory (Offer(), with its pieces and their sizes).
 * - Plan() returns this frame's pieces: whole steps in priority order, pieces in order, until the
 *   frame's byte budget is spent (the first piece always goes, so nothing starves). A step whose
 *   pieces are partly uploaded is finished before the next one starts. The urgent step (shown
 *   now, with no proxy to stand in for it) goes whole, whatever the budget.
 * - A step that stops being wanted while it is pending or partly uploaded is cancelled: it will
 *   never be completed, and its uploaded pieces are handed back for release (TakeReleases()).
 *   Cancel() does the same when the step's CPU data was evicted before the upload finished.
 * - Fully uploaded steps stay resident while they fit in the capacity, also when no longer wanted
 *   (scrubbing back finds them); room is made by evicting the least recently drawn step that is
 *   not wanted. A wanted step that does not fit without evicting a wanted one is not started
 *   ("fewer neighbours when memory is short").
 *
 * Deterministic: no clocks, no threads; the caller (vtkISRResidencyPool) calls it once per frame
 * on the render thread.
 */
#ifndef vtkISRUploadScheduler_h
#define vtkISRUploadScheduler_h

#include "vtkISRViewModule.h"

#include <cstdint>
#include <list>
#include <map>
#include <vector>

class VTKISRVIEW_EXPORT vtkISRUploadScheduler
{
public:
  /// One piece of a step: a chunk of one element's mesh.
  struct Piece
  {
    int Element = 0;
    int Chunk = 0;
    std::uint64_t Bytes = 0;
  };

  struct PieceId
  {
    int TimeStep = 0;
    int Element = 0;
    int Chunk = 0;
    bool operator==(const PieceId& other) const
    {
      return this->TimeStep == other.TimeStep && this->Element == other.Element && this->Chunk == other.Chunk;
    }
  };

  enum class State
  {
    Unknown,   ///< not offered (or cancelled, or evicted)
    Pending,   ///< offered, nothing uploaded yet
    Uploading, ///< some pieces uploaded
    Resident   ///< every piece uploaded
  };

  struct Statistics
  {
    std::uint64_t UploadedPieces = 0;
    std::uint64_t UploadedBytes = 0;
    std::uint64_t CompletedSteps = 0;
    std::uint64_t CancelledSteps = 0; ///< stale or evicted from the CPU before completion
    std::uint64_t EvictedSteps = 0;   ///< resident steps released to make room
    std::uint64_t ReusedSteps = 0;    ///< a step was wanted again while still resident
    std::uint64_t ForgottenSteps = 0; ///< steps whose source data changed (Forget)
  };

  /// Bytes of pieces per Plan() (0: no limit).
  void SetFrameBudget(std::uint64_t bytes) { this->FrameBudget = bytes; }
  std::uint64_t GetFrameBudget() const { return this->FrameBudget; }
  /// Bytes the pool may hold on the GPU, partial uploads included (0: no limit).
  void SetCapacity(std::uint64_t bytes) { this->Capacity = bytes; }
  std::uint64_t GetCapacity() const { return this->Capacity; }

  /// The steps to hold, most important first. Pending and partly uploaded steps not in the list
  /// are cancelled.
  void SetWanted(const std::vector<int>& steps);
  const std::vector<int>& GetWanted() const { return this->Wanted; }
  bool IsWanted(int step) const;

  /// A wanted step whose CPU data is in memory: its pieces in upload order. Returns false (and
  /// does nothing) when the step is not wanted or already known.
  bool Offer(int step, const std::vector<Piece>& pieces);

  /// The step's source data is gone: a pending or partial upload is cancelled (its uploaded
  /// pieces go to TakeReleases()); a resident step is not affected (its buffers are complete).
  void Cancel(int step);

  /// The step's source data changed (its files were rewritten): every uploaded piece of it, even
  /// of a resident step, goes to TakeReleases() and the step is unknown, to be offered again.
  void Forget(int step);

  /// This frame's pieces, most important first. `urgentStep` (>= 0): that step's remaining
  /// pieces all go, first, outside the budget.
  std::vector<PieceId> Plan(int urgentStep = -1);

  /// The caller built the buffers of a planned piece.
  void MarkUploaded(const PieceId& piece);

  /// Pieces whose buffers the caller should release: of cancelled and of evicted steps.
  std::vector<PieceId> TakeReleases();

  /// The caller draws this step now (least-recently-used order).
  void Touch(int step);

  State GetState(int step) const;
  bool IsResident(int step) const { return this->GetState(step) == State::Resident; }
  /// Bytes of uploaded pieces (of every step, complete or not).
  std::uint64_t GetResidentBytes() const { return this->ResidentBytes; }
  /// Bytes of all pieces of a known step (0 when unknown).
  std::uint64_t GetStepBytes(int step) const;
  /// Steps known to the scheduler (pending, uploading or resident).
  std::vector<int> GetKnownSteps() const;
  const Statistics& GetStatistics() const { return this->Stats; }

  /// Forgets everything (the content changed: other variant, elements or attribute); every
  /// uploaded piece goes to TakeReleases().
  void Reset();

private:
  struct Entry
  {
    std::vector<Piece> Pieces;
    std::vector<bool> Uploaded;
    std::size_t UploadedCount = 0;
    std::uint64_t Bytes = 0;         ///< all pieces
    std::uint64_t UploadedBytes = 0; ///< pieces uploaded so far
    std::uint64_t LastUse = 0;
  };

  State StateOf(const Entry& entry) const;
  void Drop(int step, bool evicted);
  /// Evicts unwanted resident steps (least recently used first) until `bytes` more fit beside
  /// the started steps and `startedNow` (steps the current plan starts).
  bool MakeRoom(std::uint64_t bytes, std::uint64_t startedNow);

  std::uint64_t FrameBudget = 0;
  std::uint64_t Capacity = 0;
  std::uint64_t ResidentBytes = 0;
  std::uint64_t Clock = 0;
  std::vector<int> Wanted;
  std::map<int, Entry> Steps;
  std::vector<PieceId> Releases;
  Statistics Stats;
};

#endif
