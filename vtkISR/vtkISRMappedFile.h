/**
 * @class   vtkISRMappedFile
 * @brief   The bytes of a file, memory-mapped when possible, else read once into an owned buffer.
 *
 * The mapping is private and copy-on-write: the file is never modified, and a VTK filter that
 * writes into an array in place changes only its own pages instead of crashing on a read-only
 * page. A file truncated under its mapping does not kill the process: vtkISRMappingGuard turns
 * the fault into zero pages and HasFaulted(), which owners check before trusting the data. Read
 * mode refuses bytes that changed while being read (the file's stamp before and after differ). Shared through
 * std::shared_ptr; VTK arrays that point into it hold a reference through vtkISRZeroCopy so the mapping
 * outlives every array using it.
 *
 * Owned buffers (the read fallback, and the indices vtkISRBinFile copies while validating) from
 * 256 KiB on are mapped from the system, not malloc'ed (freed, they leave the process instead of
 * fragmenting the heap), and recycled through a bounded pool; from 2 MiB on they are 2 MiB
 * aligned and advised as transparent huge pages: on this project's reference machine a
 * first touch of 4 KiB pages costs far more than the copy itself (docs/performance.md).
 */
#ifndef vtkISRMappedFile_h
#define vtkISRMappedFile_h

#include "vtkISRCoreModule.h"
#include "vtkISRFileStamp.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

class VTKISRCORE_EXPORT vtkISRMappedFile
{
public:
  enum class Mode
  {
    Map,  ///< mmap (guarded), falling back to Read when the file system cannot map
    Read, ///< one read into an owned buffer
  };

  /// Opens and maps (or reads) `path`. Throws std::runtime_error naming the file on failure.
  static std::shared_ptr<vtkISRMappedFile> Open(const std::string& path, Mode mode = Mode::Map);

  /// Maps (or reads) an already open descriptor of a regular file of `size` bytes; the caller
  /// keeps ownership of `fd`.
  static std::shared_ptr<vtkISRMappedFile> FromDescriptor(
    int fd, const std::string& path, std::uint64_t size, Mode mode);

  /// Opens `path` read-only for FromDescriptor(), counting it; throws naming the file.
  static int OpenDescriptor(const std::string& path, std::uint64_t& size);

  /// An uninitialised buffer, 64-byte aligned; from 256 KiB on mapped and recycled through a
  /// pool when released (see SetBufferPoolCapacity), from 2 MiB on 2 MiB aligned and advised as
  /// huge pages.
  static std::shared_ptr<std::uint8_t> AllocateBuffer(std::uint64_t bytes);
  /// Bytes of released buffers kept for reuse at most, unless set otherwise.
  static constexpr std::uint64_t DefaultBufferPoolCapacity = 256ull << 20;
  /// Bytes of released buffers kept for reuse (default DefaultBufferPoolCapacity); 0 frees them all.
  static void SetBufferPoolCapacity(std::uint64_t bytes);
  static std::uint64_t GetBufferPoolFreeBytes();

  /// Reads exactly `size` bytes at `offset`; throws naming the file on a short read.
  static void ReadExactly(
    int fd, const std::string& path, std::uint8_t* target, std::uint64_t size, std::uint64_t offset);

  ~vtkISRMappedFile();
  vtkISRMappedFile(const vtkISRMappedFile&) = delete;
  vtkISRMappedFile& operator=(const vtkISRMappedFile&) = delete;

  const std::uint8_t* GetData() const { return this->Data; }
  std::uint64_t GetSize() const { return this->Size; }
  const std::string& GetPath() const { return this->Path; }
  bool IsMapped() const { return this->Mapped; }
  /// The file's stamp when it was opened: what the bytes are the contents of.
  const vtkISRFileStamp& GetStamp() const { return this->Stamp; }
  /// A mapped file truncated or rewritten since: its pages now read as zeros (vtkISRMappingGuard).
  bool HasFaulted() const;

  /// Process-wide count of files opened, for tests and benchmarks that check what was read.
  static std::uint64_t GetOpenCount();

private:
  vtkISRMappedFile() = default;

  std::string Path;
  std::uint8_t* Data = nullptr;
  std::uint64_t Size = 0;
  bool Mapped = false;
  int GuardSlot = -1;
  vtkISRFileStamp Stamp;
  std::shared_ptr<std::uint8_t> Owned;
};

#endif
