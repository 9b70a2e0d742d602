/**
 * @brief   Replaces a file by writing a temporary beside it and renaming it over the old one.
 *
 * Readers see the old file or the new one, never a part of one; a reader holding the old file
 * keeps its inode. The temporary is unique per process and call, so concurrent writers of one
 * path never share it. Every write and the close are checked: a failure (a full disk, a file
 * size limit) removes the temporary, leaves the old file and throws "PATH: write failed: REASON"
 * (or "PATH: cannot create: REASON").
 */
#ifndef vtkISRReplaceFile_h
#define vtkISRReplaceFile_h

#include "vtkISRCoreModule.h"

#include <cstdio>
#include <functional>
#include <string>

namespace vtkISRReplaceFile
{
/// `write` fills the open temporary and returns false when a write failed (errno set).
VTKISRCORE_EXPORT void Write(const std::string& path, const std::function<bool(std::FILE*)>& write);
}

#endif
