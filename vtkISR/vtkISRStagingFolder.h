/**
 * @class   vtkISRStagingFolder
 * @brief   Writes a set of files into a folder all at once or not at all.
 *
 * The files are written into a hidden folder inside the destination (GetPath(), the same
 * relative paths as in the destination, on the same file system so that renames are atomic).
 * Commit() renames every file into the destination, the `last` one (the scene file) after all
 * the others, so a reader of the destination sees the old scene until every file of the new one
 * is in place, and each file changes by one rename (a reader holding the old file keeps its
 * inode). Without Commit() (an error, a full disk, a file size limit) the destructor removes the
 * staging folder, and the destination too when this created it: nothing of the failed write
 * remains.
 *
 * LinkExisting() shows a folder of the destination inside the staging folder (a relative
 * symbolic link, removed with the staging folder, never committed), for work that reads
 * existing files next to the new ones (the limits of a scene's other variants).
 */
#ifndef vtkISRStagingFolder_h
#define vtkISRStagingFolder_h

#include "vtkISRCoreModule.h"

#include <string>

class VTKISRCORE_EXPORT vtkISRStagingFolder
{
public:
  /// Creates the destination if need be and the staging folder in it; throws naming them.
  explicit vtkISRStagingFolder(const std::string& destination);
  ~vtkISRStagingFolder();
  vtkISRStagingFolder(const vtkISRStagingFolder&) = delete;
  vtkISRStagingFolder& operator=(const vtkISRStagingFolder&) = delete;

  /// Where to write: a file at GetPath()/RELATIVE becomes destination/RELATIVE on Commit().
  const std::string& GetPath() const { return this->Path; }
  const std::string& GetDestination() const { return this->Destination; }

  /// `message` with the staged paths in it named as their destinations (what the user knows).
  std::string Translate(std::string message) const;

  /// Makes destination/RELATIVE (a folder) readable as GetPath()/RELATIVE.
  void LinkExisting(const std::string& relative);

  /// Renames every staged file into the destination, creating folders, `last` (relative) at the
  /// end; then removes the staging folder. Throws naming the file when a rename fails.
  void Commit(const std::string& last);

private:
  std::string Destination;
  std::string Path;
  std::string Created; ///< the outermost folder of the destination this created, if any
  bool Committed = false;
};

#endif
