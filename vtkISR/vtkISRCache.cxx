#include "vtkISRCache.h"

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <list>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <unordered_map>
#include <unordered_set>

#include <sys/stat.h>
#include <unistd.h>

namespace
{
using Clock = std::chrono::steady_clock;

/// The file buffers kept for reuse (vtkISRMappedFile's pool) are memory the process holds on
/// top of the cache's budget: at most a quarter of it (a few files' worth, enough to recycle
/// the buffer of each evicted file into the next load), and never more than the pool's default.
/// The most recently configured cache sets it (one per process in practice).
void LimitRecycledBuffers(std::uint64_t budget)
{
  vtkISRMappedFile::SetBufferPoolCapacity(std::min(vtkISRMappedFile::DefaultBufferPoolCapacity, budget / 4));
}
}

std::size_t vtkISRCache::KeyHash::operator()(const Key& key) const
{
  std::size_t h = static_cast<std::size_t>(key.Variant);
  h = h * 1000003u ^ static_cast<std::size_t>(key.Element);
  h = h * 1000003u ^ static_cast<std::size_t>(key.TimeStep);
  h = h * 1000003u ^ static_cast<std::size_t>(key.What);
  h = h * 1000003u ^ static_cast<std::size_t>(key.Attribute + 1);
  return h;
}

struct vtkISRCache::Pin::Impl
{
  struct Entry
  {
    std::shared_ptr<vtkISRBinFile> File;
    std::uint64_t Bytes = 0;
    std::uint64_t Generation = 0; // unique per load: a reloaded file is a new generation
    int Pins = 0;
    bool FromPrefetch = false; // loaded by a prefetch and not used yet
    std::list<Key>::iterator Lru;
  };

  struct Job
  {
    Request What;
    bool Urgent = false;
    bool Running = false;
    bool Done = false;
    bool Skipped = false; // a prefetch that found no room: waiters schedule it again
    int Waiters = 0;
    std::string Error;
    std::shared_ptr<vtkISRBinFile> File; // what the load delivered, pinned for its waiters
    std::uint64_t Generation = 0;
    std::vector<Callback> Callbacks;
  };

  Options Settings;
  std::uint64_t Budget = 0;

  mutable std::mutex Mutex;
  std::condition_variable WorkReady;
  std::condition_variable LoadDone;
  mutable std::condition_variable Idle;
  std::condition_variable Wake; // interrupts throttled sleeps on shutdown

  std::unordered_map<Key, Entry, KeyHash> Entries;
  /// Entries whose files changed while pinned: out of Entries (a reload takes their key), their
  /// bytes still resident and pinned until the last pin goes. Generation -> bytes and pins.
  struct Retired
  {
    std::uint64_t Bytes = 0;
    int Pins = 0;
  };
  std::unordered_map<std::uint64_t, Retired> RetiredEntries;
  std::uint64_t NextGeneration = 1;
  std::list<Key> Lru; // front: most recently used
  std::unordered_map<Key, std::shared_ptr<Job>, KeyHash> Jobs;
  std::deque<std::shared_ptr<Job>> Queue; // front: served next
  std::uint64_t Reserved = 0;
  int Running = 0;
  bool Stopping = false;
  Statistics Stats;
  Clock::time_point DiskFreeAt = Clock::now();

  std::vector<std::thread> Workers;

  // --- all below with Mutex held ---

  void Touch(Entry& entry) { this->Lru.splice(this->Lru.begin(), this->Lru, entry.Lru); }

  /// Whether a resident entry still holds its file's contents: the path's stamp now (taken
  /// without the lock) is the one of the loaded file, and a mapping did not lose its pages.
  static bool IsCurrent(const Entry& entry, const vtkISRFileStamp& now)
  {
    const auto& mapping = entry.File->GetMapping();
    return mapping->GetStamp() == now && !mapping->HasFaulted();
  }

  /// Drops an entry whose file changed: a pinned one keeps its bytes counted until unpinned.
  void Retire(std::unordered_map<Key, Entry, KeyHash>::iterator found)
  {
    Entry& entry = found->second;
    ++this->Stats.StaleEntries;
    if (entry.Pins > 0)
      this->RetiredEntries[entry.Generation] = Retired{ entry.Bytes, entry.Pins };
    else
      this->Stats.ResidentBytes -= entry.Bytes;
    this->Lru.erase(entry.Lru);
    this->Entries.erase(found);
    this->Stats.Entries = this->Entries.size();
  }

