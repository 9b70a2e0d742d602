// vtkISRSceneView's clip planes on the demo scene: every element's actors, the GPU pool's pieces
// included, clip as set; the tissue (the wall with the lumen, two open surfaces) and the struts
// are capped, the lumen alone is not; bad planes are refused and the old ones kept; time steps
// play on with the planes and their caps.
#include "isrDemoSceneSuite.h"

#include "vtkISRCutoffLayersPass.h"
#include "vtkISRCutoffMapper.h"
#include "vtkISRResidencyPool.h"
#include "vtkISRSceneView.h"

#include "vtkActor.h"
#include "vtkNew.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace
{
class SceneClipping : public isrTest::DemoSceneSuite<3>
{
protected:
  void SetUp() override
  {
    this->Window->SetOffScreenRendering(1);
    this->Window->SetMultiSamples(0); // as isr-viewer's window (the cutoff layers need it)
    this->Window->SetSize(320, 200);
    this->Window->AddRenderer(this->Renderer);
    this->View->SetRenderer(this->Renderer);
    this->View->Open(Scene);
  }

  void Render()
  {
    this->View->Update();
    this->Window->Render();
  }

  int Element(const std::string& name) const
  {
    for (int e = 0; e < this->View->GetNumberOfElements(); ++e)
      if (this->View->GetElementName(e) == name)
        return e;
    return -1;
  }

  /// The mappers that draw `element` now: its own actor's, or the pool's pieces'.
  std::vector<vtkISRCutoffMapper*> Mappers(int element) const
  {
    std::vector<vtkISRCutoffMapper*> mappers;
    if (this->View->GetGPUPool())
      this->View->GetResidencyPool()->ForEachActor(element,
        [&](vtkActor* actor) { mappers.push_back(vtkISRCutoffMapper::SafeDownCast(actor->GetMapper())); });
    else
      mappers.push_back(vtkISRCutoffMapper::SafeDownCast(this->View->GetElementActor(element)->GetMapper()));
    return mappers;
  }

  vtkNew<vtkRenderWindow> Window;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<vtkISRSceneView> View;
};

const vtkISRClipPlane Along{ { { 0, 0, 8 } }, { { 0, 1, 0 } } };
const vtkISRClipPlane Across{ { { 0, 0, 4 } }, { { 0, 0, 1 } } };
}

TEST_F(SceneClipping, EveryPieceOfThePoolClipsAndTheTissueAndStrutsAreCapped)
{
  this->View->SetGPUPool(true);
  this->View->SetClipPlanes({ Along });
  for (int step = 0; step < this->View->GetNumberOfTimeSteps(); ++step)
  {
    this->View->SetTimeStep(step);
    for (int frame = 0; frame < 20 && !this->View->IsShownInFull(); ++frame)
      this->Render();
    ASSERT_TRUE(this->View->IsShownInFull()) << "step " << step;
  }
  for (const char* name : { "stent", "lumen", "wall" })
  {
    const auto mappers = this->Mappers(this->Element(name));
    ASSERT_FALSE(mappers.empty()) << name;
    for (auto* mapper : mappers)
    {
      ASSERT_NE(mapper, nullptr);
      ASSERT_EQ(mapper->GetClipPlanes().size(), 1u) << name;
      EXPECT_EQ(mapper->GetClipPlanes()[0], Along) << name;
      // The lumen closes the tissue with the wall; the demo winds it to face the vessel's axis,
      // out of the tissue, so its back faces show the cut as the wall's do.
      EXPECT_TRUE(mapper->GetCapClipped()) << name;
      EXPECT_FALSE(mapper->GetCapFrontFaces()) << name;
    }
  }
}

TEST_F(SceneClipping, TheLumenAloneIsNotCappedAndAnUnclippedElementStaysWhole)
{
  this->View->SetGPUPool(false);
  this->View->SetClipPlanes({ Along, Across });
  this->View->SetElementVisible(this->Element("wall"), false);
  const int stent = this->Element("stent");
  this->View->SetElementClipMask(stent, 0u);
  this->Render();
  EXPECT_FALSE(this->Mappers(this->Element("lumen"))[0]->GetCapClipped());
  EXPECT_TRUE(this->Mappers(stent)[0]->GetClipPlanes().empty());
  this->View->SetElementClipMask(stent, 2u); // the second plane only
  ASSERT_EQ(this->Mappers(stent)[0]->GetClipPlanes().size(), 1u);
  EXPECT_EQ(this->Mappers(stent)[0]->GetClipPlanes()[0], Across);
}

TEST_F(SceneClipping, BadPlanesAreRefusedAndTheOldOnesKept)
{
  this->View->SetClipPlanes({ Along });
  vtkISRClipPlane zero = Along;
  zero.Normal = { { 0, 0, 0 } };
  EXPECT_THROW(this->View->SetClipPlanes({ zero }), std::runtime_error);
  EXPECT_THROW(this->View->SetClipPlanes(std::vector<vtkISRClipPlane>(7, Along)), std::runtime_error);
  try
  {
    this->View->SetClipPlanes({ Along, zero });
  }
  catch (const std::runtime_error& error)
  {
    EXPECT_STREQ(error.what(), "--clip: clip plane 2: the normal must not be zero");
  }
  ASSERT_EQ(this->View->GetClipPlanes().size(), 1u);
  EXPECT_EQ(this->View->GetClipPlanes()[0], Along);
}

TEST_F(SceneClipping, NoPlanesNoClippingAndNoCaps)
{
  this->View->SetGPUPool(false);
  this->View->SetClipPlanes({ Along });
  this->Render();
  this->View->SetClipPlanes({});
  this->Render();
  for (int e = 0; e < this->View->GetNumberOfElements(); ++e)
  {
    EXPECT_TRUE(this->Mappers(e)[0]->GetClipPlanes().empty());
    EXPECT_FALSE(this->Mappers(e)[0]->GetLastDrawCapped());
  }
}

// The cutoff layers composite frames while only a cutoff moves; a moved plane is not a cutoff:
// that frame is drawn anew, showing the new cut.
TEST_F(SceneClipping, AMovedPlaneEndsTheCutoffLayersCompositing)
{
  this->View->SetGPUPool(false);
  this->View->SetAttribute("wss");
  this->View->SetClipPlanes({ Along });
  vtkISRCutoffLayersPass* layers = this->View->GetCutoffLayersPass();
  const auto range = this->View->GetColorRange();
  for (int frame = 0; frame < 40 && !layers->GetLastFrameComposited(); ++frame)
  {
    this->View->SetCutoff(range[0], range[1] - (frame + 1) * 1e-3 * (range[1] - range[0]));
    this->Render();
  }
  ASSERT_TRUE(layers->GetLastFrameComposited()) << "the cutoff drag never composited";
  vtkISRClipPlane moved = Along;
  moved.Origin[1] = 0.5;
  this->View->SetClipPlanes({ moved });
  this->Render();
  EXPECT_FALSE(layers->GetLastFrameComposited()) << "a frame composited from layers of the old cut";
}
