// vtkISRStagingFolder: a set of files written into a folder all at once or not at all.
#include "isrTestUtilities.h"

#include "vtkISRStagingFolder.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace fs = std::filesystem;
using isrTest::ScratchDirectory;

TEST(StagingFolder, CommitMovesEveryFileIntoPlaceAndLeavesNothingBehind)
{
  ScratchDirectory dir;
  const std::string out = dir / "out";
  fs::create_directories(dir / "out/other");
  isrTest::WriteBytes(dir / "out/scene.isr", { 'o', 'l', 'd' });
  isrTest::WriteBytes(dir / "out/other/kept.bin", { 'k' });
  {
    vtkISRStagingFolder staging(out);
    EXPECT_EQ(fs::path(staging.GetPath()).parent_path(), fs::path(out));
    staging.LinkExisting("other");
    EXPECT_TRUE(fs::exists(staging.GetPath() + "/other/kept.bin")) << "an existing folder is readable";
    fs::create_directories(staging.GetPath() + "/full/lumen");
    isrTest::WriteBytes(staging.GetPath() + "/full/lumen/lumen_0000.bin", { 'n' });
    isrTest::WriteBytes(staging.GetPath() + "/scene.isr", { 'n', 'e', 'w' });
    EXPECT_EQ(isrTest::ReadBytes(dir / "out/scene.isr"), std::vector<char>({ 'o', 'l', 'd' }))
      << "nothing changes before the commit";
    staging.Commit("scene.isr");
    EXPECT_EQ(staging.Translate(staging.GetPath() + "/a.bin: full"), out + "/a.bin: full");
  }
  EXPECT_EQ(isrTest::ReadBytes(dir / "out/scene.isr"), std::vector<char>({ 'n', 'e', 'w' }));
  EXPECT_EQ(isrTest::ReadBytes(dir / "out/full/lumen/lumen_0000.bin"), std::vector<char>({ 'n' }));
  EXPECT_EQ(isrTest::ReadBytes(dir / "out/other/kept.bin"), std::vector<char>({ 'k' }))
    << "a linked folder is not moved";
  std::size_t entries = 0;
  for (const auto& entry : fs::directory_iterator(out))
  {
    EXPECT_EQ(entry.path().filename().string().rfind(".isr-staging", 0), std::string::npos) << entry.path();
    ++entries;
  }
  EXPECT_EQ(entries, 3u); // scene.isr, full, other
}

TEST(StagingFolder, WithoutACommitTheDestinationStaysAsItWas)
{
  ScratchDirectory dir;
  const std::string out = dir / "out";
  fs::create_directories(out);
  isrTest::WriteBytes(dir / "out/scene.isr", { 'o', 'l', 'd' });
  {
    vtkISRStagingFolder staging(out);
    staging.LinkExisting("missing-is-fine");
    isrTest::WriteBytes(staging.GetPath() + "/scene.isr", { 'n', 'e', 'w' });
    isrTest::WriteBytes(staging.GetPath() + "/x.bin", { 'x' });
  } // an error before Commit()
  EXPECT_EQ(isrTest::ReadBytes(dir / "out/scene.isr"), std::vector<char>({ 'o', 'l', 'd' }));
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
}

TEST(StagingFolder, AFailedWriteIntoANewFolderLeavesNoFolder)
{
  ScratchDirectory dir;
  const std::string out = dir / "new/scene";
  {
    vtkISRStagingFolder staging(out);
    EXPECT_TRUE(fs::is_directory(out));
    isrTest::WriteBytes(staging.GetPath() + "/x.bin", { 'x' });
  }
  EXPECT_FALSE(fs::exists(dir / "new")) << "the folders made for the failed write remain";
  {
    vtkISRStagingFolder staging(out);
    isrTest::WriteBytes(staging.GetPath() + "/scene.isr", { 's' });
    staging.Commit("scene.isr");
  }
  EXPECT_TRUE(fs::exists(out + "/scene.isr")) << "a committed write keeps its folders";
}