  /// The entry of `id` if resident and current; a stale one is retired and not returned.
  Entry* FindCurrent(const Key& id, const vtkISRFileStamp& now)
  {
    auto found = this->Entries.find(id);
    if (found == this->Entries.end())
      return nullptr;
    if (IsCurrent(found->second, now))
      return &found->second;
    this->Retire(found);
    return nullptr;
  }

  /// A hit: counted (first use of a prefetched entry also as a prefetch hit), made the most
  /// recent, pinned.
  void UseResident(Entry& entry)
  {
    ++this->Stats.Hits;
    if (entry.FromPrefetch)
    {
      ++this->Stats.PrefetchHits;
      entry.FromPrefetch = false;
    }
    this->Touch(entry);
    this->PinEntry(entry);
  }

  void PinEntry(Entry& entry, int count = 1)
  {
    if (entry.Pins == 0)
      this->Stats.PinnedBytes += entry.Bytes;
    entry.Pins += count;
  }

  void NotePeaks()
  {
    this->Stats.PeakResidentBytes = std::max(this->Stats.PeakResidentBytes, this->Stats.ResidentBytes);
    const std::uint64_t allowed = this->Budget + this->Stats.PinnedBytes;
    if (this->Stats.ResidentBytes + this->Reserved > allowed)
    {
      this->Stats.PeakOverBudgetBytes =
        std::max(this->Stats.PeakOverBudgetBytes, this->Stats.ResidentBytes + this->Reserved - allowed);
    }
  }

  /// Evicts least recently used unpinned entries until `bytes` more fit; false if they cannot.
  bool MakeRoom(std::uint64_t bytes)
  {
    auto it = this->Lru.end();
    while (this->Stats.ResidentBytes + this->Reserved + bytes > this->Budget && it != this->Lru.begin())
    {
      --it;
      auto found = this->Entries.find(*it);
      if (found->second.Pins > 0)
        continue;
      this->Stats.ResidentBytes -= found->second.Bytes;
      ++this->Stats.Evictions;
      it = this->Lru.erase(it);
      this->Entries.erase(found);
    }
    return this->Stats.ResidentBytes + this->Reserved + bytes <= this->Budget;
  }

  std::shared_ptr<Job> Schedule(const Request& request, bool urgent)
  {
    auto found = this->Jobs.find(request.Id);
    if (found != this->Jobs.end())
    {
      std::shared_ptr<Job> job = found->second;
      if (urgent && !job->Urgent)
      {
        job->Urgent = true;
        if (!job->Running)
        {
          this->Queue.erase(std::find(this->Queue.begin(), this->Queue.end(), job));
          this->Queue.push_front(job);
        }
      }
      return job;
    }
    auto job = std::make_shared<Job>();
    job->What = request;
    job->Urgent = urgent;
    this->Jobs.emplace(request.Id, job);
    if (urgent)
      this->Queue.push_front(job);
    else
      this->Queue.push_back(job);
    this->WorkReady.notify_one();
    return job;
  }

  void Finish(const std::shared_ptr<Job>& job, std::vector<Callback>& callbacks)
  {
    job->Done = true;
    this->Jobs.erase(job->What.Id);
    callbacks.swap(job->Callbacks);
    this->LoadDone.notify_all();
  }

  // --- IO thread ---

