// The checked-in bad-input corpus (testing/bad-input, written by its generate.py) through
// `isr info`, `isr verify` and the VTK readers: every file gets an error that names it and a
// non-zero exit, nothing crashes or hangs. Controls from the same generator must be accepted,
// so a broken generator cannot make every case "fail" for the wrong reason.
#include "isrTestUtilities.h"

#include "vtkISRBinReader.h"
#include "vtkISRErrorCollector.h"
#include "vtkISRSceneReader.h"

#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

using isrTest::RunIsr;

namespace
{
const std::filesystem::path Corpus = std::filesystem::path(ISR_SOURCE_DIR) / "testing/bad-input";

std::vector<std::string> Files(const std::string& folder, const std::string& name = "")
{
  std::vector<std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(Corpus / folder))
    if (entry.is_regular_file() && (name.empty() || entry.path().filename() == name))
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

void ExpectRejected(const std::string& command, const std::string& file, const std::string& named)
{
  const auto result = RunIsr({ command, file });
  EXPECT_EQ(result.ExitCode, 1) << command << " " << file << "\n" << result.Output;
  EXPECT_NE(result.Output.find(named + ": "), std::string::npos) << command << " " << file << "\n"
                                                                 << result.Output;
}
}

TEST(BadInput, ControlsAreAccepted)
{
  EXPECT_EQ(RunIsr({ "info", (Corpus / "good/tetrahedron.bin").string() }).ExitCode, 0);
  EXPECT_EQ(RunIsr({ "info", (Corpus / "good/tetrahedron.wss.bin").string() }).ExitCode, 0);
  const auto agents = RunIsr({ "info", (Corpus / "good/agents.bin").string() });
  EXPECT_EQ(agents.ExitCode, 0) << agents.Output;
  EXPECT_NE(agents.Output.find("\"kind\": \"agents\""), std::string::npos) << agents.Output;
  EXPECT_NE(agents.Output.find("\"radius_range\": [0.25, 1]"), std::string::npos) << agents.Output;
  const auto verify = RunIsr({ "verify", (Corpus / "good/scene/scene.isr").string() });
  EXPECT_EQ(verify.ExitCode, 0) << verify.Output;
  EXPECT_NE(verify.Output.find("2 files"), std::string::npos) << verify.Output;

  vtkNew<vtkISRBinReader> reader;
  reader->SetFileName((Corpus / "good/tetrahedron.bin").c_str());
  vtkISRErrorCollector errors;
  errors.Observe(reader);
  reader->Update();
  EXPECT_TRUE(errors.Empty()) << errors.Joined();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 4);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfCells(), 4);
}

TEST(BadInput, BinFilesAreRejectedByInfoAndTheReader)
{
  const auto files = Files("bin");
  ASSERT_GE(files.size(), 20u);
  for (const auto& file : files)
  {
    ExpectRejected("info", file, file);
    vtkNew<vtkISRBinReader> reader;
    reader->SetFileName(file.c_str());
    vtkISRErrorCollector errors;
    errors.Observe(reader);
    reader->Update();
    EXPECT_NE(errors.Joined().find(file), std::string::npos) << file << "\n" << errors.Joined();
    EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0) << file;
  }
}

TEST(BadInput, SceneFilesAreRejectedByInfoVerifyAndTheReader)
{
  const auto files = Files("scene");
  ASSERT_GE(files.size(), 10u);
  for (const auto& file : files)
  {
    ExpectRejected("info", file, file);
    ExpectRejected("verify", file, file);
    vtkNew<vtkISRSceneReader> reader;
    reader->SetFileName(file.c_str());
    vtkISRErrorCollector errors;
    errors.Observe(reader);
    reader->Update();
    EXPECT_NE(errors.Joined().find(file), std::string::npos) << file << "\n" << errors.Joined();
  }
}

TEST(BadInput, ScenesWithBadDataFailVerifyNamingTheDataFile)
{
  const auto scenes = Files("verify", "scene.isr");
  ASSERT_GE(scenes.size(), 5u);
  for (const auto& scene : scenes)
  {
    const auto result = RunIsr({ "verify", scene });
    EXPECT_EQ(result.ExitCode, 1) << scene << "\n" << result.Output;
    EXPECT_NE(result.Output.find("full/lumen/lumen_0000."), std::string::npos) << scene << "\n"
                                                                               << result.Output;
    EXPECT_NE(result.Output.find("1 problem"), std::string::npos) << scene << "\n" << result.Output;

    // The reader refuses what opening refuses (headers, counts, indices, names, missing files,
    // non-finite positions, normals and values) and names the file.
    vtkNew<vtkISRSceneReader> reader;
    reader->SetFileName(scene.c_str());
    vtkISRErrorCollector errors;
    errors.Observe(reader);
    reader->Update();
    EXPECT_NE(errors.Joined().find("full/lumen/lumen_0000."), std::string::npos) << scene << "\n"
                                                                                 << errors.Joined();
  }
}
