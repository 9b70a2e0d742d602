// The GPU residency pool in a real render window: proxies while a step uploads and never after,
// the budget per frame, prefetched steps shown at once, cancellation, and the same picture as
// plain VTK. Counts and states only: no timing.
#include "isrTestUtilities.h"

#include "vtkISRBinWriter.h"
#include "vtkISRCache.h"
#include "vtkISRCutoffMapper.h"
#include "vtkISRDemoScene.h"
#include "vtkISRGPUFrameTimes.h"
#include "vtkISRResidencyPool.h"
#include "vtkISRResidentMapper.h"
#include "vtkISRScene.h"
#include "vtkISRSceneReader.h"
#include "vtkISRSceneView.h"
#include "vtkISRShadowCubePass.h"

#include "vtkActor.h"
#include "vtkDataArraySelection.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkMapper.h"
#include "vtkNew.h"
#include "vtkOpenGLVertexBufferObject.h"
#include "vtkPartitionedDataSet.h"
#include "vtkPartitionedDataSetCollection.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace
{
using Shown = vtkISRResidencyPool::Shown;
using State = vtkISRUploadScheduler::State;
constexpr std::uint64_t MiB = 1 << 20;

class ResidencyPool : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    Scratch = std::make_unique<isrTest::ScratchDirectory>();
    vtkISRDemoScene::Options options;
    options.TimeSteps = 6;
    options.MeshSize = vtkISRDemoScene::Size::Medium; // a lumen of several chunks at 1 MiB
    Path = vtkISRDemoScene::Generate(Scratch->Path, options);
  }
  static void TearDownTestSuite() { Scratch.reset(); }

  void SetUp() override
  {
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0);
    this->Window->SetSize(320, 240);
    this->Window->AddRenderer(this->Renderer);
    this->View->SetRenderer(this->Renderer);
    this->View->SetScalarBarVisible(false);
    this->View->SetGPUPool(true);
    this->Pool()->SetUploadFraction(0.0); // a fixed budget: deterministic frames
    this->Pool()->SetFrameBudgetBytes(MiB);
    this->View->Open(Path);
    this->View->SetVariant("full");
    this->View->SetAttribute("wss");
  }

  vtkISRResidencyPool* Pool() { return this->View->GetResidencyPool(); }
  const vtkISRUploadScheduler& Scheduler() { return this->Pool()->GetScheduler(); }

  void Frame()
  {
    this->View->Update();
    this->Window->Render();
  }

  /// Renders until the current step is shown in full (at most `limit` frames); returns the count.
  int FramesUntilFull(int limit = 200)
  {
    for (int frame = 1; frame <= limit; ++frame)
    {
      this->Frame();
      if (this->Pool()->GetShown() == Shown::Full)
        return frame;
    }
    return -1;
  }

  std::vector<unsigned char> Pixels()
  {
    vtkNew<vtkWindowToImageFilter> capture;
    capture->SetInput(this->Window);
    capture->ReadFrontBufferOff();
    capture->Update();
    auto* scalars = vtkUnsignedCharArray::SafeDownCast(capture->GetOutput()->GetPointData()->GetScalars());
    return std::vector<unsigned char>(
      scalars->GetPointer(0), scalars->GetPointer(0) + scalars->GetNumberOfValues());
  }

  static std::unique_ptr<isrTest::ScratchDirectory> Scratch;
  static std::string Path;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkISRSceneView> View;
};
std::unique_ptr<isrTest::ScratchDirectory> ResidencyPool::Scratch;
std::string ResidencyPool::Path;
}

