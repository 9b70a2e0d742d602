/**
 * @brief   Fuzz inputs as files without touching the disk: an anonymous memory file (memfd)
 *          whose /proc path the real readers open, so the fuzzers exercise the same code as
 *          users do (open, fstat, pread, mmap).
 */
#ifndef isrFuzzUtilities_h
#define isrFuzzUtilities_h

#include <cstddef>
#include <cstdint>
#include <string>

#include <sys/mman.h>
#include <unistd.h>

class isrMemoryFile
{
public:
  isrMemoryFile(const std::uint8_t* data, std::size_t size)
    : Fd(::memfd_create("isr-fuzz", MFD_CLOEXEC))
  {
    std::size_t done = 0;
    while (this->Fd >= 0 && done < size)
    {
      const ssize_t n = ::write(this->Fd, data + done, size - done);
      if (n <= 0)
        break;
      done += static_cast<std::size_t>(n);
    }
  }
  ~isrMemoryFile()
  {
    if (this->Fd >= 0)
      ::close(this->Fd);
  }
  std::string Path() const { return "/proc/self/fd/" + std::to_string(this->Fd); }

private:
  int Fd;
};

#endif
