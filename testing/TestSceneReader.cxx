// vtkISRSceneReader: time steps, selections, what gets read, pieces, missing limits, bad files.
#include "isrTestUtilities.h"

#include "vtkISRErrorCollector.h"

#include "vtkISRBinFile.h"
#include "vtkISRCache.h"
#include "vtkISRDemoScene.h"
#include "vtkISRMappedFile.h"
#include "vtkISRScene.h"
#include "vtkISRSceneReader.h"

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCompositeDataSet.h"
#include "vtkDataArray.h"
#include "vtkDataArraySelection.h"
#include "vtkDataAssembly.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkMultiBlockDataSet.h"
#include "vtkNew.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>

using isrTest::ScratchDirectory;

namespace
{
std::string MakeDemo(const ScratchDirectory& dir, int steps = 4)
{
  vtkISRDemoScene::Options options;
  options.TimeSteps = steps;
  options.Threads = 2;
  return vtkISRDemoScene::Generate(dir / "demo", options);
}

vtkPolyData* Block(vtkPartitionedDataSetCollection* output, unsigned int i)
{
  auto* partitioned = output->GetPartitionedDataSet(i);
  return partitioned && partitioned->GetNumberOfPartitions() > 0
           ? vtkPolyData::SafeDownCast(partitioned->GetPartition(0))
           : nullptr;
}

std::string BlockName(vtkPartitionedDataSetCollection* output, unsigned int i)
{
  return output->GetMetaData(i)->Get(vtkCompositeDataSet::NAME());
}

void SetTime(vtkISRSceneReader* reader, double time)
{
  reader->UpdateInformation();
  reader->GetOutputInformation(0)->Set(vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), time);
  reader->Update();
}

/// Every triangle of a block as its three vertices and their attribute values, sorted: two
/// outputs hold the same triangles exactly when these lists are equal.
using Corner = std::array<float, 8>; // x y z nx ny nz wss thickness
using Triangle = std::array<Corner, 3>;
void CollectTriangles(vtkPolyData* data, std::vector<Triangle>& out)
{
  if (!data)
    return;
  vtkDataArray* normals = data->GetPointData()->GetNormals();
  vtkDataArray* wss = data->GetPointData()->GetArray("wss");
  vtkDataArray* thickness = data->GetPointData()->GetArray("thickness");
  auto it = vtk::TakeSmartPointer(data->GetPolys()->NewIterator());
  for (it->GoToFirstCell(); !it->IsDoneWithTraversal(); it->GoToNextCell())
  {
    vtkIdType n;
    const vtkIdType* ids;
    it->GetCurrentCell(n, ids);
    Triangle triangle{};
    for (int k = 0; k < 3; ++k)
    {
      double p[3], nrm[3];
      data->GetPoint(ids[k], p);
      normals->GetTuple(ids[k], nrm);
      triangle[k] = { static_cast<float>(p[0]), static_cast<float>(p[1]), static_cast<float>(p[2]),
        static_cast<float>(nrm[0]), static_cast<float>(nrm[1]), static_cast<float>(nrm[2]),
        wss ? static_cast<float>(wss->GetComponent(ids[k], 0)) : 0.f,
        thickness ? static_cast<float>(thickness->GetComponent(ids[k], 0)) : 0.f };
    }
    out.push_back(triangle);
  }
}
}

