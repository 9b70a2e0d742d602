#include "vtkISRStagingFolder.h"

#include <filesystem>
#include <stdexcept>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace fs = std::filesystem;

vtkISRStagingFolder::vtkISRStagingFolder(const std::string& destination)
  : Destination(destination)
{
  std::error_code error;
  // A destination this creates is removed again by a write that fails: the target as it was.
  for (fs::path missing = destination; !missing.empty() && !fs::exists(missing);
       missing = missing.parent_path())
    this->Created = missing.string();
  fs::create_directories(destination, error);
  if (error)
    throw std::runtime_error(destination + ": cannot create the folder: " + error.message());
  // Hidden and named by the process: two writers into one folder never share a staging folder.
  for (int attempt = 0;; ++attempt)
  {
    this->Path =
      (fs::path(destination) / (".isr-staging-" + std::to_string(::getpid()) + "-" + std::to_string(attempt)))
        .string();
    if (fs::create_directory(this->Path, error))
      break;
    if (error || attempt > 100)
      throw std::runtime_error(destination + ": cannot create a staging folder: " +
                               (error ? error.message() : std::string("too many exist")));
  }
}

vtkISRStagingFolder::~vtkISRStagingFolder()
{
  std::error_code ignored;
  fs::remove_all(this->Path, ignored); // symbolic links are removed, not followed
  if (this->Committed || this->Created.empty())
    return;
  // The folders this made, innermost first, each only while empty (fs::remove is not recursive).
  for (fs::path folder = this->Destination; !folder.empty(); folder = folder.parent_path())
  {
    if (!fs::remove(folder, ignored) || folder == fs::path(this->Created))
      break;
  }
}

std::string vtkISRStagingFolder::Translate(std::string message) const
{
  for (std::size_t at = message.find(this->Path); at != std::string::npos;
       at = message.find(this->Path, at + this->Destination.size()))
    message.replace(at, this->Path.size(), this->Destination);
  return message;
}

void vtkISRStagingFolder::LinkExisting(const std::string& relative)
{
  const fs::path link = fs::path(this->Path) / relative;
  if (fs::exists(fs::symlink_status(link)))
    return;
  std::error_code error;
  fs::create_directories(link.parent_path(), error);
  // Relative to the link's own folder, so that it points into the destination wherever it is.
  const fs::path target = fs::relative(fs::path(this->Destination) / relative, link.parent_path(), error);
  if (!error)
    fs::create_directory_symlink(target, link, error);
  if (error)
    throw std::runtime_error(link.string() + ": cannot link to the existing folder: " + error.message());
}

void vtkISRStagingFolder::Commit(const std::string& last)
{
  std::vector<fs::path> files;
  std::error_code error;
  for (auto it = fs::recursive_directory_iterator(this->Path, error);
       !error && it != fs::recursive_directory_iterator(); it.increment(error))
  {
    if (it->is_symlink())
    {
      it.disable_recursion_pending(); // a linked existing folder: not ours to move
      continue;
    }
    const fs::path relative = fs::relative(it->path(), this->Path);
    if (it->is_regular_file() && relative != fs::path(last))
      files.push_back(relative);
  }
  if (error)
    throw std::runtime_error(this->Path + ": cannot list the staged files: " + error.message());
  if (fs::exists(fs::path(this->Path) / last))
    files.push_back(last);
  for (const fs::path& relative : files)
  {
    const fs::path to = fs::path(this->Destination) / relative;
    fs::create_directories(to.parent_path(), error);
    if (!error)
      fs::rename(fs::path(this->Path) / relative, to, error);
    if (error)
      throw std::runtime_error(to.string() + ": cannot move into place: " + error.message());
  }
  this->Committed = true;
}