TEST_F(ResidencyPool, ProxiesStandInUntilTheStepIsResidentAndNeverAfter)
{
  this->Pool()->SetFrameBudgetBytes(3 * MiB);
  const int elements = this->View->GetNumberOfElements();
  std::vector<Shown> shown;
  int pieces = 0, frames = 0;
  for (int frame = 0; frame < 60; ++frame)
  {
    this->Frame();
    shown.push_back(this->Pool()->GetShown());
    // Within the budget, except a single piece: a mesh's vertex buffers go up in one piece.
    if (this->Pool()->GetLastFramePieces() > 1)
    {
      EXPECT_LE(this->Pool()->GetLastFrameUploadBytes(), 3 * MiB) << "frame " << frame << ": over the budget";
    }
    pieces += this->Pool()->GetLastFramePieces();
    frames += this->Pool()->GetLastFramePieces() > 0 ? 1 : 0;
    if (shown.back() == Shown::Proxy)
    {
      EXPECT_EQ(this->Pool()->GetNumberOfVisiblePieceActors(), elements) << "one proxy per element";
      EXPECT_FALSE(this->View->IsShownInFull());
    }
  }
  ASSERT_EQ(shown.front(), Shown::Proxy) << "a 7.9 MB step does not upload in one 3 MiB frame";
  const auto full = std::find(shown.begin(), shown.end(), Shown::Full);
  ASSERT_NE(full, shown.end()) << "the full meshes never arrived";
  EXPECT_GE(full - shown.begin(), 2) << "the step was uploaded faster than its budget allows";
  EXPECT_GE(frames, 3) << "a 7.9 MB step in fewer than three frames of 3 MiB";
  EXPECT_GT(pieces, 0);
  EXPECT_EQ(std::count(full, shown.end(), Shown::Proxy), 0) << "proxies drawn after the full meshes";
  EXPECT_TRUE(this->View->IsShownInFull());
  EXPECT_TRUE(this->Scheduler().IsResident(0));
  int stepActors = 0;
  for (const int step : this->Scheduler().GetKnownSteps())
    stepActors += this->Pool()->GetNumberOfPieceActors(step);
  EXPECT_EQ(this->Pool()->GetNumberOfPieceActors(), stepActors) << "proxy actors left after the swap";
}

TEST_F(ResidencyPool, APrefetchedStepIsShownInFullOnItsFirstFrameWithoutABuild)
{
  this->Pool()->SetFrameBudgetBytes(4 * MiB);
  ASSERT_GT(this->FramesUntilFull(), 0);
  // Playing: the neighbours upload in the frames between two steps.
  for (int frame = 0; frame < 30 && this->Scheduler().GetState(1) != State::Resident; ++frame)
  {
    this->View->GetReader()->GetCache()->WaitIdle();
    this->Frame();
  }
  ASSERT_TRUE(this->Scheduler().IsResident(1));
  std::vector<vtkISRResidentMapper*> mappers;
  for (int e = 0; e < this->View->GetNumberOfElements(); ++e)
    this->Pool()->ForEachActor(
      e, [&](vtkActor* actor) { mappers.push_back(vtkISRResidentMapper::SafeDownCast(actor->GetMapper())); });
  ASSERT_FALSE(mappers.empty());

  this->View->SetTimeStep(1);
  this->Frame();
  EXPECT_EQ(this->Pool()->GetShown(), Shown::Full);
  EXPECT_GT(this->Pool()->GetNumberOfVisiblePieceActors(), 0);
  for (auto* mapper : mappers)
  {
    ASSERT_NE(mapper, nullptr);
    EXPECT_LE(mapper->GetBuildCount(), 1) << "a piece built its buffers again when shown";
  }
}

TEST_F(ResidencyPool, DrawsTheSamePictureAsPlainVTK)
{
  this->View->SetTimeStep(2);
  ASSERT_GT(this->FramesUntilFull(), 0);
  this->Frame();
  const auto pooled = this->Pixels();
  this->View->SetGPUPool(false);
  this->Frame();
  const auto plain = this->Pixels();
  ASSERT_EQ(pooled.size(), plain.size());
  std::size_t differing = 0, nonWhite = 0;
  for (std::size_t i = 0; i < plain.size(); i += 3)
  {
    int largest = 0;
    for (int c = 0; c < 3; ++c)
      largest = std::max(largest, std::abs(int(pooled[i + c]) - int(plain[i + c])));
    differing += largest > 8 ? 1 : 0;
    nonWhite += plain[i] < 250 ? 1 : 0;
  }
  EXPECT_GT(nonWhite, plain.size() / 3 / 10) << "the scene is not in the picture";
  EXPECT_LT(differing, plain.size() / 3 / 1000) << "chunked pieces must draw what the whole meshes draw";
}