TEST(SceneReader, ReportsTimeStepsWithoutOpeningMeshFiles)
{
  ScratchDirectory dir;
  const std::string path = MakeDemo(dir);
  const vtkISRScene scene = vtkISRScene::Load(path);
  vtkNew<vtkISRSceneReader> reader;
  reader->SetFileName(path.c_str());
  const std::uint64_t opened = vtkISRMappedFile::GetOpenCount();
  reader->UpdateInformation();
  EXPECT_EQ(vtkISRMappedFile::GetOpenCount(), opened) << "opening a scene with limits read a mesh file";
  vtkInformation* info = reader->GetOutputInformation(0);
  ASSERT_EQ(info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS()), 4);
  for (int t = 0; t < 4; ++t)
    EXPECT_EQ(info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS())[t], scene.TimeSteps[t].Time);
  EXPECT_EQ(info->Get(vtkStreamingDemandDrivenPipeline::TIME_RANGE())[1], 180.0);
  ASSERT_TRUE(info->Has(vtkISRSceneReader::SERIES_BOUNDS()));
  const auto bounds = scene.GetSeriesBounds(0);
  for (int k = 0; k < 6; ++k)
    EXPECT_EQ(info->Get(vtkISRSceneReader::SERIES_BOUNDS())[k], bounds[k]);
  EXPECT_EQ(reader->GetNumberOfVariants(), 2);
  EXPECT_STREQ(reader->GetVariantName(1), "clipped");
  EXPECT_EQ(reader->GetElementSelection()->GetNumberOfArrays(), 3);
  EXPECT_EQ(reader->GetAttributeSelection()->GetNumberOfArrays(), 2);
}

TEST(SceneReader, ReadsExactlyTheSelectedFiles)
{
  ScratchDirectory dir;
  const std::string path = MakeDemo(dir);
  const vtkISRScene scene = vtkISRScene::Load(path);
  vtkNew<vtkISRSceneReader> reader;
  reader->SetFileName(path.c_str());
  reader->PrefetchOff();
  reader->SetVariant("clipped");
  reader->UpdateInformation();
  reader->GetElementSelection()->DisableAllArrays();
  reader->GetElementSelection()->EnableArray("lumen");
  reader->GetAttributeSelection()->DisableArray("thickness");
  SetTime(reader, scene.TimeSteps[2].Time);
  auto cache = reader->GetCache();
  EXPECT_EQ(cache->GetStatistics().Loads, 2u); // the lumen mesh and its wss

  auto* output = reader->GetOutput();
  ASSERT_EQ(output->GetNumberOfPartitionedDataSets(), 1u);
  EXPECT_EQ(BlockName(output, 0), "lumen");
  vtkPolyData* lumen = Block(output, 0);
  ASSERT_NE(lumen, nullptr);
  auto file = vtkISRBinFile::Open(scene.MeshPath(1, 1, 2));
  EXPECT_EQ(lumen->GetNumberOfPoints(), static_cast<vtkIdType>(file->GetVertexCount()));
  EXPECT_EQ(lumen->GetPoint(17)[2], static_cast<double>(file->GetPositions()[3 * 17 + 2]));
  EXPECT_NE(lumen->GetPointData()->GetArray("wss"), nullptr);
  EXPECT_EQ(lumen->GetPointData()->GetArray("thickness"), nullptr);
  EXPECT_NE(lumen->GetPointData()->GetNormals(), nullptr);
  ASSERT_NE(output->GetFieldData()->GetArray("ISRTimeStep"), nullptr);
  EXPECT_EQ(output->GetFieldData()->GetArray("ISRTimeStep")->GetComponent(0, 0), 2);
  ASSERT_NE(output->GetDataAssembly(), nullptr);
  EXPECT_EQ(output->GetDataAssembly()->GetNumberOfChildren(0), 1);

  // Adding an element reads only that element; the lumen keeps its polydata object.
  reader->GetElementSelection()->EnableArray("stent");
  reader->Update();
  EXPECT_EQ(cache->GetStatistics().Loads, 3u);
  ASSERT_EQ(output->GetNumberOfPartitionedDataSets(), 2u);
  EXPECT_EQ(BlockName(output, 0), "stent");
  EXPECT_EQ(Block(output, 1), lumen);

  // Adding an attribute reads only its file.
  reader->GetAttributeSelection()->EnableArray("thickness");
  reader->Update();
  EXPECT_EQ(cache->GetStatistics().Loads, 4u);
  ASSERT_NE(Block(output, 1), nullptr);
  EXPECT_NE(Block(output, 1)->GetPointData()->GetArray("thickness"), nullptr);

  // Back to a time step seen before: all from the cache.
  SetTime(reader, scene.TimeSteps[1].Time);
  const auto loads = cache->GetStatistics().Loads;
  SetTime(reader, scene.TimeSteps[2].Time);
  EXPECT_EQ(cache->GetStatistics().Loads, loads);

  // Colour ranges: the series' from the scene, the step's from the attribute headers.
  double series[2], current[2];
  ASSERT_TRUE(reader->GetSeriesRange("wss", series));
  ASSERT_TRUE(reader->GetTimeStepRange("wss", current));
  const auto wssHeader =
    vtkISRBinFile::ReadHeader(vtkISRScene::AttributePath(scene.MeshPath(1, 1, 2), "wss"));
  EXPECT_EQ(current[0], wssHeader.ValueRange[0]);
  EXPECT_EQ(current[1], wssHeader.ValueRange[1]);
  EXPECT_LE(series[0], current[0]);
  EXPECT_GE(series[1], current[1]);
  EXPECT_FALSE(reader->GetTimeStepRange("nonexistent", current));

  // The arrays' own ranges, or the series' when asked to report them (what ParaView reads).
  double reported[2];
  Block(output, 1)->GetPointData()->GetArray("wss")->GetRange(reported);
  EXPECT_EQ(reported[0], static_cast<float>(current[0]));
  EXPECT_EQ(reported[1], static_cast<float>(current[1]));
  reader->ReportSeriesRangesOn();
  reader->Update();
  Block(output, 1)->GetPointData()->GetArray("wss")->GetRange(reported);
  EXPECT_EQ(reported[0], series[0]);
  EXPECT_EQ(reported[1], series[1]);
  Block(output, 1)->GetPointData()->GetArray("wss")->GetFiniteRange(reported);
  EXPECT_EQ(reported[1], series[1]);
  reader->ReportSeriesRangesOff();
  reader->Update();
  Block(output, 1)->GetPointData()->GetArray("wss")->GetRange(reported);
  EXPECT_EQ(reported[1], static_cast<float>(current[1]));

  // Proxies instead of full meshes.
  const vtkIdType fullPoints = Block(output, 1)->GetNumberOfPoints();
  reader->UseProxiesOn();
  reader->Update();
  ASSERT_NE(Block(output, 1), nullptr);
  EXPECT_LT(Block(output, 1)->GetNumberOfPoints() * 8, fullPoints);
  EXPECT_NE(Block(output, 1)->GetPointData()->GetArray("wss"), nullptr);
}

