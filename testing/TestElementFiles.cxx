// vtkISRElementFiles: the one definition of which files of an element the reader and the GPU
// pool show, and of the errors when some cannot be had.
#include "isrTestUtilities.h"

#include "vtkISRBinFile.h"
#include "vtkISRBinWriter.h"
#include "vtkISRCache.h"
#include "vtkISRDemoScene.h"
#include "vtkISRElementFiles.h"
#include "vtkISRScene.h"

#include <gtest/gtest.h>

namespace
{
using Mode = vtkISRElementFiles::Mode;

class ElementFiles : public ::testing::Test
{
protected:
  void SetUp() override
  {
    vtkISRDemoScene::Options options;
    options.TimeSteps = 2;
    this->Scene = vtkISRScene::Load(vtkISRDemoScene::Generate(this->Scratch.Path, options));
    this->Lumen = this->Scene.FindElement("lumen");
    this->Wss = this->Scene.FindAttribute("wss");
    this->Thickness = this->Scene.FindAttribute("thickness");
  }

  vtkISRElementFiles::Selection Lumen1() const
  {
    return { 0, this->Lumen, 1, false, { this->Wss, this->Thickness } };
  }

  std::string WssPath() const
  {
    return vtkISRScene::AttributePath(this->Scene.MeshPath(0, this->Lumen, 1), "wss");
  }

  isrTest::ScratchDirectory Scratch;
  vtkISRScene Scene;
  int Lumen = -1, Wss = -1, Thickness = -1;
  vtkISRCache Cache;
  std::vector<std::string> Errors;
};
}

TEST_F(ElementFiles, LoadPinsTheMeshThenTheAttributesTheElementHas)
{
  const auto files =
    vtkISRElementFiles::Pin(this->Cache, this->Scene, this->Lumen1(), Mode::Load, this->Errors);
  ASSERT_TRUE(files);
  EXPECT_TRUE(this->Errors.empty());
  EXPECT_EQ(files.GetAttributeIndices(), (std::vector<int>{ this->Wss, this->Thickness }));
  EXPECT_EQ(files.GetAttributeFiles().front()->GetVertexCount(), files.GetMesh()->GetVertexCount());
  EXPECT_EQ(files.GetGenerations().size(), 3u);
  // The demo's attributes are the lumen's: the stent gets its mesh alone.
  auto stent = this->Lumen1();
  stent.Element = this->Scene.FindElement("stent");
  const auto stentFiles = vtkISRElementFiles::Pin(this->Cache, this->Scene, stent, Mode::Load, this->Errors);
  ASSERT_TRUE(stentFiles);
  EXPECT_TRUE(stentFiles.GetAttributeIndices().empty());
}

TEST_F(ElementFiles, AnUnreadableAttributeDropsThatArrayNotTheElementAndNamesItsFile)
{
  isrTest::WriteBytes(this->WssPath(), std::vector<char>(64, 'x'));
  const auto files =
    vtkISRElementFiles::Pin(this->Cache, this->Scene, this->Lumen1(), Mode::Load, this->Errors);
  ASSERT_TRUE(files);
  EXPECT_EQ(files.GetAttributeIndices(), std::vector<int>{ this->Thickness });
  ASSERT_EQ(this->Errors.size(), 1u);
  EXPECT_NE(this->Errors[0].find(this->WssPath()), std::string::npos) << this->Errors[0];
  EXPECT_NE(this->Errors[0].find("(lumen is shown without wss at this time step)"), std::string::npos);
}

TEST_F(ElementFiles, AnAttributeStoredUnderAnotherNameIsDropped)
{
  const auto mesh = vtkISRBinFile::Open(this->Scene.MeshPath(0, this->Lumen, 1));
  std::vector<float> values(mesh->GetVertexCount(), 1.0f);
  vtkISRBinWriter::WriteAttribute(this->WssPath(), "pressure", values.data(), values.size());
  const auto files =
    vtkISRElementFiles::Pin(this->Cache, this->Scene, this->Lumen1(), Mode::Load, this->Errors);
  ASSERT_TRUE(files);
  EXPECT_EQ(files.GetAttributeIndices(), std::vector<int>{ this->Thickness });
  ASSERT_EQ(this->Errors.size(), 1u);
  EXPECT_NE(this->Errors[0].find("pressure"), std::string::npos) << this->Errors[0];
}

TEST_F(ElementFiles, AnUnreadableMeshLeavesTheElementOutWithAnErrorNamingIt)
{
  const std::string mesh = this->Scene.MeshPath(0, this->Lumen, 1);
  isrTest::WriteBytes(mesh, std::vector<char>(10, 'x'));
  const auto files =
    vtkISRElementFiles::Pin(this->Cache, this->Scene, this->Lumen1(), Mode::Load, this->Errors);
  EXPECT_FALSE(files);
  ASSERT_EQ(this->Errors.size(), 1u);
  EXPECT_NE(this->Errors[0].find(mesh), std::string::npos) << this->Errors[0];
}

TEST_F(ElementFiles, ResidentPinsOnlyWhatIsInMemoryAndNeverLoads)
{
  EXPECT_FALSE(
    vtkISRElementFiles::Pin(this->Cache, this->Scene, this->Lumen1(), Mode::Resident, this->Errors));
  EXPECT_FALSE(
    vtkISRElementFiles::Pin(this->Cache, this->Scene, this->Lumen1(), Mode::ResidentMesh, this->Errors));
  this->Cache.WaitIdle();
  EXPECT_EQ(this->Cache.GetStatistics().Loads, 0u);
  {
    const auto loaded =
      vtkISRElementFiles::Pin(this->Cache, this->Scene, this->Lumen1(), Mode::Load, this->Errors);
  }
  const auto resident =
    vtkISRElementFiles::Pin(this->Cache, this->Scene, this->Lumen1(), Mode::Resident, this->Errors);
  ASSERT_TRUE(resident);
  EXPECT_EQ(resident.GetAttributeIndices(), (std::vector<int>{ this->Wss, this->Thickness }));
  EXPECT_TRUE(this->Errors.empty());
}

TEST_F(ElementFiles, ResidentMeshDropsAttributesThatAreNotInMemoryResidentNeedsThemAll)
{
  // Only the mesh in memory: as after the reader failed to read the attribute.
  isrTest::WriteBytes(this->WssPath(), std::vector<char>(64, 'x'));
  vtkISRElementFiles::Pin(this->Cache, this->Scene, this->Lumen1(), Mode::Load, this->Errors);
  this->Errors.clear();
  EXPECT_FALSE(
    vtkISRElementFiles::Pin(this->Cache, this->Scene, this->Lumen1(), Mode::Resident, this->Errors));
  const auto current =
    vtkISRElementFiles::Pin(this->Cache, this->Scene, this->Lumen1(), Mode::ResidentMesh, this->Errors);
  ASSERT_TRUE(current);
  EXPECT_EQ(current.GetAttributeIndices(), std::vector<int>{ this->Thickness });
  EXPECT_TRUE(this->Errors.empty()) << "the reader already said why";
}
