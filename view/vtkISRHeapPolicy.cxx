#include "vtkISRHeapPolicy.h"

#include <cstdlib>
#include <cstring>
#include <malloc.h>

bool vtkISRHeapPolicy::KeepFreedMemory()
{
  static const bool applied = []
  {
    const char* tunables = std::getenv("GLIBC_TUNABLES");
    if (std::getenv("ISR_KEEP_MALLOC_DEFAULTS") || (tunables && std::strstr(tunables, "malloc")))
      return false;
    return mallopt(M_MMAP_THRESHOLD, 256 << 20) == 1 && mallopt(M_TRIM_THRESHOLD, 1 << 30) == 1;
  }();
  return applied;
}

void vtkISRHeapPolicy::ReturnFreedMemory()
{
  malloc_trim(0);
}
