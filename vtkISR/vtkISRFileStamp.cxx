#include "vtkISRFileStamp.h"

#include <sys/stat.h>

namespace
{
vtkISRFileStamp FromStat(const struct stat& info)
{
  vtkISRFileStamp stamp;
  stamp.Exists = true;
  stamp.Device = static_cast<std::uint64_t>(info.st_dev);
  stamp.Inode = static_cast<std::uint64_t>(info.st_ino);
  stamp.Size = static_cast<std::uint64_t>(info.st_size);
  stamp.ModifiedNs = static_cast<std::int64_t>(info.st_mtim.tv_sec) * 1000000000 + info.st_mtim.tv_nsec;
  stamp.ChangedNs = static_cast<std::int64_t>(info.st_ctim.tv_sec) * 1000000000 + info.st_ctim.tv_nsec;
  return stamp;
}
}

vtkISRFileStamp vtkISRFileStamp::OfPath(const std::string& path)
{
  struct stat info;
  return ::stat(path.c_str(), &info) == 0 ? FromStat(info) : vtkISRFileStamp();
}

vtkISRFileStamp vtkISRFileStamp::OfDescriptor(int fd)
{
  struct stat info;
  return ::fstat(fd, &info) == 0 ? FromStat(info) : vtkISRFileStamp();
}

std::string vtkISRFileStamp::DescribeChangeFrom(const vtkISRFileStamp& before) const
{
  if (!this->Exists)
    return "deleted";
  if (!before.Exists)
    return "created";
  if (this->Device != before.Device || this->Inode != before.Inode)
    return "replaced by another file";
  if (this->Size != before.Size)
    return "size " + std::to_string(this->Size) + " bytes instead of " + std::to_string(before.Size);
  return "modified";
}