TEST_F(ResidencyPool, APendingStepWhoseDataTheCacheDroppedIsCancelled)
{
  ASSERT_GT(this->FramesUntilFull(), 0);
  // Step 1 uploads now; step 2 waits for it, with its CPU data unpinned.
  std::shared_ptr<vtkISRCache> cache = this->View->GetReader()->GetCache();
  cache->WaitIdle();
  this->Frame();
  ASSERT_EQ(this->Scheduler().GetState(2), State::Pending);
  const auto cancelled = this->Scheduler().GetStatistics().CancelledSteps;
  cache->Clear();
  this->Frame();
  EXPECT_EQ(this->Scheduler().GetState(2), State::Unknown);
  EXPECT_EQ(this->Scheduler().GetStatistics().CancelledSteps, cancelled + 1);
  EXPECT_NE(this->Scheduler().GetState(1), State::Unknown) << "a started step keeps its data pinned";
  EXPECT_EQ(this->Pool()->GetShown(), Shown::Full);
}

TEST_F(ResidencyPool, AJumpCancelsTheUploadsItMadeStale)
{
  ASSERT_GT(this->FramesUntilFull(), 0);
  this->View->GetReader()->GetCache()->WaitIdle();
  for (int frame = 0; frame < 20 && this->Scheduler().GetState(1) != State::Uploading; ++frame)
    this->Frame();
  ASSERT_EQ(this->Scheduler().GetState(1), State::Uploading);
  ASSERT_GT(this->Pool()->GetNumberOfPieceActors(1), 0);

  this->View->SetTimeStep(5);
  this->Frame();
  EXPECT_EQ(this->Scheduler().GetState(1), State::Unknown) << "an upload for a step nobody wants";
  EXPECT_EQ(this->Pool()->GetNumberOfPieceActors(1), 0) << "the cancelled step's pieces were not released";
  EXPECT_EQ(this->Pool()->GetShown(), Shown::Proxy) << "step 5 was not prefetched: proxies first";
  EXPECT_GT(this->FramesUntilFull(), 0);
  EXPECT_TRUE(this->Pool()->GetErrors().empty());
}

TEST_F(ResidencyPool, GPUFrameTimesComeFromTimerQueries)
{
  vtkISRGPUFrameTimes gpu;
  gpu.Attach(this->Renderer);
  for (int frame = 0; frame < 8; ++frame)
    this->Frame();
  ASSERT_TRUE(gpu.IsSupported()) << "Mesa's llvmpipe has timer queries (GL_ARB_timer_query)";
  // Read back a frame late, never waited for: most frames, not necessarily all.
  EXPECT_GE(gpu.GetTimes().GetCount(), 4u);
  EXPECT_GT(gpu.GetTimes().GetPercentile(50), 0.0);
  EXPECT_LT(gpu.GetTimes().GetMaximum(), 60000.0);
  gpu.Detach();
  const auto count = gpu.GetTimes().GetCount();
  this->Frame();
  EXPECT_EQ(gpu.GetTimes().GetCount(), count) << "still observing after Detach()";
}

