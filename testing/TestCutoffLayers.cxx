// vtkISRCutoffLayersPass: a cutoff change composited from the captured layers shows what the
// per-fragment discard shows; anything else that changes renders through the delegate again.
#include "isrRenderTestUtilities.h"

#include "vtkISRColorMapping.h"
#include "vtkISRColorMaps.h"
#include "vtkISRCutoffLayersPass.h"
#include "vtkISRCutoffMapper.h"
#include "vtkISRRenderSteps.h"

#include "vtkRenderStepsPass.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkTransform.h"
#include "vtkTransformPolyDataFilter.h"

#include <gtest/gtest.h>

#include <array>

namespace
{
constexpr int Width = 480, Height = 120;
using Cutoffs = std::array<double, 4>; // front low, front high, middle low, middle high

/// Three planes seen face on: two colour-mapped planes with their own cutoffs (waves in opposite
/// phase; the second covers the left 60 % of the frame only, so pixels hold three fragments or
/// two) in front of a plane in its material colour (which hides a fourth), and a 2D text actor over them
/// (drawn by the opaque pass but not peeled).
struct LayeredView
{
  isrRenderTest::Scene Frame{ Width, Height };
  vtkSmartPointer<vtkPolyData> Front = isrRenderTest::MakeWaves(0.0),
                               Middle = isrRenderTest::MakeWaves(-0.05, M_PI, 0.6);
  vtkNew<vtkISRCutoffMapper> FrontMapper, MiddleMapper;
  vtkNew<vtkActor> FrontActor, MiddleActor;
  vtkNew<vtkTextActor> Label;
  vtkNew<vtkTransform> BackTransform;
  vtkNew<vtkTransformPolyDataFilter> BackShift;
  vtkNew<vtkISRCutoffLayersPass> Layers;
  vtkSmartPointer<vtkRenderStepsPass> Layered = vtkISRRenderSteps::Make(this->Layers);
  vtkNew<vtkRenderStepsPass> Plain;

  LayeredView()
  {
    const std::pair<vtkISRCutoffMapper*, vtkActor*> mapped[] = { { this->FrontMapper, this->FrontActor },
      { this->MiddleMapper, this->MiddleActor } };
    this->FrontMapper->SetInputData(this->Front);
    this->MiddleMapper->SetInputData(this->Middle);
    for (const auto& [mapper, actor] : mapped)
    {
      mapper->SetBuildAfterDraws(1); // culled from the first draw: the capture must draw all
      actor->SetMapper(mapper);
      this->Frame.Renderer->AddActor(actor);
      isrRenderTest::MapValues(actor, 0.0, 1.2);
    }
    // Through a pipeline: a change upstream reaches the mapper only when something updates it.
    this->BackShift->SetInputData(isrRenderTest::MakeWaves(-0.1));
    this->BackShift->SetTransform(this->BackTransform);
    this->Frame.Add(isrRenderTest::MakeWaves(-0.1), 0.9, 0.5, 0.1)
      ->GetMapper()
      ->SetInputConnection(this->BackShift->GetOutputPort());
    // Behind a surface without a cutoff: never shows, and needs no layer.
    this->Frame.Add(isrRenderTest::MakeWaves(-0.15), 0.1, 0.9, 0.1);
    this->Label->SetInput("ISR");
    this->Label->GetTextProperty()->SetFontSize(24);
    this->Label->GetTextProperty()->SetColor(0, 0, 0);
    this->Label->SetDisplayPosition(10, 10);
    this->Frame.Renderer->AddActor2D(this->Label);
    isrRenderTest::LookAtWaves(this->Frame.Renderer);
    this->Frame.Renderer->SetBackground(1, 0, 1);
    this->Frame.Renderer->SetPass(this->Layered);
  }

  void SetCutoffs(const Cutoffs& c)
  {
    vtkISRColorMapping::SetCutoff(this->FrontActor, c[0], c[1]);
    vtkISRColorMapping::SetCutoff(this->MiddleActor, c[2], c[3]);
  }

  std::vector<unsigned char> Render(const Cutoffs& c)
  {
    this->SetCutoffs(c);
    return this->Frame.Pixels();
  }

  /// The same frame without the layers pass: the discard alone.
  std::vector<unsigned char> Reference()
  {
    this->Frame.Renderer->SetPass(this->Plain);
    auto pixels = this->Frame.Pixels();
    this->Frame.Renderer->SetPass(this->Layered);
    return pixels;
  }
};

int WorstDifference(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b)
{
  int worst = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::abs(a[i] - b[i]));
  return worst;
}