TEST(SceneReader, PrefetchesNeighboursInThePlayingDirection)
{
  ScratchDirectory dir;
  const std::string path = MakeDemo(dir, 6);
  const vtkISRScene scene = vtkISRScene::Load(path);
  vtkNew<vtkISRSceneReader> reader;
  reader->SetFileName(path.c_str());
  SetTime(reader, scene.TimeSteps[1].Time);
  SetTime(reader, scene.TimeSteps[2].Time); // playing forward
  auto cache = reader->GetCache();
  cache->WaitIdle();
  const vtkISRCache::Key next{ 0, 1, 3, vtkISRCache::Kind::Mesh, -1 };
  const vtkISRCache::Key afterNext{ 0, 1, 4, vtkISRCache::Kind::Mesh, -1 };
  const vtkISRCache::Key beyond{ 0, 1, 5, vtkISRCache::Kind::Mesh, -1 };
  EXPECT_TRUE(cache->IsResident(next));
  EXPECT_TRUE(cache->IsResident(afterNext));
  EXPECT_FALSE(cache->IsResident(beyond));
  const auto before = cache->GetStatistics();
  SetTime(reader, scene.TimeSteps[3].Time);
  const auto after = cache->GetStatistics();
  EXPECT_EQ(after.Misses, before.Misses);
  EXPECT_GT(after.PrefetchHits, before.PrefetchHits);
}