  void Throttle(std::uint64_t bytes, std::unique_lock<std::mutex>& lock)
  {
    if (this->Settings.ThrottleBytesPerSecond == 0)
      return;
    // One simulated disk shared by every IO thread: reads queue behind each other.
    const auto start = std::max(Clock::now(), this->DiskFreeAt);
    this->DiskFreeAt = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                                 static_cast<double>(bytes) / this->Settings.ThrottleBytesPerSecond));
    const auto until = this->DiskFreeAt;
    this->Wake.wait_until(lock, until, [&] { return this->Stopping; });
  }

  void Work()
  {
    std::unique_lock<std::mutex> lock(this->Mutex);
    for (;;)
    {
      this->WorkReady.wait(lock, [&] { return this->Stopping || !this->Queue.empty(); });
      if (this->Stopping)
        return;
      std::shared_ptr<Job> job = this->Queue.front();
      this->Queue.pop_front();
      job->Running = true;
      ++this->Running;

      std::vector<Callback> callbacks;
      bool ok = false;
      const std::string path = job->What.Path;
      lock.unlock();
      struct stat info;
      const bool exists = ::stat(path.c_str(), &info) == 0;
      lock.lock();
      std::uint64_t reserved = 0;
      if (!exists)
      {
        job->Error = path + ": cannot open: no such file or not accessible";
        ++this->Stats.LoadErrors;
      }
      else if (!this->MakeRoom(static_cast<std::uint64_t>(info.st_size)) && !job->Urgent)
      {
        ++this->Stats.SkippedPrefetches;
        job->Skipped = true;
      }
      else
      {
        reserved = static_cast<std::uint64_t>(info.st_size);
        this->Reserved += reserved;
        this->NotePeaks();
        const Options settings = this->Settings;
        lock.unlock();
        std::string error;
        std::shared_ptr<vtkISRBinFile> file = Load(path, settings, error);
        lock.lock();
        if (file)
          this->Throttle(file->GetMapping()->GetSize(), lock);
        this->Reserved -= reserved;
        if (!file)
        {
          job->Error = error;
          ++this->Stats.LoadErrors;
        }
        else if (!this->Stopping)
        {
          Entry entry;
          entry.File = file;
          entry.Generation = this->NextGeneration++;
          entry.Bytes = file->GetMapping()->GetSize();
          if (file->GetIndicesOwner() != std::static_pointer_cast<const void>(file->GetMapping()) &&
              file->GetIndicesOwner())
            entry.Bytes += file->GetHeader().Arrays[vtkISRBinFormat::SlotIndices].Size;
          entry.FromPrefetch = !job->Urgent;
          this->MakeRoom(entry.Bytes);
          this->Lru.push_front(job->What.Id);
          entry.Lru = this->Lru.begin();
          auto inserted = this->Entries.emplace(job->What.Id, std::move(entry)).first;
          this->Stats.ResidentBytes += inserted->second.Bytes;
          // Waiters get their pins now, so nothing can evict the entry before they wake.
          if (job->Waiters > 0)
            this->PinEntry(inserted->second, job->Waiters);
          job->File = file;
          job->Generation = inserted->second.Generation;
          ++this->Stats.Loads;
          this->Stats.BytesRead += file->GetMapping()->GetSize();
          this->Stats.Entries = this->Entries.size();
          this->NotePeaks();
          ok = true;
        }
      }
      this->Finish(job, callbacks);
      if (!callbacks.empty())
      {
        const Key id = job->What.Id;
        lock.unlock();
        for (auto& callback : callbacks)
          callback(id, ok);
        lock.lock();
      }
      --this->Running;
      if (this->Queue.empty() && this->Running == 0)
        this->Idle.notify_all();
    }
  }

  /// Loads and validates a file; a file that changed while being read is read again, twice at
  /// most (a writer replacing it is done within that).
  static std::shared_ptr<vtkISRBinFile> Load(
    const std::string& path, const Options& settings, std::string& error)
  {
    vtkISRBinFile::OpenOptions open;
    open.Mode = settings.LoadMode;
    open.ComputeRanges = settings.ComputeRanges;
    for (int attempt = 0; attempt < 3; ++attempt)
    {
      try
      {
        return vtkISRBinFile::Open(path, open);
      }
      catch (const vtkISRFileChanged& e)
      {
        error = e.what(); // read again
      }
      catch (const std::exception& e)
      {
        error = e.what();
        break;
      }
    }
    return nullptr;
  }

  void Unpin(const Key& key, std::uint64_t generation)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    auto found = this->Entries.find(key);
    if (found != this->Entries.end() && found->second.Generation == generation)
    {
      if (--found->second.Pins == 0)
        this->Stats.PinnedBytes -= found->second.Bytes;
      return;
    }
    auto retired = this->RetiredEntries.find(generation);
    if (retired == this->RetiredEntries.end())
      return;
    if (--retired->second.Pins == 0)
    {
      this->Stats.PinnedBytes -= retired->second.Bytes;
      this->Stats.ResidentBytes -= retired->second.Bytes;
      this->RetiredEntries.erase(retired);
    }
  }
};

// ---------------------------------------------------------------------------------------------

vtkISRCache::Pin::Pin(Pin&& other) noexcept
  : Owner(std::move(other.Owner))
  , Id(other.Id)
  , Generation(other.Generation)
  , File(std::move(other.File))
{
}

vtkISRCache::Pin& vtkISRCache::Pin::operator=(Pin&& other) noexcept
{
  if (this != &other)
  {
    this->Reset();
    this->Owner = std::move(other.Owner);
    this->Id = other.Id;
    this->Generation = other.Generation;
    this->File = std::move(other.File);
  }
  return *this;
}

vtkISRCache::Pin::~Pin()
{
  this->Reset();
}

void vtkISRCache::Pin::Reset()
{
  if (this->Owner && this->File)
  {
    this->Owner->Unpin(this->Id, this->Generation);
  }
  this->Owner.reset();
  this->File.reset();
}

