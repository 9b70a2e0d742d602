// libFuzzer target: BIN header and array validation through vtkISRBinFile::Open (both load
// modes), then the full payload check isr verify runs. Nothing may crash or read out of bounds.
#include "isrFuzzUtilities.h"

#include "vtkISRBinFile.h"
#include "vtkISRZeroCopy.h"

#include <stdexcept>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const isrMemoryFile file(data, size);
  for (const auto mode : { vtkISRMappedFile::Mode::Map, vtkISRMappedFile::Mode::Read })
  {
    try
    {
      vtkISRBinFile::OpenOptions options;
      options.Mode = mode;
      auto bin = vtkISRBinFile::Open(file.Path(), options);
      std::vector<std::string> problems;
      bin->VerifyPayload(problems);
      if (bin->IsAgents())
        vtkISRZeroCopy::MakeAgentsPolyData(bin);
    }
    catch (const std::runtime_error&)
    {
      // A clear rejection is the expected outcome for most inputs.
    }
  }
  try
  {
    vtkISRBinFile::ReadHeader(file.Path());
  }
  catch (const std::runtime_error&)
  {
  }
  return 0;
}