TEST(SceneReader, PiecesUnionEqualsSerialOutput)
{
  ScratchDirectory dir;
  const std::string path = MakeDemo(dir, 2);
  vtkNew<vtkISRSceneReader> serial;
  serial->SetFileName(path.c_str());
  serial->PrefetchOff();
  serial->Update();
  std::vector<Triangle> expected;
  for (unsigned int i = 0; i < serial->GetOutput()->GetNumberOfPartitionedDataSets(); ++i)
    CollectTriangles(Block(serial->GetOutput(), i), expected);
  std::sort(expected.begin(), expected.end());
  ASSERT_GT(expected.size(), 1000u);

  for (const int pieces : { 1, 2, 3, 7 })
  {
    std::vector<Triangle> gathered;
    std::vector<std::size_t> sizes;
    for (int piece = 0; piece < pieces; ++piece)
    {
      vtkNew<vtkISRSceneReader> reader;
      reader->SetFileName(path.c_str());
      reader->PrefetchOff();
      reader->UpdatePiece(piece, pieces, 0);
      auto* output = reader->GetOutput();
      ASSERT_EQ(output->GetNumberOfPartitionedDataSets(), 3u) << "the structure differs between pieces";
      const std::size_t before = gathered.size();
      for (unsigned int i = 0; i < 3; ++i)
        CollectTriangles(Block(output, i), gathered);
      sizes.push_back(gathered.size() - before);
    }
    std::sort(gathered.begin(), gathered.end());
    EXPECT_EQ(gathered, expected) << pieces << " pieces";
    // Balanced: every piece within one triangle of the mean.
    for (const std::size_t size : sizes)
      EXPECT_NEAR(static_cast<double>(size), static_cast<double>(expected.size()) / pieces, 1.0) << pieces;
  }
}

TEST(SceneReader, MultiBlockOutputHoldsTheCollectionsPolyData)
{
  ScratchDirectory dir;
  const std::string path = MakeDemo(dir, 3);
  vtkNew<vtkISRSceneReader> reader;
  reader->SetFileName(path.c_str());
  reader->PrefetchOff();
  reader->Update();
  auto* collection = reader->GetOutput();
  ASSERT_NE(collection, nullptr);
  const unsigned int count = collection->GetNumberOfPartitionedDataSets();
  ASSERT_EQ(count, 3u);
  std::vector<vtkSmartPointer<vtkPolyData>> polyData;
  std::vector<std::string> names;
  for (unsigned int i = 0; i < count; ++i)
  {
    polyData.emplace_back(Block(collection, i));
    names.push_back(BlockName(collection, i));
    ASSERT_NE(polyData.back(), nullptr);
  }

  // The same step as a multiblock data set: the same polydata objects (no copy), names, fields.
  reader->MultiBlockOutputOn();
  reader->Update();
  auto* blocks = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(blocks, nullptr) << reader->GetOutputDataObject(0)->GetClassName();
  ASSERT_EQ(blocks->GetNumberOfBlocks(), count);
  for (unsigned int i = 0; i < count; ++i)
  {
    EXPECT_EQ(blocks->GetBlock(i), polyData[i].Get()) << i;
    EXPECT_EQ(std::string(blocks->GetMetaData(i)->Get(vtkCompositeDataSet::NAME())), names[i]);
  }
  EXPECT_NE(blocks->GetFieldData()->GetArray("ISRSeriesBounds"), nullptr);
  ASSERT_NE(blocks->GetFieldData()->GetArray("ISRTimeStep"), nullptr);
  EXPECT_EQ(blocks->GetFieldData()->GetArray("ISRTimeStep")->GetTuple1(0), 0.0);

  // Another time step arrives in the multiblock output with its time.
  const double time = reader->GetOutputInformation(0)->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS(), 2);
  SetTime(reader, time);
  blocks = vtkMultiBlockDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  ASSERT_NE(blocks, nullptr);
  EXPECT_EQ(blocks->GetInformation()->Get(vtkDataObject::DATA_TIME_STEP()), time);
  EXPECT_EQ(blocks->GetFieldData()->GetArray("ISRTimeStep")->GetTuple1(0), 2.0);
  EXPECT_NE(blocks->GetBlock(0), polyData[0].Get()) << "a new step, new polydata";

  // A piece without a share of an element has a null block in its place.
  vtkNew<vtkISRSceneReader> pieceReader;
  pieceReader->SetFileName(path.c_str());
  pieceReader->PrefetchOff();
  pieceReader->MultiBlockOutputOn();
  pieceReader->UpdatePiece(0, 7, 0);
  blocks = vtkMultiBlockDataSet::SafeDownCast(pieceReader->GetOutputDataObject(0));
  ASSERT_NE(blocks, nullptr);
  ASSERT_EQ(blocks->GetNumberOfBlocks(), 3u);
  EXPECT_NE(blocks->GetBlock(0), nullptr);
  EXPECT_EQ(blocks->GetBlock(2), nullptr);

  // And back to the collection.
  reader->MultiBlockOutputOff();
  reader->Update();
  ASSERT_NE(reader->GetOutput(), nullptr);
  EXPECT_EQ(reader->GetOutput()->GetNumberOfPartitionedDataSets(), count);
}