// ---------------------------------------------------------------------------------------------

std::uint64_t vtkISRCache::DefaultBudget()
{
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long pageSize = ::sysconf(_SC_PAGESIZE);
  if (pages <= 0 || pageSize <= 0)
    return 1ull << 30;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize) / 4;
}

vtkISRCache::vtkISRCache()
  : vtkISRCache(Options())
{
}

vtkISRCache::vtkISRCache(const Options& options)
  : State(std::make_shared<Pin::Impl>())
{
  this->State->Settings = options;
  this->State->Budget = options.BudgetBytes ? options.BudgetBytes : DefaultBudget();
  LimitRecycledBuffers(this->State->Budget);
  this->State->Stats.BudgetBytes = this->State->Budget;
  const int threads = std::max(1, std::min(options.Threads, 64));
  Pin::Impl* state = this->State.get();
  for (int i = 0; i < threads; ++i)
    this->State->Workers.emplace_back([state] { state->Work(); });
}

vtkISRCache::~vtkISRCache()
{
  {
    std::lock_guard<std::mutex> lock(this->State->Mutex);
    this->State->Stopping = true;
    // Waiters of loads that will never run are released with an error.
    for (auto& job : this->State->Queue)
    {
      job->Error = job->What.Path + ": cancelled: the cache was destroyed";
      job->Done = true;
    }
    this->State->Queue.clear();
    this->State->LoadDone.notify_all();
    this->State->WorkReady.notify_all();
    this->State->Wake.notify_all();
  }
  for (auto& worker : this->State->Workers)
    worker.join();
  std::lock_guard<std::mutex> lock(this->State->Mutex);
  this->State->Idle.notify_all();
}

vtkISRCache::Pin vtkISRCache::Get(const Request& request)
{
  Pin::Impl& s = *this->State;
  const vtkISRFileStamp now = vtkISRFileStamp::OfPath(request.Path);
  std::unique_lock<std::mutex> lock(s.Mutex);
  Pin pin;
  pin.Owner = this->State;
  pin.Id = request.Id;
  if (Pin::Impl::Entry* entry = s.FindCurrent(request.Id, now))
  {
    s.UseResident(*entry);
    pin.Generation = entry->Generation;
    pin.File = entry->File;
    return pin;
  }
  ++s.Stats.Misses;
  if (s.Stopping)
    throw std::runtime_error(request.Path + ": cancelled: the cache is shutting down");
  std::shared_ptr<Pin::Impl::Job> job;
  do
  {
    // A prefetch that was skipped for lack of room before this request made it urgent is
    // scheduled again, now urgent.
    job = s.Schedule(request, true);
    ++job->Waiters;
    s.LoadDone.wait(lock, [&] { return job->Done; });
  } while (job->Skipped && !s.Stopping);
  if (!job->Error.empty())
    throw std::runtime_error(job->Error);
  if (!job->File)
    throw std::runtime_error(request.Path + ": cancelled: the cache is shutting down");
  // The pin was taken for this waiter when the load finished (of the generation it loaded, even
  // if the file changed again since and the entry was retired).
  auto found = s.Entries.find(request.Id);
  if (found != s.Entries.end() && found->second.Generation == job->Generation)
    found->second.FromPrefetch = false;
  pin.Generation = job->Generation;
  pin.File = job->File;
  return pin;
}

vtkISRCache::Pin vtkISRCache::TryGet(const Request& request, Callback done)
{
  Pin::Impl& s = *this->State;
  const vtkISRFileStamp now = vtkISRFileStamp::OfPath(request.Path);
  std::lock_guard<std::mutex> lock(s.Mutex);
  Pin pin;
  Pin::Impl::Entry* entry = s.FindCurrent(request.Id, now);
  if (!entry)
  {
    ++s.Stats.Misses;
    if (!s.Stopping)
    {
      auto job = s.Schedule(request, true);
      if (done)
        job->Callbacks.push_back(std::move(done));
    }
    return pin;
  }
  s.UseResident(*entry);
  pin.Owner = this->State;
  pin.Id = request.Id;
  pin.Generation = entry->Generation;
  pin.File = entry->File;
  return pin;
}

vtkISRFileStamp vtkISRCache::GetLoadedStamp(const Key& key) const
{
  std::lock_guard<std::mutex> lock(this->State->Mutex);
  auto found = this->State->Entries.find(key);
  return found == this->State->Entries.end() ? vtkISRFileStamp()
                                             : found->second.File->GetMapping()->GetStamp();
}

