// The readers on files that change while they are open: a scene's files replaced, a BIN file
// rewritten or truncated under its output (mapped or read), and another process changing a
// scene's files in a loop while the scene reader plays it. Never a crash or a mix of old and new
// data; an error names each broken file; whole files read right again.
#include "isrFileMutator.h"
#include "isrTestUtilities.h"

#include "vtkISRErrorCollector.h"

#include "vtkISRBinReader.h"
#include "vtkISRBinWriter.h"
#include "vtkISRDemoScene.h"
#include "vtkISRScene.h"
#include "vtkISRSceneReader.h"

#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkElevationFilter.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include <unistd.h>

using isrTest::ScratchDirectory;

namespace
{
std::string MakeDemo(const ScratchDirectory& dir, int steps)
{
  vtkISRDemoScene::Options options;
  options.TimeSteps = steps;
  options.Threads = 2;
  return vtkISRDemoScene::Generate(dir / "demo", options);
}

void SetTime(vtkISRSceneReader* reader, double time)
{
  reader->UpdateInformation();
  reader->GetOutputInformation(0)->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), time);
  reader->Update();
}

vtkPolyData* Block(vtkPartitionedDataSetCollection* output, unsigned int i)
{
  auto* partitioned = output->GetPartitionedDataSet(i);
  return partitioned && partitioned->GetNumberOfPartitions() > 0
           ? vtkPolyData::SafeDownCast(partitioned->GetPartition(0))
           : nullptr;
}

/// Copies `from` over `to` the way ISR Viewer's writers replace files: a new file renamed over.
void Replace(const std::string& to, const std::string& from)
{
  isrTest::WriteBytes(to + ".new", isrTest::ReadBytes(from));
  std::filesystem::rename(to + ".new", to);
}
}

TEST(ChangingSceneFiles, TheSceneReaderShowsTheNewMeshAfterItsFileIsReplaced)
{
  ScratchDirectory dir;
  const std::string path = MakeDemo(dir, 3);
  const vtkISRScene scene = vtkISRScene::Load(path);
  const int stent = scene.FindElement("stent");
  ASSERT_GE(stent, 0);
  vtkNew<vtkISRSceneReader> reader;
  reader->SetFileName(path.c_str());
  vtkISRErrorCollector errors;
  errors.Observe(reader);
  SetTime(reader, scene.TimeSteps[1].Time);
  ASSERT_NE(Block(reader->GetOutput(), stent), nullptr);
  EXPECT_GT(Block(reader->GetOutput(), stent)->GetNumberOfPoints(), 6);

  const isrTest::ScratchDirectory other;
  vtkISRBinWriter::WriteMesh(other / "octahedron.bin", isrTest::MakeOctahedron().View());
  Replace(scene.MeshPath(0, stent, 1), other / "octahedron.bin");
  // ParaView's Reload Files: the reader modified, the same time step again.
  reader->Modified();
  SetTime(reader, scene.TimeSteps[1].Time);
  ASSERT_NE(Block(reader->GetOutput(), stent), nullptr);
  EXPECT_EQ(Block(reader->GetOutput(), stent)->GetNumberOfPoints(), 6) << "the cached old mesh was shown";
  // Going to another step and back shows the new one too (not the reader's kept block).
  SetTime(reader, scene.TimeSteps[0].Time);
  SetTime(reader, scene.TimeSteps[1].Time);
  EXPECT_EQ(Block(reader->GetOutput(), stent)->GetNumberOfPoints(), 6);
  EXPECT_TRUE(errors.Empty()) << errors.Joined();
}

TEST(ChangingSceneFiles, TheBinReaderReadsAFileThatChangedOnTheNextUpdate)
{
  ScratchDirectory dir;
  const std::string path = dir / "mesh.bin";
  vtkISRBinWriter::WriteMesh(path, isrTest::MakeOctahedron().View());
  vtkNew<vtkISRBinReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  EXPECT_EQ(reader->GetOutput()->GetPoints()->GetPoint(0)[0], 1.0);
  vtkISRBinWriter::WriteMesh(path, isrTest::MakeOctahedron(2.0).View());
  reader->Update(); // nothing set: the changed file alone makes the reader read again
  EXPECT_EQ(reader->GetOutput()->GetPoints()->GetPoint(0)[0], 2.0);
}

