#include "vtkISRUploadScheduler.h"

#include <algorithm>

void vtkISRUploadScheduler::SetWanted(const std::vector<int>& steps)
{
  const std::vector<int> previous = this->Wanted;
  this->Wanted.clear();
  for (const int step : steps)
    if (std::find(this->Wanted.begin(), this->Wanted.end(), step) == this->Wanted.end())
      this->Wanted.push_back(step);
  std::vector<int> stale;
  for (const auto& [step, entry] : this->Steps)
  {
    const bool resident = this->StateOf(entry) == State::Resident;
    if (!resident && !this->IsWanted(step))
      stale.push_back(step);
    else if (resident && this->IsWanted(step) &&
             std::find(previous.begin(), previous.end(), step) == previous.end())
      ++this->Stats.ReusedSteps;
  }
  for (const int step : stale)
  {
    this->Drop(step, false);
    ++this->Stats.CancelledSteps;
  }
}

bool vtkISRUploadScheduler::IsWanted(int step) const
{
  return std::find(this->Wanted.begin(), this->Wanted.end(), step) != this->Wanted.end();
}

bool vtkISRUploadScheduler::Offer(int step, const std::vector<Piece>& pieces)
{
  if (!this->IsWanted(step) || this->Steps.count(step))
    return false;
  Entry entry;
  entry.Pieces = pieces;
  entry.Uploaded.assign(pieces.size(), false);
  for (const auto& piece : pieces)
    entry.Bytes += piece.Bytes;
  entry.LastUse = ++this->Clock;
  this->Steps.emplace(step, std::move(entry));
  return true;
}

void vtkISRUploadScheduler::Cancel(int step)
{
  auto found = this->Steps.find(step);
  if (found != this->Steps.end() && this->StateOf(found->second) != State::Resident)
  {
    this->Drop(step, false);
    ++this->Stats.CancelledSteps;
  }
}

void vtkISRUploadScheduler::Forget(int step)
{
  if (this->Steps.count(step))
  {
    this->Drop(step, false);
    ++this->Stats.ForgottenSteps;
  }
}

vtkISRUploadScheduler::State vtkISRUploadScheduler::StateOf(const Entry& entry) const
{
  if (entry.UploadedCount == entry.Pieces.size())
    return State::Resident;
  return entry.UploadedCount == 0 ? State::Pending : State::Uploading;
}

vtkISRUploadScheduler::State vtkISRUploadScheduler::GetState(int step) const
{
  auto found = this->Steps.find(step);
  return found == this->Steps.end() ? State::Unknown : this->StateOf(found->second);
}

void vtkISRUploadScheduler::Drop(int step, bool evicted)
{
  auto found = this->Steps.find(step);
  if (found == this->Steps.end())
    return;
  const Entry& entry = found->second;
  for (std::size_t i = 0; i < entry.Pieces.size(); ++i)
    if (entry.Uploaded[i])
      this->Releases.push_back({ step, entry.Pieces[i].Element, entry.Pieces[i].Chunk });
  this->ResidentBytes -= entry.UploadedBytes;
  if (evicted)
    ++this->Stats.EvictedSteps;
  this->Steps.erase(found);
}

bool vtkISRUploadScheduler::MakeRoom(std::uint64_t bytes, std::uint64_t startedNow)
{
  if (this->Capacity == 0)
    return true;
  // Room is counted for whole steps: a started step reserves all of its pieces, so it can finish.
  auto reserved = [this]()
  {
    std::uint64_t total = 0;
    for (const auto& [step, entry] : this->Steps)
      if (entry.UploadedCount > 0)
        total += entry.Bytes;
    return total;
  };
  std::uint64_t used = reserved() + startedNow;
  while (used + bytes > this->Capacity)
  {
    int victim = -1;
    std::uint64_t oldest = 0;
    for (const auto& [step, entry] : this->Steps)
      if (this->StateOf(entry) == State::Resident && !this->IsWanted(step) &&
          (victim < 0 || entry.LastUse < oldest))
      {
        victim = step;
        oldest = entry.LastUse;
      }
    if (victim < 0)
      return false;
    this->Drop(victim, true);
    used = reserved() + startedNow;
  }
  return true;
}