void vtkISRCache::Prefetch(const std::vector<Request>& requests)
{
  Pin::Impl& s = *this->State;
  std::lock_guard<std::mutex> lock(s.Mutex);
  if (s.Stopping)
    return;
  std::unordered_set<Key, KeyHash> wanted;
  for (const auto& request : requests)
    wanted.insert(request.Id);
  // Cancel queued prefetches nobody wants any more; urgent and running jobs stay.
  std::deque<std::shared_ptr<Pin::Impl::Job>> urgent;
  for (auto& job : s.Queue)
  {
    if (job->Urgent)
    {
      urgent.push_back(job);
    }
    else if (!wanted.count(job->What.Id))
    {
      ++s.Stats.CancelledPrefetches;
      s.Jobs.erase(job->What.Id);
    }
  }
  s.Queue.swap(urgent);
  // Wanted entries that are resident become recent, requests[0] the most recent.
  for (auto it = requests.rbegin(); it != requests.rend(); ++it)
  {
    auto found = s.Entries.find(it->Id);
    if (found != s.Entries.end())
      s.Touch(found->second);
  }
  std::unordered_set<Key, KeyHash> queued;
  for (const auto& request : requests)
  {
    if (s.Entries.count(request.Id) || !queued.insert(request.Id).second)
      continue;
    auto existing = s.Jobs.find(request.Id);
    if (existing != s.Jobs.end())
    {
      // Still queued as a prefetch from the previous set: it was removed above; queue it again.
      if (!existing->second->Running && !existing->second->Urgent)
        s.Queue.push_back(existing->second);
      continue;
    }
    s.Schedule(request, false);
  }
  s.WorkReady.notify_all();
}

void vtkISRCache::Clear()
{
  Pin::Impl& s = *this->State;
  std::lock_guard<std::mutex> lock(s.Mutex);
  std::deque<std::shared_ptr<Pin::Impl::Job>> urgent;
  for (auto& job : s.Queue)
  {
    if (job->Urgent)
      urgent.push_back(job);
    else
    {
      ++s.Stats.CancelledPrefetches;
      s.Jobs.erase(job->What.Id);
    }
  }
  s.Queue.swap(urgent);
  for (auto it = s.Lru.begin(); it != s.Lru.end();)
  {
    auto found = s.Entries.find(*it);
    if (found->second.Pins > 0)
    {
      ++it;
      continue;
    }
    s.Stats.ResidentBytes -= found->second.Bytes;
    s.Entries.erase(found);
    it = s.Lru.erase(it);
  }
  s.Stats.Entries = s.Entries.size();
}

bool vtkISRCache::IsResident(const Key& key) const
{
  std::lock_guard<std::mutex> lock(this->State->Mutex);
  return this->State->Entries.count(key) > 0;
}

void vtkISRCache::SetBudgetBytes(std::uint64_t bytes)
{
  Pin::Impl& s = *this->State;
  std::lock_guard<std::mutex> lock(s.Mutex);
  s.Budget = bytes ? bytes : DefaultBudget();
  s.Stats.BudgetBytes = s.Budget;
  LimitRecycledBuffers(s.Budget);
  s.MakeRoom(0);
  s.Stats.Entries = s.Entries.size();
}

std::uint64_t vtkISRCache::GetBudgetBytes() const
{
  std::lock_guard<std::mutex> lock(this->State->Mutex);
  return this->State->Budget;
}

vtkISRCache::Statistics vtkISRCache::GetStatistics() const
{
  std::lock_guard<std::mutex> lock(this->State->Mutex);
  Statistics stats = this->State->Stats;
  stats.Entries = this->State->Entries.size();
  stats.LoadsInFlight = static_cast<std::uint64_t>(this->State->Running);
  return stats;
}

void vtkISRCache::ResetStatistics()
{
  Pin::Impl& s = *this->State;
  std::lock_guard<std::mutex> lock(s.Mutex);
  const Statistics old = s.Stats;
  s.Stats = Statistics();
  s.Stats.ResidentBytes = old.ResidentBytes;
  s.Stats.PinnedBytes = old.PinnedBytes;
  s.Stats.PeakResidentBytes = old.ResidentBytes;
  s.Stats.BudgetBytes = old.BudgetBytes;
  s.Stats.Entries = s.Entries.size();
}

void vtkISRCache::WaitIdle() const
{
  std::unique_lock<std::mutex> lock(this->State->Mutex);
  this->State->Idle.wait(
    lock, [&] { return this->State->Stopping || (this->State->Queue.empty() && this->State->Running == 0); });
}