/// Pixels whose colour is the plane in material colour (0.9, 0.5, 0.1, lit face on).
int MaterialPixels(const std::vector<unsigned char>& pixels)
{
  int count = 0;
  for (std::size_t i = 0; i < pixels.size(); i += 3)
    count += std::abs(pixels[i] - 230) < 12 && std::abs(pixels[i + 1] - 128) < 12 && pixels[i + 2] < 40;
  return count;
}
}

TEST(CutoffLayers, CompositesWhatTheDiscardShows)
{
  LayeredView view;
  // The first frame and a frame with the same cutoffs draw through the delegate.
  view.Render({ 0.0, 0.3, 0.0, 0.3 });
  EXPECT_FALSE(view.Layers->GetLastFrameComposited());
  view.Render({ 0.0, 0.3, 0.0, 0.3 });
  EXPECT_FALSE(view.Layers->GetLastFrameComposited());
  EXPECT_EQ(view.Layers->GetCaptures(), 0);
  // A drag: narrow first (the mappers cull most triangles then), wider later, one side moved
  // alone, everything hidden, nothing hidden. One layer is captured a frame (the default): three
  // frames capture the three layers and draw as without the pass, the fourth finds no fourth
  // layer and is the first composited.
  const Cutoffs drag[] = { { 0.0, 0.35, 0.0, 0.3 }, { 0.0, 0.4, 0.0, 0.3 }, { 0.0, 0.45, 0.1, 0.3 },
    { 0.0, 0.6, 0.2, 0.5 }, { 0.3, 0.9, 0.2, 0.5 }, { 0.3, 0.9, 0.7, 2.0 }, { 2.0, 3.0, 2.0, 3.0 },
    { -1.0, 2.0, 0.4, 0.45 }, { -1.0, 2.0, -1.0, 2.0 } };
  ASSERT_EQ(view.Layers->GetLayersPerFrame(), 1);
  for (std::size_t i = 0; i < std::size(drag); ++i)
  {
    const Cutoffs& c = drag[i];
    const auto layered = view.Render(c);
    EXPECT_EQ(view.Layers->GetLastFrameComposited(), i >= 3) << "frame " << i;
    const auto reference = view.Reference();
    EXPECT_LE(WorstDifference(layered, reference), 1) << c[0] << ".." << c[1] << ", " << c[2] << ".." << c[3];
  }
  // One capture for the whole drag, of at most three fragments a pixel (the layers end at the
  // plane without a cutoff).
  EXPECT_EQ(view.Layers->GetCaptures(), 1);
  EXPECT_EQ(view.Layers->GetCapturedLayers(), 3);
  // The default 8 layers of 16 bytes a pixel, and 44 bytes a pixel besides.
  EXPECT_EQ(view.Layers->GetStorageBytes(), static_cast<std::size_t>(Width) * Height * (8 * 16 + 44));
  // Both mapped planes cut off: the back plane fills the frame (but for the label).
  const auto back = view.Render({ 2.0, 3.0, 2.0, 3.0 });
  EXPECT_GT(MaterialPixels(back), Width * Height * 9 / 10);
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
}

TEST(CutoffLayers, AnyOtherChangeRendersThroughTheDelegate)
{
  LayeredView view;
  view.Layers->SetLayersPerFrame(8); // the whole capture in the frame of the change
  const Cutoffs first = { 0.0, 0.4, 0.0, 0.4 }, second = { 0.0, 0.6, 0.1, 0.6 };
  view.Render(first);
  view.Render(second);
  ASSERT_TRUE(view.Layers->GetLastFrameComposited());
  const std::function<void()> changes[] = {
    [&] { view.Frame.Renderer->GetActiveCamera()->SetParallelScale(0.1); },
    [&] { vtkISRColorMapping::SetRange(view.FrontActor, 0.0, 0.8); },
    [&]
    {
      vtkDataArray* values = view.Front->GetPointData()->GetArray("value");
      for (vtkIdType i = 0; i < values->GetNumberOfTuples(); ++i)
        values->SetTuple1(i, 1.0 - values->GetTuple1(i));
      values->Modified();
    },
    [&] { view.MiddleActor->SetVisibility(false); },
    [&] { view.FrontActor->GetProperty()->SetAmbient(0.5); },
    [&] { view.BackTransform->Translate(0.3, 0.1, 0.0); },
  };
  int captures = view.Layers->GetCaptures();
  for (std::size_t k = 0; k < std::size(changes); ++k)
  {
    changes[k]();
    // The same cutoffs: the old layers would show the scene before the change.
    const auto changed = view.Render(second);
    EXPECT_FALSE(view.Layers->GetLastFrameComposited()) << "change " << k;
    EXPECT_LE(WorstDifference(changed, view.Reference()), 1) << "change " << k;
    // The next cutoff change captures the new scene.
    const auto moved = view.Render(k % 2 ? first : Cutoffs{ 0.0, 0.5, 0.1, 0.5 });
    EXPECT_TRUE(view.Layers->GetLastFrameComposited()) << "change " << k;
    EXPECT_EQ(view.Layers->GetCaptures(), ++captures) << "change " << k;
    EXPECT_LE(WorstDifference(moved, view.Reference()), 1) << "change " << k;
  }
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
}

