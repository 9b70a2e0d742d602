/**
 * @class   vtkISRCache
 * @brief   Memory-budgeted LRU cache of BIN files with background IO, LIFO service and prefetch.
 *
 * The CPU cache of the original viewer (Molenaar 2016, sections 2.1.3 and 3.3.3), with the limits
 * it lacked: a byte budget, least-recently-used eviction, and pinning. An entry in use by the
 * current output (or a pending GPU upload) is pinned and never evicted, so eviction can never pull
 * data from under a consumer: the race the thesis describes between evicting a CPU item and an
 * upload that still reads it.
 *
 * Loads run on a small pool of IO threads. Requests are served last-in-first-out because the
 * newest request matters most when the user scrubs; a prefetch set replaces the previous one, and
 * queued prefetches that are no longer wanted are cancelled before they start. Blocking Get()
 * requests go ahead of every prefetch and are never cancelled.
 *
 * Budget accounting: an entry costs the bytes of its file plus the indices copied on open. A load
 * reserves its bytes (evicting LRU entries) before it reads, so resident + reserved bytes never
 * exceed the budget, except for pinned entries and blocking loads that cannot fit otherwise:
 * resident <= budget + pinned, always. The buffers of evicted files kept for reuse
 * (vtkISRMappedFile) are limited to a quarter of the budget on top.
 *
 * Files that change: an entry holds the contents of its file as loaded (read into memory by
 * default, so nothing that happens to the file afterwards can reach the data in use). Get() and
 * TryGet() compare the path's stamp (vtkISRFileStamp: inode, size, times) with the loaded one; a
 * file replaced, rewritten, truncated or deleted since is dropped and loaded again, never mixed
 * with the old data. Pins of the old contents keep them valid (and counted) until released; each
 * load is a new generation (Pin::GetGeneration) so consumers that keep derived data, such as GPU
 * buffers, can tell. A file that changes while being read is read again (twice at most).
 *
 * Thread safety: every public method may be called from any thread. Completion callbacks run on
 * an IO thread, outside the cache's lock.
 */
#ifndef vtkISRCache_h
#define vtkISRCache_h

#include "vtkISRBinFile.h"
#include "vtkISRCoreModule.h"
#include "vtkISRFileStamp.h"

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

class VTKISRCORE_EXPORT vtkISRCache
{
public:
  enum class Kind : std::uint8_t
  {
    Mesh,
    Proxy,
    Attribute,     ///< an attribute of the full mesh
    ProxyAttribute ///< an attribute of the proxy
  };

  struct Key
  {
    int Variant = 0;
    int Element = 0;
    int TimeStep = 0;
    Kind What = Kind::Mesh;
    int Attribute = -1; ///< attribute index for Attribute and ProxyAttribute, else -1

    bool operator==(const Key& other) const
    {
      return this->Variant == other.Variant && this->Element == other.Element &&
             this->TimeStep == other.TimeStep && this->What == other.What &&
             this->Attribute == other.Attribute;
    }
  };

  struct KeyHash
  {
    std::size_t operator()(const Key& key) const;
  };

  /// What to load: a key and the file it lives in.
  struct Request
  {
    Key Id;
    std::string Path;
  };

  struct Options
  {
    std::uint64_t BudgetBytes = 0; ///< 0: a quarter of physical memory
    int Threads = 2;
    /// Read: pread into recycled huge-page buffers, so data is resident when delivered (default);
    /// Map: private mappings, pages faulted in by whoever touches them first.
    vtkISRMappedFile::Mode LoadMode = vtkISRMappedFile::Mode::Read;
    /// Test and benchmark only: simulate a disk of this many bytes per second (0: off).
    std::uint64_t ThrottleBytesPerSecond = 0;
    /// Loaded files know their arrays' ranges (vtkISRBinFile::OpenOptions::ComputeRanges), found
    /// on the IO threads, so that VTK consumers asking for ranges (ParaView's data information,
    /// on every time step) do not scan the arrays on the main thread.
    bool ComputeRanges = false;
  };