TEST_F(ResidencyPool, TheSwapFromProxiesToFullMeshesKeepsPositionAndColour)
{
  // What the picture covers and its mean colour: the proxies stand in without a jump.
  struct Look
  {
    int Box[4] = { 1 << 30, 1 << 30, -1, -1 }; // x0, y0, x1, y1 of non-background pixels
    double Mean[3] = { 0, 0, 0 };
  };
  auto look = [this]
  {
    const auto pixels = this->Pixels();
    Look result;
    std::size_t count = 0;
    for (int y = 0; y < 240; ++y)
      for (int x = 0; x < 320; ++x)
      {
        const unsigned char* p = &pixels[3 * (y * 320 + x)];
        if (p[0] > 245 && p[1] > 245 && p[2] > 245)
          continue;
        result.Box[0] = std::min(result.Box[0], x);
        result.Box[1] = std::min(result.Box[1], y);
        result.Box[2] = std::max(result.Box[2], x);
        result.Box[3] = std::max(result.Box[3], y);
        for (int c = 0; c < 3; ++c)
          result.Mean[c] += p[c];
        ++count;
      }
    for (int c = 0; c < 3; ++c)
      result.Mean[c] /= std::max<std::size_t>(count, 1);
    return result;
  };
  this->Renderer->SetBackground(1, 1, 1);
  this->Frame();
  ASSERT_EQ(this->Pool()->GetShown(), Shown::Proxy);
  const Look proxy = look();
  ASSERT_GT(this->FramesUntilFull(), 0);
  this->Frame();
  const Look full = look();
  for (int i = 0; i < 4; ++i)
    EXPECT_NEAR(proxy.Box[i], full.Box[i], 3) << "the outline moved by more than 3 pixels";
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(proxy.Mean[c], full.Mean[c], 12.0) << "the colours changed with the swap";
}

TEST(ResidencyPoolCoordinates, KeepsVTKsFastPathUnlessTheDataIsFarFromTheOrigin)
{
  using VBO = vtkOpenGLVertexBufferObject;
  // A stent in millimetres, in metres and in micrometres: floats need no help at any scale.
  const double millimetres[6] = { -2, 2, -2, 2, 0, 20 };
  const double metres[6] = { -0.002, 0.002, -0.002, 0.002, 0, 0.02 };
  const double micrometres[6] = { -2000, 2000, -2000, 2000, 0, 20000 };
  for (const double* bounds : { millimetres, metres, micrometres })
    EXPECT_EQ(vtkISRResidencyPool::ChooseShiftScale(bounds), VBO::DISABLE_SHIFT_SCALE);
  // The same stent 1 km away (scanner coordinates): a translation restores the precision.
  const double far[6] = { 1e6 - 2, 1e6 + 2, -2, 2, 0, 20 };
  EXPECT_EQ(vtkISRResidencyPool::ChooseShiftScale(far), VBO::AUTO_SHIFT);
  EXPECT_EQ(vtkISRResidencyPool::ChooseShiftScale(nullptr), VBO::DISABLE_SHIFT_SCALE);
}