TEST(CutoffLayers, MoreFragmentsThanLayersRenderThroughTheDelegate)
{
  LayeredView view;
  view.Layers->SetMaximumLayers(2);
  view.Render({ 0.0, 0.3, 0.0, 0.3 });
  // Three frames capture two layers and the probe that finds a third; the rest draw as without.
  for (const Cutoffs& c : { Cutoffs{ 0.0, 0.5, 0.0, 0.5 }, Cutoffs{ 2.0, 3.0, 2.0, 3.0 },
         Cutoffs{ 0.0, 0.6, 0.0, 0.5 }, Cutoffs{ 0.1, 0.6, 0.0, 0.5 }, Cutoffs{ 0.2, 0.6, 0.0, 0.5 } })
  {
    const auto pixels = view.Render(c);
    EXPECT_FALSE(view.Layers->GetLastFrameComposited());
    EXPECT_LE(WorstDifference(pixels, view.Reference()), 1);
  }
  // Tried once for this scene, not at every cutoff change; layers that cannot be used are freed.
  EXPECT_EQ(view.Layers->GetCaptures(), 1);
  EXPECT_EQ(view.Layers->GetStorageBytes(), 0u);
  // The back plane shows where both planes in front are cut off, as without the pass.
  EXPECT_GT(MaterialPixels(view.Render({ 2.0, 3.0, 2.0, 3.0 })), Width * Height * 9 / 10);
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
}

TEST(CutoffLayers, LaterPassesAndOffsetViewportsSeeTheCompositedDepth)
{
  LayeredView view;
  view.Layers->SetLayersPerFrame(8);
  // A translucent plane between the two mapped ones shows only where the front one is cut off:
  // the translucent pass depth-tests against the depth the composite writes.
  vtkActor* veil = view.Frame.Add(isrRenderTest::MakeWaves(-0.025), 0.1, 0.2, 0.9);
  veil->GetProperty()->SetOpacity(0.5);
  // The renderer does not start at the window's corner.
  view.Frame.Renderer->SetViewport(0.2, 0.25, 1.0, 1.0);
  view.Render({ 0.0, 0.3, 0.0, 0.3 });
  for (const Cutoffs& c : { Cutoffs{ 0.0, 0.4, 0.0, 0.3 }, Cutoffs{ 0.0, 0.6, 0.2, 0.5 },
         Cutoffs{ 0.3, 0.9, 0.7, 2.0 }, Cutoffs{ 2.0, 3.0, 0.0, 2.0 } })
  {
    const auto layered = view.Render(c);
    EXPECT_TRUE(view.Layers->GetLastFrameComposited());
    EXPECT_LE(WorstDifference(layered, view.Reference()), 1)
      << c[0] << ".." << c[1] << ", " << c[2] << ".." << c[3];
  }
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
}

TEST(CutoffLayers, PeelsByTheDepthItsShadersWrite)
{
  // Coincident-topology offsets make VTK's shaders write gl_FragDepth; a large one on the middle
  // plane puts it in front of the front plane (the depth test uses it, gl_FragCoord does not).
  vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
  {
    LayeredView view;
    view.Layers->SetLayersPerFrame(8);
    view.MiddleMapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(0.0, -20000.0);
    view.Render({ 0.0, 0.3, 0.0, 0.3 });
    for (const Cutoffs& c :
      { Cutoffs{ 0.0, 0.4, 0.0, 0.35 }, Cutoffs{ 0.0, 0.6, 0.2, 0.5 }, Cutoffs{ 0.3, 0.9, 0.7, 2.0 } })
    {
      const auto layered = view.Render(c);
      EXPECT_TRUE(view.Layers->GetLastFrameComposited());
      EXPECT_LE(WorstDifference(layered, view.Reference()), 1)
        << c[0] << ".." << c[1] << ", " << c[2] << ".." << c[3];
    }
    EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
  }
  vtkMapper::SetResolveCoincidentTopologyToDefault();
}

