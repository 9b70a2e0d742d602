/**
 * @class   vtkISRChecksum
 * @brief   CRC32C (Castagnoli) used for BIN header and payload checksums.
 *
 * Own code because no library at hand has it: zlib (bundled with VTK) computes CRC-32, another
 * polynomial, and the BIN format is defined with CRC32C (docs/bin-format.md).
 *
 * Software slicing-by-8 (Kounavis & Berry, "A Systematic Approach to Building High Performance
 * Software-based CRC Generators", 2005): about 8 bytes per table step, no CPU feature checks, the
 * same result on every machine. Incremental: pass the previous value to continue a running CRC.
 */
#ifndef vtkISRChecksum_h
#define vtkISRChecksum_h

#include "vtkISRCoreModule.h"

#include <cstddef>
#include <cstdint>

namespace vtkISRChecksum
{
VTKISRCORE_EXPORT std::uint32_t Crc32c(const void* data, std::size_t size, std::uint32_t previous = 0);
}

#endif