TEST(SceneReader, OpensAScenesWithoutCachedLimits)
{
  ScratchDirectory dir;
  const std::string path = MakeDemo(dir, 3);
  vtkISRScene scene = vtkISRScene::Load(path);
  const auto bounds = scene.GetSeriesBounds(0);
  scene.ClearLimits();
  const std::string bare = dir / "demo/bare.isr";
  scene.Save(bare);
  vtkNew<vtkISRSceneReader> reader;
  reader->SetFileName(bare.c_str());
  const std::uint64_t opened = vtkISRMappedFile::GetOpenCount();
  reader->UpdateInformation();
  // Only headers: one per mesh of every variant, element and time step.
  EXPECT_EQ(vtkISRMappedFile::GetOpenCount() - opened, 2u * 3u * 3u);
  double series[6];
  ASSERT_TRUE(reader->GetSeriesBounds(series));
  for (int k = 0; k < 6; ++k)
    EXPECT_EQ(series[k], bounds[k]);
  reader->UpdatePiece(1, 2, 0);
  EXPECT_GT(Block(reader->GetOutput(), 1) ? Block(reader->GetOutput(), 1)->GetNumberOfCells() : 0, 0);
}

TEST(SceneReader, BadFilesAreNamedAndTheRestStaysUsable)
{
  ScratchDirectory dir;
  const std::string path = MakeDemo(dir, 3);
  const vtkISRScene scene = vtkISRScene::Load(path);
  std::filesystem::remove(scene.MeshPath(0, 1, 1));
  std::filesystem::resize_file(vtkISRScene::AttributePath(scene.MeshPath(0, 1, 2), "wss"), 1000);
  vtkNew<vtkISRSceneReader> reader;
  reader->SetFileName(path.c_str());
  vtkISRErrorCollector errors;
  errors.Observe(reader);
  SetTime(reader, scene.TimeSteps[1].Time);
  EXPECT_NE(errors.Joined().find(scene.MeshPath(0, 1, 1)), std::string::npos) << errors.Joined();
  auto* output = reader->GetOutput();
  ASSERT_EQ(output->GetNumberOfPartitionedDataSets(), 3u);
  EXPECT_NE(Block(output, 0), nullptr); // the stent
  EXPECT_EQ(Block(output, 1), nullptr); // the missing lumen
  EXPECT_NE(Block(output, 2), nullptr); // the wall

  errors.Clear();
  SetTime(reader, scene.TimeSteps[2].Time);
  EXPECT_NE(
    errors.Joined().find(vtkISRScene::AttributePath(scene.MeshPath(0, 1, 2), "wss")), std::string::npos)
    << errors.Joined();

  errors.Clear();
  SetTime(reader, scene.TimeSteps[0].Time);
  EXPECT_TRUE(errors.Empty()) << errors.Joined();
  EXPECT_NE(Block(reader->GetOutput(), 1), nullptr);

  // A scene file that is not a scene fails in RequestInformation, naming it.
  const std::string bad = dir / "bad.isr";
  isrTest::WriteBytes(bad, { '{', '}' });
  vtkNew<vtkISRSceneReader> other;
  other->SetFileName(bad.c_str());
  vtkISRErrorCollector otherErrors;
  otherErrors.Observe(other);
  other->Update();
  EXPECT_NE(otherErrors.Joined().find(bad + ": missing \"format\""), std::string::npos)
    << otherErrors.Joined();
}