TEST(CutoffLayers, ChangesDuringACaptureStartItAgain)
{
  LayeredView view;
  view.Render({ 0.0, 0.3, 0.0, 0.3 });
  view.Render({ 0.0, 0.4, 0.0, 0.3 }); // the capture's first layer
  EXPECT_EQ(view.Layers->GetCaptures(), 1);
  vtkISRColorMapping::SetRange(view.MiddleActor, 0.0, 0.6); // mid-capture
  EXPECT_LE(WorstDifference(view.Render({ 0.0, 0.4, 0.0, 0.3 }), view.Reference()), 1);
  EXPECT_FALSE(view.Layers->GetLastFrameComposited());
  // A new capture of the new scene: four frames (three layers and the empty fourth).
  for (int frame = 0; frame < 4; ++frame)
  {
    const Cutoffs c = { 0.0, 0.45 + 0.05 * frame, 0.0, 0.3 };
    const auto pixels = view.Render(c);
    EXPECT_EQ(view.Layers->GetLastFrameComposited(), frame == 3) << "frame " << frame;
    EXPECT_LE(WorstDifference(pixels, view.Reference()), 1) << "frame " << frame;
  }
  EXPECT_EQ(view.Layers->GetCaptures(), 2);
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
}

TEST(CutoffLayers, MultisampledFramesRenderThroughTheDelegate)
{
  LayeredView view;
  view.Frame.Window->SetMultiSamples(4);
  view.Render({ 0.0, 0.3, 0.0, 0.3 });
  for (const Cutoffs& c : { Cutoffs{ 0.0, 0.4, 0.0, 0.3 }, Cutoffs{ 0.0, 0.6, 0.2, 0.5 } })
  {
    view.Render(c);
    EXPECT_FALSE(view.Layers->GetLastFrameComposited());
  }
  EXPECT_EQ(view.Layers->GetCaptures(), 0);
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
}

TEST(CutoffLayers, CoincidentSurfacesShowAsWithoutThePass)
{
  // A plane in its material colour, then a colour-mapped plane at the same depth, over a third
  // behind them. The ordinary frame's depth test (GL_LEQUAL) shows the later one where it is not
  // cut off and the earlier one where it is; the layers must keep both.
  isrRenderTest::Scene frame(Width, Height);
  frame.Add(isrRenderTest::MakeWaves(0.0), 0.9, 0.5, 0.1);
  vtkNew<vtkISRCutoffMapper> mapper;
  mapper->SetInputData(isrRenderTest::MakeWaves(0.0, 1.0));
  vtkNew<vtkActor> mapped;
  mapped->SetMapper(mapper);
  frame.Renderer->AddActor(mapped);
  frame.Add(isrRenderTest::MakeWaves(-0.1), 0.1, 0.9, 0.1);
  isrRenderTest::MapValues(mapped, 0.0, 1.2);
  isrRenderTest::LookAtWaves(frame.Renderer);
  vtkNew<vtkISRCutoffLayersPass> layers;
  layers->SetLayersPerFrame(8);
  vtkSmartPointer<vtkRenderStepsPass> layered = vtkISRRenderSteps::Make(layers);
  vtkNew<vtkRenderStepsPass> plain;
  frame.Renderer->SetPass(layered);
  vtkISRColorMapping::SetCutoff(mapped, 0.0, 0.3);
  frame.Pixels();
  for (const double high : { 0.4, 0.6, 0.8 })
  {
    vtkISRColorMapping::SetCutoff(mapped, 0.0, high);
    const auto composited = frame.Pixels();
    EXPECT_TRUE(layers->GetLastFrameComposited());
    frame.Renderer->SetPass(plain);
    const auto reference = frame.Pixels();
    frame.Renderer->SetPass(layered);
    EXPECT_LE(WorstDifference(composited, reference), 1) << "cutoff 0.." << high;
    // Where the mapped plane is cut off the first plane shows, not the one behind.
    EXPECT_GT(MaterialPixels(reference), Width * Height / 20) << "cutoff 0.." << high;
  }
  EXPECT_EQ(isrRenderTest::GLErrors(), 0u);
}
