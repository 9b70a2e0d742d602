#include "vtkISRMappedFile.h"

#include "vtkISRMappingGuard.h"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <map>
#include <mutex>
#include <stdexcept>

#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

namespace
{
std::atomic<std::uint64_t> OpenCount{ 0 };
constexpr std::uint64_t HugePage = 2u << 20;
/// Buffers from this size on are mapped from the system and recycled (the pool), not malloc'ed.
constexpr std::uint64_t MappedBufferBytes = 256u << 10;

struct FileDescriptor
{
  int Fd = -1;
  ~FileDescriptor()
  {
    if (this->Fd >= 0)
    {
      ::close(this->Fd);
    }
  }
};

std::runtime_error SystemError(const std::string& path, const char* what)
{
  return std::runtime_error(path + ": " + what + ": " + std::strerror(errno));
}
}

int vtkISRMappedFile::OpenDescriptor(const std::string& path, std::uint64_t& size)
{
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0)
  {
    throw SystemError(path, "cannot open");
  }
  OpenCount.fetch_add(1, std::memory_order_relaxed);
  struct stat info;
  if (::fstat(fd, &info) != 0 || !S_ISREG(info.st_mode))
  {
    ::close(fd);
    throw std::runtime_error(path + ": not a regular file");
  }
  size = static_cast<std::uint64_t>(info.st_size);
  return fd;
}

namespace
{
/**
 * A buffer of `capacity` bytes mapped from the system; from HugePage on, HugePage aligned and
 * advised as huge pages. Not from malloc: freed, it goes back to the system at once
 * instead of staying in the heap as free memory, which the heap policy of the rendering
 * processes (vtkISRHeapPolicy) would keep resident and fragmented.
 */
std::uint8_t* MapBuffer(std::uint64_t capacity, std::uint64_t bytes)
{
  if (capacity < HugePage)
  {
    void* mapped = ::mmap(nullptr, capacity, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (mapped == MAP_FAILED)
      throw std::runtime_error("out of memory allocating " + std::to_string(bytes) + " bytes");
    return static_cast<std::uint8_t*>(mapped);
  }
  const std::uint64_t span = capacity + HugePage;
  void* mapped = ::mmap(nullptr, span, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (mapped == MAP_FAILED)
    throw std::runtime_error("out of memory allocating " + std::to_string(bytes) + " bytes");
  const auto start = reinterpret_cast<std::uintptr_t>(mapped);
  const std::uintptr_t aligned = (start + HugePage - 1) / HugePage * HugePage;
  if (aligned > start)
    ::munmap(mapped, aligned - start);
  if (start + span > aligned + capacity)
    ::munmap(reinterpret_cast<void*>(aligned + capacity), start + span - aligned - capacity);
  auto* memory = reinterpret_cast<std::uint8_t*>(aligned);
  // Advice only: where huge pages are off this changes nothing.
  ::madvise(memory, capacity, MADV_HUGEPAGE);
  return memory;
}

/**
 * Recycles large buffers. Fresh memory is expensive to touch (a page fault per page, even with
 * huge pages a fault and a zeroing per 2 MiB), while meshes of neighbouring time steps have
 * nearly the same size: a returned buffer is kept and handed to the next request it fits.
 */
class BufferPool
{
public:
  std::uint8_t* Take(std::uint64_t capacity, std::uint64_t& actual)
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    // Best fit, wasting at most a quarter of the buffer.
    auto it = this->Free.lower_bound(capacity);
    if (it != this->Free.end() && it->first <= capacity + capacity / 4)
    {
      actual = it->first;
      std::uint8_t* memory = it->second;
      this->Free.erase(it);
      this->FreeBytes -= actual;
      return memory;
    }
    return nullptr;
  }

  void Give(std::uint8_t* memory, std::uint64_t capacity)
  {
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      if (this->FreeBytes + capacity <= this->Capacity)
      {
        this->Free.emplace(capacity, memory);
        this->FreeBytes += capacity;
        return;
      }
    }
    ::munmap(memory, capacity);
  }

  void SetCapacity(std::uint64_t bytes)
  {
    std::multimap<std::uint64_t, std::uint8_t*> released;
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->Capacity = bytes;
      while (this->FreeBytes > this->Capacity && !this->Free.empty())
      {
        auto largest = std::prev(this->Free.end());
        this->FreeBytes -= largest->first;
        released.insert(*largest);
        this->Free.erase(largest);
      }
    }
    for (auto& entry : released)
      ::munmap(entry.second, entry.first);
  }

  std::uint64_t GetFreeBytes()
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    return this->FreeBytes;
  }

private:
  std::mutex Mutex;
  std::multimap<std::uint64_t, std::uint8_t*> Free;
  std::uint64_t FreeBytes = 0;
  std::uint64_t Capacity = vtkISRMappedFile::DefaultBufferPoolCapacity;
};