// Parallel runs: each rank's pool draws exactly the triangles its reader's piece delivers
// (vtkISRPiecePartition), and the pieces together draw the whole step once.
TEST_F(ResidencyPool, EachPieceDrawsWhatTheReadersPieceDelivers)
{
  vtkISRSceneReader* reader = this->View->GetReader();
  const vtkISRScene* scene = this->View->GetScene();
  double bounds[6];
  reader->GetSeriesBounds(bounds);
  vtkISRResidencyPool::Content content;
  content.Variant = scene->FindVariant("full");
  for (int e = 0; e < static_cast<int>(scene->Elements.size()); ++e)
    content.Elements.push_back(e);
  content.NumberOfPieces = 3;
  std::vector<vtkIdType> total(scene->Elements.size(), 0);
  for (int piece = 0; piece < 3; ++piece)
  {
    vtkNew<vtkRenderer> renderer;
    this->Window->AddRenderer(renderer);
    vtkNew<vtkISRResidencyPool> pool;
    pool->SetRenderer(renderer);
    pool->SetScene(scene, reader->GetCache(), bounds);
    content.Piece = piece;
    pool->SetContent(content);
    pool->SetUploadFraction(0.0);
    pool->SetCurrent(2, 0);
    for (int frame = 0; frame < 100 && pool->GetShown() != Shown::Full; ++frame)
      this->Window->Render();
    ASSERT_EQ(pool->GetShown(), Shown::Full) << "piece " << piece;
    vtkNew<vtkISRSceneReader> pieceReader;
    pieceReader->SetFileName(Path.c_str());
    pieceReader->SetVariant("full");
    pieceReader->GetAttributeSelection()->DisableAllArrays();
    pieceReader->UpdateInformation();
    pieceReader->GetOutputInformation(0)->Set(
      vtkStreamingDemandDrivenPipeline::UPDATE_TIME_STEP(), scene->TimeSteps[2].Time);
    pieceReader->UpdatePiece(piece, 3, 0);
    for (int e = 0; e < static_cast<int>(scene->Elements.size()); ++e)
    {
      vtkIdType drawn = 0;
      pool->ForEachActor(e,
        [&](vtkActor* actor)
        {
          vtkInformation* keys = actor->GetPropertyKeys();
          const bool parked = keys && keys->Has(vtkISRShadowCubePass::PREPARING());
          if (actor->GetVisibility() && !parked)
            drawn += vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput())->GetNumberOfCells();
        });
      vtkPartitionedDataSet* partitioned = pieceReader->GetOutput()->GetPartitionedDataSet(e);
      const vtkIdType delivered =
        partitioned && partitioned->GetNumberOfPartitions() > 0
          ? vtkPolyData::SafeDownCast(partitioned->GetPartition(0))->GetNumberOfCells()
          : 0;
      EXPECT_EQ(drawn, delivered) << "piece " << piece << ", element " << e;
      total[e] += drawn;
    }
    pool->SetRenderer(nullptr);
    this->Window->RemoveRenderer(renderer);
  }
  for (int e = 0; e < static_cast<int>(scene->Elements.size()); ++e)
    EXPECT_EQ(total[e], static_cast<vtkIdType>(scene->GetLimits(content.Variant, e, 2).Triangles)) << e;
}

// A neighbour uploaded in advance whose file is then replaced (a user re-running a conversion):
// when it is shown, the reader reads the new file and the pool builds the step again from it,
// never drawing the old buffers for the new data.
TEST_F(ResidencyPool, AResidentStepWhoseFilesChangedIsBuiltAgainFromTheNewFiles)
{
  isrTest::ScratchDirectory own;
  vtkISRDemoScene::Options options;
  options.TimeSteps = 3;
  const std::string path = vtkISRDemoScene::Generate(own.Path, options);
  this->View->Open(path);
  this->View->SetVariant("full");
  this->Pool()->SetFrameBudgetBytes(64 * MiB);
  ASSERT_GT(this->FramesUntilFull(), 0);
  for (int frame = 0; frame < 30 && !this->Scheduler().IsResident(1); ++frame)
  {
    this->View->GetReader()->GetCache()->WaitIdle();
    this->Frame();
  }
  ASSERT_TRUE(this->Scheduler().IsResident(1));

  const vtkISRScene scene = vtkISRScene::Load(path);
  const int stent = scene.FindElement("stent");
  const std::string mesh = scene.MeshPath(scene.FindVariant("full"), stent, 1);
  vtkISRBinWriter::WriteMesh(mesh, isrTest::MakeOctahedron().View()); // renamed over the old file
  const auto forgotten = this->Scheduler().GetStatistics().ForgottenSteps;
  this->View->SetTimeStep(1);
  ASSERT_GT(this->FramesUntilFull(), 0);
  EXPECT_EQ(this->Scheduler().GetStatistics().ForgottenSteps, forgotten + 1);
  vtkIdType points = 0;
  this->Pool()->ForEachActor(stent,
    [&](vtkActor* actor)
    {
      if (actor->GetVisibility())
        points += vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput())->GetNumberOfPoints();
    });
  EXPECT_EQ(points, 6) << "the stent drawn is not the new file's octahedron";
  EXPECT_TRUE(this->View->GetErrors().empty());
}

