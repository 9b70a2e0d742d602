/**
 * @class   vtkISRMappingGuard
 * @brief   Turns the SIGBUS of a file truncated under its private mapping into zero pages and an
 *          error for that file, instead of the end of the process.
 *
 * The pages of a mapped file that is truncated afterwards are gone: the next access past the new
 * end raises SIGBUS, which kills the process (in ParaView, with everything the user had open).
 * Readers cannot check before every access, since VTK filters read the arrays directly, so the
 * guard handles the signal. A fault inside a registered mapping replaces the whole mapping with
 * zero-filled pages at the same address (the faulting access is retried and reads zeros), marks
 * it faulted and writes one line naming the file to stderr; its owner then sees HasFaulted() and
 * reports an error for that file instead of using the zeros. A fault anywhere else goes to the
 * handler installed before the guard's (or kills the process as without it).
 *
 * Invariants: the handler is installed on the first Register() and uses only async-signal-safe
 * calls (mmap, write) on lock-free slots. At most Capacity mappings are registered at a time;
 * Register() returns -1 beyond, and the caller then reads the file instead of mapping it.
 */
#ifndef vtkISRMappingGuard_h
#define vtkISRMappingGuard_h

#include "vtkISRCoreModule.h"

#include <cstddef>
#include <cstdint>
#include <string>

namespace vtkISRMappingGuard
{
constexpr int Capacity = 4096;

/// Guards [address, address + size) of a private file mapping of `path`; the slot, or -1.
VTKISRCORE_EXPORT int Register(void* address, std::size_t size, const std::string& path);
/// Before the mapping is unmapped.
VTKISRCORE_EXPORT void Unregister(int slot);
/// Whether the mapping of `slot` lost its file's pages (they now read as zeros).
VTKISRCORE_EXPORT bool HasFaulted(int slot);
/// Faults handled since the process started.
VTKISRCORE_EXPORT std::uint64_t GetFaultCount();
}

#endif