  struct Statistics
  {
    std::uint64_t Hits = 0;         ///< Get/TryGet found the entry resident
    std::uint64_t Misses = 0;       ///< Get/TryGet had to wait for or schedule a load
    std::uint64_t PrefetchHits = 0; ///< hits on entries a prefetch brought in, first use
    std::uint64_t Loads = 0;
    std::uint64_t LoadErrors = 0;
    std::uint64_t BytesRead = 0;
    std::uint64_t Evictions = 0;
    std::uint64_t CancelledPrefetches = 0; ///< stale before they started
    std::uint64_t SkippedPrefetches = 0;   ///< no room without evicting pinned data
    std::uint64_t ResidentBytes = 0;
    std::uint64_t PinnedBytes = 0;
    std::uint64_t PeakResidentBytes = 0;
    std::uint64_t PeakOverBudgetBytes = 0; ///< max of resident - budget - pinned (0 when respected)
    std::uint64_t Entries = 0;
    std::uint64_t BudgetBytes = 0;
    std::uint64_t LoadsInFlight = 0; ///< loads an IO thread is working on right now
    std::uint64_t StaleEntries = 0;  ///< entries dropped because their file changed
  };

  /// A pinned entry: the data stays resident while the Pin lives. Move-only; empty when the data
  /// was not available.
  class VTKISRCORE_EXPORT Pin
  {
  public:
    Pin() = default;
    Pin(Pin&& other) noexcept;
    Pin& operator=(Pin&& other) noexcept;
    Pin(const Pin&) = delete;
    Pin& operator=(const Pin&) = delete;
    ~Pin();

    explicit operator bool() const { return static_cast<bool>(this->File); }
    const std::shared_ptr<vtkISRBinFile>& GetFile() const { return this->File; }
    /// Which load of the key this is: a file loaded again after it changed has a new one.
    std::uint64_t GetGeneration() const { return this->Generation; }
    const Key& GetKey() const { return this->Id; }
    void Reset();

  private:
    friend class vtkISRCache;
    struct Impl;
    std::shared_ptr<Impl> Owner; // keeps the cache's state alive
    Key Id;
    std::uint64_t Generation = 0;
    std::shared_ptr<vtkISRBinFile> File;
  };

  using Callback = std::function<void(const Key&, bool ok)>;

  vtkISRCache();
  explicit vtkISRCache(const Options& options);
  ~vtkISRCache();
  vtkISRCache(const vtkISRCache&) = delete;
  vtkISRCache& operator=(const vtkISRCache&) = delete;

  /// Blocks until the entry is resident and returns it pinned. Throws std::runtime_error with the
  /// loader's message (naming the file) when it cannot be loaded.
  Pin Get(const Request& request);

  /// Returns the entry pinned when resident, else an empty Pin and schedules a load (ahead of
  /// prefetches); `done` runs on an IO thread when that load finishes or fails.
  Pin TryGet(const Request& request, Callback done = Callback());

  /// Replaces the prefetch set: queued prefetches not in `requests` are cancelled, the others
  /// keep their place, new ones are queued so that requests[0] is served first.
  void Prefetch(const std::vector<Request>& requests);

  /// Drops every unpinned entry and cancels queued prefetches.
  void Clear();

  /// True when the entry is resident (no side effects on LRU order or statistics, and no check
  /// of its file: Get and TryGet make that).
  bool IsResident(const Key& key) const;

  /// The stamp of the file the resident entry of `key` was loaded from (Exists false when none
  /// is resident): consumers that keep derived data compare it with the stamp they used.
  vtkISRFileStamp GetLoadedStamp(const Key& key) const;

  void SetBudgetBytes(std::uint64_t bytes);
  std::uint64_t GetBudgetBytes() const;
  Statistics GetStatistics() const;
  void ResetStatistics();

  /// Blocks until no load is queued or running (tests and benchmarks).
  void WaitIdle() const;

  /// A quarter of physical memory.
  static std::uint64_t DefaultBudget();

private:
  std::shared_ptr<Pin::Impl> State;
};

#endif
