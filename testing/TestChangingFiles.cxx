// Files that change under the cache: replaced, rewritten in place, truncated, deleted, while
// pinned or not, and another process doing all of that in a loop. The cache never mixes old and
// new contents, names the file of every error, and holds the right data once files are whole.
#include "isrFileMutator.h"
#include "isrTestUtilities.h"

#include "vtkISRBinFile.h"
#include "vtkISRBinWriter.h"
#include "vtkISRCache.h"
#include "vtkISRMappingGuard.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <random>
#include <thread>

#include <unistd.h>

using isrTest::ScratchDirectory;

namespace
{
constexpr std::uint64_t Values = 8192;

float ValueOf(int file, int version)
{
  return static_cast<float>(1000 * version + file);
}

/// An attribute file whose values all equal ValueOf(file, version), at `path` (through rename).
void WriteVersion(const std::string& path, int file, int version)
{
  const std::vector<float> values(Values + 64 * version, ValueOf(file, version));
  vtkISRBinWriter::WriteAttribute(path, "a", values.data(), values.size());
}

vtkISRCache::Request RequestFor(const std::string& path, int step)
{
  vtkISRCache::Request request;
  request.Id.TimeStep = step;
  request.Id.What = vtkISRCache::Kind::Attribute;
  request.Id.Attribute = 0;
  request.Path = path;
  return request;
}

/// Whether every value of the pinned file is ValueOf(file, v) for one version v, and which.
int VersionIn(const vtkISRCache::Pin& pin, int file)
{
  const auto& data = pin.GetFile();
  const float* values = data->GetValues();
  const std::uint64_t count = data->GetVertexCount();
  if (count == 0)
    return -1;
  for (std::uint64_t i = 1; i < count; ++i)
    if (values[i] != values[0])
      return -1;
  const int version = static_cast<int>(values[0]) / 1000;
  return values[0] == ValueOf(file, version) && count == Values + 64 * version ? version : -1;
}

/// Get() of `path` fails with an error that names the file.
void ExpectErrorNaming(vtkISRCache& cache, const std::string& path, const char* what)
{
  try
  {
    cache.Get(RequestFor(path, 0));
    ADD_FAILURE() << what;
  }
  catch (const std::exception& e)
  {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

/// Changes the file in place (same inode, as `cp` over it does) and makes sure its stamp moved:
/// file times are coarse (a few milliseconds), and two writes in one tick look the same.
void RewriteInPlace(const std::string& path, int file, int version)
{
  const vtkISRFileStamp before = vtkISRFileStamp::OfPath(path);
  const std::string scratch = path + ".scratch";
  WriteVersion(scratch, file, version);
  const std::vector<char> bytes = isrTest::ReadBytes(scratch);
  std::remove(scratch.c_str());
  do
  {
    std::FILE* out = std::fopen(path.c_str(), "r+b");
    ASSERT_NE(out, nullptr);
    ASSERT_EQ(std::fwrite(bytes.data(), 1, bytes.size(), out), bytes.size());
    std::fclose(out);
    ASSERT_EQ(::truncate(path.c_str(), static_cast<off_t>(bytes.size())), 0);
    if (vtkISRFileStamp::OfPath(path) == before)
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
  } while (vtkISRFileStamp::OfPath(path) == before);
}
}

TEST(ChangingFiles, AFileReplacedByRenameIsLoadedAgainWhileOldPinsKeepTheOldValues)
{
  ScratchDirectory dir;
  const std::string path = dir / "a.bin";
  WriteVersion(path, 0, 0);
  vtkISRCache cache;
  vtkISRCache::Pin old = cache.Get(RequestFor(path, 0));
  ASSERT_EQ(VersionIn(old, 0), 0);
  WriteVersion(path, 0, 1); // the writers' way: a temporary file renamed over the old one
  vtkISRCache::Pin fresh = cache.Get(RequestFor(path, 0));
  EXPECT_EQ(VersionIn(fresh, 0), 1) << "the new contents, not the cached ones";
  EXPECT_NE(fresh.GetGeneration(), old.GetGeneration());
  EXPECT_EQ(VersionIn(old, 0), 0) << "a pin of the old contents still reads them";
  EXPECT_EQ(cache.GetStatistics().StaleEntries, 1u);
  EXPECT_EQ(cache.GetStatistics().Loads, 2u);
  vtkISRCache::Pin again = cache.Get(RequestFor(path, 0));
  EXPECT_EQ(again.GetGeneration(), fresh.GetGeneration()) << "an unchanged file is a hit";
  EXPECT_EQ(cache.GetStatistics().Loads, 2u);
}

TEST(ChangingFiles, AFileRewrittenInPlaceIsLoadedAgain)
{
  ScratchDirectory dir;
  const std::string path = dir / "a.bin";
  WriteVersion(path, 3, 0);
  vtkISRCache cache;
  EXPECT_EQ(VersionIn(cache.Get(RequestFor(path, 0)), 3), 0);
  RewriteInPlace(path, 3, 2);
  EXPECT_EQ(VersionIn(cache.Get(RequestFor(path, 0)), 3), 2);
  EXPECT_EQ(cache.GetStatistics().StaleEntries, 1u);
}

TEST(ChangingFiles, ATruncatedFileIsAnErrorNamingItUntilItIsWholeAgain)
{
  ScratchDirectory dir;
  const std::string path = dir / "a.bin";
  WriteVersion(path, 1, 0);
  vtkISRCache cache;
  EXPECT_EQ(VersionIn(cache.Get(RequestFor(path, 0)), 1), 0);
  ASSERT_EQ(::truncate(path.c_str(), 4096), 0);
  ExpectErrorNaming(cache, path, "a truncated file was delivered");
  EXPECT_FALSE(cache.IsResident(RequestFor(path, 0).Id)) << "the stale entry is dropped";
  WriteVersion(path, 1, 1);
  EXPECT_EQ(VersionIn(cache.Get(RequestFor(path, 0)), 1), 1);
}

TEST(ChangingFiles, ADeletedFileIsAnErrorNamingItAndLoadsOnceItIsBack)
{
  ScratchDirectory dir;
  const std::string path = dir / "a.bin";
  WriteVersion(path, 2, 0);
  vtkISRCache cache;
  vtkISRCache::Pin pinned = cache.Get(RequestFor(path, 0));
  std::filesystem::remove(path);
  EXPECT_FALSE(cache.TryGet(RequestFor(path, 0))) << "TryGet does not deliver a deleted file's data";
  ExpectErrorNaming(cache, path, "a deleted file was delivered");
  EXPECT_EQ(VersionIn(pinned, 2), 0);
  WriteVersion(path, 2, 3);
  EXPECT_EQ(VersionIn(cache.Get(RequestFor(path, 0)), 2), 3);
}

TEST(ChangingFiles, BytesOfOldContentsCountUntilTheirLastPinGoes)
{
  ScratchDirectory dir;
  const std::string path = dir / "a.bin";
  WriteVersion(path, 0, 0);
  vtkISRCache cache;
  std::uint64_t oldBytes = 0;
  {
    vtkISRCache::Pin first = cache.Get(RequestFor(path, 0));
    vtkISRCache::Pin second = cache.Get(RequestFor(path, 0));
    oldBytes = cache.GetStatistics().ResidentBytes;
    WriteVersion(path, 0, 1);
    vtkISRCache::Pin fresh = cache.Get(RequestFor(path, 0));
    const auto stats = cache.GetStatistics();
    EXPECT_GT(stats.ResidentBytes, oldBytes) << "old (pinned) and new contents are both in memory";
    EXPECT_EQ(stats.PinnedBytes, stats.ResidentBytes);
    first.Reset();
    EXPECT_EQ(cache.GetStatistics().ResidentBytes, stats.ResidentBytes) << "one pin of the old left";
  }
  const auto stats = cache.GetStatistics();
  EXPECT_EQ(stats.PinnedBytes, 0u);
  EXPECT_EQ(stats.ResidentBytes, std::filesystem::file_size(path)) << "only the new contents remain";
  cache.Clear();
  EXPECT_EQ(cache.GetStatistics().ResidentBytes, 0u);
}

TEST(ChangingFiles, ATruncatedMappingReadsZerosAndSaysSoInsteadOfKillingTheProcess)
{
  ScratchDirectory dir;
  const std::string path = dir / "a.bin";
  WriteVersion(path, 1, 0);
  vtkISRBinFile::OpenOptions options;
  options.Mode = vtkISRMappedFile::Mode::Map;
  auto file = vtkISRBinFile::Open(path, options);
  ASSERT_TRUE(file->GetMapping()->IsMapped());
  ASSERT_FALSE(file->GetMapping()->HasFaulted());
  ASSERT_EQ(::truncate(path.c_str(), 0), 0);
  const std::uint64_t faults = vtkISRMappingGuard::GetFaultCount();
  // What a VTK filter downstream does: read the array, here its last value.
  const volatile float last = file->GetValues()[file->GetVertexCount() - 1];
  EXPECT_EQ(last, 0.0f) << "the lost pages read as zeros";
  EXPECT_TRUE(file->GetMapping()->HasFaulted());
  EXPECT_EQ(vtkISRMappingGuard::GetFaultCount(), faults + 1);
  // The file written again: a new open maps the new contents.
  WriteVersion(path, 1, 2);
  auto again = vtkISRBinFile::Open(path, options);
  EXPECT_FALSE(again->GetMapping()->HasFaulted());
  EXPECT_EQ(again->GetValues()[0], ValueOf(1, 2));
}

// Another process truncates, rewrites in place, replaces and deletes four files in a loop while
// this one reads them through the cache (read mode, two IO threads) and maps them directly.
TEST(ChangingFiles, ReadersSurviveAnotherProcessChangingTheirFilesInALoop)
{
  ScratchDirectory dir;
  constexpr int Files = 4, Versions = 3;
  std::vector<std::string> paths;
  for (int f = 0; f < Files; ++f)
  {
    paths.push_back(dir / ("f" + std::to_string(f) + ".bin"));
    for (int v = 0; v < Versions; ++v)
      WriteVersion(paths.back() + ".v" + std::to_string(v), f, v);
    WriteVersion(paths.back(), f, 0);
  }
  vtkISRCache::Options cacheOptions;
  cacheOptions.Threads = 2;
  vtkISRCache cache(cacheOptions);
  vtkISRBinFile::OpenOptions mapped;
  mapped.Mode = vtkISRMappedFile::Mode::Map;
  std::mt19937 random(7);
  int delivered = 0, errors = 0, mappedOpens = 0;
  {
    isrTest::FileMutator mutator(paths, Versions, 600, 11);
    while (mutator.Running())
    {
      const int f = static_cast<int>(random() % Files);
      try
      {
        vtkISRCache::Pin pin = cache.Get(RequestFor(paths[f], f));
        EXPECT_GE(VersionIn(pin, f), 0) << paths[f] << ": delivered contents that are not one version";
        ++delivered;
      }
      catch (const std::exception& e)
      {
        EXPECT_NE(std::string(e.what()).find(paths[f]), std::string::npos) << e.what();
        ++errors;
      }
      cache.Prefetch({ RequestFor(paths[(f + 1) % Files], (f + 1) % Files) });
      try
      {
        // Mapped contents may change under the mapping (that is what mapping means); what
        // matters is that touching every value never kills the process.
        auto file = vtkISRBinFile::Open(paths[f], mapped);
        volatile float sum = 0;
        for (std::uint64_t i = 0; i < file->GetVertexCount(); i += 1024)
          sum = sum + file->GetValues()[i];
        ++mappedOpens;
      }
      catch (const std::exception& e)
      {
        EXPECT_NE(std::string(e.what()).find(paths[f]), std::string::npos) << e.what();
      }
    }
    EXPECT_EQ(mutator.Wait(), 0);
  }
  std::cerr << delivered << " deliveries, " << errors << " errors, " << mappedOpens << " mapped opens, "
            << vtkISRMappingGuard::GetFaultCount() << " mapping faults, "
            << cache.GetStatistics().StaleEntries << " stale entries\n";
  EXPECT_GT(delivered, 0);
  EXPECT_GT(errors, 0) << "the loop should have broken some reads";
  EXPECT_GT(cache.GetStatistics().StaleEntries, 0u);
  // Whole again: every file delivers its final contents.
  for (int f = 0; f < Files; ++f)
  {
    WriteVersion(paths[f], f, 2);
    EXPECT_EQ(VersionIn(cache.Get(RequestFor(paths[f], f)), f), 2) << paths[f];
  }
}