std::vector<vtkISRUploadScheduler::PieceId> vtkISRUploadScheduler::Plan(int urgentStep)
{
  std::vector<PieceId> plan;
  std::uint64_t spent = 0;
  std::uint64_t startedNow = 0; // steps this plan starts: not yet counted as reserved
  auto take = [&](int step, Entry& entry, bool unlimited)
  {
    for (std::size_t i = 0; i < entry.Pieces.size(); ++i)
    {
      if (entry.Uploaded[i])
        continue;
      const PieceId id{ step, entry.Pieces[i].Element, entry.Pieces[i].Chunk };
      if (std::find(plan.begin(), plan.end(), id) != plan.end())
        continue;
      if (!unlimited && this->FrameBudget > 0 && !plan.empty() &&
          spent + entry.Pieces[i].Bytes > this->FrameBudget)
        return false;
      plan.push_back(id);
      spent += entry.Pieces[i].Bytes;
    }
    return true;
  };

  auto urgent = this->Steps.find(urgentStep);
  if (urgentStep >= 0 && urgent != this->Steps.end() && this->StateOf(urgent->second) != State::Resident)
  {
    if (urgent->second.UploadedCount == 0)
    {
      this->MakeRoom(urgent->second.Bytes, 0); // shown now: it goes even when nothing can be evicted
      startedNow += urgent->second.Bytes;
    }
    take(urgentStep, urgent->second, true);
  }
  // Steps already started first (finishing one is worth more than starting another), then the
  // rest in the order of the wanted list.
  for (const bool started : { true, false })
  {
    for (const int step : this->Wanted)
    {
      auto found = this->Steps.find(step);
      if (found == this->Steps.end() || this->StateOf(found->second) == State::Resident ||
          (found->second.UploadedCount > 0) != started)
        continue;
      const bool alreadyPlanned =
        std::any_of(plan.begin(), plan.end(), [step](const PieceId& id) { return id.TimeStep == step; });
      if (!started && !alreadyPlanned)
      {
        if (!this->MakeRoom(found->second.Bytes, startedNow))
          return plan; // lower-priority steps would need the same room
        startedNow += found->second.Bytes;
      }
      if (!take(step, found->second, false))
        return plan;
    }
  }
  return plan;
}

void vtkISRUploadScheduler::MarkUploaded(const PieceId& piece)
{
  auto found = this->Steps.find(piece.TimeStep);
  if (found == this->Steps.end())
    return;
  Entry& entry = found->second;
  for (std::size_t i = 0; i < entry.Pieces.size(); ++i)
    if (!entry.Uploaded[i] && entry.Pieces[i].Element == piece.Element &&
        entry.Pieces[i].Chunk == piece.Chunk)
    {
      entry.Uploaded[i] = true;
      ++entry.UploadedCount;
      entry.UploadedBytes += entry.Pieces[i].Bytes;
      this->ResidentBytes += entry.Pieces[i].Bytes;
      ++this->Stats.UploadedPieces;
      this->Stats.UploadedBytes += entry.Pieces[i].Bytes;
      if (entry.UploadedCount == entry.Pieces.size())
        ++this->Stats.CompletedSteps;
      return;
    }
}

std::vector<vtkISRUploadScheduler::PieceId> vtkISRUploadScheduler::TakeReleases()
{
  std::vector<PieceId> releases;
  releases.swap(this->Releases);
  return releases;
}

void vtkISRUploadScheduler::Touch(int step)
{
  auto found = this->Steps.find(step);
  if (found == this->Steps.end())
    return;
  found->second.LastUse = ++this->Clock;
}

std::uint64_t vtkISRUploadScheduler::GetStepBytes(int step) const
{
  auto found = this->Steps.find(step);
  return found == this->Steps.end() ? 0 : found->second.Bytes;
}

std::vector<int> vtkISRUploadScheduler::GetKnownSteps() const
{
  std::vector<int> steps;
  for (const auto& [step, entry] : this->Steps)
    steps.push_back(step);
  return steps;
}

void vtkISRUploadScheduler::Reset()
{
  std::vector<int> steps = this->GetKnownSteps();
  for (const int step : steps)
    this->Drop(step, false);
  this->Wanted.clear();
}
