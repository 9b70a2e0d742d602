#include "vtkISRReplaceFile.h"

#include <atomic>
#include <cerrno>
#include <cstring>
#include <stdexcept>

#include <unistd.h>

void vtkISRReplaceFile::Write(const std::string& path, const std::function<bool(std::FILE*)>& write)
{
  static std::atomic<std::uint64_t> counter{ 0 };
  const std::string temporary =
    path + "." + std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1)) + ".part";
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file)
    throw std::runtime_error(path + ": cannot create: " + std::strerror(errno));
  bool ok = write(file);
  int error = ok ? 0 : errno;
  if (std::fclose(file) != 0 && ok)
  {
    ok = false;
    error = errno;
  }
  if (ok && std::rename(temporary.c_str(), path.c_str()) != 0)
  {
    ok = false;
    error = errno;
  }
  if (!ok)
  {
    std::remove(temporary.c_str());
    throw std::runtime_error(path + ": write failed: " + std::strerror(error));
  }
}
