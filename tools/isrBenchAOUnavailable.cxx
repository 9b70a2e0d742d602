// `isr bench ao` in a build without Embree: the suite says what it needs.
#include "isrBench.h"

#include <stdexcept>

int isrBenchAO(const isrBenchContext&)
{
  throw std::runtime_error("the ao suite traces rays with Embree 3, which this isr was built without: "
                           "install Debian's libembree-dev and reconfigure");
}
