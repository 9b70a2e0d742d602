/**
 * @class   vtkISRFileStamp
 * @brief   What identifies the contents of a file without reading it: device, inode, size and
 *          modification and change times (nanoseconds).
 *
 * Two stamps of the same path are equal while nobody replaced or rewrote the file: a writer that
 * renames a new file over it changes the inode; one that rewrites or truncates it in place
 * changes the size or the times (ctime cannot be set back by a user). Readers compare the stamp
 * of what they loaded with the path's current stamp to drop data of files changed since, and
 * the stamps taken before and after a read to refuse bytes that changed while being read.
 */
#ifndef vtkISRFileStamp_h
#define vtkISRFileStamp_h

#include "vtkISRCoreModule.h"

#include <cstdint>
#include <stdexcept>
#include <string>

struct VTKISRCORE_EXPORT vtkISRFileStamp
{
  bool Exists = false; ///< false: the path could not be stat'ed (deleted, or no permission)
  std::uint64_t Device = 0;
  std::uint64_t Inode = 0;
  std::uint64_t Size = 0;
  std::int64_t ModifiedNs = 0;
  std::int64_t ChangedNs = 0;

  /// The stamp of `path` now (Exists false when it cannot be stat'ed).
  static vtkISRFileStamp OfPath(const std::string& path);
  /// The stamp of an open descriptor (Exists false when fstat fails).
  static vtkISRFileStamp OfDescriptor(int fd);

  bool operator==(const vtkISRFileStamp& other) const
  {
    return this->Exists == other.Exists && this->Device == other.Device && this->Inode == other.Inode &&
           this->Size == other.Size && this->ModifiedNs == other.ModifiedNs &&
           this->ChangedNs == other.ChangedNs;
  }
  bool operator!=(const vtkISRFileStamp& other) const { return !(*this == other); }

  /// What differs from `before`, for messages: "replaced", "size 4096 instead of 81920",
  /// "modified", or "deleted".
  std::string DescribeChangeFrom(const vtkISRFileStamp& before) const;
};

/// Thrown when a file changed while it was being read: reading it again may succeed.
struct VTKISRCORE_EXPORT vtkISRFileChanged : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

#endif