TEST(ChangingSceneFiles, AMappedFileTruncatedUnderAFilterReadsZerosAndTheNextUpdateNamesIt)
{
  ScratchDirectory dir;
  const std::string path = dir / "mesh.bin";
  vtkISRBinWriter::WriteMesh(path, isrTest::MakeOctahedron(3.0).View());
  vtkNew<vtkISRBinReader> reader;
  reader->SetFileName(path.c_str());
  reader->UseMemoryMapOn();
  vtkISRErrorCollector errors;
  errors.Observe(reader);
  vtkNew<vtkElevationFilter> filter; // reads every point, as the Calculator of the report did
  filter->SetInputConnection(reader->GetOutputPort());
  filter->Update();
  ASSERT_EQ(::truncate(path.c_str(), 100), 0);
  // The filter's next run reads the lost pages: zeros, not SIGBUS. The reader sees its file
  // changed and reads it again first, which fails naming the file.
  filter->Modified();
  filter->Update();
  EXPECT_NE(errors.Joined().find(path), std::string::npos) << errors.Joined();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 0);
  // The data itself, used by something outside the pipeline after the truncation, is zeros.
  vtkISRBinWriter::WriteMesh(path, isrTest::MakeOctahedron(3.0).View());
  reader->Update();
  vtkSmartPointer<vtkPolyData> kept = reader->GetOutput();
  ASSERT_EQ(::truncate(path.c_str(), 0), 0);
  double point[3];
  kept->GetPoint(5, point);
  EXPECT_EQ(point[2], 0.0) << "the lost pages of a mapped file read as zeros";
  errors.Clear();
  vtkISRBinWriter::WriteMesh(path, isrTest::MakeOctahedron(3.0).View());
  reader->Update();
  EXPECT_TRUE(errors.Empty()) << errors.Joined();
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPoints(), 6);
}

// Another process truncates, rewrites in place, replaces (with another step's file) and deletes
// the lumen's and wall's files while the scene reader plays the series back and forth.
TEST(ChangingSceneFiles, TheSceneReaderSurvivesAnotherProcessChangingItsFilesInALoop)
{
  ScratchDirectory dir;
  constexpr int Steps = 3;
  const std::string path = MakeDemo(dir, Steps);
  const vtkISRScene scene = vtkISRScene::Load(path);
  std::vector<std::string> targets;
  std::map<int, std::set<vtkIdType>> validCells; // element -> triangle counts of its versions
  for (const char* name : { "lumen", "wall" })
  {
    const int e = scene.FindElement(name);
    ASSERT_GE(e, 0);
    for (int t = 0; t < Steps; ++t)
    {
      validCells[e].insert(static_cast<vtkIdType>(scene.GetLimits(0, e, t).Triangles));
      std::vector<std::string> files{ scene.MeshPath(0, e, t) };
      for (const auto& attribute : scene.Attributes)
        if (std::filesystem::exists(vtkISRScene::AttributePath(files[0], attribute.Name)))
          files.push_back(vtkISRScene::AttributePath(files[0], attribute.Name));
      const int next = (t + 1) % Steps;
      for (std::size_t f = 0; f < files.size(); ++f)
      {
        const std::string nextFile =
          f == 0 ? scene.MeshPath(0, e, next)
                 : vtkISRScene::AttributePath(scene.MeshPath(0, e, next), scene.Attributes[f - 1].Name);
        isrTest::WriteBytes(files[f] + ".v0", isrTest::ReadBytes(files[f]));
        isrTest::WriteBytes(
          files[f] + ".v1", isrTest::ReadBytes(std::filesystem::exists(nextFile) ? nextFile : files[f]));
        targets.push_back(files[f]);
      }
    }
  }
  vtkNew<vtkISRSceneReader> reader;
  reader->SetFileName(path.c_str());
  vtkISRErrorCollector errors;
  errors.Observe(reader);
  int updates = 0, withErrors = 0;
  {
    isrTest::FileMutator mutator(targets, 2, 400, 5);
    for (int t = 0; mutator.Running(); t = (t + 1) % (2 * Steps))
    {
      errors.Clear();
      const int step = t < Steps ? t : 2 * Steps - 1 - t;
      SetTime(reader, scene.TimeSteps[step].Time);
      ++updates;
      if (!errors.Empty())
      {
        ++withErrors;
        EXPECT_NE(errors.Joined().find(dir.Path), std::string::npos)
          << "an error naming no file: " << errors.Joined();
      }
      for (const auto& [e, counts] : validCells)
      {
        if (vtkPolyData* block = Block(reader->GetOutput(), static_cast<unsigned int>(e)))
        {
          EXPECT_TRUE(counts.count(block->GetNumberOfCells())) << "a block of no valid version";
        }
      }
    }
    EXPECT_EQ(mutator.Wait(), 0);
  }
  std::cerr << updates << " updates, " << withErrors << " with errors\n";
  EXPECT_GT(updates, Steps);
  EXPECT_GT(withErrors, 0);
  // Whole again: every step reads without an error and with the triangles the scene lists.
  for (const auto& target : targets)
    Replace(target, target + ".v0");
  for (int step = 0; step < Steps; ++step)
  {
    errors.Clear();
    SetTime(reader, scene.TimeSteps[step].Time);
    EXPECT_TRUE(errors.Empty()) << errors.Joined();
    for (const auto& [e, counts] : validCells)
    {
      vtkPolyData* block = Block(reader->GetOutput(), static_cast<unsigned int>(e));
      ASSERT_NE(block, nullptr);
      EXPECT_EQ(block->GetNumberOfCells(), static_cast<vtkIdType>(scene.GetLimits(0, e, step).Triangles));
    }
  }
}
