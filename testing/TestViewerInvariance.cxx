// isr-viewer on data unlike the demo, as a user gets there: a mesh from another tool (.vtp)
// through `isr convert`, then headless screenshots. The same model scaled and moved far from the
// origin gives the same picture with the default camera and with --camera, SSAO and the shadow
// cube on; a flat mesh is seen face on.
#include "isrImageDifference.h"
#include "isrTestShapes.h"
#include "isrTestUtilities.h"
#include "isrTubeFixture.h"

#include "vtkISRClipPlane.h"

#include "vtkBoundingBox.h"
#include "vtkDataArray.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPNGReader.h"
#include "vtkPointData.h"
#include "vtkXMLPolyDataWriter.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace
{
namespace fs = std::filesystem;
using isrTestShapes::Placement;

struct Picture
{
  int Width = 0, Height = 0;
  std::vector<unsigned char> RGB;
};

Picture ReadPicture(const std::string& path)
{
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName(path.c_str());
  reader->Update();
  Picture picture;
  int* dims = reader->GetOutput()->GetDimensions();
  picture.Width = dims[0];
  picture.Height = dims[1];
  vtkDataArray* scalars = reader->GetOutput()->GetPointData()->GetScalars();
  if (!scalars)
    return picture;
  for (vtkIdType i = 0; i < scalars->GetNumberOfTuples(); ++i)
    for (int c = 0; c < 3; ++c)
      picture.RGB.push_back(static_cast<unsigned char>(scalars->GetComponent(i, c)));
  return picture;
}

isrImageDifference::Result Difference(const Picture& a, const Picture& b)
{
  // A missing or unreadable picture is a difference, never a match.
  if (a.RGB.empty() || b.RGB.empty() || a.Width != b.Width || a.Height != b.Height)
    return {};
  return isrImageDifference::Compare(a.RGB, b.RGB, a.Width, a.Height);
}

class ViewerInvariance : public ::testing::Test
{
protected:
  /// Writes `model` at `placement` as a .vtp (as another tool would), converts it into a scene.
  /// With `withValues`, a point array "wss" that rises along x (a colour-mapped map).
  std::string Convert(
    vtkPolyData* model, const Placement& placement, const std::string& name, bool withValues = false)
  {
    const std::string vtp = this->Scratch.Path + "/" + name + ".vtp";
    auto placed = isrTestShapes::Placed(model, placement);
    if (withValues)
    {
      vtkNew<vtkFloatArray> values;
      values->SetName("wss");
      for (vtkIdType i = 0; i < model->GetNumberOfPoints(); ++i)
        values->InsertNextValue(static_cast<float>(model->GetPoint(i)[0]));
      placed->GetPointData()->AddArray(values);
    }
    vtkNew<vtkXMLPolyDataWriter> writer;
    writer->SetFileName(vtp.c_str());
    writer->SetInputData(placed);
    writer->SetDataModeToAppended();
    writer->Write();
    const std::string out = this->Scratch.Path + "/" + name;
    const auto result = isrTest::RunIsr({ "convert", vtp, "-o", out, "--element", "model" });
    EXPECT_EQ(result.ExitCode, 0) << result.Output;
    return out + "/scene.isr";
  }

  Picture Screenshot(const std::string& scene, std::vector<std::string> arguments, const std::string& name)
  {
    const std::string png = this->Scratch.Path + "/" + name + ".png";
    arguments.insert(arguments.begin(), scene);
    for (const char* extra : { "--size", "400x300", "--screenshot" })
      arguments.push_back(extra);
    arguments.push_back(png);
    const auto run = isrTest::RunProgram(ISR_VIEWER_EXECUTABLE, arguments);
    EXPECT_EQ(run.ExitCode, 0) << run.Output;
    Picture picture = ReadPicture(png);
    EXPECT_FALSE(picture.RGB.empty()) << "no screenshot at " << png;
    return picture;
  }

  isrTest::ScratchDirectory Scratch;
};

// The reference at scale 1 at the origin against tiny, far and huge-and-far copies, compared as
// the pass tests compare (a one-pixel shift allowed): mean at most 0.5 of 255, at most 0.25 % of
// the pixels off by more than 24. The struts 10^4 diagonals away come closest (0.37, 0.15 %):
// their 32-bit vertices are exact to 6e-4 of the diagonal, over half a texel of the 1024 maps.
// A wrong shadow or occlusion costs 1 % to 50 %.
TEST_F(ViewerInvariance, SamePictureAtEveryScaleAndPlace)
{
  const Placement placements[] = { { 1, 0 }, { 1e-4, 0 }, { 1, 3000 }, { 1e3, 1e4 } };
  const std::vector<std::vector<std::string>> views = { { "--ssao", "--shadow-cube" },
    { "--shadow-cube", "--shadow-element-colors", "--camera", "30,20,1.3" },
    { "--ssao", "--camera", "-40,35,1.6" } };
  for (const char* modelName : { "SphereOnSlabWithPost", "StrutRing" })
  {
    auto model = std::string(modelName) == "StrutRing" ? isrTestShapes::StrutRing()
                                                       : isrTestShapes::SphereOnSlabWithPost();
    std::vector<std::string> scenes;
    for (std::size_t p = 0; p < std::size(placements); ++p)
      scenes.push_back(this->Convert(model, placements[p], std::string(modelName) + std::to_string(p)));
    for (std::size_t v = 0; v < views.size(); ++v)
    {
      const Picture reference = this->Screenshot(scenes[0], views[v], "reference");
      for (std::size_t p = 1; p < scenes.size(); ++p)
      {
        const auto difference = Difference(this->Screenshot(scenes[p], views[v], "placed"), reference);
        std::cerr << modelName << ", view " << v << ", " << placements[p].Name() << ": mean "
                  << difference.Mean << ", above 24: " << 100 * difference.FractionAbove24 << " %\n";
        EXPECT_LE(difference.Mean, 0.5) << modelName << ", view " << v << ", " << placements[p].Name();
        EXPECT_LE(difference.FractionAbove24, 0.0025)
          << modelName << ", view " << v << ", " << placements[p].Name();
      }
    }
  }
}

// A closed tube cut along its length by a tilted plane, capped: the plane given in the placed
// model's coordinates (as a user gives it for their data) cuts the same picture at every scale and
// place, with SSAO and the shadow cube; the caps are a large part of the picture.
TEST_F(ViewerInvariance, ClippedAndCappedTheSameAtEveryScaleAndPlace)
{
  auto tube = isrTest::ThickTube(0.6, 1.0, 4.0, 96);
  const Placement placements[] = { { 1, 0 }, { 1e-4, 0 }, { 1, 3000 }, { 1e3, 1e4 } };
  const double diagonal = vtkBoundingBox(tube->GetBounds()).GetDiagonalLength();
  const auto direction = isrTestShapes::OffsetDirection();
  auto clip = [&](const Placement& placement)
  {
    const double origin[3] = { 0, 0.1, 2 };
    vtkISRClipPlane plane;
    for (int c = 0; c < 3; ++c)
      plane.Origin[c] =
        placement.Scale * origin[c] + placement.Offset * placement.Scale * diagonal * direction[c];
    plane.Normal = { { 0, 1, 0.3 } };
    return plane.Format();
  };
  const std::vector<std::vector<std::string>> views = { { "--ssao", "--shadow-cube" },
    { "--camera", "30,20,1.2" } };
  std::vector<std::string> scenes;
  for (std::size_t p = 0; p < std::size(placements); ++p)
    scenes.push_back(this->Convert(tube, placements[p], "tube" + std::to_string(p)));
  for (std::size_t v = 0; v < views.size(); ++v)
  {
    auto view = [&](std::size_t p, bool caps)
    {
      auto arguments = views[v];
      arguments.insert(arguments.end(),
        { "--clip", clip(placements[p]), std::string("--caps=") + (caps ? "true" : "false") });
      return arguments;
    };
    const Picture reference = this->Screenshot(scenes[0], view(0, true), "reference");
    const auto uncapped = Difference(this->Screenshot(scenes[0], view(0, false), "uncapped"), reference);
    EXPECT_GE(uncapped.FractionAbove24, 0.03) << "view " << v << ": the caps are missing";
    for (std::size_t p = 1; p < scenes.size(); ++p)
    {
      const auto difference = Difference(this->Screenshot(scenes[p], view(p, true), "placed"), reference);
      std::cerr << "clipped tube, view " << v << ", " << placements[p].Name() << ": mean " << difference.Mean
                << ", above 24: " << 100 * difference.FractionAbove24 << " %\n";
      EXPECT_LE(difference.Mean, 0.5) << "view " << v << ", " << placements[p].Name();
      EXPECT_LE(difference.FractionAbove24, 0.0025) << "view " << v << ", " << placements[p].Name();
    }
  }
}

// An unrolled map on z = 0 (with a hole), colour-mapped: the default view looks at it face on, so
// it covers most of the picture, and the same at any scale and place.
TEST_F(ViewerInvariance, DefaultViewSeesAFlatMeshFaceOn)
{
  auto sheet = isrTestShapes::FlatSheetWithHole();
  const std::vector<std::string> mapped = { "--attribute", "wss" };
  const Picture reference = this->Screenshot(this->Convert(sheet, { 1, 0 }, "sheet", true), mapped, "sheet");
  ASSERT_FALSE(reference.RGB.empty());
  // The background is the first pixel's colour (a corner: the sheet is fitted with a margin).
  std::size_t covered = 0;
  for (std::size_t i = 0; i < reference.RGB.size(); i += 3)
    covered += std::abs(int(reference.RGB[i]) - int(reference.RGB[0])) +
                 std::abs(int(reference.RGB[i + 1]) - int(reference.RGB[1])) +
                 std::abs(int(reference.RGB[i + 2]) - int(reference.RGB[2])) >
               30;
  const double fraction = 3.0 * covered / reference.RGB.size();
  // 3 x 1.2 fitted into 4:3 less the legend's strip (a quarter of 400 pixels) covers about 23 %
  // less the hole; edge on it would be a line.
  EXPECT_GT(fraction, 0.15) << "the flat mesh covers " << 100 * fraction << " % of the picture";
  const Picture far =
    this->Screenshot(this->Convert(sheet, { 1e-3, 1e4 }, "sheetFar", true), mapped, "sheetFar");
  const auto difference = Difference(far, reference);
  EXPECT_LE(difference.Mean, 0.25);
  EXPECT_LE(difference.FractionAbove24, 0.001);
}
}
