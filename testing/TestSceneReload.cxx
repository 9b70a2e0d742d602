// vtkISRSceneView::Reload: a scene file that a conversion rewrote with more time steps is read
// again with what the view showed kept (variant, elements, colouring, planes, camera, the step of
// the same index, or the newest when following); a broken rewrite leaves the old scene shown.
#include "isrTestUtilities.h"

#include "vtkISRDemoScene.h"
#include "vtkISRScene.h"
#include "vtkISRSceneView.h"

#include "vtkCamera.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace
{
namespace fs = std::filesystem;

class SceneReload : public ::testing::Test
{
protected:
  static void SetUpTestSuite()
  {
    Scratch = new isrTest::ScratchDirectory;
    for (const int steps : { 3, 5 })
    {
      vtkISRDemoScene::Options options;
      options.TimeSteps = steps;
      options.Proxies = false;
      vtkISRDemoScene::Generate(Scratch->Path + "/steps" + std::to_string(steps), options);
    }
  }
  static void TearDownTestSuite()
  {
    delete Scratch;
    Scratch = nullptr;
  }

  /// The scene of `steps` steps into the live folder, its scene file last (as a conversion
  /// commits it).
  void WriteLive(int steps)
  {
    isrTest::CopySceneCommittingLast(Scratch->Path + "/steps" + std::to_string(steps), this->Live);
  }

  void SetUp() override
  {
    this->Live = Scratch->Path + "/live-" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(this->Live);
    this->WriteLive(3);
    this->Window->SetOffScreenRendering(1);
    this->Window->SetSize(320, 200);
    this->Window->AddRenderer(this->Renderer);
    this->View->SetRenderer(this->Renderer);
    this->View->Open((this->Live / "scene.isr").string());
  }

  int Element(const std::string& name) const
  {
    for (int e = 0; e < this->View->GetNumberOfElements(); ++e)
      if (this->View->GetElementName(e) == name)
        return e;
    return -1;
  }

  long long ShownIndex() const { return this->View->GetScene()->TimeSteps[this->View->GetTimeStep()].Index; }

  static inline isrTest::ScratchDirectory* Scratch = nullptr;
  fs::path Live;
  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkISRSceneView> View;
};
}

TEST_F(SceneReload, AddedStepsAppearAndWhatWasShownStays)
{
  this->View->SetVariant("clipped");
  this->View->SetTimeStep(1);
  this->View->SetElementVisible(this->Element("wall"), false);
  this->View->SetElementOpacity(this->Element("stent"), 0.5);
  this->View->SetAttribute("wss");
  this->View->SetCutoff(1.0, 3.0);
  const vtkISRClipPlane plane{ { { 0, 0, 8 } }, { { 0, 1, 0 } } };
  this->View->SetClipPlanes({ plane });
  this->View->SetElementClipMask(this->Element("stent"), 0u);
  this->View->SetCameraView(30, 20, 1.3);
  this->View->Update();
  this->Window->Render();
  double position[3];
  this->Renderer->GetActiveCamera()->GetPosition(position);

  this->WriteLive(5);
  EXPECT_EQ(this->View->Reload(), 2);
  EXPECT_EQ(this->View->GetNumberOfTimeSteps(), 5);
  EXPECT_EQ(this->ShownIndex(), 1);
  EXPECT_EQ(this->View->GetVariant(), "clipped");
  EXPECT_FALSE(this->View->GetElementVisible(this->Element("wall")));
  EXPECT_DOUBLE_EQ(this->View->GetElementOpacity(this->Element("stent")), 0.5);
  EXPECT_EQ(this->View->GetElementClipMask(this->Element("stent")), 0u);
  EXPECT_EQ(this->View->GetAttribute(), "wss");
  EXPECT_EQ(this->View->GetCutoff(), (std::array<double, 2>{ { 1.0, 3.0 } }));
  ASSERT_EQ(this->View->GetClipPlanes().size(), 1u);
  EXPECT_EQ(this->View->GetClipPlanes()[0], plane);
  double after[3];
  this->Renderer->GetActiveCamera()->GetPosition(after);
  for (int c = 0; c < 3; ++c)
    EXPECT_DOUBLE_EQ(after[c], position[c]);
  this->Window->Render(); // the reloaded scene draws
  EXPECT_TRUE(this->View->GetErrors().empty());
}

TEST_F(SceneReload, FollowingShowsTheNewestStepWhenTheLastWasShown)
{
  this->View->SetTimeStep(-1);
  this->WriteLive(5);
  EXPECT_EQ(this->View->Reload(true), 2);
  EXPECT_EQ(this->ShownIndex(), 4);
  // Not at the last step: the same step stays, following or not.
  this->View->SetTimeStep(2);
  EXPECT_EQ(this->View->Reload(true), 0);
  EXPECT_EQ(this->ShownIndex(), 2);
}

TEST_F(SceneReload, ABrokenRewriteIsRefusedNamingTheFileAndTheOldSceneStays)
{
  this->View->SetTimeStep(2);
  {
    std::ofstream broken(this->Live / "scene.isr", std::ios::trunc);
    broken << "{ \"format\": \"isr-scene\", ";
  }
  try
  {
    this->View->Reload();
    ADD_FAILURE() << "a truncated scene file was read";
  }
  catch (const std::runtime_error& error)
  {
    EXPECT_NE(std::string(error.what()).find((this->Live / "scene.isr").string()), std::string::npos)
      << error.what();
  }
  EXPECT_EQ(this->View->GetNumberOfTimeSteps(), 3);
  EXPECT_EQ(this->ShownIndex(), 2);
  this->View->Update();
  this->Window->Render();
}