BufferPool& Pool()
{
  // Never destroyed: buffers may come back from static VTK objects during exit.
  static BufferPool* pool = new BufferPool;
  return *pool;
}
}

std::shared_ptr<std::uint8_t> vtkISRMappedFile::AllocateBuffer(std::uint64_t bytes)
{
  if (bytes < MappedBufferBytes)
  {
    void* memory = std::aligned_alloc(64, (std::max<std::uint64_t>(bytes, 1) + 63) / 64 * 64);
    if (!memory)
      throw std::runtime_error("out of memory allocating " + std::to_string(bytes) + " bytes");
    return std::shared_ptr<std::uint8_t>(
      static_cast<std::uint8_t*>(memory), [](std::uint8_t* p) { std::free(p); });
  }
  const std::uint64_t unit = bytes >= HugePage ? HugePage : MappedBufferBytes;
  std::uint64_t capacity = (bytes + unit - 1) / unit * unit;
  std::uint8_t* memory = Pool().Take(capacity, capacity);
  if (!memory)
    memory = MapBuffer(capacity, bytes);
  return std::shared_ptr<std::uint8_t>(memory, [capacity](std::uint8_t* p) { Pool().Give(p, capacity); });
}

void vtkISRMappedFile::SetBufferPoolCapacity(std::uint64_t bytes)
{
  Pool().SetCapacity(bytes);
}

std::uint64_t vtkISRMappedFile::GetBufferPoolFreeBytes()
{
  return Pool().GetFreeBytes();
}

void vtkISRMappedFile::ReadExactly(
  int fd, const std::string& path, std::uint8_t* target, std::uint64_t size, std::uint64_t offset)
{
  std::uint64_t done = 0;
  while (done < size)
  {
    const ssize_t n = ::pread(fd, target + done, size - done, static_cast<off_t>(offset + done));
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    if (n <= 0)
    {
      throw std::runtime_error(path + ": read failed after " + std::to_string(done) + " of " +
                               std::to_string(size) + " bytes at offset " + std::to_string(offset));
    }
    done += static_cast<std::uint64_t>(n);
  }
}

std::shared_ptr<vtkISRMappedFile> vtkISRMappedFile::Open(const std::string& path, Mode mode)
{
  FileDescriptor file;
  std::uint64_t size = 0;
  file.Fd = OpenDescriptor(path, size);
  return FromDescriptor(file.Fd, path, size, mode);
}

std::shared_ptr<vtkISRMappedFile> vtkISRMappedFile::FromDescriptor(
  int fd, const std::string& path, std::uint64_t size, Mode mode)
{
  std::shared_ptr<vtkISRMappedFile> result(new vtkISRMappedFile);
  result->Path = path;
  result->Size = size;
  result->Stamp = vtkISRFileStamp::OfDescriptor(fd);
  if (size == 0)
  {
    return result;
  }
  if (mode == Mode::Map)
  {
    void* address = ::mmap(nullptr, size, PROT_READ | PROT_WRITE, MAP_PRIVATE, fd, 0);
    if (address != MAP_FAILED)
    {
      result->GuardSlot = vtkISRMappingGuard::Register(address, size, path);
      if (result->GuardSlot >= 0)
      {
        result->Data = static_cast<std::uint8_t*>(address);
        result->Mapped = true;
        return result;
      }
      // No guard left: an unguarded mapping could kill the process; read instead.
      ::munmap(address, size);
    }
  }
  result->Owned = AllocateBuffer(size);
  result->Data = result->Owned.get();
  // Bytes that changed while being read are a mix of two files: refused, the caller reads again.
  auto refuseChanged = [&]
  {
    const vtkISRFileStamp after = vtkISRFileStamp::OfDescriptor(fd);
    if (after != result->Stamp)
      throw vtkISRFileChanged(
        path + ": changed while being read (" + after.DescribeChangeFrom(result->Stamp) + "); read it again");
  };
  try
  {
    ReadExactly(fd, path, result->Data, size, 0);
  }
  catch (const std::exception&)
  {
    refuseChanged(); // a short read of a file truncated meanwhile says so
    throw;
  }
  refuseChanged();
  return result;
}

bool vtkISRMappedFile::HasFaulted() const
{
  return this->Mapped && vtkISRMappingGuard::HasFaulted(this->GuardSlot);
}

vtkISRMappedFile::~vtkISRMappedFile()
{
  if (this->Mapped)
  {
    vtkISRMappingGuard::Unregister(this->GuardSlot);
    ::munmap(this->Data, this->Size);
  }
}

std::uint64_t vtkISRMappedFile::GetOpenCount()
{
  return OpenCount.load(std::memory_order_relaxed);
}