TEST_F(ResidencyPool, AnElementWhoseAttributeFileIsBrokenIsDrawnWithoutItLikeThePlainPathDrawsIt)
{
  // The reader's rule, which the pool shares (vtkISRElementFiles): an attribute that cannot be
  // read drops that array, with an error naming its file, not the element.
  isrTest::ScratchDirectory own;
  vtkISRDemoScene::Options options;
  options.TimeSteps = 3;
  const std::string path = vtkISRDemoScene::Generate(own.Path, options);
  const vtkISRScene scene = vtkISRScene::Load(path);
  const int lumen = scene.FindElement("lumen");
  const std::string broken =
    vtkISRScene::AttributePath(scene.MeshPath(scene.FindVariant("full"), lumen, 1), "wss");
  isrTest::WriteBytes(broken, std::vector<char>(100, 'x'));
  this->View->SetRenderer(nullptr); // the fixture's view draws nothing here
  for (const bool pool : { false, true })
  {
    SCOPED_TRACE(pool ? "GPU pool" : "plain path");
    vtkNew<vtkISRSceneView> view;
    view->SetRenderer(this->Renderer);
    view->SetScalarBarVisible(false);
    view->SetGPUPool(pool);
    view->Open(path);
    view->SetVariant("full");
    view->SetAttribute("wss");
    view->SetTimeStep(1);
    vtkIdType points = 0;
    for (int frame = 0; frame < 50 && points == 0; ++frame)
    {
      view->Update();
      this->Window->Render();
      if (pool && view->GetResidencyPool()->GetShown() != Shown::Full)
        continue; // proxies stand in: not what is asked
      if (pool)
        view->GetResidencyPool()->ForEachActor(lumen,
          [&](vtkActor* actor)
          {
            if (actor->GetVisibility())
              points += vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput())->GetNumberOfPoints();
          });
      else if (view->GetElementActor(lumen)->GetVisibility())
        points = vtkPolyData::SafeDownCast(view->GetElementActor(lumen)->GetMapper()->GetInput())
                   ->GetNumberOfPoints();
    }
    EXPECT_GT(points, 0) << "the lumen is not drawn";
    std::string errors;
    for (const auto& error : view->GetErrors())
      errors += error + "\n";
    EXPECT_NE(errors.find(broken), std::string::npos) << errors;
    EXPECT_NE(errors.find("lumen is shown without wss"), std::string::npos) << errors;
    view->SetRenderer(nullptr);
  }
}

// A proxy is a simplified stand-in that need not close where its element does: clipped, it is
// cut open, while the full meshes that replace it are capped.
TEST_F(ResidencyPool, ClippedProxiesAreCutOpenAndTheFullMeshesCapped)
{
  this->Pool()->SetFrameBudgetBytes(3 * MiB);
  this->View->SetClipPlanes({ vtkISRClipPlane{ { { 0, 0, 8 } }, { { 0, 1, 0 } } } });
  const int wall = [&]
  {
    for (int e = 0; e < this->View->GetNumberOfElements(); ++e)
      if (this->View->GetElementName(e) == "wall")
        return e;
    return -1;
  }();
  auto mappers = [&]
  {
    std::vector<vtkISRCutoffMapper*> all;
    this->Pool()->ForEachActor(
      wall, [&](vtkActor* actor) { all.push_back(vtkISRCutoffMapper::SafeDownCast(actor->GetMapper())); });
    return all;
  };
  this->Frame();
  ASSERT_EQ(this->Pool()->GetShown(), Shown::Proxy);
  int proxies = 0;
  for (auto* mapper : mappers())
    if (!mapper->GetCapAllowed())
    {
      ++proxies;
      EXPECT_EQ(mapper->GetClipPlanes().size(), 1u); // clipped all the same
      EXPECT_FALSE(mapper->GetLastDrawCapped());
    }
  EXPECT_EQ(proxies, 1) << "the wall's proxy";
  ASSERT_GT(this->FramesUntilFull(), 0);
  for (auto* mapper : mappers())
  {
    EXPECT_TRUE(mapper->GetCapAllowed());
    EXPECT_TRUE(mapper->GetCapClipped());
  }
}
