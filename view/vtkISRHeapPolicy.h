/**
 * @brief   The heap policy of the processes that render ISR scenes: freed large blocks stay in
 *          the heap.
 *
 * With glibc's defaults, a block above the mmap threshold is mapped fresh and unmapped when
 * freed, and the heap's free top is trimmed back to the system; every such block is then faulted
 * in again page by page the next time. Mesa's software renderer allocates its per-frame bins and
 * the GPU pool its chunk copies that way, and a page fault costs more here than copying the page
 * (docs/performance.md): frames ran up to twice as slow, alternating, in the processes whose heap
 * happened to be laid out so. KeepFreedMemory() raises both thresholds (mmap for blocks above
 * 256 MB, trim above 1 GB): the price is that memory freed by the process stays in its RSS
 * until ReturnFreedMemory() (isr-viewer calls it when idle).
 *
 * isr-viewer and `isr bench scrub` apply it at start; the ParaView plugin when its first ISR
 * Surface representation is created. Left alone when the user set glibc's malloc tunables
 * (GLIBC_TUNABLES with "malloc") or ISR_KEEP_MALLOC_DEFAULTS.
 */
#ifndef vtkISRHeapPolicy_h
#define vtkISRHeapPolicy_h

#include "vtkISRViewModule.h"

namespace vtkISRHeapPolicy
{
/// Applies the policy once per process; returns whether it is in effect.
VTKISRVIEW_EXPORT bool KeepFreedMemory();

/// Gives the free memory the heap holds back to the system (malloc_trim): what the policy keeps
/// for the next frames, once there are none for a while. isr-viewer calls it when its window has
/// been idle for two seconds, so that a viewer left open for a day does not keep every freed
/// block of the day's fragmentation resident.
VTKISRVIEW_EXPORT void ReturnFreedMemory();
}

#endif