TEST(SceneReader, AnUnreadableAttributeDropsTheArrayNotTheMesh)
{
  ScratchDirectory dir;
  const std::string path = MakeDemo(dir, 3);
  const vtkISRScene scene = vtkISRScene::Load(path);
  const int lumen = scene.FindElement("lumen");
  ASSERT_GE(lumen, 0);
  const std::string missing = vtkISRScene::AttributePath(scene.MeshPath(0, lumen, 1), "wss");
  std::filesystem::remove(missing);
  vtkNew<vtkISRSceneReader> reader;
  reader->SetFileName(path.c_str());
  vtkISRErrorCollector errors;
  errors.Observe(reader);
  SetTime(reader, scene.TimeSteps[1].Time);
  EXPECT_NE(errors.Joined().find(missing), std::string::npos) << errors.Joined();
  vtkPolyData* block = Block(reader->GetOutput(), static_cast<unsigned int>(lumen));
  ASSERT_NE(block, nullptr) << "the lumen was dropped with its wss file";
  EXPECT_EQ(block->GetNumberOfCells(), static_cast<vtkIdType>(scene.GetLimits(0, lumen, 1).Triangles));
  EXPECT_EQ(block->GetPointData()->GetArray("wss"), nullptr);
  EXPECT_NE(block->GetPointData()->GetArray("thickness"), nullptr);
  EXPECT_STREQ(block->GetPointData()->GetScalars()->GetName(), "thickness");

  // The file back: the next read of that step has the array again.
  errors.Clear();
  isrTest::WriteBytes(
    missing, isrTest::ReadBytes(vtkISRScene::AttributePath(scene.MeshPath(0, lumen, 0), "wss")));
  SetTime(reader, scene.TimeSteps[0].Time);
  SetTime(reader, scene.TimeSteps[1].Time);
  block = Block(reader->GetOutput(), static_cast<unsigned int>(lumen));
  ASSERT_NE(block, nullptr);
  EXPECT_NE(block->GetPointData()->GetArray("wss"), nullptr) << errors.Joined();
}

TEST(SceneReader, ClaimsEveryIsrFileSoThatABadOneGetsItsOwnError)
{
  ScratchDirectory dir;
  const std::string empty = dir / "empty.isr", corrupt = dir / "corrupt.ISR", other = dir / "notes.txt",
                    renamed = dir / "scene.json";
  isrTest::WriteBytes(empty, {});
  isrTest::WriteBytes(corrupt, { '{', '"', 'f' });
  isrTest::WriteBytes(other, { 'h', 'i' });
  const std::string text = "{\"format\": \"isr-scene\"}";
  isrTest::WriteBytes(renamed, std::vector<char>(text.begin(), text.end()));
  EXPECT_EQ(vtkISRSceneReader::CanReadFile(empty.c_str()), 1);
  EXPECT_EQ(vtkISRSceneReader::CanReadFile(corrupt.c_str()), 1);
  EXPECT_EQ(vtkISRSceneReader::CanReadFile(renamed.c_str()), 1);
  EXPECT_EQ(vtkISRSceneReader::CanReadFile(other.c_str()), 0);
  vtkNew<vtkISRSceneReader> reader;
  reader->SetFileName(corrupt.c_str());
  vtkISRErrorCollector errors;
  errors.Observe(reader);
  reader->UpdateInformation();
  EXPECT_NE(errors.Joined().find(corrupt + ":"), std::string::npos) << errors.Joined();
}
